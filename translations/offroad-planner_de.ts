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
        <location filename="../widgets/gui/layers_dock.cpp" line="64" />
        <source>Layer</source>
        <translation>Ebene</translation>
    </message>
    <message>
        <location filename="../widgets/gui/layers_dock.cpp" line="64" />
        <source>Features</source>
        <translation>Objekte</translation>
    </message>
    <message>
        <location filename="../widgets/gui/layers_dock.cpp" line="64" />
        <source>Class</source>
        <translation>Klasse</translation>
    </message>
    <message>
        <location filename="../widgets/gui/layers_dock.cpp" line="73" />
        <source>Vector layers: classified by their tags, or forced to a class</source>
        <translation>Vektorebenen: nach ihren Tags klassifiziert oder fest einer Klasse zugeordnet</translation>
    </message>
    <message>
        <location filename="../widgets/gui/layers_dock.cpp" line="76" />
        <source>&amp;Add layer…</source>
        <translation>Ebene &amp;hinzufügen…</translation>
    </message>
    <message>
        <location filename="../widgets/gui/layers_dock.cpp" line="77" />
        <source>&amp;Remove</source>
        <translation>&amp;Entfernen</translation>
    </message>
    <message>
        <location filename="../widgets/gui/layers_dock.cpp" line="78" />
        <source>Remove the selected layer from the map</source>
        <translation>Die ausgewählte Ebene von der Karte entfernen</translation>
    </message>
    <message>
        <location filename="../widgets/gui/layers_dock.cpp" line="91" />
        <source>Legend (show/hide)</source>
        <translation>Legende (ein/aus)</translation>
    </message>
    <message>
        <location filename="../widgets/gui/layers_dock.cpp" line="104" />
        <source>Intermediate map</source>
        <translation>Zwischenkarte</translation>
    </message>
    <message>
        <location filename="../widgets/gui/layers_dock.cpp" line="106" />
        <source>Show the class &amp;overlay</source>
        <translation>Klassen-&amp;Overlay zeigen</translation>
    </message>
    <message>
        <location filename="../widgets/gui/layers_dock.cpp" line="108" />
        <source>The planning grid's cell classes as a semi-transparent overlay</source>
        <translation>Die Zellklassen des Planungsrasters als halbtransparentes Overlay</translation>
    </message>
    <message>
        <location filename="../widgets/gui/layers_dock.cpp" line="113" />
        <location filename="../widgets/gui/layers_dock.cpp" line="175" />
        <source>Opacity:</source>
        <translation>Deckkraft:</translation>
    </message>
    <message>
        <location filename="../widgets/gui/layers_dock.cpp" line="117" />
        <source>Opacity of the class overlay</source>
        <translation>Deckkraft des Klassen-Overlays</translation>
    </message>
    <message>
        <location filename="../widgets/gui/layers_dock.cpp" line="154" />
        <source>Ground classes of the class overlay (from land cover and ground-cover tags); steep: steeper than the vehicle's slope limit, blocked</source>
        <translation>Untergrundklassen des Klassen-Overlays (aus Bodenbedeckung und Tags zur Bodenbeschaffenheit); zu steil: steiler als die Hangneigungsgrenze des Fahrzeugs, gesperrt</translation>
    </message>
    <message>
        <location filename="../widgets/gui/layers_dock.cpp" line="160" />
        <source>Terrain (elevation)</source>
        <translation>Gelände (Höhe)</translation>
    </message>
    <message>
        <location filename="../widgets/gui/layers_dock.cpp" line="162" />
        <location filename="../widgets/gui/layers_dock.cpp" line="206" />
        <source>No DEM: File ▸ Add Elevation, or drop one on the map</source>
        <translation>Kein DEM: Datei ▸ Höhendaten hinzufügen, oder eines auf die Karte ziehen</translation>
    </message>
    <message>
        <location filename="../widgets/gui/layers_dock.cpp" line="180" />
        <source>Opacity of the layer</source>
        <translation>Deckkraft der Ebene</translation>
    </message>
    <message>
        <location filename="../widgets/gui/layers_dock.cpp" line="185" />
        <source>Show the &amp;hillshade</source>
        <translation>&amp;Schummerung zeigen</translation>
    </message>
    <message>
        <location filename="../widgets/gui/layers_dock.cpp" line="186" />
        <source>Shaded relief of the DEM (GDAL hillshade, light from the north-west)</source>
        <translation>Schattiertes Relief des DEM (GDAL-Schummerung, Licht aus Nordwesten)</translation>
    </message>
    <message>
        <location filename="../widgets/gui/layers_dock.cpp" line="188" />
        <source>Show ground over the &amp;slope limit</source>
        <translation>Untergrund über der Hangneigungs&amp;grenze zeigen</translation>
    </message>
    <message>
        <location filename="../widgets/gui/layers_dock.cpp" line="189" />
        <source>DEM pixels steeper than the vehicle's slope limit (Vehicle &amp; planner dock)</source>
        <translation>DEM-Pixel, die steiler als die Hangneigungsgrenze des Fahrzeugs sind (Dock „Fahrzeug &amp; Planer“)</translation>
    </message>
    <message>
        <location filename="../widgets/gui/layers_dock.cpp" line="200" />
        <source>DEM %1: %2 × %3 pixels of %4 m</source>
        <translation>DEM %1: %2 × %3 Pixel zu %4 m</translation>
    </message>
    <message>
        <location filename="../widgets/gui/layers_dock.cpp" line="207" />
        <source>Land cover %1</source>
        <translation>Bodenbedeckung %1</translation>
    </message>
    <message>
        <location filename="../widgets/gui/layers_dock.cpp" line="226" />
        <source>%1 (!)</source>
        <translation>%1 (!)</translation>
    </message>
    <message>
        <location filename="../widgets/gui/layers_dock.cpp" line="227" />
        <source>; %1 unclassified</source>
        <translation>; %1 nicht klassifiziert</translation>
    </message>
    <message>
        <location filename="../widgets/gui/layers_dock.cpp" line="231" />
        <source>Auto (tags)</source>
        <translation>Automatisch (Tags)</translation>
    </message>
    <message>
        <location filename="../widgets/gui/layers_dock.cpp" line="236" />
        <source>Class of this layer's features: auto-classified by tags, or forced</source>
        <translation>Klasse der Objekte dieser Ebene: automatisch nach Tags klassifiziert oder fest vorgegeben</translation>
    </message>
