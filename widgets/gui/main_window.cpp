#include "gui/main_window.hpp"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCheckBox>
#include <QCloseEvent>
#include <QDateTime>
#include <QDir>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QElapsedTimer>
#include <QFileDialog>
#include <QFileInfo>
#include <QGuiApplication>
#include <QJsonArray>
#include <QKeyEvent>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QPushButton>
#include <QScrollArea>
#include <QSettings>
#include <QStatusBar>
#include <QTimer>
#include <QToolBar>
#include <QUndoStack>
#include <QUndoView>
#include <QUrl>

#include "gui/autosave.hpp"
#include "gui/commands.hpp"
#include "gui/files.hpp"
#include "gui/layers_dock.hpp"
#include "gui/profile_plot.hpp"
#include "gui/project_file.hpp"
#include "gui/route_dock.hpp"
#include "gui/scene_geo.hpp"
#include "gui/scene_overlay.hpp"
#include "gui/vehicle_dock.hpp"
#include "map/map_canvas.hpp"

namespace offroad::gui {

namespace {
constexpr int kMaxRecent = 8;

QString cellClassName(map::CellClass c) {
    return QString::fromStdString(std::string(map::to_string(c)));
}

}  // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
    setObjectName("MainWindow");
    setWindowTitle(tr("offroad-planner"));
    setAcceptDrops(true);
    session_ = new Session(this);
    canvas_ = new mapview::MapCanvas(this);
    canvas_->setObjectName("mapCanvas");
    canvas_->setFocusPolicy(Qt::StrongFocus);
    canvas_->setMinimumSize(400, 300);
    setCentralWidget(canvas_);
    overlay_ = new SceneOverlay(*canvas_, *session_, this);
    autosave_ = new Autosave(*session_, this);
    connect(autosave_, &Autosave::writeFailed, this, &MainWindow::showError);

    const MessageFn msg = [this](const QString& m) { showInfo(m); };
    const ConfirmFn ask = [this](const QString& q) { return confirm(q); };
    keep_out_tool_ = std::make_unique<PolygonTool>(*session_, *overlay_,
                                                   map::FeatureClass::restricted, ask, msg);
    passable_tool_ =
        std::make_unique<PolygonTool>(*session_, *overlay_, map::FeatureClass::passable, ask, msg);
    start_tool_ = std::make_unique<PoseTool>(*session_, *overlay_, PoseRole::start, msg);
    goal_tool_ = std::make_unique<PoseTool>(*session_, *overlay_, PoseRole::goal, msg);
    select_tool_ = std::make_unique<SelectTool>(*session_, *overlay_, msg);

    buildDocks();
    buildActions();
    buildStatusBar();

    connect(session_, &Session::mapLoaded, this, &MainWindow::onMapLoaded);
    connect(session_, &Session::mapFailed, this, &MainWindow::onMapFailed);
    connect(session_, &Session::mapLoading, this, [this](const QString& path) {
        showInfo(tr("Loading %1…").arg(QFileInfo(path).fileName()));
    });
    connect(session_, &Session::planError, this, &MainWindow::showError);
    connect(session_, &Session::preparationStarted, this,
            [this] { statusBar()->showMessage(tr("Preparing the map for planning…")); });
    connect(session_, &Session::preparationFinished, this, [this](double s, bool cancelled) {
        if (!cancelled)
            statusBar()->showMessage(
                tr("Map ready for planning (prepared in %1 s)").arg(s, 0, 'f', 1), 8000);
    });
    connect(session_, &Session::planProgress, this, [this](const QString& stage) {
        statusBar()->showMessage(tr("Planning: %1…").arg(stage));
    });
    connect(session_, &Session::planFinished, this, [this] {
        const auto& o = session_->lastOutcome();
        if (o && o->result.ok()) {
            last_error_.clear();
            showInfo(tr("Route planned: %1 m in %2 s")
                         .arg(o->result.route.length_m(), 0, 'f', 1)
                         .arg(o->wall_s, 0, 'f', 2));
        }
    });
    connect(session_, &Session::terrainChanged, this, [this] {
        if (const auto* b = session_->builder())
            canvas_->setClassOverlay(*b, session_->takeCellSnapshot());
        showTerrain();
        const auto t = session_->terrain();
        showInfo(t ? tr("Elevation: %1 (%2 × %3 pixels of %4 m)")
                         .arg(QFileInfo(session_->terrainFiles().dem).fileName())
                         .arg(t->width())
                         .arg(t->height())
                         .arg(t->pixel_m(), 0, 'f', 1)
                   : tr("Map rebuilt"));
    });
    connect(session_, &Session::terrainFailed, this, &MainWindow::showError);
    connect(session_, &Session::terrainWarning, this, &MainWindow::showError);
    connect(session_, &Session::settingsChanged, this,
            [this] { canvas_->setSlopeLimit(session_->settings().profile.max_slope_deg); });
    connect(session_, &Session::mapCellsChanged, this, [this](const map::CellWindow& w) {
        if (const auto* b = session_->builder()) canvas_->updateClassOverlay(*b, w);
    });
    connect(canvas_, &mapview::MapCanvas::cursorMoved, this, &MainWindow::onCursor);
    connect(canvas_, &mapview::MapCanvas::viewChanged, this, &MainWindow::updateScale);
    connect(canvas_, &mapview::MapCanvas::filesDropped, this, &MainWindow::openFiles);
    connect(canvas_, &mapview::MapCanvas::backgroundProgress, this,
            [this](int percent, const QString& what) {
                if (percent < 100)
                    statusBar()->showMessage(tr("%1 %2%").arg(what).arg(percent), 2000);
            });

