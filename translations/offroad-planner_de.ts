<?xml version='1.0' encoding='utf-8'?>
<TS version="2.1" language="de_DE">
<context>
    <name>Commands</name>
    <message>
        <location filename="../widgets/gui/commands.cpp" line="9" />
        <source>passable area</source>
        <translation>befahrbare Fläche</translation>
    </message>
    <message>
        <location filename="../widgets/gui/commands.cpp" line="10" />
        <source>keep-out area</source>
        <translation>Sperrfläche</translation>
    </message>
    <message>
        <location filename="../widgets/gui/commands.cpp" line="16" />
        <source>Draw %1</source>
        <translation>%1 zeichnen</translation>
    </message>
    <message>
        <location filename="../widgets/gui/commands.cpp" line="24" />
        <source>Delete %1</source>
        <translation>%1 löschen</translation>
    </message>
    <message>
        <location filename="../widgets/gui/commands.cpp" line="40" />
        <source>Set start</source>
        <translation>Start setzen</translation>
    </message>
    <message>
        <location filename="../widgets/gui/commands.cpp" line="41" />
        <source>Set goal</source>
        <translation>Ziel setzen</translation>
    </message>
</context>
<context>
    <name>offroad::gui::LayersDock</name>
    <message>
        <location filename="../widgets/gui/layers_dock.cpp" line="46" />
        <source>Layer</source>
        <translation>Ebene</translation>
    </message>
    <message>
        <location filename="../widgets/gui/layers_dock.cpp" line="46" />
        <source>Features</source>
        <translation>Objekte</translation>
    </message>
    <message>
        <location filename="../widgets/gui/layers_dock.cpp" line="46" />
        <source>Class</source>
        <translation>Klasse</translation>
    </message>
    <message>
        <location filename="../widgets/gui/layers_dock.cpp" line="55" />
        <source>Vector layers: classified by their tags, or forced to a class</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/layers_dock.cpp" line="58" />
        <source>&amp;Add layer…</source>
        <translation>Ebene &amp;hinzufügen…</translation>
    </message>
    <message>
        <location filename="../widgets/gui/layers_dock.cpp" line="59" />
        <source>&amp;Remove</source>
        <translation>&amp;Entfernen</translation>
    </message>
    <message>
        <location filename="../widgets/gui/layers_dock.cpp" line="60" />
        <source>Remove the selected layer from the map</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/layers_dock.cpp" line="73" />
        <source>Legend (show/hide)</source>
        <translation>Legende (ein/aus)</translation>
    </message>
    <message>
        <location filename="../widgets/gui/layers_dock.cpp" line="86" />
        <source>Intermediate map</source>
        <translation>Zwischenkarte</translation>
    </message>
    <message>
        <location filename="../widgets/gui/layers_dock.cpp" line="88" />
        <source>Show the class &amp;overlay</source>
        <translation>Klassen-&amp;Overlay zeigen</translation>
    </message>
    <message>
        <location filename="../widgets/gui/layers_dock.cpp" line="90" />
        <source>The planning grid's cell classes as a semi-transparent overlay</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/layers_dock.cpp" line="95" />
        <source>Opacity:</source>
        <translation>Deckkraft:</translation>
    </message>
    <message>
        <location filename="../widgets/gui/layers_dock.cpp" line="99" />
        <source>Opacity of the class overlay</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/layers_dock.cpp" line="126" />
        <source>%1 (!)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/layers_dock.cpp" line="127" />
        <source>; %1 unclassified</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/layers_dock.cpp" line="131" />
        <source>Auto (tags)</source>
        <translation>Automatisch (Tags)</translation>
    </message>
    <message>
        <location filename="../widgets/gui/layers_dock.cpp" line="136" />
        <source>Class of this layer's features: auto-classified by tags, or forced</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>offroad::gui::MainWindow</name>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="75" />
        <location filename="../widgets/gui/main_window.cpp" line="360" />
        <location filename="../widgets/gui/main_window.cpp" line="538" />
        <source>offroad-planner</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="100" />
        <source>Loading %1…</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="104" />
        <source>Planning: %1…</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="110" />
        <source>Route planned: %1 m in %2 s</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="120" />
        <source>%1 %2%</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="151" />
        <source>Layers</source>
        <translation>Ebenen</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="152" />
        <source>History</source>
        <translation>Verlauf</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="156" />
        <source>Vehicle &amp; planner</source>
        <translation>Fahrzeug &amp; Planer</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="158" />
        <source>Route</source>
        <translation>Route</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="183" />
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="184" />
        <source>&amp;Open Map…</source>
        <translation>Karte ö&amp;ffnen…</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="185" />
        <source>Open map (raster or project)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="186" />
        <location filename="../widgets/gui/main_window.cpp" line="197" />
        <source>Projects (*.offroad)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="189" />
        <source>&amp;Add Layer…</source>
        <translation>Ebene &amp;hinzufügen…</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="189" />
        <source>Ctrl+L</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="190" />
        <source>Add vector layers</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="193" />
        <source>Open &amp;Demo Map</source>
        <translation>&amp;Demokarte öffnen</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="194" />
        <source>&amp;Recent Files</source>
        <translation>&amp;Zuletzt geöffnet</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="196" />
        <source>&amp;Save Project…</source>
        <translation>Projekt &amp;speichern…</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="197" />
        <source>Save project</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="201" />
        <source>Export Route as &amp;GeoJSON…</source>
        <translation>Route als &amp;GeoJSON exportieren…</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="201" />
        <source>Ctrl+E</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="202" />
        <location filename="../widgets/gui/main_window.cpp" line="206" />
        <source>Export route</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="202" />
        <location filename="../widgets/gui/main_window.cpp" line="210" />
        <source>GeoJSON (*.geojson)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="205" />
        <source>Export Route as G&amp;PX…</source>
        <translation>Route als G&amp;PX exportieren…</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="205" />
        <source>Ctrl+Shift+E</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="206" />
        <source>GPX (*.gpx)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="209" />
        <source>E&amp;xport Areas…</source>
        <translation>Flächen e&amp;xportieren…</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="210" />
        <source>Export drawn areas</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="213" />
        <source>&amp;Import Areas…</source>
        <translation>Flächen &amp;importieren…</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="214" />
        <source>Import areas</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="218" />
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="220" />
        <source>&amp;Edit</source>
        <translation>&amp;Bearbeiten</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="221" />
        <source>&amp;Undo</source>
        <translation>&amp;Rückgängig</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="224" />
        <source>&amp;Redo</source>
        <translation>&amp;Wiederherstellen</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="236" />
        <source>&amp;Delete Selected Vertex or Area	Del</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="239" />
        <source>&amp;Close Polygon	Enter</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="243" />
        <source>Clear &amp;Start and Goal</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="244" />
        <source>Clear start and goal</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="250" />
        <source>&amp;Tools</source>
        <translation>&amp;Werkzeuge</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="251" />
        <source>Tools</source>
        <translation>Werkzeuge</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="264" />
        <source>&amp;Navigate</source>
        <translation>&amp;Navigieren</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="264" />
        <source>N</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="264" />
        <source>Pan and zoom the map</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="265" />
        <source>&amp;Edit Areas</source>
        <translation>Flächen &amp;bearbeiten</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="265" />
        <source>E</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="266" />
        <source>Select a polygon, drag its vertices, insert from mid-edge handles, Delete removes</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="267" />
        <source>&amp;Keep-out Area</source>
        <translation>&amp;Sperrfläche</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="267" />
        <source>K</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="268" />
        <source>Draw a restricted polygon: click vertices, double-click or Enter closes</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="269" />
        <source>&amp;Passable Area</source>
        <translation>&amp;Befahrbare Fläche</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="269" />
        <source>P</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="270" />
        <source>Draw a passable polygon: click vertices, double-click or Enter closes</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="271" />
        <source>&amp;Start</source>
        <translation>&amp;Start</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="271" />
        <source>S</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="272" />
        <source>Press at the start and drag towards its heading</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="273" />
        <source>&amp;Goal</source>
        <translation>&amp;Ziel</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="273" />
        <source>G</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="274" />
        <source>Press at the goal and drag towards its heading</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="277" />
        <source>&amp;Plan</source>
        <translation>&amp;Planen</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="278" />
        <source>&amp;Plan Route</source>
        <translation>Route &amp;planen</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="279" />
        <source>Plan a route from the start to the goal (F5)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="280" />
        <source>&amp;Cancel Planning</source>
        <translation>Planung &amp;abbrechen</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="282" />
        <source>&amp;Re-plan When a Pose Moves</source>
        <translation>&amp;Neu planen, wenn sich eine Pose ändert</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="296" />
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="297" />
        <source>&amp;Fit Map</source>
        <translation>Karte &amp;einpassen</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="297" />
        <source>Ctrl+0</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="298" />
        <source>Zoom &amp;In</source>
        <translation>Ver&amp;größern</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="301" />
        <source>Zoom &amp;Out</source>
        <translation>Ver&amp;kleinern</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="304" />
        <source>&amp;Class Overlay</source>
        <translation>&amp;Klassen-Overlay</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="304" />
        <source>Ctrl+M</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="316" />
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="317" />
        <source>&amp;Keyboard Shortcuts</source>
        <translation>&amp;Tastenkürzel</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="319" />
        <source>Keyboard shortcuts</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="320" />
        <source>&lt;table&gt;&lt;tr&gt;&lt;td&gt;Ctrl+O / Ctrl+L&lt;/td&gt;&lt;td&gt;open map / add layer&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;N E K P S G&lt;/td&gt;&lt;td&gt;navigate, edit areas, keep-out, passable, start, goal&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;click, double-click / Enter&lt;/td&gt;&lt;td&gt;add vertex, close polygon&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;Backspace / Esc&lt;/td&gt;&lt;td&gt;remove last vertex / cancel polygon&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;Del&lt;/td&gt;&lt;td&gt;delete selected vertex or area&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;press-drag&lt;/td&gt;&lt;td&gt;place start/goal and set its bearing&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;F5 / Shift+F5, Esc&lt;/td&gt;&lt;td&gt;plan / cancel planning&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;Ctrl+Z / Ctrl+Shift+Z&lt;/td&gt;&lt;td&gt;undo / redo&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;Ctrl+E / Ctrl+Shift+E&lt;/td&gt;&lt;td&gt;export GeoJSON / GPX&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;arrows, +/-, Ctrl+0&lt;/td&gt;&lt;td&gt;pan, zoom, fit&lt;/td&gt;&lt;/tr&gt;&lt;/table&gt;</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="332" />
        <source>&amp;About</source>
        <translation>Ü&amp;ber</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="333" />
        <source>About offroad-planner</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="334" />
        <source>offroad-planner %1
