#include "gui/session.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <utility>

#include <QCoreApplication>
#include <QDeadlineTimer>
#include <QFileInfo>
#include <QThread>
#include <QUndoStack>

#include "map/background_jobs.hpp"
#include "map/terrain_layers.hpp"
#include "offroad/common/error.hpp"
#include "offroad/common/memory_budget.hpp"
#include "offroad/common/stats.hpp"
#include "offroad/geo/gdal_env.hpp"
#include "offroad/geo/raster.hpp"
#include "offroad/terrain/landcover.hpp"
#include "offroad/terrain/terrain.hpp"

namespace offroad::gui {

namespace {

bool sameRing(const geo::Ring& a, const geo::Ring& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (a[i].x != b[i].x || a[i].y != b[i].y) return false;
    return true;
}

QString fromStd(const std::string& s) {
    return QString::fromStdString(s);
}

}  // namespace

bool sameArea(const UserArea& a, const UserArea& b) {
    return a.kind == b.kind && sameRing(a.ring_m, b.ring_m);
}

struct Session::MapState {
    std::unique_ptr<geo::GeoRaster> raster;
    std::unique_ptr<map::MapBuilder> builder;
    std::unique_ptr<planner::Planner> planner;
    QString raster_path;
    std::vector<std::uint8_t> cell_snapshot;  ///< the map's cells as built (until taken)
    planner::CellSizeChoice cell;             ///< the cell size and why
    TerrainFiles files;                       ///< the DEM and land cover in the builder
    map::TerrainPtr terrain;
    QImage hillshade;
};

namespace {

/// What reading a terrain file gave: the terrain (or land cover), warnings, or an error.
struct TerrainRead {
    map::TerrainPtr terrain;
    map::LandCoverPtr landcover;
    QImage hillshade;
    QString error;
    QStringList warnings;
};

QStringList warningsOf(const common::Diagnostics& diag) {
    QStringList out;
    for (const auto& w : diag.warnings) out << QString::fromStdString(w).section('\n', 0, 0);
    return out;
}

/// Worker: reads a DEM into the frame (a partial cover is a warning, none an error) and shades it.
TerrainRead readDem(const QString& path, const geo::PlanningFrame& frame) {
    TerrainRead r;
    try {
        common::Diagnostics diag;
        terrain::DemOptions options;
        options.allow_partial = true;  // the app warns and treats the rest as unknown ground
        auto t = std::make_shared<const terrain::Terrain>(
            terrain::Terrain::load(path.toStdString(), frame, options, diag));
        if (!(t->coverage() > 0.0))
            throw common::InputError(path.toStdString() + ": the DEM does not cover the map");
        r.warnings = warningsOf(diag);
        QString shade_error;
        r.hillshade = mapview::hillshadeImage(*t, &shade_error);
        if (r.hillshade.isNull()) r.warnings << QStringLiteral("%1: %2").arg(path, shade_error);
        r.terrain = std::move(t);
    } catch (const std::exception& e) {
        r.error = QString::fromUtf8(e.what()).section('\n', 0, 0);
    }
    return r;
}

/// Worker: reads a land-cover raster with the ESA WorldCover codes.
TerrainRead readLandcover(const QString& path, const geo::PlanningFrame& frame) {
    TerrainRead r;
    try {
        common::Diagnostics diag;
        r.landcover = std::make_shared<const terrain::LandCover>(
            terrain::LandCover::load(path.toStdString(), frame, terrain::esa_worldcover(), diag));
        r.warnings = warningsOf(diag);
    } catch (const std::exception& e) {
        r.error = QString::fromUtf8(e.what()).section('\n', 0, 0);
    }
    return r;
}

}  // namespace

/// One area edit for the worker: remove the builder's old polygon and/or add the new one.
struct Session::AreaOp {
    AreaId id = 0;
    std::optional<map::UserAreaId> remove;
    std::optional<UserArea> add;
};

/// An area-edit and/or plan job: its inputs, copied on the GUI thread before it starts, and what
/// the worker reports (read on the GUI thread once it is done).
struct Session::EditJob {
    std::vector<AreaOp> ops;
    bool do_plan = false;
    PlannerSettings settings;
    planner::Pose start;
    planner::Pose goal;

