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
#include "offroad/common/error.hpp"
#include "offroad/common/stats.hpp"
#include "offroad/geo/gdal_env.hpp"
#include "offroad/geo/raster.hpp"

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
};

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
    const QThread* thread = nullptr;
    double wall_s = 0.0;

    /// Worker: applies ops to the builder, collecting the changed cell window.
    void applyAreaOps(map::MapBuilder& builder);
    /// Worker: plans from start to goal (exceptions become an unreachable result).
    void runPlan(planner::Planner& planner, const std::atomic<bool>* cancel,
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

    /// Worker: reads the raster and layers and builds the map and its planner; on failure sets
    /// error and leaves nothing built.
    void load(const PendingLoad& what, std::optional<double> cell_m, double clearance_m);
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
    worker_->clearAndWait();
}

// --- map ---------------------------------------------------------------------------------------

void Session::openMap(const QString& raster_path, const QList<LayerSpec>& layers) {
    const bool new_raster = !state_ || QFileInfo(raster_path).absoluteFilePath() !=
                                           QFileInfo(state_->raster_path).absoluteFilePath();
    startLoad(raster_path, layers, new_raster);
}

void Session::setLayers(const QList<LayerSpec>& layers) {
    if (!state_) return;
    startLoad(state_->raster_path, layers, false);
}

void Session::addLayers(const QStringList& paths) {
    if (!state_) {
        emit mapFailed(tr("Open a map (raster) before adding layers"));
        return;
    }
    QList<LayerSpec> layers = pending_load_ ? pending_load_->layers : layers_;
    for (const QString& p : paths) layers.append(LayerSpec{p, std::nullopt});
    startLoad(state_->raster_path, layers, false);
}

void Session::startLoad(const QString& raster_path, const QList<LayerSpec>& layers,
                        bool new_raster) {
    const bool was_new = pending_load_ && pending_load_->new_raster;
    pending_load_ = PendingLoad{raster_path, layers, was_new || new_raster};
    loading_ = true;
    emit mapLoading(raster_path);
    if (plan_running_ && cancel_) cancel_->store(true);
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
    settings_ = s;
    emit settingsChanged();
    if (reload && state_) startLoad(state_->raster_path, layers_, false);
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
        return job_running_ || pending_load_.has_value() || plan_pending_ ||
               (state_ && !areasApplied());
    };
    while (busy()) {
        if (deadline.hasExpired()) return false;
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
        if (busy()) QThread::msleep(2);
    }
    return true;
}

// --- the jobs, on the worker -------------------------------------------------------------------

void Session::LoadJob::load(const PendingLoad& what, std::optional<double> cell_m,
                            double clearance_m) {
    try {
        raster = std::make_unique<geo::GeoRaster>(what.raster.toStdString());
        cell = planner::choose_cell_size(*raster, cell_m, clearance_m);
        builder = std::make_unique<map::MapBuilder>(*raster, cell.cell_m);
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
    }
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

void Session::EditJob::runPlan(planner::Planner& planner, const std::atomic<bool>* cancel,
                               const std::function<void(std::string_view)>& progress) {
    try {
        result = planner.plan(start, goal, settings.toParams(), cancel, progress);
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
    std::vector<AreaOp> ops = areaDiff();
    const bool do_plan = plan_pending_ && start_ && goal_ && settings_.validate().isEmpty();
    plan_pending_ = false;
    if (ops.empty() && !do_plan) return;
    startEditPlanJob(std::move(ops), do_plan);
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
    auto job = std::make_shared<LoadJob>();
    worker_->run([job, load, cell, clearance] { job->load(load, cell, clearance); },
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
        emit mapLoaded();
        if (load.new_raster) {
            emit areasChanged();
            emit posesChanged();
        }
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
            if (job->do_plan) job->runPlan(*planner, cancel.get(), progress);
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