</context>
<context>
    <name>offroad::gui::MainWindow</name>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="53" />
        <location filename="../widgets/gui/main_window.cpp" line="487" />
        <location filename="../widgets/gui/main_window.cpp" line="724" />
        <source>offroad-planner</source>
        <translation>offroad-planner</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="80" />
        <source>Loading %1…</source>
        <translation>Lade %1…</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="84" />
        <source>Planning: %1…</source>
        <translation>Planung: %1…</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="90" />
        <source>Route planned: %1 m in %2 s</source>
        <translation>Route geplant: %1 m in %2 s</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="99" />
        <source>Elevation: %1 (%2 × %3 pixels of %4 m)</source>
        <translation>Höhendaten: %1 (%2 × %3 Pixel zu %4 m)</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="104" />
        <source>Map rebuilt</source>
        <translation>Karte neu aufgebaut</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="119" />
        <source>%1 %2%</source>
        <translation>%1 %2 %</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="133" />
        <source>Open a map with File ▸ Open Map (Ctrl+O), or drop a raster and its layers on the window</source>
        <translation>Eine Karte mit Datei ▸ Karte öffnen (Ctrl+O) öffnen oder ein Raster und seine Ebenen auf das Fenster ziehen</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="157" />
        <source>Layers</source>
        <translation>Ebenen</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="158" />
        <source>History</source>
        <translation>Verlauf</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="163" />
        <source>Vehicle &amp; planner</source>
        <translation>Fahrzeug &amp; Planer</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="165" />
        <source>Route</source>
        <translation>Route</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="179" />
        <source>Elevation profile</source>
        <translation>Höhenprofil</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="218" />
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="219" />
        <source>&amp;Open Map…</source>
        <translation>Karte ö&amp;ffnen…</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="220" />
        <source>Open map (raster or project)</source>
        <translation>Karte öffnen (Raster oder Projekt)</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="221" />
        <location filename="../widgets/gui/main_window.cpp" line="244" />
        <source>Projects (*.offroad)</source>
        <translation>Projekte (*.offroad)</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="225" />
        <source>&amp;Add Layer…</source>
        <translation>Ebene &amp;hinzufügen…</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="225" />
        <source>Ctrl+L</source>
        <translation>Ctrl+L</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="226" />
        <source>Add vector layers</source>
        <translation>Vektorebenen hinzufügen</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="229" />
        <source>Add &amp;Elevation (DEM)…</source>
        <translation>Höh&amp;endaten (DEM) hinzufügen…</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="230" />
        <source>Add elevation (DEM)</source>
        <translation>Höhendaten (DEM) hinzufügen</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="233" />
        <source>Add Land &amp;Cover…</source>
        <translation>Bodenbede&amp;ckung hinzufügen…</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="234" />
        <source>Add land cover (ESA WorldCover codes)</source>
        <translation>Bodenbedeckung hinzufügen (ESA-WorldCover-Codes)</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="238" />
        <source>Open &amp;Demo Map</source>
        <translation>&amp;Demokarte öffnen</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="239" />
        <source>&amp;Recent Files</source>
        <translation>&amp;Zuletzt geöffnet</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="242" />
        <source>&amp;Save Project…</source>
        <translation>Projekt &amp;speichern…</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="244" />
        <source>Save project</source>
        <translation>Projekt speichern</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="249" />
        <source>Export Route as &amp;GeoJSON…</source>
        <translation>Route als &amp;GeoJSON exportieren…</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="249" />
        <source>Ctrl+E</source>
        <translation>Ctrl+E</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="251" />
        <location filename="../widgets/gui/main_window.cpp" line="256" />
        <source>Export route</source>
        <translation>Route exportieren</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="251" />
        <location filename="../widgets/gui/main_window.cpp" line="261" />
        <source>GeoJSON (*.geojson)</source>
        <translation>GeoJSON (*.geojson)</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="255" />
        <source>Export Route as G&amp;PX…</source>
        <translation>Route als G&amp;PX exportieren…</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="255" />
        <source>Ctrl+Shift+E</source>
        <translation>Ctrl+Shift+E</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="256" />
        <source>GPX (*.gpx)</source>
        <translation>GPX (*.gpx)</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="259" />
        <source>E&amp;xport Areas…</source>
        <translation>Flächen e&amp;xportieren…</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="261" />
        <source>Export drawn areas</source>
        <translation>Gezeichnete Flächen exportieren</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="264" />
        <source>&amp;Import Areas…</source>
        <translation>Flächen &amp;importieren…</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="265" />
        <source>Import areas</source>
        <translation>Flächen importieren</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="269" />
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="273" />
        <source>&amp;Edit</source>
        <translation>&amp;Bearbeiten</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="274" />
        <source>&amp;Undo</source>
        <translation>&amp;Rückgängig</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="277" />
        <source>&amp;Redo</source>
        <translation>&amp;Wiederherstellen</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="290" />
        <source>&amp;Delete Selected Vertex or Area	Del</source>
        <translation>Ausgewählten Punkt oder Fläche &amp;löschen	Del</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="296" />
        <source>&amp;Close Polygon	Enter</source>
        <translation>Polygon &amp;schließen	Enter</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="301" />
        <source>Clear &amp;Start and Goal</source>
        <translation>Start und Ziel &amp;entfernen</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="302" />
        <source>Clear start and goal</source>
        <translation>Start und Ziel entfernen</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="310" />
        <source>&amp;Tools</source>
        <translation>&amp;Werkzeuge</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="311" />
        <source>Tools</source>
        <translation>Werkzeuge</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="325" />
        <source>&amp;Navigate</source>
        <translation>&amp;Navigieren</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="325" />
        <source>N</source>
        <translation>N</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="326" />
        <source>Pan and zoom the map</source>
        <translation>Karte verschieben und zoomen</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="327" />
        <source>&amp;Edit Areas</source>
        <translation>Flächen &amp;bearbeiten</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="327" />
        <source>E</source>
        <translation>E</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="328" />
        <source>Select a polygon, drag its vertices, insert from mid-edge handles, Delete removes</source>
        <translation>Polygon auswählen, seine Punkte ziehen, über die Griffe in Kantenmitte Punkte einfügen, Del löscht</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="329" />
        <source>&amp;Keep-out Area</source>
        <translation>&amp;Sperrfläche</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="329" />
        <source>K</source>
        <translation>K</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="330" />
        <source>Draw a restricted polygon: click vertices, double-click or Enter closes</source>
        <translation>Sperrfläche zeichnen: Punkte anklicken, Doppelklick oder Enter schließt</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="331" />
        <source>&amp;Passable Area</source>
        <translation>&amp;Befahrbare Fläche</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="331" />
        <source>P</source>
        <translation>P</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="332" />
        <source>Draw a passable polygon: click vertices, double-click or Enter closes</source>
        <translation>Befahrbare Fläche zeichnen: Punkte anklicken, Doppelklick oder Enter schließt</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="333" />
        <source>&amp;Start</source>
        <translation>&amp;Start</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="333" />
        <source>S</source>
        <translation>S</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="334" />
        <source>Press at the start and drag towards its heading</source>
        <translation>Am Start drücken und in Richtung seines Kurses ziehen</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="335" />
        <source>&amp;Goal</source>
        <translation>&amp;Ziel</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="335" />
        <source>G</source>
        <translation>G</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="336" />
        <source>Press at the goal and drag towards its heading</source>
        <translation>Am Ziel drücken und in Richtung seines Kurses ziehen</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="342" />
        <source>&amp;Plan</source>
        <translation>&amp;Planen</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="344" />
        <source>&amp;Plan Route</source>
        <translation>Route &amp;planen</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="345" />
        <source>Plan a route from the start to the goal (F5)</source>
        <translation>Eine Route vom Start zum Ziel planen (F5)</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="346" />
        <source>&amp;Cancel Planning</source>
        <translation>Planung &amp;abbrechen</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="349" />
        <source>&amp;Re-plan When a Pose Moves</source>
        <translation>&amp;Neu planen, wenn sich eine Pose ändert</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="367" />
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="368" />
        <source>&amp;Fit Map</source>
        <translation>Karte &amp;einpassen</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="368" />
        <source>Ctrl+0</source>
        <translation>Ctrl+0</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="370" />
        <source>Zoom &amp;In</source>
        <translation>Ver&amp;größern</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="373" />
        <source>Zoom &amp;Out</source>
        <translation>Ver&amp;kleinern</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="376" />
        <source>&amp;Class Overlay</source>
        <translation>&amp;Klassen-Overlay</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="377" />
        <source>Ctrl+M</source>
        <translation>Ctrl+M</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="392" />
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="394" />
        <source>&amp;Keyboard Shortcuts</source>
        <translation>&amp;Tastenkürzel</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="396" />
        <source>Keyboard shortcuts</source>
        <translation>Tastenkürzel</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="397" />
        <source>&lt;table&gt;&lt;tr&gt;&lt;td&gt;Ctrl+O / Ctrl+L&lt;/td&gt;&lt;td&gt;open map / add layer&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;N E K P S G&lt;/td&gt;&lt;td&gt;navigate, edit areas, keep-out, passable, start, goal&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;click, double-click / Enter&lt;/td&gt;&lt;td&gt;add vertex, close polygon&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;Backspace / Esc&lt;/td&gt;&lt;td&gt;remove last vertex / cancel polygon&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;Del&lt;/td&gt;&lt;td&gt;delete selected vertex or area&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;press-drag&lt;/td&gt;&lt;td&gt;place start/goal and set its bearing&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;F5 / Shift+F5, Esc&lt;/td&gt;&lt;td&gt;plan / cancel planning&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;Ctrl+Z / Ctrl+Shift+Z&lt;/td&gt;&lt;td&gt;undo / redo&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;Ctrl+E / Ctrl+Shift+E&lt;/td&gt;&lt;td&gt;export GeoJSON / GPX&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;arrows, +/-, Ctrl+0&lt;/td&gt;&lt;td&gt;pan, zoom, fit&lt;/td&gt;&lt;/tr&gt;&lt;/table&gt;</source>
        <translation>&lt;table&gt;&lt;tr&gt;&lt;td&gt;Ctrl+O / Ctrl+L&lt;/td&gt;&lt;td&gt;Karte öffnen / Ebene hinzufügen&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;N E K P S G&lt;/td&gt;&lt;td&gt;Navigieren, Flächen bearbeiten, Sperrfläche, befahrbare Fläche, Start, Ziel&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;Klick, Doppelklick / Enter&lt;/td&gt;&lt;td&gt;Punkt hinzufügen, Polygon schließen&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;Backspace / Esc&lt;/td&gt;&lt;td&gt;letzten Punkt entfernen / Polygon verwerfen&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;Del&lt;/td&gt;&lt;td&gt;ausgewählten Punkt oder ausgewählte Fläche löschen&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;Drücken und Ziehen&lt;/td&gt;&lt;td&gt;Start/Ziel setzen und seinen Kurs festlegen&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;F5 / Shift+F5, Esc&lt;/td&gt;&lt;td&gt;planen / Planung abbrechen&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;Ctrl+Z / Ctrl+Shift+Z&lt;/td&gt;&lt;td&gt;rückgängig / wiederherstellen&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;Ctrl+E / Ctrl+Shift+E&lt;/td&gt;&lt;td&gt;GeoJSON / GPX exportieren&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;Pfeiltasten, +/-, Ctrl+0&lt;/td&gt;&lt;td&gt;verschieben, zoomen, einpassen&lt;/td&gt;&lt;/tr&gt;&lt;/table&gt;</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="411" />
        <source>&amp;About</source>
        <translation>Ü&amp;ber</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="412" />
        <source>About offroad-planner</source>
        <translation>Über offroad-planner</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="413" />
        <source>offroad-planner %1