    std::vector<std::pair<AreaId, map::UserAreaId>> added;
    std::vector<AreaId> failed;  ///< areas the builder rejected
    QString area_error;
    map::CellWindow window;
    bool changed_cells = false;
    std::optional<planner::PlanResult> result;
    std::vector<map::RouteCrossing> crossings;  ///< of result's route
    const QThread* thread = nullptr;
    double wall_s = 0.0;

    /// Worker: applies ops to the builder, collecting the changed cell window.
    void applyAreaOps(map::MapBuilder& builder);
    /// Worker: plans from start to goal (exceptions become an unreachable result) and lists the
    /// crossings of its route.
    void runPlan(planner::Planner& planner, const map::MapBuilder& builder,
                 const std::atomic<bool>* cancel,
                 const std::function<void(std::string_view)>& progress);

  private:
    void addWindow(const map::CellWindow& w) {
        window = changed_cells ? window.unite(w) : w;
        changed_cells = changed_cells || !w.empty();
    }
};

/// A load job: the map built on the worker, moved into the Session's MapState when it is done.
struct Session::LoadJob {
    std::unique_ptr<geo::GeoRaster> raster;
    std::unique_ptr<map::MapBuilder> builder;
    std::unique_ptr<planner::Planner> planner;
    std::vector<std::uint8_t> cells;
    std::vector<LayerStatus> status;
    planner::CellSizeChoice cell;
    QString error;
    TerrainFiles files;  ///< the terrain files that could be used
    map::TerrainPtr terrain;
    QImage hillshade;
    QStringList terrain_errors;  ///< terrain files left out (the map loads without them)
    QStringList terrain_warnings;

    /// Worker: reads the raster and layers and builds the map and its planner; on failure sets
    /// error and leaves nothing built.
    void load(const PendingLoad& what, std::optional<double> cell_m, double clearance_m,
              double max_slope_deg, const map::VehicleAccess& access);
    /// Worker: gives the builder the load's DEM and land cover (before it is built).
    void addTerrain(const TerrainFiles& wanted, double max_slope_deg);
};

/// A terrain job: a DEM, land cover or slope limit applied to the builder (which rebuilds the
/// map), with the new cells for the class overlay.
struct Session::TerrainJob {
    PendingTerrain what;
    double max_slope_deg = 20.0;
    map::VehicleAccess access;  ///< the profile's rules for mapped ways
    TerrainRead dem;
    TerrainRead landcover;
    std::vector<std::uint8_t> cells;
    QString error;