Offline route planning for off-road vehicles.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="348" />
        <source>Cursor latitude, longitude (WGS 84, decimal degrees)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="349" />
        <source>Cursor position in degrees, minutes, seconds</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="350" />
        <source>Grid cell (column, row) under the cursor and its class</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="351" />
        <source>Map scale at 96 dpi</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="395" />
        <source>%1: no such file</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="404" />
        <source>%1: not a raster, vector layer or project</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="429" />
        <location filename="../widgets/gui/main_window.cpp" line="535" />
        <source>offroad-planner — %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="434" />
        <source>Open a map (raster) before adding layers</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="443" />
        <source>The demo map is missing (%1)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="476" />
        <source>Map loaded: %1 (%2 layers, %3 × %4 cells of %5 m)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="507" />
        <source>Demo start and goal</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="552" />
        <source>Wrote %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="562" />
        <source>Wrote %1 areas to %2</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="573" />
        <source>Imported %1 areas from %2</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="580" />
        <source>Nothing to save: open a map first</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="610" />
        <source>%1: cannot be written</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="614" />
        <source>Saved %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="621" />
        <source>%1: cannot be read</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="628" />
        <source>%1: not an offroad-planner project</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="651" />
        <source>Open project</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="708" />
        <source>Cancelling…</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="731" />
        <source>cell %1, %2: %3</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="732" />
        <source>cell %1, %2</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="738" />
        <source>1:%1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="791" />
        <source>Quit and discard the unfinished polygon?</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>Tools</name>
    <message>
        <location filename="../widgets/gui/tools.cpp" line="45" />
        <source>Passable area: click to add vertices, double-click or Enter to close, Backspace removes the last, Esc cancels</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/tools.cpp" line="46" />
        <source>Keep-out area: click to add vertices, double-click or Enter to close, Backspace removes the last, Esc cancels</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/tools.cpp" line="117" />
        <source>A polygon needs at least 3 vertices</source>
        <translation>Ein Polygon braucht mindestens 3 Punkte</translation>
    </message>
    <message>
        <location filename="../widgets/gui/tools.cpp" line="123" />
        <source>The polygon cannot be projected to the map's planning frame</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/tools.cpp" line="129" />
        <source>Area added (Ctrl+Z to undo)</source>
        <translation>Fläche hinzugefügt (Strg+Z macht rückgängig)</translation>
    </message>
    <message>
        <location filename="../widgets/gui/tools.cpp" line="135" />
        <source>Discard the unfinished polygon with %1 vertices?</source>
        <translation>Das unfertige Polygon mit %1 Punkten verwerfen?</translation>
    </message>
    <message>
        <location filename="../widgets/gui/tools.cpp" line="139" />
        <source>Polygon cancelled</source>
        <translation>Polygon verworfen</translation>
    </message>