    QSettings settings;
    const PlannerSettings ps = PlannerSettings::load(settings);
    vehicle_dock_->setSettings(ps);
    session_->setSettings(ps);
    session_->setAutoReplan(settings.value("planner/auto_replan", false).toBool());
    action("actionAutoReplan")->setChecked(session_->autoReplan());
    resize(1280, 800);
    restoreGeometry(settings.value("window/geometry").toByteArray());
    restoreState(settings.value("window/state").toByteArray());
    rebuildRecentMenu();
    setTool(ToolKind::navigate);
    statusBar()->showMessage(tr(
        "Open a map with File ▸ Open Map (Ctrl+O), or drop a raster and its layers on the window"));
}

MainWindow::~MainWindow() {
    canvas_->setTool(nullptr);
}

// --- construction ------------------------------------------------------------------------------

void MainWindow::buildDocks() {
    auto dock = [this](const QString& title, const QString& name, QWidget* w,
                       Qt::DockWidgetArea area) {
        auto* d = new QDockWidget(title, this);
        d->setObjectName(name);
        d->setWidget(w);
        addDockWidget(area, d);
        return d;
    };
    layers_dock_ = new LayersDock(*session_, *canvas_);
    auto* layers_scroll = new QScrollArea;  // the dock is taller than small screens
    layers_scroll->setWidgetResizable(true);
    layers_scroll->setFrameShape(QFrame::NoFrame);
    layers_scroll->setWidget(layers_dock_);
    auto* layers = dock(tr("Layers"), "layersDock", layers_scroll, Qt::LeftDockWidgetArea);
    auto* history = dock(tr("History"), "historyDock", new QUndoView(session_->undoStack()),
                         Qt::LeftDockWidgetArea);
    tabifyDockWidget(layers, history);
    layers->raise();
    vehicle_dock_ = new VehicleDock;
    dock(tr("Vehicle & planner"), "vehicleDock", vehicle_dock_, Qt::RightDockWidgetArea);
    route_dock_ = new RouteDock(*session_);
    dock(tr("Route"), "routeDock", route_dock_, Qt::RightDockWidgetArea);
    connect(layers_dock_, &LayersDock::addLayerRequested, this,
            [this] { action("actionAddLayer")->trigger(); });
    connect(vehicle_dock_, &VehicleDock::settingsEdited, this, [this](const PlannerSettings& s) {
        const QString bad = s.validate();
        if (!bad.isEmpty()) {
            showError(bad);
            return;
        }
        session_->setSettings(s);
        QSettings settings;
        s.save(settings);
    });
    profile_plot_ = new ProfilePlot;
    auto* profile =
        dock(tr("Elevation profile"), "profileDock", profile_plot_, Qt::BottomDockWidgetArea);
    profile->setMinimumHeight(170);
    connect(profile_plot_, &ProfilePlot::hovered, overlay_, &SceneOverlay::setProfileMarker);
    connect(session_, &Session::planFinished, this, [this] {
        const auto& o = session_->lastOutcome();
        if (o && o->result.ok())
            profile_plot_->setReport(o->result.report);
        else
            profile_plot_->clear();
    });
    connect(session_, &Session::mapLoaded, profile_plot_, [this] {
        if (!session_->lastOutcome()) profile_plot_->clear();
    });
    connect(route_dock_, &RouteDock::planRequested, this, &MainWindow::plan);
    connect(route_dock_, &RouteDock::cancelRequested, this, &MainWindow::cancelPlan);
}

template <typename Slot>
QAction* MainWindow::makeAction(const QString& text, const QString& name, const QKeySequence& key,
                                Slot slot) {
    auto* a = new QAction(text, this);
    a->setObjectName(name);
    if (!key.isEmpty()) a->setShortcut(key);
    connect(a, &QAction::triggered, this, slot);
    addAction(a);
    return a;
}

void MainWindow::buildActions() {
    buildFileMenu();
    buildEditMenu();
    QToolBar* bar = buildToolsMenu();
    buildPlanMenu(bar);
    buildViewMenu(bar);
    buildHelpMenu();
}

