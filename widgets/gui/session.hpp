#pragma once
// Session: the open document of the desktop app — the map (raster, layers, MapBuilder, Planner),
// the user's keep-out/passable areas and start/goal poses, the planner settings, the undo stack
// and the last plan result. Every MapBuilder mutation and every plan runs on one worker thread
// (a one-thread mapview::BackgroundJobs), one job at a time; the GUI thread reads the builder only
// between jobs (and, for cellClassAt, once a plan job has published its area edits).

#include <atomic>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string_view>
#include <vector>

#include <QElapsedTimer>
#include <QImage>
#include <QObject>
#include <QString>
#include <QStringList>

#include "gui/planner_settings.hpp"
#include "offroad/geo/frame.hpp"
#include "offroad/map/classes.hpp"
#include "offroad/map/crossings.hpp"
#include "offroad/map/map_builder.hpp"
#include "offroad/planner/cell_size.hpp"
#include "offroad/planner/planner.hpp"

class QUndoStack;
class QThread;

namespace offroad::mapview {
class BackgroundJobs;
}

namespace offroad::gui {

/// The memory budget of a map's planning grid in MB: $OFFROAD_MAX_MEMORY_MB when it is a positive
/// number, else half the machine's RAM (common::default_memory_budget_mb, as the CLI's
/// --max-memory). A map whose grid would need more is refused when it is opened.
double memoryBudgetMb();

/// A vector layer of the map: a file, auto-classified by tags unless a class is forced.
struct LayerSpec {
    QString path;
    std::optional<map::FeatureClass> forced_class;
    bool operator==(const LayerSpec&) const = default;
};

/// The terrain inputs of a map: a DEM (any GDAL raster with a CRS) and a categorical land-cover
/// raster read with the ESA WorldCover codes (terrain::esa_worldcover()); empty = none.
struct TerrainFiles {
    QString dem;
    QString landcover;
    bool operator==(const TerrainFiles&) const = default;
};

/// What loading a layer reported, for the Layers dock.
struct LayerStatus {
    LayerSpec spec;
    std::array<int, map::kFeatureClassCount> features{};
    int unclassified = 0;
    int read = 0;
    QString warning;  ///< e.g. "no feature inside the raster"
};

/// Session-local id of a user area (stable across undo/redo, unlike the builder's ids).
using AreaId = int;

/// A user keep-out (restricted) or passable polygon, ring in planning metres (not closed).
struct UserArea {
    map::FeatureClass kind = map::FeatureClass::restricted;
    geo::Ring ring_m;
};
bool sameArea(const UserArea& a, const UserArea& b);

enum class PoseRole { start, goal };

/// The outcome of one plan, as the Route dock shows it.
struct PlanOutcome {
    planner::PlanResult result;
    PlannerSettings settings;  ///< what it was planned with
    planner::Pose start;
    planner::Pose goal;
    /// The decks (bridges, tunnels, level crossings, fords) and open gates the route passes, in
    /// order (map::route_crossings, on the worker); empty without a route.
    std::vector<map::RouteCrossing> crossings;
    double wall_s = 0.0;              ///< wall-clock time of the job
    const QThread* thread = nullptr;  ///< the thread it ran on (tests: never the GUI thread)
};

class Session : public QObject {
    Q_OBJECT
  public:
    explicit Session(QObject* parent = nullptr);
    ~Session() override;