<message>
        <location filename="../widgets/gui/tools.cpp" line="165" />
        <source>Bearing %1°</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/tools.cpp" line="179" />
        <source>That point cannot be projected to the planning frame</source>
        <translation type="unfinished" />
    </message>
<message>
        <location filename="../widgets/gui/tools.cpp" line="249" />
        <source>Area selected: drag a vertex, drag a mid-edge handle to insert one, Delete removes</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/tools.cpp" line="287" />
        <source>Insert vertex</source>
        <translation>Punkt einfügen</translation>
    </message>
    <message>
        <location filename="../widgets/gui/tools.cpp" line="287" />
        <source>Move vertex</source>
        <translation>Punkt verschieben</translation>
    </message>
    <message>
        <location filename="../widgets/gui/tools.cpp" line="303" />
        <source>Delete vertex</source>
        <translation>Punkt löschen</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <location filename="../widgets/gui/layers_dock.cpp" line="29" />
        <location filename="../widgets/gui/route_dock.cpp" line="33" />
        <source>Trail</source>
        <translation>Weg</translation>
    </message>
    <message>
        <location filename="../widgets/gui/layers_dock.cpp" line="30" />
        <source>Road</source>
        <translation>Straße</translation>
    </message>
    <message>
        <location filename="../widgets/gui/layers_dock.cpp" line="31" />
        <source>Obstacle (building)</source>
        <translation>Hindernis (Gebäude)</translation>
    </message>
    <message>
        <location filename="../widgets/gui/layers_dock.cpp" line="32" />
        <source>Water</source>
        <translation>Wasser</translation>
    </message>
    <message>
        <location filename="../widgets/gui/layers_dock.cpp" line="33" />
        <source>Tree</source>
        <translation>Baum</translation>
    </message>
    <message>
        <location filename="../widgets/gui/layers_dock.cpp" line="34" />
        <source>Restricted (keep-out)</source>
        <translation>Gesperrt</translation>
    </message>
    <message>
        <location filename="../widgets/gui/layers_dock.cpp" line="35" />
        <source>Passable</source>
        <translation>Befahrbar</translation>
    </message>
    <message>
        <location filename="../widgets/gui/planner_settings.cpp" line="44" />
        <source>Wheelbase must be positive metres</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/planner_settings.cpp" line="46" />
        <source>Maximum steering angle must be in (0, 89) degrees</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/planner_settings.cpp" line="47" />
        <source>Minimum radius must be zero or more metres</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/planner_settings.cpp" line="48" />
        <source>Vehicle width must be positive metres</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/planner_settings.cpp" line="49" />
        <source>Margin must be zero or more metres</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/planner_settings.cpp" line="51" />
        <source>Clearance must be zero or more metres</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/planner_settings.cpp" line="52" />
        <source>Off-road cost must be 1 or more</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/planner_settings.cpp" line="53" />
        <source>Time limit must be positive seconds</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/planner_settings.cpp" line="54" />
        <source>Cell size must be positive metres</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/planner_settings.cpp" line="56" />
        <source>Smoothing weights must be zero or more</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="34" />
        <source>Off-road grid</source>
        <translation>Gelände (Raster)</translation>
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="35" />
        <source>Hybrid A*</source>
        <translation>Hybrid A*</translation>
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="36" />
        <source>Smoothed</source>
        <translation>Geglättet</translation>
    </message>