Offline route planning for off-road vehicles.</source>
        <translation>offroad-planner %1
Offline-Routenplanung für Geländefahrzeuge.</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="429" />
        <source>Cursor latitude, longitude (WGS 84, decimal degrees)</source>
        <translation>Geografische Breite, Länge des Cursors (WGS 84, Dezimalgrad)</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="430" />
        <source>Cursor position in degrees, minutes, seconds</source>
        <translation>Cursorposition in Grad, Minuten, Sekunden</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="432" />
        <source>Grid cell (column, row) under the cursor and its class</source>
        <translation>Rasterzelle (Spalte, Zeile) unter dem Cursor und ihre Klasse</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="433" />
        <source>Map scale at 96 dpi</source>
        <translation>Kartenmaßstab bei 96 dpi</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="540" />
        <source>%1: no such file</source>
        <translation>%1: Datei nicht vorhanden</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="557" />
        <source>%1: not a raster, DEM, vector layer or project</source>
        <translation>%1: weder Raster noch DEM, Vektorebene oder Projekt</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="588" />
        <location filename="../widgets/gui/main_window.cpp" line="721" />
        <source>offroad-planner — %1</source>
        <translation>offroad-planner — %1</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="593" />
        <source>Open a map (raster) before adding elevation</source>
        <translation>Vor dem Hinzufügen von Höhendaten eine Karte (Raster) öffnen</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="596" />
        <source>Loading elevation %1…</source>
        <translation>Lade Höhendaten %1…</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="602" />
        <source>Open a map (raster) before adding land cover</source>
        <translation>Vor dem Hinzufügen der Bodenbedeckung eine Karte (Raster) öffnen</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="605" />
        <source>Loading land cover %1…</source>
        <translation>Lade Bodenbedeckung %1…</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="622" />
        <source>Open a map (raster) before adding layers</source>
        <translation>Vor dem Hinzufügen von Ebenen eine Karte (Raster) öffnen</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="631" />
        <source>The demo map is missing (%1)</source>
        <translation>Die Demokarte fehlt (%1)</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="673" />
        <source>Map loaded: %1 (%2 layers, %3 × %4 cells; %5)</source>
        <translation>Karte geladen: %1 (%2 Ebenen, %3 × %4 Zellen; %5)</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="692" />
        <source>Demo start and goal</source>
        <translation>Demo-Start und -Ziel</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="738" />
        <source>Wrote %1</source>
        <translation>%1 geschrieben</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="748" />
        <source>Wrote %1 areas to %2</source>
        <translation>%1 Flächen nach %2 geschrieben</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="759" />
        <source>Imported %1 areas from %2</source>
        <translation>%1 Flächen aus %2 importiert</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="766" />
        <source>Nothing to save: open a map first</source>
        <translation>Nichts zu speichern: zuerst eine Karte öffnen</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="770" />
        <source>%1: cannot be written</source>
        <translation>%1: kann nicht geschrieben werden</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="774" />
        <source>Saved %1</source>
        <translation>%1 gespeichert</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="783" />
        <source>%1: cannot be read</source>
        <translation>%1: kann nicht gelesen werden</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="784" />
        <source>%1: not an offroad-planner project</source>
        <translation>%1: kein offroad-planner-Projekt</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="809" />
        <source>Open project</source>
        <translation>Projekt öffnen</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="860" />
        <source>Cancelling…</source>
        <translation>Wird abgebrochen…</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="884" />
        <source>cell %1, %2: %3</source>
        <translation>Zelle %1, %2: %3</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="886" />
        <source>cell %1, %2</source>
        <translation>Zelle %1, %2</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="893" />
        <source>1:%1</source>
        <translation>1:%1</translation>
    </message>
    <message>
        <location filename="../widgets/gui/main_window.cpp" line="948" />
        <source>Quit and discard the unfinished polygon?</source>
        <translation>Beenden und das unfertige Polygon verwerfen?</translation>
    </message>