void MainWindow::buildFileMenu() {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    file->addAction(makeAction(tr("&Open Map…"), "actionOpenMap", QKeySequence::Open, [this] {
        const QString p = askOpenFile(tr("Open map (raster or project)"),
                                      rasterFileFilter() + ";;" + tr("Projects (*.offroad)"));
        if (!p.isEmpty()) openFiles({p});
    }));
    file->addAction(
        makeAction(tr("&Add Layer…"), "actionAddLayer", QKeySequence(tr("Ctrl+L")), [this] {
            const QStringList p = askOpenFiles(tr("Add vector layers"), vectorFileFilter());
            if (!p.isEmpty()) addLayers(p);
        }));
    file->addAction(makeAction(tr("Add &Elevation (DEM)…"), "actionAddDem", QKeySequence(), [this] {
        const QString p = askOpenFile(tr("Add elevation (DEM)"), demFileFilter());
        if (!p.isEmpty()) addDem(p);
    }));
    file->addAction(
        makeAction(tr("Add Land &Cover…"), "actionAddLandcover", QKeySequence(), [this] {
            const QString p =
                askOpenFile(tr("Add land cover (ESA WorldCover codes)"), rasterFileFilter());
            if (!p.isEmpty()) addLandcover(p);
        }));
    file->addAction(
        makeAction(tr("Open &Demo Map"), "actionOpenDemo", QKeySequence(), [this] { openDemo(); }));
    recent_menu_ = file->addMenu(tr("&Recent Files"));
    file->addSeparator();
    file->addAction(
        makeAction(tr("&Save Project…"), "actionSaveProject", QKeySequence::Save, [this] {
            const QString p =
                askSaveFile(tr("Save project"), "project.offroad", tr("Projects (*.offroad)"));
            if (!p.isEmpty()) saveProject(p);
        }));
    file->addSeparator();
    file->addAction(makeAction(
        tr("Export Route as &GeoJSON…"), "actionExportGeoJson", QKeySequence(tr("Ctrl+E")), [this] {
            const QString p =
                askSaveFile(tr("Export route"), "route.geojson", tr("GeoJSON (*.geojson)"));
            if (!p.isEmpty()) exportRoute(p, false);
        }));
    file->addAction(makeAction(
        tr("Export Route as G&PX…"), "actionExportGpx", QKeySequence(tr("Ctrl+Shift+E")), [this] {
            const QString p = askSaveFile(tr("Export route"), "route.gpx", tr("GPX (*.gpx)"));
            if (!p.isEmpty()) exportRoute(p, true);
        }));
    file->addAction(makeAction(tr("E&xport Areas…"), "actionExportAreas", QKeySequence(), [this] {
        const QString p =
            askSaveFile(tr("Export drawn areas"), "areas.geojson", tr("GeoJSON (*.geojson)"));
        if (!p.isEmpty()) exportAreas(p);
    }));
    file->addAction(makeAction(tr("&Import Areas…"), "actionImportAreas", QKeySequence(), [this] {
        const QString p = askOpenFile(tr("Import areas"), vectorFileFilter());
        if (!p.isEmpty()) importAreas(p);
    }));
    file->addSeparator();
    file->addAction(makeAction(tr("&Quit"), "actionQuit", QKeySequence::Quit, [this] { close(); }));
}

void MainWindow::buildEditMenu() {
    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    QAction* undo = session_->undoStack()->createUndoAction(this, tr("&Undo"));
    undo->setObjectName("actionUndo");
    undo->setShortcut(QKeySequence::Undo);
    QAction* redo = session_->undoStack()->createRedoAction(this, tr("&Redo"));
    redo->setObjectName("actionRedo");
    // The platform's redo keys plus Ctrl+Y, each once (a duplicate would make it ambiguous).
    QList<QKeySequence> redo_keys = QKeySequence::keyBindings(QKeySequence::Redo);
    for (const QKeySequence& k :
         {QKeySequence(Qt::CTRL | Qt::Key_Y), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z)})
        if (!redo_keys.contains(k)) redo_keys << k;
    redo->setShortcuts(redo_keys);
    addAction(undo);
    addAction(redo);
    edit->addAction(undo);
    edit->addAction(redo);
    edit->addSeparator();
    edit->addAction(makeAction(tr("&Delete Selected Vertex or Area\tDel"), "actionDelete",
                               QKeySequence(), [this] {
                                   if (tool_kind_ == ToolKind::select)
                                       select_tool_->deleteSelection();
                               }));
    edit->addAction(
        makeAction(tr("&Close Polygon\tEnter"), "actionClosePolygon", QKeySequence(), [this] {
            if (tool_kind_ == ToolKind::keep_out) keep_out_tool_->finish();
            if (tool_kind_ == ToolKind::passable) passable_tool_->finish();
        }));
    edit->addAction(
        makeAction(tr("Clear &Start and Goal"), "actionClearPoses", QKeySequence(), [this] {
            auto* m = new QUndoCommand(tr("Clear start and goal"));
            new SetPoseCommand(*session_, PoseRole::start, std::nullopt, m);
            new SetPoseCommand(*session_, PoseRole::goal, std::nullopt, m);
            session_->undoStack()->push(m);
        }));
}

QToolBar* MainWindow::buildToolsMenu() {
    QMenu* tools = menuBar()->addMenu(tr("&Tools"));
    QToolBar* bar = addToolBar(tr("Tools"));
    bar->setObjectName("toolsToolBar");
    bar->setToolButtonStyle(Qt::ToolButtonTextOnly);
    tool_group_ = new QActionGroup(this);
    auto tool = [&](const QString& text, const QString& name, const QKeySequence& key,
                    ToolKind kind, const QString& tip) {
        QAction* a = makeAction(text, name, key, [this, kind] { setTool(kind); });
        a->setCheckable(true);
        a->setToolTip(tip + " (" + key.toString(QKeySequence::NativeText) + ")");
        a->setData(static_cast<int>(kind));
        tool_group_->addAction(a);
        tools->addAction(a);
        bar->addAction(a);
    };
    tool(tr("&Navigate"), "actionToolNavigate", QKeySequence(tr("N")), ToolKind::navigate,
         tr("Pan and zoom the map"));
    tool(tr("&Edit Areas"), "actionToolSelect", QKeySequence(tr("E")), ToolKind::select,
         tr("Select a polygon, drag its vertices, insert from mid-edge handles, Delete removes"));
    tool(tr("&Keep-out Area"), "actionToolKeepOut", QKeySequence(tr("K")), ToolKind::keep_out,
         tr("Draw a restricted polygon: click vertices, double-click or Enter closes"));
    tool(tr("&Passable Area"), "actionToolPassable", QKeySequence(tr("P")), ToolKind::passable,
         tr("Draw a passable polygon: click vertices, double-click or Enter closes"));
    tool(tr("&Start"), "actionToolStart", QKeySequence(tr("S")), ToolKind::start,
         tr("Press at the start and drag towards its heading"));
    tool(tr("&Goal"), "actionToolGoal", QKeySequence(tr("G")), ToolKind::goal,
         tr("Press at the goal and drag towards its heading"));
    bar->addSeparator();
    return bar;
}

