#pragma once
// MainWindow: the desktop app's window — the map canvas in the centre, the Layers, Vehicle &
// planner, Route and History docks, menus and toolbar with shortcuts, the status bar (cursor
// lon/lat in decimal and DMS, grid cell and its class, map scale), files (open, add layer, drag
// and drop, recent files, projects, exports) and QSettings persistence.

#include <functional>
#include <memory>
#include <optional>

#include <QJsonObject>
#include <QMainWindow>
#include <QStringList>

#include "gui/session.hpp"
#include "gui/tools.hpp"

class QAction;
class QActionGroup;
class QLabel;
class QMenu;
class QToolBar;

namespace offroad::mapview {
class MapCanvas;
}

namespace offroad::gui {

class Autosave;
class LayersDock;
class ProfilePlot;
class RouteDock;
class SceneOverlay;
class VehicleDock;

enum class ToolKind { navigate, select, keep_out, passable, start, goal };

class MainWindow : public QMainWindow {
    Q_OBJECT
  public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    Session& session() { return *session_; }
    mapview::MapCanvas& canvas() { return *canvas_; }
    SceneOverlay& overlay() { return *overlay_; }
    RouteDock& routeDock() { return *route_dock_; }
    VehicleDock& vehicleDock() { return *vehicle_dock_; }
    LayersDock& layersDock() { return *layers_dock_; }
    ProfilePlot& profilePlot() { return *profile_plot_; }
    Autosave& autosave() { return *autosave_; }
    /// The last one-line error shown (Route dock and status bar); empty if none since the last
    /// success.
    QString lastError() const { return last_error_; }

    /// Replaces the yes/no question box (tests answer without a modal dialog).
    void setConfirm(ConfirmFn confirm);
    void setTool(ToolKind kind);
    ToolKind toolKind() const { return tool_kind_; }
    PolygonTool& polygonTool(map::FeatureClass kind);

    /// Opens rasters, DEMs, projects and vector layers by kind (File ▸ Open, drag and drop,
    /// command line; files.hpp's fileKind tells a DEM from a map raster). A DEM given with a map
    /// raster, or dropped on an open map, becomes the map's elevation; a DEM alone without a map
    /// is opened as the map and is its elevation too.
    void openFiles(const QStringList& paths);
    void openMap(const QString& raster_path, const QList<LayerSpec>& layers = {},
                 const TerrainFiles& terrain = {});
    void addLayers(const QStringList& paths);
    /// The map's elevation / land cover (File ▸ Add Elevation, Add Land Cover), loaded off the
    /// GUI thread; errors are one line in the status bar and the Route dock.
    void addDem(const QString& path);
    void addLandcover(const QString& path);
    /// The bundled demo map with example poses and its keep-out area; false if it is missing.
    bool openDemo();
    void setDemoDir(const QString& dir) { demo_dir_ = dir; }
    /// Plan as soon as the map (and its poses) are loaded.
    void setPlanWhenLoaded(bool on) { plan_when_loaded_ = on; }
    bool plan();
    void cancelPlan();

    bool exportRoute(const QString& path, bool gpx);
    bool exportAreas(const QString& path);
    bool importAreas(const QString& path);
    bool saveProject(const QString& path);
    /// On start: when the previous run left a recovery file (Autosave), asks Restore / Discard —
    /// $OFFROAD_RECOVERY=restore|discard|keep answers without asking; unset on the offscreen
    /// platform it is kept. Restoring reopens its map, applies its areas and poses and leaves
    /// the document modified; a file that cannot be read is moved aside with one line, one whose
    /// map does not open is kept for the next start. True when the restored map is loading
    /// (mapLoaded or mapFailed follows).
    bool offerRecovery();

    /// Calls then(true) once the map, any plan and the canvas tiles are done, or then(false)
    /// after timeout_ms.
    void whenSettled(std::function<void(bool)> then, int timeout_ms = 180000);
    bool settled() const;
    bool saveScreenshot(const QString& png_path);

    QAction* action(const QString& name) const;  ///< by objectName (tests)
    QStringList recentFiles() const;

  protected:
    void closeEvent(QCloseEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;

  private:
    /// The menus, toolbar and their actions: one builder per menu.
    void buildActions();
    void buildFileMenu();
    void buildEditMenu();
    QToolBar* buildToolsMenu();  ///< also the toolbar, returned for the Plan and View menus
    void buildPlanMenu(QToolBar* bar);
    void buildViewMenu(QToolBar* bar);
    void buildHelpMenu();
    /// An action of the window with a name (tests find it), an optional shortcut and its slot.
    template <typename Slot>
    QAction* makeAction(const QString& text, const QString& name, const QKeySequence& key,
                        Slot slot);
    void buildDocks();
    void buildStatusBar();
    void onMapLoaded();
    void onMapFailed(const QString& error);
    /// The canvas's terrain layers, class overlay and slope limit from the session.
    void showTerrain();
    void onCursor(QPointF scene);
    void updateScale();
    void showError(const QString& message);
    void showInfo(const QString& message);
    void addRecent(const QString& path);
    void rebuildRecentMenu();
    void openProject(const QString& path, bool recovered = false);
    /// A restore whose map did not load: the recovery file is held for the next start, one line.
    void keepRecovery(const QString& error);
    /// Applies a pending project's areas and poses; true when they came from a recovery file.
    bool applyPendingProject();
    /// The Restore / Discard answer for a recovery file (env var, or the question box).
    enum class RecoveryAnswer { restore, discard, keep };
    RecoveryAnswer askRecovery(const QString& recovery_path, const QJsonObject& project);
    bool confirm(const QString& question);
    // File dialogs starting in the last directory used; the window gets the focus back after.
    QString askOpenFile(const QString& caption, const QString& filter);
    QStringList askOpenFiles(const QString& caption, const QString& filter);
    QString askSaveFile(const QString& caption, const QString& name, const QString& filter);
    void afterDialog();

    Session* session_ = nullptr;
    mapview::MapCanvas* canvas_ = nullptr;
    SceneOverlay* overlay_ = nullptr;
    LayersDock* layers_dock_ = nullptr;
    VehicleDock* vehicle_dock_ = nullptr;
    RouteDock* route_dock_ = nullptr;
    ProfilePlot* profile_plot_ = nullptr;
    Autosave* autosave_ = nullptr;
    std::unique_ptr<PolygonTool> keep_out_tool_;
    std::unique_ptr<PolygonTool> passable_tool_;
    std::unique_ptr<PoseTool> start_tool_;
    std::unique_ptr<PoseTool> goal_tool_;
    std::unique_ptr<SelectTool> select_tool_;
    ToolKind tool_kind_ = ToolKind::navigate;
    QActionGroup* tool_group_ = nullptr;
    QMenu* recent_menu_ = nullptr;
    QLabel* lonlat_label_ = nullptr;
    QLabel* dms_label_ = nullptr;
    QLabel* cell_label_ = nullptr;
    QLabel* scale_label_ = nullptr;
    ConfirmFn confirm_;
    QString last_error_;
    bool plan_when_loaded_ = false;
    bool demo_poses_pending_ = false;
    QString demo_dir_;
    std::optional<QJsonObject> pending_project_;
    bool pending_recovered_ = false;  ///< pending_project_ is a recovery file
    bool new_document_ = false;       ///< the loading map opens a document (autosave baseline)
};

}  // namespace offroad::gui