    /// Worker: reads what changed; on an error leaves the builder as it was.
    void run(map::MapBuilder& builder);
};

namespace {

/// What the Layers dock shows for a layer: its counts and, when nothing of it is on the map, why.
LayerStatus statusOfLayer(const LayerSpec& spec, const map::LayerReport& rep) {
    LayerStatus st;
    st.spec = spec;
    st.features = rep.features;
    st.unclassified = rep.unclassified;
    st.read = rep.file.features_read;
    if (rep.classified() == 0) {
        if (rep.file.features_read == 0)
            st.warning = Session::tr("layer is empty");
        else if (rep.file.features_inside == 0 || rep.unclassified == 0)
            // (features classified but lying only in the clip margin around
            // the raster count as inside for the reader, not for the map)
            st.warning =
                Session::tr("none of its %1 features is on the map").arg(rep.file.features_read);
        else
            st.warning = Session::tr("none of its %1 features matched a class rule: set a class")
                             .arg(rep.unclassified);
    }
    return st;
}

}  // namespace

Session::Session(QObject* parent)
    : QObject(parent),
      undo_(new QUndoStack(this)),
      worker_(std::make_unique<mapview::BackgroundJobs>(this, 1, true)) {
    qRegisterMetaType<map::CellWindow>();
    geo::ensure_gdal();
}

Session::~Session() {
    if (cancel_) cancel_->store(true);
    if (prepare_cancel_) prepare_cancel_->store(true);
    worker_->clearAndWait();
}

// --- map ---------------------------------------------------------------------------------------

void Session::openMap(const QString& raster_path, const QList<LayerSpec>& layers,
                      const TerrainFiles& terrain) {
    const bool new_raster = !state_ || QFileInfo(raster_path).absoluteFilePath() !=
                                           QFileInfo(state_->raster_path).absoluteFilePath();
    startLoad(raster_path, layers, terrain, new_raster);
}

void Session::setLayers(const QList<LayerSpec>& layers) {
    if (!state_) return;
    startLoad(state_->raster_path, layers, terrainFiles(), false);
}

void Session::addLayers(const QStringList& paths) {
    if (!state_) {
        emit mapFailed(tr("Open a map (raster) before adding layers"));
        return;
    }
    QList<LayerSpec> layers = pending_load_ ? pending_load_->layers : layers_;
    for (const QString& p : paths) layers.append(LayerSpec{p, std::nullopt});
    startLoad(state_->raster_path, layers, terrainFiles(), false);
}

void Session::startLoad(const QString& raster_path, const QList<LayerSpec>& layers,
                        const TerrainFiles& terrain, bool new_raster) {
    const bool was_new = pending_load_ && pending_load_->new_raster;
    pending_load_ = PendingLoad{raster_path, layers, terrain, was_new || new_raster};
    pending_terrain_.reset();  // the load reads the terrain files itself
    loading_ = true;
    emit mapLoading(raster_path);
    if (plan_running_ && cancel_) cancel_->store(true);
    if (prepare_running_ && prepare_cancel_) prepare_cancel_->store(true);  // for the old map
    kick();
}

void Session::setDem(const QString& path) {
    TerrainFiles files = terrainFiles();
    files.dem = path;
    requestTerrain(files, true, false, false);
}

void Session::setLandcover(const QString& path) {
    TerrainFiles files = terrainFiles();
    files.landcover = path;
    requestTerrain(files, false, true, false);
}

TerrainFiles Session::terrainFiles() const {
    if (pending_load_) return pending_load_->terrain;
    if (pending_terrain_) return pending_terrain_->files;
    return state_ ? state_->files : TerrainFiles{};
}

std::shared_ptr<const terrain::Terrain> Session::terrain() const {
    return state_ ? state_->terrain : nullptr;
}

QImage Session::hillshade() const {
    return state_ ? state_->hillshade : QImage();
}

void Session::requestTerrain(const TerrainFiles& files, bool dem, bool landcover, bool slope) {
    if (!state_ && !loading_) {
        emit terrainFailed(tr("Open a map (raster) before adding elevation or land cover"));
        return;
    }
    if (pending_load_) {  // the load reads them (and uses the current slope limit)
        pending_load_->terrain = files;
        return;
    }
    PendingTerrain p = pending_terrain_.value_or(PendingTerrain{});
    p.files = files;
    p.dem_changed = p.dem_changed || dem;
    p.landcover_changed = p.landcover_changed || landcover;
    p.slope_changed = p.slope_changed || slope;
    pending_terrain_ = p;
    if (prepare_running_ && prepare_cancel_) prepare_cancel_->store(true);  // for the old ground
    if (plan_running_ && cancel_) {
        cancel_->store(true);  // the map changes under it: plan again once it is rebuilt
        plan_pending_ = true;
    }
    kick();
}

bool Session::hasMap() const {
    return state_ != nullptr;
}

std::vector<std::uint8_t> Session::takeCellSnapshot() {
    if (!state_) return {};
    return std::exchange(state_->cell_snapshot, {});
}
QString Session::rasterPath() const {
    return state_ ? state_->raster_path : QString();
}
const planner::CellSizeChoice* Session::cellSize() const {
    return state_ ? &state_->cell : nullptr;
}

const geo::PlanningFrame* Session::frame() const {
    return state_ ? &state_->builder->frame() : nullptr;
}
const map::MapBuilder* Session::builder() const {
    return state_ && !job_running_ ? state_->builder.get() : nullptr;
}

std::optional<map::CellClass> Session::cellClassAt(geo::XY p, int* col, int* row) const {
    if (!state_) return std::nullopt;
    const auto& grid = state_->builder->frame().grid();
    const geo::XY g = grid.planning_to_grid(p.x, p.y);
    const int c = static_cast<int>(std::floor(g.x));
    const int r = static_cast<int>(std::floor(g.y));
    if (col) *col = c;
    if (row) *row = r;
    // A running job may be writing the cells (a load, or area edits before its plan): read them
    // only once the worker has published that it is done writing (acquire pairs with its release).
    if (job_running_ && !(map_published_ && map_published_->load(std::memory_order_acquire)))
        return std::nullopt;
    const auto& m = state_->builder->map();
    if (!m.contains(c, r)) return std::nullopt;
    if (!state_->builder->built()) return std::nullopt;
    return m.at(c, r);
}

// --- areas and poses ---------------------------------------------------------------------------

void Session::insertArea(AreaId id, const UserArea& area) {
    areas_[id] = area;
    if (id >= next_area_id_) next_area_id_ = id + 1;
    result_stale_ = last_outcome_.has_value();  // before the signal: the Route dock reads it
    emit areasChanged();
    markStale();
}

void Session::removeArea(AreaId id) {
    if (areas_.erase(id) == 0) return;
    result_stale_ = last_outcome_.has_value();  // before the signal: the Route dock reads it
    emit areasChanged();
    markStale();
}

void Session::setAreaRing(AreaId id, const geo::Ring& ring_m) {
    auto it = areas_.find(id);
    if (it == areas_.end()) return;
    it->second.ring_m = ring_m;
    result_stale_ = last_outcome_.has_value();  // before the signal: the Route dock reads it
    emit areasChanged();
    markStale();
}

bool Session::areasApplied() const {
    if (areas_.size() != applied_.size()) return false;
    for (const auto& [id, a] : areas_) {
        auto it = applied_.find(id);
        if (it == applied_.end() || !sameArea(it->second.area, a)) return false;
    }
    return true;
}

const std::optional<planner::Pose>& Session::pose(PoseRole role) const {
    return role == PoseRole::start ? start_ : goal_;
}

void Session::setPose(PoseRole role, const std::optional<planner::Pose>& p) {
    (role == PoseRole::start ? start_ : goal_) = p;
    result_stale_ = last_outcome_.has_value();
    emit posesChanged();
    markStale();
}

void Session::markStale() {
    result_stale_ = last_outcome_.has_value();
    if (plan_running_ && cancel_) {
        cancel_->store(true);  // its inputs changed: stop it and plan again with the new ones
        plan_pending_ = true;
    } else if (auto_replan_ && start_ && goal_ && state_) {
        plan_pending_ = true;
    }
    kick();
}

// --- settings ----------------------------------------------------------------------------------

void Session::setSettings(const PlannerSettings& s) {
    if (s == settings_) return;
    // The map is rebuilt when its cell size changes: a new --cell-size, or (automatic size) a
    // clearance whose default cell differs from the one the map has.
    bool reload = s.cell_size_m != settings_.cell_size_m;
    if (!reload && !s.cell_size_m && state_)
        reload = planner::choose_cell_size(state_->cell.raster_m, std::nullopt, s.clearance_m())
                     .cell_m != state_->cell.cell_m;
    // The slope limit and the vehicle's mapped-way rules are the map's: it is repainted.
    const bool slope_changed = s.profile.max_slope_deg != settings_.profile.max_slope_deg ||
                               !(s.profile.access == settings_.profile.access);
    settings_ = s;
    emit settingsChanged();
    if (reload && state_)
        startLoad(state_->raster_path, layers_, terrainFiles(), false);
    else if (slope_changed && (state_ || loading_))
        requestTerrain(terrainFiles(), false, false, true);
}

// --- planning ----------------------------------------------------------------------------------

bool Session::plan(QString* why) {
    QString reason;
    if (!state_ && !loading_)
        reason = tr("No map: open a map first (File ▸ Open Map)");
    else if (!start_)
        reason = tr("No start pose: place it with the Start tool");
    else if (!goal_)
        reason = tr("No goal pose: place it with the Goal tool");
    else if (const QString bad = settings_.validate(); !bad.isEmpty())
        reason = bad;
    else if (plan_running_)
        reason = tr("Already planning");
    if (!reason.isEmpty()) {
        if (why) *why = reason;
        emit planError(reason);
        return false;
    }
    plan_pending_ = true;
    kick();
    return true;
}

void Session::cancelPlan() {
    plan_pending_ = false;
    if (plan_running_ && cancel_) cancel_->store(true);
}

void Session::setWorkerStageHook(std::function<void(std::string_view)> hook) {
    stage_hook_ = std::move(hook);
}

void Session::setWorkerEditHook(std::function<void()> hook) {
    edit_hook_ = std::move(hook);
}

bool Session::waitIdle(int timeout_ms) {
    QDeadlineTimer deadline(timeout_ms);
    auto busy = [this] {
        return job_running_ || pending_load_.has_value() || pending_terrain_.has_value() ||
               plan_pending_ || (state_ && !areasApplied());
    };
    while (busy()) {
        if (deadline.hasExpired()) return false;
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
        if (busy()) QThread::msleep(2);
    }
    return true;
}

// --- the jobs, on the worker -------------------------------------------------------------------

void Session::LoadJob::addTerrain(const TerrainFiles& wanted, double max_slope_deg) {
    builder->set_max_slope(max_slope_deg);
    if (!wanted.dem.isEmpty()) {
        TerrainRead r = readDem(wanted.dem, builder->frame());
        terrain_warnings << r.warnings;
        if (r.error.isEmpty()) {
            files.dem = wanted.dem;
            terrain = r.terrain;
            hillshade = std::move(r.hillshade);
            builder->set_terrain(terrain, max_slope_deg);
        } else {
            terrain_errors << r.error;
        }
    }
    if (!wanted.landcover.isEmpty()) {
        TerrainRead r = readLandcover(wanted.landcover, builder->frame());
        terrain_warnings << r.warnings;
        if (r.error.isEmpty()) {
            files.landcover = wanted.landcover;
            builder->set_landcover(r.landcover);
        } else {
            terrain_errors << r.error;
        }
    }
}

double memoryBudgetMb() {
    bool ok = false;
    const double mb = qEnvironmentVariable("OFFROAD_MAX_MEMORY_MB").toDouble(&ok);
    return ok && mb > 0.0 ? mb : common::default_memory_budget_mb();
}

void Session::LoadJob::load(const PendingLoad& what, std::optional<double> cell_m,
                            double clearance_m, double max_slope_deg,
                            const map::VehicleAccess& access) {
    try {
        raster = std::make_unique<geo::GeoRaster>(what.raster.toStdString());
        cell = planner::choose_cell_size(*raster, cell_m, clearance_m);
        planner::check_grid_budget(*raster, cell.cell_m, memoryBudgetMb());
        builder = std::make_unique<map::MapBuilder>(*raster, cell.cell_m);
        builder->set_vehicle_access(access);
        common::Diagnostics diag;
        for (const auto& spec : what.layers) {
            const map::LayerInput in{spec.path.toStdString(), spec.forced_class, std::nullopt};
            map::LayerReport rep;
            try {
                rep = builder->add_layer(in, diag);
            } catch (const std::exception& e) {
                throw common::InputError(e.what());
            }
            status.push_back(statusOfLayer(spec, rep));
        }
        addTerrain(what.terrain, max_slope_deg);
        builder->build();
        planner = std::make_unique<planner::Planner>(*builder);
        // The display's copy of the cells, made here rather than on the GUI thread
        // (85 MB on Swellendam at 0.5 m: ~40 ms).
        const auto c = builder->map().cells();
        cells.assign(c.begin(), c.end());
    } catch (const std::exception& e) {
        error = QString::fromUtf8(e.what());
        planner.reset();
        builder.reset();
        raster.reset();
        terrain.reset();
    }
}

void Session::TerrainJob::run(map::MapBuilder& builder) {
    if (what.dem_changed && !what.files.dem.isEmpty())
        dem = readDem(what.files.dem, builder.frame());
    if (what.landcover_changed && !what.files.landcover.isEmpty())
        landcover = readLandcover(what.files.landcover, builder.frame());
    error = !dem.error.isEmpty() ? dem.error : landcover.error;
    if (!error.isEmpty()) return;        // the builder stays as it was
    builder.set_vehicle_access(access);  // rebuilds only when a way opens or closes
    if (what.dem_changed)
        builder.set_terrain(dem.terrain, max_slope_deg);
    else if (what.slope_changed)
        builder.set_max_slope(max_slope_deg);
    if (what.landcover_changed) builder.set_landcover(landcover.landcover);
    const auto c = builder.map().cells();
    cells.assign(c.begin(), c.end());
}

void Session::EditJob::applyAreaOps(map::MapBuilder& builder) {
    for (const auto& op : ops) {
        if (op.remove && builder.remove_user_area(*op.remove))
            addWindow(builder.last_update_window());
        if (op.add) {
            try {
                const auto bid = builder.add_user_area(op.add->kind, {op.add->ring_m});
                added.emplace_back(op.id, bid);
                addWindow(builder.last_update_window());
            } catch (const std::exception& e) {
                failed.push_back(op.id);
                area_error = QString::fromUtf8(e.what());
            }
        }
    }
}

void Session::EditJob::runPlan(planner::Planner& planner, const map::MapBuilder& builder,
                               const std::atomic<bool>* cancel,
                               const std::function<void(std::string_view)>& progress) {
    try {
        result = planner.plan(start, goal, settings.toParams(), cancel, progress);
        if (result->ok()) crossings = map::route_crossings(builder, result->route.polyline_m());
    } catch (const std::exception& e) {
        planner::PlanResult r;
        r.status = planner::PlanStatus::unreachable;
        r.error = e.what();
        result = std::move(r);
    }
}

// --- the job queue -----------------------------------------------------------------------------

void Session::kick() {
    if (job_running_) return;
    if (pending_load_) {
        const PendingLoad load = *pending_load_;
        pending_load_.reset();
        startLoadJob(load);
        return;
    }
    if (!state_) {
        plan_pending_ = false;
        return;
    }
    if (pending_terrain_) {
        const PendingTerrain what = *pending_terrain_;
        pending_terrain_.reset();
        startTerrainJob(what);
        return;
    }
    std::vector<AreaOp> ops = areaDiff();
    const bool do_plan = plan_pending_ && start_ && goal_ && settings_.validate().isEmpty();
    plan_pending_ = false;
    if (ops.empty() && !do_plan) {
        if (prepare_pending_) startPrepareJob();  // a plan would build the structures itself
        return;
    }
    startEditPlanJob(std::move(ops), do_plan);
}

void Session::startPrepareJob() {
    prepare_pending_ = false;
    if (!settings_.validate().isEmpty()) return;  // a plan could not start with them either
    job_running_ = true;
    prepare_running_ = true;
    emit idleChanged(false);
    prepare_cancel_ = std::make_shared<std::atomic<bool>>(false);
    struct Outcome {
        double seconds = 0.0;
        bool cancelled = false;
    };
    auto out = std::make_shared<Outcome>();
    planner::Planner* planner = state_->planner.get();
    const planner::PlannerParams params = settings_.toParams();
    auto cancel = prepare_cancel_;
    emit preparationStarted();
    worker_->run(
        [planner, params, cancel, out] {
            const common::Stopwatch sw;
            try {
                planner->prepare(params, nullptr, cancel.get());
            } catch (const common::Cancelled&) {
                out->cancelled = true;
            } catch (const std::exception&) {
                out->cancelled = true;  // the plan builds (and reports) it again
            }
            out->seconds = sw.elapsed_s();
        },
        [this, out] {
            job_running_ = false;
            prepare_running_ = false;
            emit preparationFinished(out->seconds, out->cancelled);
            kick();
            if (!job_running_) emit idleChanged(true);
        });
}

std::vector<Session::AreaOp> Session::areaDiff() const {
    std::vector<AreaOp> ops;
    for (const auto& [id, applied] : applied_) {
        auto it = areas_.find(id);
        if (it == areas_.end() || !sameArea(it->second, applied.area))
            ops.push_back({id, applied.builder_id, std::nullopt});
    }
    for (const auto& [id, area] : areas_) {
        auto it = applied_.find(id);
        if (it == applied_.end() || !sameArea(it->second.area, area)) {
            auto op = std::find_if(ops.begin(), ops.end(),
                                   [id = id](const AreaOp& o) { return o.id == id; });
            if (op != ops.end())
                op->add = area;
            else
                ops.push_back({id, std::nullopt, area});
        }
    }
    return ops;
}

void Session::startLoadJob(const PendingLoad& load) {
    job_running_ = true;
    map_published_ =
        std::make_shared<const std::atomic<bool>>(false);  // no map reads during a load
    emit idleChanged(false);
    const std::optional<double> cell = settings_.cell_size_m;
    const double clearance = settings_.clearance_m();
    const double max_slope = settings_.profile.max_slope_deg;
    const map::VehicleAccess access = settings_.profile.access;
    auto job = std::make_shared<LoadJob>();
    worker_->run([job, load, cell, clearance, max_slope,
                  access] { job->load(load, cell, clearance, max_slope, access); },
                 [this, job, load] { finishLoadJob(*job, load); });
}

void Session::finishLoadJob(LoadJob& job, const PendingLoad& load) {
    job_running_ = false;
    if (!pending_load_) loading_ = false;
    if (!job.error.isEmpty()) {
        emit mapFailed(job.error.section('\n', 0, 0));
    } else {
        auto st = std::make_unique<MapState>();
        st->raster = std::move(job.raster);
        st->builder = std::move(job.builder);
        st->planner = std::move(job.planner);
        st->raster_path = load.raster;
        st->cell_snapshot = std::move(job.cells);
        st->cell = job.cell;
        st->files = job.files;
        st->terrain = std::move(job.terrain);
        st->hillshade = std::move(job.hillshade);
        // The previous map (builder, planner caches: 100+ MB) is freed on the worker.
        if (state_) {
            std::shared_ptr<MapState> old(std::move(state_));
            worker_->run([old = std::move(old)]() mutable { old.reset(); }, [] {});
        }
        state_ = std::move(st);
        layers_ = load.layers;
        layer_status_ = std::move(job.status);
        applied_.clear();
        if (load.new_raster) {
            areas_.clear();
            start_.reset();
            goal_.reset();
            undo_->clear();
            last_outcome_.reset();
            result_stale_ = false;
            plan_pending_ = false;
        } else {
            result_stale_ = last_outcome_.has_value();
        }
        prepare_pending_ = true;
        emit mapLoaded();
        if (load.new_raster) {
            emit areasChanged();
            emit posesChanged();
        }
        for (const QString& e : job.terrain_errors) emit terrainFailed(e);
        for (const QString& w : job.terrain_warnings) emit terrainWarning(w);
    }
    kick();
    if (!job_running_) emit idleChanged(true);
}

void Session::startTerrainJob(const PendingTerrain& what) {
    job_running_ = true;
    map_published_ =
        std::make_shared<const std::atomic<bool>>(false);  // the job rebuilds the whole map
    emit idleChanged(false);
    auto job = std::make_shared<TerrainJob>();
    job->what = what;
    job->max_slope_deg = settings_.profile.max_slope_deg;
    job->access = settings_.profile.access;
    map::MapBuilder* builder = state_->builder.get();
    worker_->run([job, builder] { job->run(*builder); }, [this, job] { finishTerrainJob(*job); });
}

void Session::finishTerrainJob(TerrainJob& job) {
    job_running_ = false;
    if (!job.error.isEmpty()) {
        emit terrainFailed(job.error);
    } else if (state_) {
        if (job.what.dem_changed) {
            state_->files.dem = job.what.files.dem;
            state_->terrain = job.dem.terrain;
            state_->hillshade = std::move(job.dem.hillshade);
        }
        if (job.what.landcover_changed) state_->files.landcover = job.what.files.landcover;
        state_->cell_snapshot = std::move(job.cells);
        prepare_pending_ = true;
        if (last_outcome_) {
            result_stale_ = true;
            // The ground changed under the route: plan it again.
            if (start_ && goal_) plan_pending_ = true;
        }
        emit terrainChanged();
        for (const QString& w : job.dem.warnings + job.landcover.warnings) emit terrainWarning(w);
    }
    kick();
    if (!job_running_) emit idleChanged(true);
}

void Session::startEditPlanJob(std::vector<AreaOp> ops, bool do_plan) {
    job_running_ = true;
    plan_running_ = do_plan;
    emit idleChanged(false);
    cancel_ = std::make_shared<std::atomic<bool>>(false);
    // The GUI may read the map again once the worker has applied (and published) the edits.
    auto published = std::make_shared<std::atomic<bool>>(ops.empty());
    map_published_ = published;
    auto job = std::make_shared<EditJob>();
    job->ops = std::move(ops);
    job->do_plan = do_plan;
    job->settings = settings_;
    job->start = start_.value_or(planner::Pose{});
    job->goal = goal_.value_or(planner::Pose{});
    map::MapBuilder* builder = state_->builder.get();
    planner::Planner* planner = state_->planner.get();
    auto cancel = cancel_;
    auto hook = stage_hook_;
    auto edit_hook = job->ops.empty() ? std::function<void()>() : edit_hook_;
    mapview::BackgroundJobs* worker = worker_.get();
    const auto progress = [worker, session = this, hook](std::string_view stage) {
        const QString s = QString::fromUtf8(stage.data(), static_cast<qsizetype>(stage.size()));
        worker->post([session, s] { emit session->planProgress(s); });
        if (hook) hook(stage);
    };
    if (do_plan) emit planStarted();
    worker_->run(
        [job, builder, planner, cancel, published, edit_hook, progress] {
            if (edit_hook) edit_hook();  // (tests) before the clock starts
            common::Stopwatch sw;
            job->thread = QThread::currentThread();
            job->applyAreaOps(*builder);
            published->store(true, std::memory_order_release);  // the plan only reads the map
            if (job->do_plan) job->runPlan(*planner, *builder, cancel.get(), progress);
            job->wall_s = sw.elapsed_s();
        },
        [this, job] { finishEditPlanJob(*job); });
}

void Session::finishEditPlanJob(EditJob& job) {
    job_running_ = false;
    for (const auto& op : job.ops) {
        if (op.remove) applied_.erase(op.id);
    }
    for (const auto& [id, bid] : job.added) {
        const auto op = std::find_if(job.ops.begin(), job.ops.end(),
                                     [id = id](const AreaOp& o) { return o.id == id; });
        applied_[id] = AppliedArea{bid, *op->add};
    }
    for (const AreaId id : job.failed) {
        // The builder refused the polygon: drop it so the view matches the map.
        areas_.erase(id);
    }
    if (!job.failed.empty()) {
        emit areasChanged();
        emit planError(tr("Area not applied: %1").arg(job.area_error));
    }
    if (job.changed_cells) {
        if (state_) state_->cell_snapshot = {};  // out of date
        emit mapCellsChanged(job.window);
    }
    if (job.result) {
        plan_running_ = false;
        const bool restarted =
            job.result->status == planner::PlanStatus::cancelled && plan_pending_;
        if (!restarted) {
            PlanOutcome o;
            o.result = std::move(*job.result);
            o.settings = job.settings;
            o.start = job.start;
            o.goal = job.goal;
            o.crossings = std::move(job.crossings);
            o.wall_s = job.wall_s;
            o.thread = job.thread;
            last_outcome_ = std::move(o);
            result_stale_ = false;
            emit planFinished();
            if (!last_outcome_->result.ok()) emit planError(fromStd(last_outcome_->result.error));
        }
    }
    kick();
    if (!job_running_) emit idleChanged(true);
}

}  // namespace offroad::gui