void MainWindow::buildPlanMenu(QToolBar* bar) {
    QMenu* planm = menuBar()->addMenu(tr("&Plan"));
    QAction* planA =
        makeAction(tr("&Plan Route"), "actionPlan", QKeySequence(Qt::Key_F5), [this] { plan(); });
    planA->setToolTip(tr("Plan a route from the start to the goal (F5)"));
    QAction* cancelA = makeAction(tr("&Cancel Planning"), "actionCancelPlan",
                                  QKeySequence(Qt::SHIFT | Qt::Key_F5), [this] { cancelPlan(); });
    cancelA->setEnabled(false);
    QAction* autoA = makeAction(tr("&Re-plan When a Pose Moves"), "actionAutoReplan",
                                QKeySequence(), [this](bool on) {
                                    session_->setAutoReplan(on);
                                    QSettings().setValue("planner/auto_replan", on);
                                });
    autoA->setCheckable(true);
    planm->addAction(planA);
    planm->addAction(cancelA);
    planm->addSeparator();
    planm->addAction(autoA);
    bar->addAction(planA);
    bar->addAction(cancelA);
    connect(session_, &Session::idleChanged, this,
            [this, cancelA] { cancelA->setEnabled(session_->planning()); });
    connect(session_, &Session::planStarted, this, [cancelA] { cancelA->setEnabled(true); });
}

void MainWindow::buildViewMenu(QToolBar* bar) {
    QMenu* view = menuBar()->addMenu(tr("&View"));
    view->addAction(makeAction(tr("&Fit Map"), "actionFit", QKeySequence(tr("Ctrl+0")),
                               [this] { canvas_->fitToMap(); }));
    view->addAction(makeAction(tr("Zoom &In"), "actionZoomIn", QKeySequence::ZoomIn, [this] {
        canvas_->zoomBy(1.25, QPointF(canvas_->viewport()->rect().center()));
    }));
    view->addAction(makeAction(tr("Zoom &Out"), "actionZoomOut", QKeySequence::ZoomOut, [this] {
        canvas_->zoomBy(1 / 1.25, QPointF(canvas_->viewport()->rect().center()));
    }));
    QAction* overlayA = makeAction(tr("&Class Overlay"), "actionClassOverlay",
                                   QKeySequence(tr("Ctrl+M")), [this](bool on) {
                                       canvas_->setClassOverlayVisible(on);
                                       layers_dock_->overlayToggle()->setChecked(on);
                                   });
    overlayA->setCheckable(true);
    overlayA->setChecked(canvas_->classOverlayVisible());
    connect(layers_dock_->overlayToggle(), &QAbstractButton::toggled, overlayA,
            &QAction::setChecked);
    view->addAction(overlayA);
    view->addSeparator();
    for (QDockWidget* d : findChildren<QDockWidget*>()) view->addAction(d->toggleViewAction());
    view->addAction(bar->toggleViewAction());
}

void MainWindow::buildHelpMenu() {
    QMenu* help = menuBar()->addMenu(tr("&Help"));
    help->addAction(makeAction(
        tr("&Keyboard Shortcuts"), "actionShortcuts", QKeySequence::HelpContents, [this] {
            QMessageBox::information(
                this, tr("Keyboard shortcuts"),
                tr("<table>"
                   "<tr><td>Ctrl+O / Ctrl+L</td><td>open map / add layer</td></tr>"
                   "<tr><td>N E K P S G</td><td>navigate, edit areas, keep-out, passable, start, "
                   "goal</td></tr>"
                   "<tr><td>click, double-click / Enter</td><td>add vertex, close polygon</td></tr>"
                   "<tr><td>Backspace / Esc</td><td>remove last vertex / cancel polygon</td></tr>"
                   "<tr><td>Del</td><td>delete selected vertex or area</td></tr>"
                   "<tr><td>press-drag</td><td>place start/goal and set its bearing</td></tr>"
                   "<tr><td>F5 / Shift+F5, Esc</td><td>plan / cancel planning</td></tr>"
                   "<tr><td>Ctrl+Z / Ctrl+Shift+Z</td><td>undo / redo</td></tr>"
                   "<tr><td>Ctrl+E / Ctrl+Shift+E</td><td>export GeoJSON / GPX</td></tr>"
                   "<tr><td>arrows, +/-, Ctrl+0</td><td>pan, zoom, fit</td></tr></table>"));
            afterDialog();
        }));
    help->addAction(makeAction(tr("&About"), "actionAbout", QKeySequence(), [this] {
        QMessageBox::about(this, tr("About offroad-planner"),
                           tr("offroad-planner %1\nOffline route planning for off-road vehicles.")
                               .arg(QCoreApplication::applicationVersion()));
        afterDialog();
    }));
}

void MainWindow::buildStatusBar() {
    auto label = [this](const QString& name, const QString& tip, int min_width) {
        auto* l = new QLabel;
        l->setObjectName(name);
        l->setToolTip(tip);
        l->setMinimumWidth(min_width);
        statusBar()->addPermanentWidget(l);
        return l;
    };
    lonlat_label_ =
        label("statusLonLat", tr("Cursor latitude, longitude (WGS 84, decimal degrees)"), 170);
    dms_label_ = label("statusDms", tr("Cursor position in degrees, minutes, seconds"), 200);
    cell_label_ =
        label("statusCell", tr("Grid cell (column, row) under the cursor and its class"), 150);
    scale_label_ = label("statusScale", tr("Map scale at 96 dpi"), 90);
}