</context>
<context>
    <name>Tools</name>
    <message>
        <location filename="../widgets/gui/tools.cpp" line="45" />
        <source>Passable area: click to add vertices, double-click or Enter to close, Backspace removes the last, Esc cancels</source>
        <translation>Befahrbare Fläche: Klicken fügt Punkte hinzu, Doppelklick oder Enter schließt, Backspace entfernt den letzten, Esc bricht ab</translation>
    </message>
    <message>
        <location filename="../widgets/gui/tools.cpp" line="46" />
        <source>Keep-out area: click to add vertices, double-click or Enter to close, Backspace removes the last, Esc cancels</source>
        <translation>Sperrfläche: Klicken fügt Punkte hinzu, Doppelklick oder Enter schließt, Backspace entfernt den letzten, Esc bricht ab</translation>
    </message>
    <message>
        <location filename="../widgets/gui/tools.cpp" line="117" />
        <source>A polygon needs at least 3 vertices</source>
        <translation>Ein Polygon braucht mindestens 3 Punkte</translation>
    </message>
    <message>
        <location filename="../widgets/gui/tools.cpp" line="123" />
        <source>The polygon cannot be projected to the map's planning frame</source>
        <translation>Das Polygon kann nicht in das Planungskoordinatensystem der Karte projiziert werden</translation>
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
        <translation>Kurs %1°</translation>
    </message>
    <message>
        <location filename="../widgets/gui/tools.cpp" line="179" />
        <source>That point cannot be projected to the planning frame</source>
        <translation>Dieser Punkt kann nicht in das Planungskoordinatensystem projiziert werden</translation>
    </message>
<message>
        <location filename="../widgets/gui/tools.cpp" line="249" />
        <source>Area selected: drag a vertex, drag a mid-edge handle to insert one, Delete removes</source>
        <translation>Fläche ausgewählt: einen Punkt ziehen, einen Griff in Kantenmitte ziehen fügt einen ein, Del löscht</translation>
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
    <name>offroad::gui::ProfilePlot</name>
    <message>
        <location filename="../widgets/gui/profile_plot.cpp" line="47" />
        <location filename="../widgets/gui/profile_plot.cpp" line="104" />
        <location filename="../widgets/gui/profile_plot.cpp" line="117" />
        <source>No route yet</source>
        <translation>Noch keine Route</translation>
    </message>
    <message>
        <location filename="../widgets/gui/profile_plot.cpp" line="50" />
        <source>Move the mouse over the profile: the elevation and grade there, and a marker at that point of the route on the map. Line colour: grade below 8 % green, below 15 % yellow, steeper red.</source>
        <translation>Die Maus über das Profil bewegen: Höhe und Steigung an dieser Stelle sowie eine Markierung an diesem Punkt der Route auf der Karte. Linienfarbe: Steigung unter 8 % grün, unter 15 % gelb, steiler rot.</translation>
    </message>
    <message>
        <location filename="../widgets/gui/profile_plot.cpp" line="67" />
        <source>Distance (m)</source>
        <translation>Entfernung (m)</translation>
    </message>
    <message>
        <location filename="../widgets/gui/profile_plot.cpp" line="70" />
        <source>Elevation (m)</source>
        <translation>Höhe (m)</translation>
    </message>
    <message>
        <location filename="../widgets/gui/profile_plot.cpp" line="118" />
        <source>No elevation along the route: add a DEM (File ▸ Add Elevation)</source>
        <translation>Keine Höhendaten entlang der Route: ein DEM hinzufügen (Datei ▸ Höhendaten hinzufügen)</translation>
    </message>
    <message>
        <location filename="../widgets/gui/profile_plot.cpp" line="132" />
        <source>%1 m of route, climb %2 m, descent %3 m: hover for elevation and grade</source>
        <translation>%1 m Route, Anstieg %2 m, Abstieg %3 m: Maus darüber bewegen für Höhe und Steigung</translation>
    </message>
    <message>
        <location filename="../widgets/gui/profile_plot.cpp" line="197" />
        <source>%1 m: elevation %2 m, grade %3 %</source>
        <translation>%1 m: Höhe %2 m, Steigung %3 %</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <location filename="../widgets/gui/layers_dock.cpp" line="32" />
        <location filename="../widgets/gui/route_dock.cpp" line="36" />
        <source>Trail</source>
        <translation>Weg</translation>
    </message>
    <message>
        <location filename="../widgets/gui/layers_dock.cpp" line="33" />
        <location filename="../widgets/gui/vehicle_dock.cpp" line="200" />
        <source>Road</source>
        <translation>Straße</translation>
    </message>
    <message>
        <location filename="../widgets/gui/layers_dock.cpp" line="34" />
        <source>Obstacle (building)</source>
        <translation>Hindernis (Gebäude)</translation>
    </message>
    <message>
        <location filename="../widgets/gui/layers_dock.cpp" line="35" />
        <source>Water</source>
        <translation>Wasser</translation>
    </message>
    <message>
        <location filename="../widgets/gui/layers_dock.cpp" line="36" />
        <source>Tree</source>
        <translation>Baum</translation>
    </message>
    <message>
        <location filename="../widgets/gui/layers_dock.cpp" line="37" />
        <source>Restricted (keep-out)</source>
        <translation>Gesperrt</translation>
    </message>
    <message>
        <location filename="../widgets/gui/layers_dock.cpp" line="38" />
        <source>Passable</source>
        <translation>Befahrbar</translation>
    </message>
    <message>
        <location filename="../widgets/gui/layers_dock.cpp" line="39" />
        <source>Ground cover</source>
        <translation>Bodenbeschaffenheit</translation>
    </message>
    <message>
        <location filename="../widgets/gui/layers_dock.cpp" line="45" />
        <location filename="../widgets/gui/vehicle_dock.cpp" line="204" />
        <source>Open ground</source>
        <translation>Offenes Gelände</translation>
    </message>
    <message>
        <location filename="../widgets/gui/layers_dock.cpp" line="46" />
        <location filename="../widgets/gui/vehicle_dock.cpp" line="216" />
        <source>Forest</source>
        <translation>Wald</translation>
    </message>
    <message>
        <location filename="../widgets/gui/layers_dock.cpp" line="47" />
        <location filename="../widgets/gui/vehicle_dock.cpp" line="210" />
        <source>Scrub</source>
        <translation>Gebüsch</translation>
    </message>
    <message>
        <location filename="../widgets/gui/layers_dock.cpp" line="48" />
        <location filename="../widgets/gui/vehicle_dock.cpp" line="206" />
        <source>Grass, crop</source>
        <translation>Wiese, Acker</translation>
    </message>
    <message>
        <location filename="../widgets/gui/layers_dock.cpp" line="49" />
        <location filename="../widgets/gui/vehicle_dock.cpp" line="218" />
        <source>Wetland</source>
        <translation>Feuchtgebiet</translation>
    </message>
    <message>
        <location filename="../widgets/gui/layers_dock.cpp" line="50" />
        <location filename="../widgets/gui/vehicle_dock.cpp" line="212" />
        <source>Sand, scree</source>
        <translation>Sand, Geröll</translation>
    </message>
    <message>
        <location filename="../widgets/gui/layers_dock.cpp" line="51" />
        <location filename="../widgets/gui/vehicle_dock.cpp" line="214" />
        <source>Bare rock</source>
        <translation>Blanker Fels</translation>
    </message>
    <message>
        <location filename="../widgets/gui/layers_dock.cpp" line="52" />
        <location filename="../widgets/gui/vehicle_dock.cpp" line="208" />
        <source>Built-up</source>
        <translation>Bebaut</translation>
    </message>
    <message>
        <location filename="../widgets/gui/layers_dock.cpp" line="53" />
        <source>Too steep</source>
        <translation>Zu steil</translation>
    </message>
    <message>
        <location filename="../widgets/gui/planner_settings.cpp" line="53" />
        <source>Wheelbase must be positive metres</source>
        <translation>Der Radstand muss eine positive Meterzahl sein</translation>
    </message>
    <message>
        <location filename="../widgets/gui/planner_settings.cpp" line="55" />
        <source>Maximum steering angle must be in (0, 89) degrees</source>
        <translation>Der maximale Lenkwinkel muss in (0, 89) Grad liegen</translation>
    </message>
    <message>
        <location filename="../widgets/gui/planner_settings.cpp" line="56" />
        <source>Minimum radius must be zero or more metres</source>
        <translation>Der minimale Radius muss null oder mehr Meter betragen</translation>
    </message>
    <message>
        <location filename="../widgets/gui/planner_settings.cpp" line="57" />
        <source>Vehicle width must be positive metres</source>
        <translation>Die Fahrzeugbreite muss eine positive Meterzahl sein</translation>
    </message>
    <message>
        <location filename="../widgets/gui/planner_settings.cpp" line="58" />
        <source>Margin must be zero or more metres</source>
        <translation>Der Sicherheitsabstand muss null oder mehr Meter betragen</translation>
    </message>
    <message>
        <location filename="../widgets/gui/planner_settings.cpp" line="60" />
        <source>Clearance must be zero or more metres</source>
        <translation>Der Freiraum muss null oder mehr Meter betragen</translation>
    </message>
    <message>
        <location filename="../widgets/gui/planner_settings.cpp" line="62" />
        <source>Comfort clearance must be zero or more metres</source>
        <translation>Der Komfort-Freiraum muss null oder mehr Meter betragen</translation>
    </message>
    <message>
        <location filename="../widgets/gui/planner_settings.cpp" line="64" />
        <source>Comfort detour must be zero or more per cent</source>
        <translation>Der Komfort-Umweg muss null oder mehr Prozent betragen</translation>
    </message>
    <message>
        <location filename="../widgets/gui/planner_settings.cpp" line="65" />
        <source>Off-road cost must be 1 or more</source>
        <translation>Die Geländekosten müssen 1 oder mehr betragen</translation>
    </message>
    <message>
        <location filename="../widgets/gui/planner_settings.cpp" line="66" />
        <source>Time limit must be positive seconds</source>
        <translation>Das Zeitlimit muss eine positive Sekundenzahl sein</translation>
    </message>
    <message>
        <location filename="../widgets/gui/planner_settings.cpp" line="68" />
        <source>Cell size must be positive metres</source>
        <translation>Die Zellgröße muss eine positive Meterzahl sein</translation>
    </message>
    <message>
        <location filename="../widgets/gui/planner_settings.cpp" line="70" />
        <source>Smoothing weights must be zero or more</source>
        <translation>Die Glättungsgewichte müssen null oder mehr betragen</translation>
    </message>
    <message>
        <location filename="../widgets/gui/planner_settings.cpp" line="72" />
        <source>Slope limit must be in (0, 90) degrees</source>
        <translation>Die Hangneigungsgrenze muss in (0, 90) Grad liegen</translation>
    </message>
    <message>
        <location filename="../widgets/gui/planner_settings.cpp" line="75" />
        <source>Speeds must be zero (impassable) or more km/h</source>
        <translation>Geschwindigkeiten müssen null (unbefahrbar) oder mehr km/h betragen</translation>
    </message>
    <message>
        <location filename="../widgets/gui/planner_settings.cpp" line="77" />
        <source>At least one ground class needs a speed above 0 km/h</source>
        <translation>Mindestens eine Untergrundklasse braucht eine Geschwindigkeit über 0 km/h</translation>
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="38" />
        <source>Off-road grid</source>
        <translation>Gelände (Raster)</translation>
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="40" />
        <source>Hybrid A*</source>
        <translation>Hybrid A*</translation>
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="42" />
        <source>Smoothed</source>
        <translation>Geglättet</translation>
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="69" />
        <source>%1 h %2 min %3 s</source>
        <translation>%1 h %2 min %3 s</translation>
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="73" />
        <source>%1 min %2 s</source>
        <translation>%1 min %2 s</translation>
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="74" />
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="202" />
        <source>Trail, track</source>
        <translation>Weg, Fahrweg</translation>
    </message>