</context>
<context>
    <name>offroad::gui::RouteDock</name>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="54" />
        <source>&amp;Plan (F5)</source>
        <translation>&amp;Planen (F5)</translation>
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="56" />
        <source>Plan a route from the start to the goal on a worker thread</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="57" />
        <source>&amp;Cancel</source>
        <translation>&amp;Abbrechen</translation>
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="59" />
        <source>Stop the running plan (Shift+F5)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="70" />
        <location filename="../widgets/gui/route_dock.cpp" line="113" />
        <source>idle</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="73" />
        <source>No route yet</source>
        <translation>Noch keine Route</translation>
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="90" />
        <source>Start and goal (lon, lat °, bearing ° from north)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="92" />
        <source>Start:</source>
        <translation>Start:</translation>
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="93" />
        <source>Goal:</source>
        <translation>Ziel:</translation>
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="105" />
        <source>starting…</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="106" />
        <source>Planning…</source>
        <translation>Plane…</translation>
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="118" />
        <source>Route out of date: the areas or poses changed (F5 to re-plan)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="139" />
        <source>%1 (%2 of %3)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="163" />
        <source>Longitude, degrees east (WGS 84)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="164" />
        <source>Latitude, degrees north (WGS 84)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="165" />
        <source>Compass bearing, degrees clockwise from north; '—' = any heading</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="179" />
        <source>That position cannot be projected to the map's planning frame</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="229" />
        <source>Length</source>
        <translation>Länge</translation>
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="229" />
        <location filename="../widgets/gui/route_dock.cpp" line="236" />
        <source>%1 m</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="244" />
        <location filename="../widgets/gui/route_dock.cpp" line="263" />
        <source>Time %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="244" />
        <location filename="../widgets/gui/route_dock.cpp" line="263" />
        <location filename="../widgets/gui/route_dock.cpp" line="264" />
        <source>%1 s</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="250" />
        <source>Max curvature</source>
        <translation>Max. Krümmung</translation>
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="252" />
        <source>%1 1/m (vehicle limit %2 1/m%3)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="255" />
        <source>, EXCEEDED</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="256" />
        <source>%1 1/m (vehicle turns on the spot)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="258" />
        <source>Min clearance</source>
        <translation>Min. Abstand</translation>
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="258" />
        <source>%1 m (required %2 m)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="259" />
        <source>CSD</source>
        <translation>CSD</translation>
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="259" />
        <source>%1 1/m</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="261" />
        <source>Hybrid A* pieces</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="261" />
        <source>%1 of %2 solved, %3 fillets</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="264" />
        <source>Wall time</source>
        <translation>Gesamtzeit</translation>
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="265" />
        <source>Route %1 m, %2 segments</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>offroad::gui::SceneOverlay</name>
    <message>
        <location filename="../widgets/gui/scene_overlay.cpp" line="214" />
        <source>Start</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/scene_overlay.cpp" line="214" />
        <source>Goal</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>offroad::gui::Session</name>
    <message>
        <location filename="../widgets/gui/session.cpp" line="102" />
        <source>Open a map (raster) before adding layers</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/session.cpp" line="208" />
        <source>No map: open a map first (File ▸ Open Map)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/session.cpp" line="209" />
        <source>No start pose: place it with the Start tool</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/session.cpp" line="210" />
        <source>No goal pose: place it with the Goal tool</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/session.cpp" line="212" />
        <source>Already planning</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/session.cpp" line="278" />
        <source>layer is empty</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/session.cpp" line="280" />
        <source>no feature inside the map</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/session.cpp" line="281" />
        <source>no feature matched a class rule: set a class</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/session.cpp" line="428" />
        <source>Area not applied: %1</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>offroad::gui::VehicleDock</name>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="44" />
        <source>Vehicle</source>
        <translation>Fahrzeug</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="47" />
        <source>Bicycle / Ackermann</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="48" />
        <source>Differential drive</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="49" />
        <source>Skid-steer</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="50" />
        <source>How the vehicle steers (--vehicle bicycle|diff|skid)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="51" />
        <source>&amp;Model:</source>
        <translation>&amp;Modell:</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="52" />
        <source>Bicycle model: distance between the axles (--wheelbase)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="53" />
        <source>&amp;Wheelbase:</source>
        <translation>&amp;Radstand:</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="54" />
        <source>Bicycle model: maximum steering angle (--max-steer)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="55" />
        <source>Max &amp;steering:</source>
        <translation>Max. &amp;Lenkwinkel:</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="57" />
        <source>Differential/skid: minimum turning radius, 0 = turns on the spot (--min-radius)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="58" />
        <source>Min &amp;radius:</source>
        <translation>Min. &amp;Radius:</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="59" />
        <source>Vehicle body width (--width)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="60" />
        <source>W&amp;idth:</source>
        <translation>B&amp;reite:</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="61" />
        <source>Safety margin on each side (--margin)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="62" />
        <source>M&amp;argin:</source>
        <translation>Sicherheits&amp;abstand:</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="63" />
        <source>May drive backwards</source>
        <translation>Darf rückwärts fahren</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="64" />
        <source>Reeds-Shepp manoeuvres with reversing (--reverse)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="68" />
        <source>Minimum turning radius of this vehicle: wheelbase / tan(max steering) for a bicycle</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="69" />
        <source>Turning radius:</source>
        <translation>Wendekreisradius:</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="72" />
        <source>Planner</source>
        <translation>Planer</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="74" />
        <source>Automatic (width/2 + margin)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="75" />
        <source>Clearance from every obstacle; automatic = half the width plus the margin</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="76" />
        <source>Required distance from any blocked cell (--clearance)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="77" />
        <source>&amp;Clearance:</source>
        <translation>&amp;Freiraum:</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="79" />
        <source>Use the trail network</source>
        <translation>Wegenetz benutzen</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="80" />
        <source>Off: purely off-road routes (--no-trails)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="83" />
        <source>Graph</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="84" />
        <source>Wavefront</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="85" />
        <source>Routing along trails: vector graph or the paper's wavefront (--trail-method)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="86" />
        <source>&amp;Trail method:</source>
        <translation>&amp;Wegmethode:</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="88" />
        <source>JPS</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="89" />
        <source>A*</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="90" />
        <source>Grid search for the off-road legs (--search)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="91" />
        <source>S&amp;earch:</source>
        <translation>S&amp;uche:</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="92" />
        <source>Cost of one off-road metre relative to one trail metre (--offroad-cost)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="93" />
        <source>&amp;Off-road cost:</source>
        <translation>&amp;Geländekosten:</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="94" />
        <source>Time limit of one plan (--time-limit)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="95" />
        <source>Time &amp;limit:</source>
        <translation>Zeit&amp;limit:</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="96" />
        <source>Raster resolution</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="97" />
        <source>Grid cell side: the raster's ground resolution, or a value (--cell-size); changing it rebuilds the map</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="98" />
        <source>Grid cell side in metres (--cell-size); rebuilds the map</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="99" />
        <source>Cell si&amp;ze:</source>
        <translation>Zell&amp;größe:</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="103" />
        <source>Drivable route</source>
        <translation>Befahrbare Route</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="105" />
        <source>Hybrid A* at tight corners</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="106" />
        <source>Make the route kinematically feasible: corner detection, Hybrid A*, fillets (--drivable)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="108" />
        <source>Smooth the rest</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="109" />
        <source>Voronoi-field smoother between the Hybrid A* pieces</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="111" />
        <source>λo: weight of the obstacle (Voronoi field) term</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="112" />
        <source>Obstacle weight λo:</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="113" />
        <source>λk: weight of the curvature penalty</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="114" />
        <source>Curvature weight λk:</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="115" />
        <source>λs: weight of the smoothness term</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="116" />
        <source>Smoothness weight λs:</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="119" />
        <source>Reset to defaults</source>
        <translation>Standardwerte</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="204" />
        <source>%1 m (max curvature %2 1/m)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="205" />
        <source>0 m (turns on the spot)</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>Files</name>
    <message>
        <location filename="../widgets/gui/files.cpp" line="46" />
        <source>Rasters (*.tif *.tiff *.vrt *.img *.jp2 *.png *.jpg);;All files (*)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/files.cpp" line="49" />
        <source>Vector files (*.geojson *.json *.gpkg *.shp *.kml *.gpx *.osm *.pbf *.fgb);;All files (*)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/files.cpp" line="95" />
        <source>No route to export: plan first (F5)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/files.cpp" line="96" />
        <location filename="../widgets/gui/files.cpp" line="113" />
        <source>No map</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/files.cpp" line="114" />
        <source>There are no drawn areas to export</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/files.cpp" line="117" />
        <source>GDAL has no GeoJSON driver</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/files.cpp" line="122" />
        <source>cannot be written</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/files.cpp" line="128" />
        <source>cannot create layer</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/files.cpp" line="135" />
        <source>An area cannot be converted to WGS 84</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/files.cpp" line="145" />
        <source>cannot write a feature</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/files.cpp" line="149" />
        <source>cannot be replaced</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/files.cpp" line="156" />
        <source>Open a map before importing areas</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/files.cpp" line="183" />
        <source>no polygon inside the map</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../widgets/gui/files.cpp" line="186" />
        <source>Import %1 areas</source>
        <translation type="unfinished" />
    </message>
</context>
</TS>