// --- file dialogs ------------------------------------------------------------------------------

namespace {
constexpr const char* kLastDirKey = "files/lastDir";
QString lastDir() {
    const QString d = QSettings().value(kLastDirKey).toString();
    return !d.isEmpty() && QDir(d).exists() ? d : QDir::currentPath();
}
void rememberDir(const QString& file) {
    if (!file.isEmpty()) QSettings().setValue(kLastDirKey, QFileInfo(file).absolutePath());
}
}  // namespace

void MainWindow::afterDialog() {
    // Without a window manager (bare X servers, Xvfb) nobody gives the focus back to the window
    // when a dialog closes, and the keyboard shortcuts would stop working.
    activateWindow();
    canvas_->setFocus();
}

QString MainWindow::askOpenFile(const QString& caption, const QString& filter) {
    const QString p = QFileDialog::getOpenFileName(this, caption, lastDir(), filter);
    afterDialog();
    rememberDir(p);
    return p;
}

QStringList MainWindow::askOpenFiles(const QString& caption, const QString& filter) {
    const QStringList p = QFileDialog::getOpenFileNames(this, caption, lastDir(), filter);
    afterDialog();
    if (!p.isEmpty()) rememberDir(p.front());
    return p;
}

QString MainWindow::askSaveFile(const QString& caption, const QString& name,
                                const QString& filter) {
    const QString p =
        QFileDialog::getSaveFileName(this, caption, QDir(lastDir()).filePath(name), filter);
    afterDialog();
    rememberDir(p);
    return p;
}

// --- tools -------------------------------------------------------------------------------------

void MainWindow::setConfirm(ConfirmFn c) {
    confirm_ = std::move(c);
}

bool MainWindow::confirm(const QString& question) {
    if (confirm_) return confirm_(question);
    const bool yes = QMessageBox::question(this, tr("offroad-planner"), question,
                                           QMessageBox::Yes | QMessageBox::No,
                                           QMessageBox::No) == QMessageBox::Yes;
    afterDialog();
    return yes;
}

PolygonTool& MainWindow::polygonTool(map::FeatureClass kind) {
    return kind == map::FeatureClass::passable ? *passable_tool_ : *keep_out_tool_;
}

void MainWindow::setTool(ToolKind kind) {
    tool_kind_ = kind;
    mapview::CanvasTool* t = nullptr;
    switch (kind) {
        case ToolKind::navigate:
            t = nullptr;
            break;
        case ToolKind::select:
            t = select_tool_.get();
            break;
        case ToolKind::keep_out:
            t = keep_out_tool_.get();
            break;
        case ToolKind::passable:
            t = passable_tool_.get();
            break;
        case ToolKind::start:
            t = start_tool_.get();
            break;
        case ToolKind::goal:
            t = goal_tool_.get();
            break;
    }
    canvas_->setTool(t);
    for (QAction* a : tool_group_->actions())
        if (a->data().toInt() == static_cast<int>(kind)) a->setChecked(true);
    canvas_->setFocus();
}

QAction* MainWindow::action(const QString& name) const {
    return findChild<QAction*>(name);
}

// --- files -------------------------------------------------------------------------------------

void MainWindow::openFiles(const QStringList& paths) {
    QString raster;
    QString dem;
    QString project;
    QStringList vectors;
    for (const QString& p : paths) {
        if (!QFileInfo::exists(p)) {
            showError(tr("%1: no such file").arg(p));
            continue;
        }
        switch (fileKind(p)) {
            case FileKind::raster:
                if (raster.isEmpty()) raster = p;
                break;
            case FileKind::dem:
                if (dem.isEmpty()) dem = p;
                break;
            case FileKind::project:
                project = p;
                break;
            case FileKind::vector:
                vectors << p;
                break;
            case FileKind::unknown:
                showError(tr("%1: not a raster, DEM, vector layer or project").arg(p));
                break;
        }
    }
    if (!project.isEmpty()) {
        openProject(project);
        return;
    }
    const bool have_map = session_->hasMap() || session_->loading();
    if (raster.isEmpty() && !dem.isEmpty() && !have_map) raster = dem;  // the DEM is the map
    if (!raster.isEmpty()) {
        QList<LayerSpec> layers;
        for (const QString& v : vectors) layers.append(LayerSpec{v, std::nullopt});
        openMap(raster, layers, TerrainFiles{dem, {}});
        return;
    }
    if (!vectors.isEmpty()) addLayers(vectors);
    if (!dem.isEmpty()) addDem(dem);
}

void MainWindow::openMap(const QString& raster_path, const QList<LayerSpec>& layers,
                         const TerrainFiles& terrain) {
    QString error;
    if (!canvas_->openRaster(raster_path, &error)) {
        showError(error.section('\n', 0, 0));
        return;
    }
    canvas_->clearFeatures();
    overlay_->clearAll();
    profile_plot_->clear();
    session_->openMap(raster_path, layers, terrain);
    new_document_ = true;
    setWindowTitle(tr("offroad-planner — %1").arg(QFileInfo(raster_path).fileName()));
}

void MainWindow::addDem(const QString& path) {
    if (!session_->hasMap() && !session_->loading()) {
        showError(tr("Open a map (raster) before adding elevation"));
        return;
    }
    showInfo(tr("Loading elevation %1…").arg(QFileInfo(path).fileName()));
    session_->setDem(path);
}