</context>
<context>
    <name>offroad::gui::RouteDock</name>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="80" />
        <source>&amp;Plan (F5)</source>
        <translation>&amp;Planen (F5)</translation>
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="82" />
        <source>Plan a route from the start to the goal on a worker thread</source>
        <translation>Eine Route vom Start zum Ziel in einem Hintergrund-Thread planen</translation>
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="83" />
        <source>&amp;Cancel</source>
        <translation>&amp;Abbrechen</translation>
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="85" />
        <source>Stop the running plan (Shift+F5)</source>
        <translation>Die laufende Planung anhalten (Shift+F5)</translation>
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="96" />
        <location filename="../widgets/gui/route_dock.cpp" line="139" />
        <source>idle</source>
        <translation>bereit</translation>
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="99" />
        <source>No route yet</source>
        <translation>Noch keine Route</translation>
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="116" />
        <source>Start and goal (lon, lat °, bearing ° from north)</source>
        <translation>Start und Ziel (Länge, Breite °, Kurs ° von Nord)</translation>
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="118" />
        <source>Start:</source>
        <translation>Start:</translation>
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="119" />
        <source>Goal:</source>
        <translation>Ziel:</translation>
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="131" />
        <source>starting…</source>
        <translation>starte…</translation>
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="132" />
        <source>Planning…</source>
        <translation>Plane…</translation>
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="144" />
        <source>Route out of date: the areas or poses changed (F5 to re-plan)</source>
        <translation>Route veraltet: Flächen oder Posen haben sich geändert (F5 plant neu)</translation>
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="178" />
        <source>%1 (%2 of %3)</source>
        <translation>%1 (%2 von %3)</translation>
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="202" />
        <source>Longitude, degrees east (WGS 84)</source>
        <translation>Geografische Länge, Grad Ost (WGS 84)</translation>
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="203" />
        <source>Latitude, degrees north (WGS 84)</source>
        <translation>Geografische Breite, Grad Nord (WGS 84)</translation>
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="205" />
        <source>Compass bearing, degrees clockwise from north; '—' = any heading</source>
        <translation>Kompasskurs, Grad im Uhrzeigersinn von Nord; '—' = beliebiger Kurs</translation>
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="212" />
        <source>Not placed yet: use the %1 tool (%2) or type a position and press Enter</source>
        <translation>Noch nicht gesetzt: das Werkzeug %1 (%2) verwenden oder eine Position eingeben und Enter drücken</translation>
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="213" />
        <source>Start</source>
        <translation>Start</translation>
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="213" />
        <source>Goal</source>
        <translation>Ziel</translation>
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="227" />
        <source>That position cannot be projected to the map's planning frame</source>
        <translation>Diese Position kann nicht in das Planungskoordinatensystem der Karte projiziert werden</translation>
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="260" />
        <source>&lt;i&gt;not placed&lt;/i&gt;</source>
        <translation>&lt;i&gt;nicht gesetzt&lt;/i&gt;</translation>
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="281" />
        <source>ETA</source>
        <translation>Fahrzeit</translation>
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="282" />
        <source>%1 (%2 profile)</source>
        <translation>%1 (Profil %2)</translation>
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="284" />
        <location filename="../widgets/gui/route_dock.cpp" line="293" />
        <source>Climb</source>
        <translation>Anstieg</translation>
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="284" />
        <location filename="../widgets/gui/route_dock.cpp" line="285" />
        <location filename="../widgets/gui/route_dock.cpp" line="299" />
        <location filename="../widgets/gui/route_dock.cpp" line="319" />
        <location filename="../widgets/gui/route_dock.cpp" line="327" />
        <source>%1 m</source>
        <translation>%1 m</translation>
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="285" />
        <source>Descent</source>
        <translation>Abstieg</translation>
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="286" />
        <source>Max grade</source>
        <translation>Max. Steigung</translation>
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="286" />
        <source>%1 %</source>
        <translation>%1 %</translation>
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="287" />
        <source>Max terrain slope</source>
        <translation>Max. Hangneigung</translation>
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="287" />
        <source>%1° (limit %2°)</source>
        <translation>%1° (Grenze %2°)</translation>
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="293" />
        <source>— (no DEM)</source>
        <translation>— (kein DEM)</translation>
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="297" />
        <source>On %1</source>
        <translation>Auf %1</translation>
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="319" />
        <source>Length</source>
        <translation>Länge</translation>
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="335" />
        <location filename="../widgets/gui/route_dock.cpp" line="361" />
        <source>Time %1</source>
        <translation>Zeit %1</translation>
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="335" />
        <location filename="../widgets/gui/route_dock.cpp" line="361" />
        <location filename="../widgets/gui/route_dock.cpp" line="362" />
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="342" />
        <source>Max curvature</source>
        <translation>Max. Krümmung</translation>
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="344" />
        <source>%1 1/m (vehicle limit %2 1/m%3)</source>
        <translation>%1 1/m (Fahrzeuggrenze %2 1/m%3)</translation>
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="347" />
        <source>, EXCEEDED</source>
        <translation>, ÜBERSCHRITTEN</translation>
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="348" />
        <source>%1 1/m (vehicle turns on the spot)</source>
        <translation>%1 1/m (Fahrzeug wendet auf der Stelle)</translation>
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="350" />
        <source>Min clearance</source>
        <translation>Min. Abstand</translation>
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="350" />
        <source>%1 m (required %2 m)</source>
        <translation>%1 m (gefordert %2 m)</translation>
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="353" />
        <source>CSD</source>
        <translation>CSD</translation>
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="353" />
        <source>%1 1/m</source>
        <translation>%1 1/m</translation>
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="354" />
        <source>Stops to reverse</source>
        <translation>Fahrtrichtungswechsel</translation>
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="356" />
        <source>Hybrid A* pieces</source>
        <translation>Hybrid-A*-Abschnitte</translation>
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="356" />
        <source>%1 of %2 solved, %3 fillets</source>
        <translation>%1 von %2 gelöst, %3 Ausrundungen</translation>
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="362" />
        <source>Wall time</source>
        <translation>Gesamtzeit</translation>
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="363" />
        <source>Route %1 m, %2 segments, ETA %3%4</source>
        <translation>Route %1 m, %2 Segmente, Fahrzeit %3%4</translation>
    </message>
    <message>
        <location filename="../widgets/gui/route_dock.cpp" line="368" />
        <source>, climb %1 m</source>
        <translation>, Anstieg %1 m</translation>
    </message>