    // --- map ---------------------------------------------------------------------------------
    /// Loads a raster with layers on the worker; mapLoaded or mapFailed follows. The previous map
    /// stays until the new one is built. A different raster clears areas, poses and undo history.
    void openMap(const QString& raster_path, const QList<LayerSpec>& layers,
                 const TerrainFiles& terrain = {});
    /// Reloads the current raster with these layers (add, remove, class override, cell size).
    void setLayers(const QList<LayerSpec>& layers);
    void addLayers(const QStringList& paths);
    bool hasMap() const;
    /// Gives the map a DEM (its slope limit: settings().profile.max_slope_deg) or, with "",
    /// removes it; read and applied on the worker (MapBuilder::set_terrain rebuilds the map), then
    /// terrainChanged, or terrainFailed with one line and the map as it was.
    void setDem(const QString& path);
    /// The same for land cover (MapBuilder::set_landcover, ESA WorldCover codes).
    void setLandcover(const QString& path);
    /// The terrain files of the map as loaded (or as they will be once pending work is done).
    TerrainFiles terrainFiles() const;
    /// The map's DEM (shared with the builder; immutable) and its hillshade image (made on the
    /// worker with mapview::hillshadeImage); null without a DEM.
    std::shared_ptr<const terrain::Terrain> terrain() const;
    QImage hillshade() const;
    bool loading() const { return loading_; }
    QString rasterPath() const;
    const QList<LayerSpec>& layers() const { return layers_; }
    const std::vector<LayerStatus>& layerStatus() const { return layer_status_; }
    /// The map's cell size and how it was chosen (planner::choose_cell_size); nullptr without a
    /// map.
    const planner::CellSizeChoice* cellSize() const;
    /// The planning frame (thread-safe transforms); nullptr without a map.
    const geo::PlanningFrame* frame() const;
    /// The builder, for display. Only valid to read while idle() (no job on the worker).
    const map::MapBuilder* builder() const;
    /// A copy of builder()->map().cells() made on the worker when the map was built, for the
    /// class overlay (so the GUI thread does not copy the whole map); empty once taken, and
    /// dropped when an area edit changes the map. Take it in a mapLoaded slot.
    std::vector<std::uint8_t> takeCellSnapshot();
    /// Class of the grid cell at a planning point, when the point is on the map and no job can be
    /// writing the map's cells: nothing while a map loads or while a job applies area edits (its
    /// plan, which only reads the map, starts once the worker has published the edits); col and
    /// row are set whenever there is a map.
    std::optional<map::CellClass> cellClassAt(geo::XY planning_m, int* col = nullptr,
                                              int* row = nullptr) const;
    /// No job running on the worker.
    bool idle() const { return !job_running_; }

    // --- user areas (called by undo commands) ------------------------------------------------
    const std::map<AreaId, UserArea>& areas() const { return areas_; }
    AreaId newAreaId() { return next_area_id_++; }
    void insertArea(AreaId id, const UserArea& area);
    void removeArea(AreaId id);
    void setAreaRing(AreaId id, const geo::Ring& ring_m);
    /// Areas whose effect is in the builder's map (false while an edit is still being applied).
    bool areasApplied() const;

    // --- poses (called by undo commands) -----------------------------------------------------
    const std::optional<planner::Pose>& pose(PoseRole role) const;
    void setPose(PoseRole role, const std::optional<planner::Pose>& pose);

    // --- settings ----------------------------------------------------------------------------
    const PlannerSettings& settings() const { return settings_; }
    /// A cell size change reloads the map; other changes apply to the next plan.
    void setSettings(const PlannerSettings& settings);
    bool autoReplan() const { return auto_replan_; }
    void setAutoReplan(bool on) { auto_replan_ = on; }

    QUndoStack* undoStack() const { return undo_; }

    // --- planning ----------------------------------------------------------------------------
    /// Plans on the worker (after applying pending area edits). Returns false with *why set when
    /// it cannot start (no map, no start or goal, bad settings).
    bool plan(QString* why = nullptr);
    /// Asks the running plan to stop (the planner polls the flag; it ends within milliseconds).
    void cancelPlan();
    bool planning() const { return plan_running_; }
    /// The planner's structures for the current settings (clearance and comfort grids, cost
    /// fields, trail network, parts) are being built on the worker: started by itself once a map,
    /// DEM or land cover is loaded (preparationStarted, then preparationFinished); a plan asked
    /// for meanwhile starts when it ends, and builds only what it did not; a new map, DEM or land
    /// cover cancels it.
    bool preparing() const { return prepare_running_; }
    const std::optional<PlanOutcome>& lastOutcome() const { return last_outcome_; }
    /// True when areas or poses changed after the last plan.
    bool resultStale() const { return result_stale_; }
    /// Blocks (processing events) until the worker is idle and nothing is pending, or timeout.
    bool waitIdle(int timeout_ms);

    /// Test hook, called on the worker thread at every planner stage (after progress is sent).
    void setWorkerStageHook(std::function<void(std::string_view)> hook);
    /// Test hook, called on the worker thread by a job that edits areas, before its first edit.
    void setWorkerEditHook(std::function<void()> hook);