void MainWindow::addLandcover(const QString& path) {
    if (!session_->hasMap() && !session_->loading()) {
        showError(tr("Open a map (raster) before adding land cover"));
        return;
    }
    showInfo(tr("Loading land cover %1…").arg(QFileInfo(path).fileName()));
    session_->setLandcover(path);
}

void MainWindow::showTerrain() {
    const auto t = session_->terrain();
    if (t != canvas_->terrain()) {
        if (t)
            canvas_->setTerrain(t, session_->hillshade());
        else
            canvas_->clearTerrain();
    }
    canvas_->setSlopeLimit(session_->settings().profile.max_slope_deg);
}

void MainWindow::addLayers(const QStringList& paths) {
    if (!session_->hasMap() && !session_->loading()) {
        showError(tr("Open a map (raster) before adding layers"));
        return;
    }
    session_->addLayers(paths);
}

bool MainWindow::openDemo() {
    const QDir dir(demo_dir_);
    if (demo_dir_.isEmpty() || !dir.exists("base.tif")) {
        showError(tr("The demo map is missing (%1)").arg(dir.absoluteFilePath("base.tif")));
        return false;
    }
    QList<LayerSpec> layers;
    for (const char* name : {"trails", "roads", "rivers", "water", "buildings", "trees"})
        if (dir.exists(QString(name) + ".geojson"))
            layers.append(
                LayerSpec{dir.absoluteFilePath(QString(name) + ".geojson"), std::nullopt});
    demo_poses_pending_ = true;
    openMap(dir.absoluteFilePath("base.tif"), layers);
    return true;
}

void MainWindow::onMapLoaded() {
    const auto* b = session_->builder();
    if (canvas_->rasterPath() != session_->rasterPath()) {
        QString error;
        canvas_->openRaster(session_->rasterPath(), &error);
    }
    if (b) {
        canvas_->setFeatures(*b);
        canvas_->setClassOverlay(*b, session_->takeCellSnapshot());
    }
    showTerrain();
    // The settings file is written (and synced) in an event of its own, not in this one.
    QTimer::singleShot(0, this, [this, path = session_->rasterPath()] { addRecent(path); });
    onCursor(
        canvas_->mapToScene(canvas_->viewport()->rect().center()));  // status bar: the view centre
    updateScale();
    int warnings = 0;
    for (const auto& st : session_->layerStatus())
        if (!st.warning.isEmpty()) {
            ++warnings;
            showError(QStringLiteral("%1: %2").arg(QFileInfo(st.spec.path).fileName(), st.warning));
        }
    const auto* cell = session_->cellSize();
    if (cell != nullptr && !cell->warning.empty()) {
        ++warnings;
        showError(QString::fromStdString(cell->warning));
    }
    if (warnings == 0) {
        last_error_.clear();
        showInfo(tr("Map loaded: %1 (%2 layers, %3 × %4 cells; %5)")
                     .arg(QFileInfo(session_->rasterPath()).fileName())
                     .arg(session_->layers().size())
                     .arg(session_->frame()->grid().width)
                     .arg(session_->frame()->grid().height)
                     .arg(cell != nullptr ? QString::fromStdString(cell->reason) : QString()));
    }
    if (demo_poses_pending_) {
        demo_poses_pending_ = false;
        // The demo's keep-out area as an editable user area (drawn, undoable, exported).
        const QString restricted = QDir(demo_dir_).absoluteFilePath("restricted.geojson");
        if (QFileInfo::exists(restricted)) {
            QString err;
            gui::importAreas(*session_, restricted, &err);
        }
        const auto* frame = session_->frame();
        if (const auto poses =
                frame ? readDemoPoses(QDir(demo_dir_).absoluteFilePath("pairs.csv"), *frame)
                      : std::nullopt) {
            auto* m = new QUndoCommand(tr("Demo start and goal"));
            new SetPoseCommand(*session_, PoseRole::start, poses->start, m);
            new SetPoseCommand(*session_, PoseRole::goal, poses->goal, m);
            session_->undoStack()->push(m);
        }
    }
    const bool recovered = applyPendingProject();
    if (new_document_) {  // what is on screen now is the document as opened (or never saved)
        new_document_ = false;
        autosave_->setBaseline(recovered ? std::nullopt : projectJson(*session_));
    }
    if (plan_when_loaded_) {
        plan_when_loaded_ = false;
        plan();
    }
}

void MainWindow::onMapFailed(const QString& error) {
    demo_poses_pending_ = false;
    const bool recovery_failed = pending_project_ && pending_recovered_;
    pending_project_.reset();
    pending_recovered_ = false;
    new_document_ = false;
    plan_when_loaded_ = false;
    if (recovery_failed)
        keepRecovery(error);
    else
        showError(error);
    // The canvas may show a raster the session could not load: go back to the session's map.
    if (canvas_->rasterPath() != session_->rasterPath()) {
        if (session_->hasMap()) {
            QString e;
            canvas_->openRaster(session_->rasterPath(), &e);
            if (const auto* b = session_->builder()) {
                canvas_->setFeatures(*b);
                canvas_->setClassOverlay(*b);
            }
            showTerrain();
            setWindowTitle(
                tr("offroad-planner — %1").arg(QFileInfo(session_->rasterPath()).fileName()));
        } else {
            canvas_->closeRaster();
            setWindowTitle(tr("offroad-planner"));
        }
    }
    overlay_->rebuildAreas();
    overlay_->rebuildPoses();
    overlay_->rebuildRoute();
}

bool MainWindow::exportRoute(const QString& path, bool gpx) {
    const QString err = gpx ? exportRouteGpx(*session_, path) : exportRouteGeoJson(*session_, path);
    if (!err.isEmpty()) {
        showError(err);
        return false;
    }
    showInfo(tr("Wrote %1").arg(path));
    return true;
}