</context>
<context>
    <name>offroad::gui::SceneOverlay</name>
    <message>
        <location filename="../widgets/gui/scene_overlay.cpp" line="231" />
        <source>Start</source>
        <translation>Start</translation>
    </message>
    <message>
        <location filename="../widgets/gui/scene_overlay.cpp" line="231" />
        <source>Goal</source>
        <translation>Ziel</translation>
    </message>
    <message>
        <location filename="../widgets/gui/scene_overlay.cpp" line="319" />
        <source>Point of the elevation profile under the mouse</source>
        <translation>Punkt des Höhenprofils unter der Maus</translation>
    </message>
</context>
<context>
    <name>offroad::gui::Session</name>
    <message>
        <location filename="../widgets/gui/session.cpp" line="197" />
        <source>layer is empty</source>
        <translation>Ebene ist leer</translation>
    </message>
    <message>
        <location filename="../widgets/gui/session.cpp" line="202" />
        <source>none of its %1 features is on the map</source>
        <translation>keines ihrer %1 Objekte liegt auf der Karte</translation>
    </message>
    <message>
        <location filename="../widgets/gui/session.cpp" line="204" />
        <source>none of its %1 features matched a class rule: set a class</source>
        <translation>keines ihrer %1 Objekte passt zu einer Klassenregel: eine Klasse festlegen</translation>
    </message>
    <message>
        <location filename="../widgets/gui/session.cpp" line="241" />
        <source>Open a map (raster) before adding layers</source>
        <translation>Vor dem Hinzufügen von Ebenen eine Karte (Raster) öffnen</translation>
    </message>
    <message>
        <location filename="../widgets/gui/session.cpp" line="288" />
        <source>Open a map (raster) before adding elevation or land cover</source>
        <translation>Vor dem Hinzufügen von Höhendaten oder Bodenbedeckung eine Karte (Raster) öffnen</translation>
    </message>
    <message>
        <location filename="../widgets/gui/session.cpp" line="429" />
        <source>No map: open a map first (File ▸ Open Map)</source>
        <translation>Keine Karte: zuerst eine Karte öffnen (Datei ▸ Karte öffnen)</translation>
    </message>
    <message>
        <location filename="../widgets/gui/session.cpp" line="431" />
        <source>No start pose: place it with the Start tool</source>
        <translation>Keine Startpose: mit dem Werkzeug Start setzen</translation>
    </message>
    <message>
        <location filename="../widgets/gui/session.cpp" line="433" />
        <source>No goal pose: place it with the Goal tool</source>
        <translation>Keine Zielpose: mit dem Werkzeug Ziel setzen</translation>
    </message>
    <message>
        <location filename="../widgets/gui/session.cpp" line="437" />
        <source>Already planning</source>
        <translation>Planung läuft bereits</translation>
    </message>
    <message>
        <location filename="../widgets/gui/session.cpp" line="782" />
        <source>Area not applied: %1</source>
        <translation>Fläche nicht übernommen: %1</translation>
    </message>