  signals:
    void mapLoading(const QString& raster_path);
    void mapLoaded();
    void mapFailed(const QString& error);
    /// A DEM, land cover or slope limit changed the map (after mapLoaded for a load).
    void terrainChanged();
    /// A DEM or land cover could not be used: one line (the map stays as it was).
    void terrainFailed(const QString& error);
    /// A warning of a DEM or land cover that was used (partial cover, no-data): one line.
    void terrainWarning(const QString& warning);
    void areasChanged();
    void posesChanged();
    void settingsChanged();
    /// The builder's map changed in this cell window (after area edits were applied).
    void mapCellsChanged(const map::CellWindow& window);
    void planStarted();
    void planProgress(const QString& stage);
    void planFinished();
    /// A plan could not start, or failed: one line for the Route dock and the status bar.
    void planError(const QString& message);
    void idleChanged(bool idle);
    void preparationStarted();
    /// The preparation ended: its seconds on the worker, and whether it was cancelled.
    void preparationFinished(double seconds, bool cancelled);

  private:
    struct MapState;
    struct AppliedArea {
        map::UserAreaId builder_id = 0;
        UserArea area;
    };
    struct AreaOp;
    struct EditJob;
    struct LoadJob;
    struct TerrainJob;
    struct PendingLoad {
        QString raster;
        QList<LayerSpec> layers;
        TerrainFiles terrain;
        bool new_raster = false;
    };
    /// A terrain change for the worker: the files wanted and what changed.
    struct PendingTerrain {
        TerrainFiles files;
        bool dem_changed = false;
        bool landcover_changed = false;
        bool slope_changed = false;
    };
    void startLoad(const QString& raster_path, const QList<LayerSpec>& layers,
                   const TerrainFiles& terrain, bool new_raster);
    /// Queues a terrain job (or folds the files into a pending load).
    void requestTerrain(const TerrainFiles& files, bool dem, bool landcover, bool slope);
    void startTerrainJob(const PendingTerrain& what);
    void finishTerrainJob(TerrainJob& job);
    /// Starts the next job when none runs: a pending load first, else area edits and/or a plan.
    void kick();
    /// The edits that bring the builder's map to the areas the user sees.
    std::vector<AreaOp> areaDiff() const;
    void startLoadJob(const PendingLoad& load);
    void finishLoadJob(LoadJob& job, const PendingLoad& load);
    void startEditPlanJob(std::vector<AreaOp> ops, bool do_plan);
    /// Builds the planner's structures for the current settings on the worker (see preparing).
    void startPrepareJob();
    void finishEditPlanJob(EditJob& job);
    void markStale();

    QUndoStack* undo_ = nullptr;
    std::unique_ptr<mapview::BackgroundJobs> worker_;  ///< one thread, kept
    std::unique_ptr<MapState> state_;
    QList<LayerSpec> layers_;
    std::vector<LayerStatus> layer_status_;
    std::map<AreaId, UserArea> areas_;
    std::map<AreaId, AppliedArea> applied_;
    AreaId next_area_id_ = 1;
    std::optional<planner::Pose> start_;
    std::optional<planner::Pose> goal_;
    PlannerSettings settings_;
    bool auto_replan_ = false;
    bool loading_ = false;
    bool job_running_ = false;
    bool plan_running_ = false;
    bool plan_pending_ = false;
    bool result_stale_ = false;
    bool prepare_pending_ = false;  ///< a map or terrain changed: prepare when nothing else waits
    bool prepare_running_ = false;
    std::shared_ptr<std::atomic<bool>> prepare_cancel_;
    std::shared_ptr<std::atomic<bool>> cancel_;
    /// Set (release) by the running job's worker once it will not write the map any more; read
    /// (acquire) by cellClassAt. False while a load or an area edit runs.
    std::shared_ptr<const std::atomic<bool>> map_published_;
    std::optional<PlanOutcome> last_outcome_;
    std::optional<PendingLoad> pending_load_;
    std::optional<PendingTerrain> pending_terrain_;
    std::function<void(std::string_view)> stage_hook_;
    std::function<void()> edit_hook_;
};

}  // namespace offroad::gui

Q_DECLARE_METATYPE(offroad::map::CellWindow)