bool MainWindow::exportAreas(const QString& path) {
    const QString err = gui::exportAreas(*session_, path);
    if (!err.isEmpty()) {
        showError(err);
        return false;
    }
    showInfo(tr("Wrote %1 areas to %2").arg(session_->areas().size()).arg(path));
    return true;
}

bool MainWindow::importAreas(const QString& path) {
    QString err;
    const int n = gui::importAreas(*session_, path, &err);
    if (n == 0) {
        showError(err);
        return false;
    }
    showInfo(tr("Imported %1 areas from %2").arg(n).arg(QFileInfo(path).fileName()));
    return true;
}

bool MainWindow::saveProject(const QString& path) {
    const auto project = projectJson(*session_);
    if (!project) {
        showError(tr("Nothing to save: open a map first"));
        return false;
    }
    if (!writeProject(*project, path)) {
        showError(tr("%1: cannot be written").arg(path));
        return false;
    }
    autosave_->setBaseline(*project);
    addRecent(path);
    showInfo(tr("Saved %1").arg(path));
    return true;
}

void MainWindow::openProject(const QString& path, bool recovered) {
    ProjectReadError error = ProjectReadError::none;
    QString message;
    const auto project = readProject(path, &error, &message);
    if (!project) {
        showError(message);
        return;
    }
    pending_project_ = project->json;
    pending_recovered_ = recovered;
    if (!recovered) addRecent(path);
    if (!project->profile_error.isEmpty()) showError(project->profile_error);
    if (project->profile || project->objective) {
        PlannerSettings s = session_->settings();
        if (project->profile) s.profile = *project->profile;
        if (project->objective) s.objective = *project->objective;
        if (s.validate().isEmpty()) {
            vehicle_dock_->setSettings(s);
            session_->setSettings(s);
        }
    }
    openMap(project->raster, project->layers, project->terrain);
    if (recovered && !session_->loading()) {  // its raster did not open
        pending_project_.reset();
        pending_recovered_ = false;
        keepRecovery(lastError());
    }
}

void MainWindow::keepRecovery(const QString& error) {
    autosave_->holdRecovery();
    showError(tr("%1; the recovery file %2 is kept for the next start")
                  .arg(error.section('\n', 0, 0), autosave_->path()));
}

bool MainWindow::applyPendingProject() {
    if (!pending_project_) return false;
    const QJsonObject o = *pending_project_;
    const bool recovered = pending_recovered_;
    pending_project_.reset();
    pending_recovered_ = false;
    const auto* frame = session_->frame();
    if (!frame) return recovered;
    ProjectEdits edits = projectEdits(o, *frame);
    auto* m = new QUndoCommand(recovered ? tr("Restore unsaved edits") : tr("Open project"));
    for (UserArea& a : edits.areas) new AddAreaCommand(*session_, std::move(a), m);
    if (edits.start) new SetPoseCommand(*session_, PoseRole::start, edits.start, m);
    if (edits.goal) new SetPoseCommand(*session_, PoseRole::goal, edits.goal, m);
    if (m->childCount() > 0) {
        session_->undoStack()->push(m);
        if (!recovered) session_->undoStack()->setClean();  // a restore was never saved
    } else {
        delete m;
    }
    return recovered;
}

bool MainWindow::offerRecovery() {
    if (!autosave_->hasRecovery()) return false;
    const QString path = autosave_->path();
    QString message;
    const auto project = readProject(path, nullptr, &message);
    if (!project) {
        const QString aside = autosave_->moveRecoveryAside();
        showError(aside.isEmpty() ? tr("%1 (and it cannot be moved aside)").arg(message)
                                  : tr("%1; moved to %2").arg(message, aside));
        return false;
    }
    switch (askRecovery(path, project->json)) {
        case RecoveryAnswer::restore:
            autosave_->adoptRecovery();
            openProject(path, true);
            if (!session_->loading()) return false;  // keepRecovery said why
            showInfo(tr("Restoring the unsaved edits from %1…").arg(path));
            return true;
        case RecoveryAnswer::discard:
            autosave_->discardRecovery();
            showInfo(tr("Discarded the unsaved edits of the last session"));
            return false;
        case RecoveryAnswer::keep:
            break;
    }
    showInfo(tr("Kept the recovery file %1 for the next start").arg(path));
    return false;
}

MainWindow::RecoveryAnswer MainWindow::askRecovery(const QString& recovery_path,
                                                   const QJsonObject& project) {
    const QString env = qEnvironmentVariable("OFFROAD_RECOVERY").trimmed().toLower();
    if (env == "restore") return RecoveryAnswer::restore;
    if (env == "discard") return RecoveryAnswer::discard;
    if (env == "keep") return RecoveryAnswer::keep;
    if (!env.isEmpty()) {
        showError(tr("OFFROAD_RECOVERY=%1: expected restore, discard or keep; the recovery file "
                     "is kept")
                      .arg(env));
        return RecoveryAnswer::keep;
    }
    if (QGuiApplication::platformName() == "offscreen") return RecoveryAnswer::keep;
    QMessageBox box(QMessageBox::Question, tr("offroad-planner"),
                    tr("offroad-planner did not exit cleanly. Restore the unsaved edits of %1 "
                       "(%2 areas, autosaved %3)?")
                        .arg(QFileInfo(project["raster"].toString()).fileName())
                        .arg(project["areas"].toArray().size())
                        .arg(QDateTime::fromString(project["autosaved_utc"].toString(), Qt::ISODate)
                                 .toLocalTime()
                                 .toString()),
                    QMessageBox::NoButton, this);
    box.setInformativeText(recovery_path);
    QPushButton* restore = box.addButton(tr("Restore"), QMessageBox::AcceptRole);
    box.addButton(tr("Discard"), QMessageBox::DestructiveRole);
    box.setDefaultButton(restore);
    box.exec();
    afterDialog();
    return box.clickedButton() == restore ? RecoveryAnswer::restore : RecoveryAnswer::discard;
}