</context>
<context>
    <name>offroad::gui::VehicleDock</name>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="53" />
        <source>Reset to defaults</source>
        <translation>Standardwerte</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="66" />
        <source>Vehicle</source>
        <translation>Fahrzeug</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="69" />
        <source>Bicycle / Ackermann</source>
        <translation>Einspurmodell / Ackermann</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="70" />
        <source>Differential drive</source>
        <translation>Differentialantrieb</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="72" />
        <source>Skid-steer</source>
        <translation>Rutschlenkung (Skid-Steer)</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="73" />
        <source>How the vehicle steers (--vehicle bicycle|diff|skid)</source>
        <translation>Wie das Fahrzeug lenkt (--vehicle bicycle|diff|skid)</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="74" />
        <source>&amp;Model:</source>
        <translation>&amp;Modell:</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="76" />
        <source>Bicycle model: distance between the axles (--wheelbase)</source>
        <translation>Einspurmodell: Abstand zwischen den Achsen (--wheelbase)</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="77" />
        <source>&amp;Wheelbase:</source>
        <translation>&amp;Radstand:</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="78" />
        <source>Bicycle model: maximum steering angle (--max-steer)</source>
        <translation>Einspurmodell: maximaler Lenkwinkel (--max-steer)</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="79" />
        <source>Max &amp;steering:</source>
        <translation>Max. &amp;Lenkwinkel:</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="82" />
        <source>Differential/skid: minimum turning radius, 0 = turns on the spot (--min-radius)</source>
        <translation>Differential/Rutschlenkung: minimaler Wendekreisradius, 0 = wendet auf der Stelle (--min-radius)</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="83" />
        <source>Min &amp;radius:</source>
        <translation>Min. &amp;Radius:</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="84" />
        <source>Vehicle body width (--width)</source>
        <translation>Breite der Fahrzeugkarosserie (--width)</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="85" />
        <source>W&amp;idth:</source>
        <translation>B&amp;reite:</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="86" />
        <source>Safety margin on each side (--margin)</source>
        <translation>Sicherheitsabstand auf jeder Seite (--margin)</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="87" />
        <source>M&amp;argin:</source>
        <translation>Sicherheits&amp;abstand:</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="88" />
        <source>May drive backwards</source>
        <translation>Darf rückwärts fahren</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="89" />
        <source>Reeds-Shepp manoeuvres with reversing (--reverse)</source>
        <translation>Reeds-Shepp-Manöver mit Rückwärtsfahrt (--reverse)</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="94" />
        <source>Minimum turning radius of this vehicle: wheelbase / tan(max steering) for a bicycle</source>
        <translation>Minimaler Wendekreisradius dieses Fahrzeugs: Radstand / tan(max. Lenkwinkel) beim Einspurmodell</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="95" />
        <source>Turning radius:</source>
        <translation>Wendekreisradius:</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="100" />
        <source>Planner</source>
        <translation>Planer</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="102" />
        <source>Automatic (width/2 + margin)</source>
        <translation>Automatisch (Breite/2 + Sicherheitsabstand)</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="104" />
        <source>Clearance from every obstacle; automatic = half the width plus the margin</source>
        <translation>Freiraum zu jedem Hindernis; automatisch = halbe Breite plus Sicherheitsabstand</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="106" />
        <source>Required distance from any blocked cell (--clearance)</source>
        <translation>Geforderter Abstand zu jeder gesperrten Zelle (--clearance)</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="107" />
        <source>&amp;Clearance:</source>
        <translation>&amp;Freiraum:</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="111" />
        <source>Preferred distance from obstacles, kept where it makes the route at most the comfort detour longer; 0 or not more than the clearance: off (--comfort-clearance)</source>
        <translation>Bevorzugter Abstand zu Hindernissen, eingehalten, wo er die Route höchstens um den Komfort-Umweg verlängert; 0 oder nicht größer als der Freiraum: aus (--comfort-clearance)</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="114" />
        <source>Off</source>
        <translation>Aus</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="115" />
        <source>C&amp;omfort clearance:</source>
        <translation>K&amp;omfort-Freiraum:</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="118" />
        <source>Length the comfort clearance may add to the shortest route, in per cent (--comfort-detour, as a fraction)</source>
        <translation>Länge, die der Komfort-Freiraum der kürzesten Route hinzufügen darf, in Prozent (--comfort-detour, als Anteil)</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="121" />
        <source>Comfort &amp;detour:</source>
        <translation>Komfort-Umw&amp;eg:</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="122" />
        <source>Use the trail network</source>
        <translation>Wegenetz benutzen</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="124" />
        <source>Off: purely off-road routes (--no-trails)</source>
        <translation>Aus: reine Geländerouten (--no-trails)</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="127" />
        <source>Graph</source>
        <translation>Graph</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="128" />
        <source>Wavefront</source>
        <translation>Wellenfront</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="130" />
        <source>Routing along trails: vector graph or the paper's wavefront (--trail-method)</source>
        <translation>Routing entlang von Wegen: Vektorgraph oder das Wellenfront-Verfahren der Veröffentlichung (--trail-method)</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="131" />
        <source>&amp;Trail method:</source>
        <translation>&amp;Wegmethode:</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="133" />
        <source>JPS</source>
        <translation>JPS</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="134" />
        <source>A*</source>
        <translation>A*</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="136" />
        <source>Grid search for the off-road legs (--search)</source>
        <translation>Rastersuche für die Geländeabschnitte (--search)</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="137" />
        <source>S&amp;earch:</source>
        <translation>S&amp;uche:</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="140" />
        <source>Cost of one off-road metre relative to one trail metre (--offroad-cost)</source>
        <translation>Kosten eines Meters im Gelände im Verhältnis zu einem Meter auf einem Weg (--offroad-cost)</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="141" />
        <source>&amp;Off-road cost:</source>
        <translation>&amp;Geländekosten:</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="142" />
        <source>Time limit of one plan (--time-limit)</source>
        <translation>Zeitlimit einer Planung (--time-limit)</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="145" />
        <source>Time &amp;limit:</source>
        <translation>Zeit&amp;limit:</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="146" />
        <source>Raster resolution</source>
        <translation>Rasterauflösung</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="149" />
        <source>Grid cell side: automatic is the raster's ground resolution kept within [clearance / 8, clearance / 2], or a value (--cell-size); changing it rebuilds the map</source>
        <translation>Seitenlänge einer Rasterzelle: automatisch ist die Bodenauflösung des Rasters, begrenzt auf [Freiraum / 8, Freiraum / 2], oder ein fester Wert (--cell-size); eine Änderung baut die Karte neu auf</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="152" />
        <source>Grid cell side in metres (--cell-size); rebuilds the map</source>
        <translation>Seitenlänge einer Rasterzelle in Metern (--cell-size); baut die Karte neu auf</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="154" />
        <source>Cell si&amp;ze:</source>
        <translation>Zell&amp;größe:</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="160" />
        <source>Drivable route</source>
        <translation>Befahrbare Route</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="162" />
        <source>Hybrid A* at tight corners</source>
        <translation>Hybrid A* an engen Kurven</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="165" />
        <source>Make the route kinematically feasible: corner detection, Hybrid A*, fillets (--drivable)</source>
        <translation>Die Route kinematisch befahrbar machen: Eckenerkennung, Hybrid A*, Ausrundungen (--drivable)</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="168" />
        <source>Smooth the rest</source>
        <translation>Den Rest glätten</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="169" />
        <source>Voronoi-field smoother between the Hybrid A* pieces</source>
        <translation>Voronoi-Feld-Glättung zwischen den Hybrid-A*-Abschnitten</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="172" />
        <source>λo: weight of the obstacle (Voronoi field) term</source>
        <translation>λo: Gewicht des Hindernisterms (Voronoi-Feld)</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="173" />
        <source>Obstacle weight λo:</source>
        <translation>Hindernisgewicht λo:</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="174" />
        <source>λk: weight of the curvature penalty</source>
        <translation>λk: Gewicht des Krümmungsstrafterms</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="175" />
        <source>Curvature weight λk:</source>
        <translation>Krümmungsgewicht λk:</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="176" />
        <source>λs: weight of the smoothness term</source>
        <translation>λs: Gewicht des Glattheitsterms</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="177" />
        <source>Smoothness weight λs:</source>
        <translation>Glattheitsgewicht λs:</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="226" />
        <source>Ground and slope (vehicle profile)</source>
        <translation>Untergrund und Hangneigung (Fahrzeugprofil)</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="233" />
        <source>Built-in profiles: speeds per ground class and slope limit (--profile); choosing one replaces the fields below</source>
        <translation>Eingebaute Profile: Geschwindigkeiten je Untergrundklasse und Hangneigungsgrenze (--profile); die Auswahl eines Profils ersetzt die Felder darunter</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="240" />
        <source>&amp;Preset:</source>
        <translation>&amp;Vorlage:</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="243" />
        <source>Fastest (time)</source>
        <translation>Schnellste (Zeit)</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="244" />
        <source>Shortest (length)</source>
        <translation>Kürzeste (Länge)</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="246" />
        <source>What the planner minimises: travel time by the speeds below and the grade, or length (--objective)</source>
        <translation>Was der Planer minimiert: die Fahrzeit nach den Geschwindigkeiten unten und der Steigung, oder die Länge (--objective)</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="248" />
        <source>O&amp;bjective:</source>
        <translation>O&amp;ptimierungsziel:</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="250" />
        <source>Ground steeper than this is blocked (--max-slope); changing it rebuilds the map and plans again</source>
        <translation>Steilerer Untergrund ist gesperrt (--max-slope); eine Änderung baut die Karte neu auf und plant erneut</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="253" />
        <source>Slope &amp;limit:</source>
        <translation>Hang&amp;neigungsgrenze:</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="256" />
        <source>Ground</source>
        <translation>Untergrund</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="256" />
        <source>Speed</source>
        <translation>Geschwindigkeit</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="262" />
        <source>Speed on level ground per class, km/h; 0 = impassable</source>
        <translation>Geschwindigkeit auf ebenem Untergrund je Klasse, km/h; 0 = unbefahrbar</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="270" />
        <source>Speed on %1, km/h (0 = impassable)</source>
        <translation>Geschwindigkeit für %1, km/h (0 = unbefahrbar)</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="271" />
        <source>impassable</source>
        <translation>unbefahrbar</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="404" />
        <source>(modified)</source>
        <translation>(geändert)</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="407" />
        <source>%1 m (max curvature %2 1/m)</source>
        <translation>%1 m (max. Krümmung %2 1/m)</translation>
    </message>
    <message>
        <location filename="../widgets/gui/vehicle_dock.cpp" line="408" />
        <source>0 m (turns on the spot)</source>
        <translation>0 m (wendet auf der Stelle)</translation>
    </message>