void MainWindow::addRecent(const QString& path) {
    QSettings s;
    QStringList list = s.value("recentFiles").toStringList();
    const QString abs = QFileInfo(path).absoluteFilePath();
    list.removeAll(abs);
    list.prepend(abs);
    while (list.size() > kMaxRecent) list.removeLast();
    s.setValue("recentFiles", list);
    rebuildRecentMenu();
}

QStringList MainWindow::recentFiles() const {
    return QSettings().value("recentFiles").toStringList();
}

void MainWindow::rebuildRecentMenu() {
    recent_menu_->clear();
    const QStringList list = recentFiles();
    int i = 1;
    for (const QString& p : list) {
        QAction* a =
            recent_menu_->addAction(QStringLiteral("&%1 %2").arg(i++).arg(QFileInfo(p).fileName()));
        a->setToolTip(p);
        connect(a, &QAction::triggered, this, [this, p] { openFiles({p}); });
    }
    recent_menu_->setEnabled(!list.isEmpty());
}

// --- planning ----------------------------------------------------------------------------------

bool MainWindow::plan() {
    QString why;
    if (!session_->plan(&why)) return false;  // planError shows why
    return true;
}

void MainWindow::cancelPlan() {
    if (!session_->planning()) return;
    session_->cancelPlan();
    showInfo(tr("Cancelling…"));
}

// --- status bar --------------------------------------------------------------------------------

void MainWindow::onCursor(QPointF scene) {
    const auto* frame = session_->frame();
    const auto ll = canvas_->sceneToLonLat(scene);
    if (!ll) {
        lonlat_label_->clear();
        dms_label_->clear();
        cell_label_->clear();
        return;
    }
    lonlat_label_->setText(formatDecimal(ll->x(), ll->y()));
    dms_label_->setText(formatDms(ll->x(), ll->y()));
    if (!frame) {
        cell_label_->clear();
        return;
    }
    const auto p = toPlanning(*frame, scene);
    int c = 0, r = 0;
    const auto cls = p ? session_->cellClassAt(*p, &c, &r) : std::nullopt;
    if (p && cls)
        cell_label_->setText(tr("cell %1, %2: %3").arg(c).arg(r).arg(cellClassName(*cls)));
    else if (p)
        cell_label_->setText(tr("cell %1, %2").arg(c).arg(r));
    else
        cell_label_->clear();
}

void MainWindow::updateScale() {
    const double n = canvas_->scaleDenominator();
    scale_label_->setText(n > 0 ? tr("1:%1").arg(QLocale().toString(qRound64(n))) : QString());
}

void MainWindow::showError(const QString& message) {
    if (message.isEmpty()) return;
    last_error_ = message;
    route_dock_->showError(message);
    statusBar()->showMessage(message, 15000);
}

void MainWindow::showInfo(const QString& message) {
    statusBar()->showMessage(message, 8000);
}

// --- settle / screenshot -----------------------------------------------------------------------

bool MainWindow::settled() const {
    return session_->idle() && !session_->loading() && !session_->planning() &&
           session_->areasApplied() && !canvas_->tilesPending();
}

void MainWindow::whenSettled(std::function<void(bool)> then, int timeout_ms) {
    auto* timer = new QTimer(this);
    auto elapsed = std::make_shared<QElapsedTimer>();
    elapsed->start();
    auto stable = std::make_shared<int>(0);
    connect(timer, &QTimer::timeout, this, [this, timer, elapsed, stable, then, timeout_ms] {
        // settled for a few consecutive polls (queued results and repaints get through)
        *stable = settled() ? *stable + 1 : 0;
        if (*stable >= 3 || elapsed->elapsed() > timeout_ms) {
            timer->stop();
            timer->deleteLater();
            then(*stable >= 3);
        }
    });
    timer->start(100);
}

bool MainWindow::saveScreenshot(const QString& png_path) {
    const QPixmap pm = grab();
    return !pm.isNull() && pm.save(png_path, "PNG");
}

// --- events ------------------------------------------------------------------------------------

void MainWindow::keyPressEvent(QKeyEvent* event) {
    if (event->key() == Qt::Key_Escape && session_->planning()) {
        cancelPlan();
        return;
    }
    QMainWindow::keyPressEvent(event);
}

void MainWindow::closeEvent(QCloseEvent* event) {
    if (keep_out_tool_->vertexCount() >= 3 || passable_tool_->vertexCount() >= 3) {
        if (!confirm(tr("Quit and discard the unfinished polygon?"))) {
            event->ignore();
            return;
        }
    }
    session_->cancelPlan();
    QSettings s;
    s.setValue("window/geometry", saveGeometry());
    s.setValue("window/state", saveState());
    vehicle_dock_->settings().save(s);
    event->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
    if (event->mimeData()->hasUrls()) event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
    QStringList paths;
    for (const QUrl& url : event->mimeData()->urls())
        if (url.isLocalFile()) paths << url.toLocalFile();
    if (!paths.isEmpty()) {
        event->acceptProposedAction();
        openFiles(paths);
    }
}

}  // namespace offroad::gui