</context>
<context>
    <name>Files</name>
    <message>
        <location filename="../widgets/gui/files.cpp" line="61" />
        <source>Elevation (*.tif *.tiff *.hgt *.vrt *.img *.asc *.dem);;All files (*)</source>
        <translation>Höhendaten (*.tif *.tiff *.hgt *.vrt *.img *.asc *.dem);;Alle Dateien (*)</translation>
    </message>
    <message>
        <location filename="../widgets/gui/files.cpp" line="65" />
        <source>Rasters (*.tif *.tiff *.vrt *.img *.jp2 *.png *.jpg);;All files (*)</source>
        <translation>Raster (*.tif *.tiff *.vrt *.img *.jp2 *.png *.jpg);;Alle Dateien (*)</translation>
    </message>
    <message>
        <location filename="../widgets/gui/files.cpp" line="68" />
        <source>Vector files (*.geojson *.json *.gpkg *.shp *.kml *.gpx *.osm *.pbf *.fgb);;All files (*)</source>
        <translation>Vektordateien (*.geojson *.json *.gpkg *.shp *.kml *.gpx *.osm *.pbf *.fgb);;Alle Dateien (*)</translation>
    </message>
    <message>
        <location filename="../widgets/gui/files.cpp" line="95" />
        <source>No route to export: plan first (F5)</source>
        <translation>Keine Route zum Exportieren: zuerst planen (F5)</translation>
    </message>
    <message>
        <location filename="../widgets/gui/files.cpp" line="96" />
        <location filename="../widgets/gui/files.cpp" line="113" />
        <source>No map</source>
        <translation>Keine Karte</translation>
    </message>
    <message>
        <location filename="../widgets/gui/files.cpp" line="114" />
        <source>There are no drawn areas to export</source>
        <translation>Es gibt keine gezeichneten Flächen zum Exportieren</translation>
    </message>
    <message>
        <location filename="../widgets/gui/files.cpp" line="117" />
        <source>GDAL has no GeoJSON driver</source>
        <translation>GDAL hat keinen GeoJSON-Treiber</translation>
    </message>
    <message>
        <location filename="../widgets/gui/files.cpp" line="122" />
        <source>cannot be written</source>
        <translation>kann nicht geschrieben werden</translation>
    </message>
    <message>
        <location filename="../widgets/gui/files.cpp" line="128" />
        <source>cannot create layer</source>
        <translation>Ebene kann nicht erstellt werden</translation>
    </message>
    <message>
        <location filename="../widgets/gui/files.cpp" line="135" />
        <source>An area cannot be converted to WGS 84</source>
        <translation>Eine Fläche kann nicht in WGS 84 umgerechnet werden</translation>
    </message>
    <message>
        <location filename="../widgets/gui/files.cpp" line="145" />
        <source>cannot write a feature</source>
        <translation>ein Objekt kann nicht geschrieben werden</translation>
    </message>
    <message>
        <location filename="../widgets/gui/files.cpp" line="149" />
        <source>cannot be replaced</source>
        <translation>kann nicht ersetzt werden</translation>
    </message>
    <message>
        <location filename="../widgets/gui/files.cpp" line="156" />
        <source>Open a map before importing areas</source>
        <translation>Vor dem Importieren von Flächen eine Karte öffnen</translation>
    </message>
    <message>
        <location filename="../widgets/gui/files.cpp" line="183" />
        <source>no polygon inside the map</source>
        <translation>kein Polygon innerhalb der Karte</translation>
    </message>
    <message>
        <location filename="../widgets/gui/files.cpp" line="186" />
        <source>Import %1 areas</source>
        <translation>%1 Flächen importieren</translation>
    </message>
</context>
</TS>