#pragma once
// Planner: the route from a start to a goal pose on a built map — snapping to the trail network
// (Algorithm 1), trail routing (wavefront or graph), off-trail legs by JPS or A* (LegSearcher), or
// a purely off-road route, made drivable for the vehicle (the drivable stage) — returned as a
// route::Route with stage timings (stages.hpp names them; defaults.hpp gives the defaults).

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "offroad/common/stats.hpp"
#include "offroad/geo/frame.hpp"
#include "offroad/map/map_builder.hpp"
#include "offroad/planner/drivable.hpp"
#include "offroad/planner/prepared_map.hpp"
#include "offroad/route/metrics.hpp"
#include "offroad/route/route.hpp"
#include "offroad/search/grid_search.hpp"
#include "offroad/search/occupancy.hpp"
#include "offroad/terrain/profile.hpp"
#include "offroad/terrain/route_report.hpp"
#include "offroad/terrain/travel_cost.hpp"
#include "offroad/trails/network.hpp"
#include "offroad/trails/router.hpp"
#include "offroad/trails/snap.hpp"

namespace offroad::planner {

enum class SearchMethod { jps, astar };

/// Everything that shapes a plan. Defaults in brackets: these initialisers are the defaults of
/// the library, the CLI and the app (defaults.hpp; the app's one difference is said there).
struct PlannerParams {
    /// [1.2: the default vehicle's width/2 + margin] required distance from any blocked cell
    double clearance_m = kinematics::Vehicle{}.clearance_m();
    /// [2.0] preferred clearance, metres: every off-road search is repeated on a grid with this
    /// clearance (ends joined by the shortest escape from the obstacle's vicinity), and that path
    /// is taken when it is at most comfort_detour longer. Keeps routes off obstacles where there
    /// is room, so corners can be rounded and smoothing has space. <= clearance_m: off.
    double comfort_clearance_m = 2.0;
    /// [0.1] accepted relative extra length of the comfort path (0..0.5)
    double comfort_detour = 0.1;
    bool use_trails = true;  ///< [true] false: purely off-road (the paper's "without road network")
    SearchMethod search = SearchMethod::jps;                        ///< [jps] for the off-road legs
    trails::TrailMethod trail_method = trails::TrailMethod::graph;  ///< [graph]
    int wavefront_downsample = 8;  ///< [8] d_f of the wavefront method
    /// [1.5] cost of one metre off-road relative to one metre on the network (1..5): the route
    /// minimises trail metres + factor x off-road metres, so trails are followed where that
    /// helps. 1 = plain shortest length (the paper's choice of candidate pair).
    double offroad_cost_factor = 1.5;
    bool compare_direct = true;  ///< [true] also consider the purely off-road route by cost
    /// [time] what every stage minimises (terrain/travel_cost.hpp): travel time by `profile`, or
    /// length (trail metres + offroad_cost_factor x off-road metres, the old rule).
    terrain::Objective objective = terrain::Objective::time;
    /// [car4x4] speeds per ground class and trail kind, slope limit, grade function. The slope
    /// limit that blocks cells is the MapBuilder's (set_terrain); callers set it from
    /// profile.max_slope_deg.
    terrain::VehicleProfile profile = terrain::default_profile();
    /// [true] under the time objective with a DEM, whether the grade also steers the searches
    /// (grid legs by the guided cost search — its coarse steps priced by the grade between block
    /// centres too — and trail steps by direction; the drivable stage's Hybrid A* pieces stay by
    /// ground speed). false: the searches minimise time by ground speed only (so off-road legs on
    /// ground of one speed keep JPS) and the grade enters only the ETA and the report
    /// (offroad-plan --no-grade-in-search, for measuring). Measured (bench/results/extra/speed_28,
    /// 40 pairs): on the Andorra window at 30 deg the --global-only routes' ETA is 8 % lower in
    /// median per pair (up to 31 %) than by ground speed; on Swellendam with land cover the
    /// drivable routes' 0.3 % lower.
    bool grade_in_searches = true;
    /// [false] true: off-road legs under a non-uniform cost by the exact cost_search (optimal on
    /// the grid, admissible coarse bound; far slower) instead of guided_cost_search — the
    /// reference the guided search is measured against (offroad-plan --exact-legs).
    bool exact_legs = false;
    /// [10] seconds for the searches and the drivable stage of one query, shared as Planner::plan
    /// describes (the preparation of the grids and networks is not counted).
    double time_limit_s = 10.0;
    bool shortcut_legs = true;  ///< [true] string-pull off-road legs into any-angle polylines
    /// [4] passes of tighten_path after string pulling (towards the taut string; 0 = greedy
    /// string pulling only). 0..8: each pass costs about one more line-of-sight test per vertex.
    int tighten_passes = 4;
    trails::NetworkParams network;
    trails::SnapParams snap;
    /// [true] make the route kinematically feasible for drivable_params.vehicle (the drivable
    /// stage: corner detection, Hybrid A* on map slices, fillets, optional smoothing); false: the
    /// global route as it is (offroad-plan --global-only).
    bool drivable = true;
    /// vehicle, Hybrid A*, smoother. Planner::plan overrides its clearance_m (with clearance_m),
    /// time_limit_s (what is left of the query's), hybrid.cancel, comfort_grid and local_rule,
    /// and sets hybrid.proximity_m to comfort_clearance_m when it is <= 0 and comfort is on.
    DrivableParams drivable_params;
};

/// A pose in planning coordinates; the bearing is carried along for the export.
struct Pose {
    geo::XY position_m;
    std::optional<double> bearing_deg;  ///< compass bearing, degrees clockwise from north
};

enum class PlanStatus { ok, start_blocked, goal_blocked, unreachable, time_limit, cancelled };
std::string_view to_string(PlanStatus s);

/// A narrow passage (collision/passages.hpp) the vehicle does not fit through that would join
/// the start's and the goal's parts of the map: why a query is unreachable.
struct NarrowPassage {
    std::string kind;    ///< "bridge", "gap", "passable area"
    geo::XY position_m;  ///< its narrowest place, planning metres
    double width_m = 0;  ///< its free width there on the true geometry (2 x the clearance there)
    double need_m = 0;   ///< what the vehicle needs: 2 x the clearance
};

struct PlanResult {
    PlanStatus status = PlanStatus::unreachable;
    std::string error;  ///< one line, when not ok
    route::Route route;
    /// Seconds per TimeKey (stages.hpp lists the keys: the one-off builds of the derived
    /// structures when this query built them — there is no "prepare" key —, the try's stages,
    /// ground_check, first_try after a second try, and total).
    common::StageTimes times;
    std::size_t expanded = 0;  ///< search expansions, all searches together
    bool used_trails = false;
    double grid_length_m = 0.0;  ///< 8-connected optimum of the direct start-goal search (when run)
    std::vector<geo::XY> start_candidates;  ///< Algorithm 1 output, grid coordinates
    std::vector<geo::XY> goal_candidates;
    DrivableStats drivable;  ///< what the drivable stage did (when run)
    /// The first try (centre-to-centre grids) came closer than the clearance on the ground, so the
    /// query was planned again with the ground rule in every stage.
    bool ground_replanned = false;
    /// Unreachable because the only connections between the start's and the goal's parts of the
    /// map cross narrow passages the vehicle does not fit through: the widest of them (the error
    /// names it too).
    std::optional<NarrowPassage> narrowest_passage;
    route::RouteMetrics metrics;  ///< CSD, MOD, max |curvature| of the final route
    /// ETA, metres per ground class, climb/descent, grade and slope of the final route
    /// (terrain::report_route with the query's profile and the map's terrain).
    terrain::RouteReport report;

    bool ok() const { return status == PlanStatus::ok; }
};

/// What an exported route says of how it was planned (route::RouteInfo parameters, as text, and
/// metrics), the same from the CLI and the desktop app.
std::vector<std::pair<std::string, std::string>> export_parameters(const PlannerParams& params,
                                                                   double cell_size_m);
std::vector<std::pair<std::string, double>> export_metrics(const PlanResult& result);

/// Plans on one MapBuilder's map. Caches the clearance grids, cost fields and trail networks, and
/// rebuilds them when the map's revision or the parameters that shape them change (after an area
/// edit, updates them for the edited window: PreparedMap). Every query is first
/// planned on grids that measure clearance between cell centres (the fast, roomy first try);
/// its route is kept only when collision::check_path finds every point more than the clearance
/// from every blocked cell's square on the ground; else the query is planned again on grids of
/// the ground rule (collision/ground_rule.hpp) in every stage, whose routes keep it by
/// construction. Either way the route keeps the clearance within collision::kSampleTolerance_m
/// of the true obstacle geometry.
///
/// Threads: plan, prepare and memory_bytes may be called from several threads at once on one
/// Planner (and several Planners may share one MapBuilder). Shared read-only by all calls: the
/// MapBuilder (its IntermediateMap, frame, Terrain and LandCover) and the prepared structures —
/// clearance and comfort grids (search::OccupancyGrid), their cost_search block fields
/// (search::CostField), trail networks (trails::TrailNetwork) and wavefront rasters — kept by
/// two PreparedMaps (prepared_map.hpp: one per clearance rule, keyed by the map's generation and
/// the inputs each structure depends on), each built once, outside the look-up lock (a call
/// waits only for a build of what it needs itself), and never changed after, held by shared_ptr
/// so a query keeps its own alive while another evicts them. Per call: the result, the query's
/// travel cost, the searches' state, the drivable stage's local grids, and a search workspace
/// leased from the PreparedMap's pool of the generation (never used by two calls at once). The
/// caches keep the structures of the last few parameter sets (kCachedGrids grids and
/// kCachedNetworks networks per rule, least recently used evicted), so queries that alternate
/// between a few clearances do not rebuild and do not grow the cache. The MapBuilder must not be
/// changed while any call runs; after a change (a new revision: generation) the next call drops
/// every cached structure and idle workspace of the old generation.
///
/// One try is its list of stages: the ends (a blocked start or goal ends it), the route via
/// trails (snap, legs, trail_routing; with use_trails and a usable network), the direct route
/// (purely off-road; when there is no trail route, without trails, or when compare_direct and it
/// may be cheaper), then the drivable stage on the cheaper of the two.
///
/// How params.time_limit_s is shared (wall-clock seconds):
/// - prepare (clearance grids, networks, wavefront raster) is not limited: only cancel stops it;
/// - the first try's clock starts after prepare, with the whole time_limit_s: every off-road
///   search (JPS/A*, the comfort search too) gets what is left of it when it starts; snapping,
///   trail routing and string pulling are not limited;
/// - the drivable stage gets what is left when it starts (DrivableParams::time_limit_s, whose own
///   default is replaced): a trail route half of it (the rest is for its fallback, the direct
///   route), the direct route all of it; the fallback gets all that is then left; each at least
///   DrivableParams::min_time_limit_s (so a route found late is still made drivable). Within it,
///   every Hybrid A* search is also capped by the drivable stage's per-search cap, and the
///   smoothing and assembly are not limited;
/// - the ground check is not limited; a second try gets time_limit_s less everything since plan
///   began (prepare, the first try and its check), on a clock started after its own preparation
///   (the ground rule's comfort grid and networks, not limited), shared as in the first try.
/// So a query's wall time can exceed time_limit_s by the unlimited parts. When searches ran out of
/// time and no candidate route was found, the plan fails with PlanStatus::time_limit; when the
/// drivable stage runs out, with PlanStatus::unreachable ("no drivable route: ..." says why).
class Planner {
  public:
    explicit Planner(const map::MapBuilder& builder);
    ~Planner();
    Planner(const Planner&) = delete;
    Planner& operator=(const Planner&) = delete;

    /// Called from the planning thread as each stage begins, with to_string(PlanStage): prepare,
    /// the try's stages, and ground_replan before the second try (stages.hpp).
    using ProgressFn = std::function<void(std::string_view stage)>;

    /// Plans one route. cancel: polled by every search (a set flag ends the plan with
    /// PlanStatus::cancelled within milliseconds); progress: optional stage callback.
    PlanResult plan(const Pose& start, const Pose& goal, const PlannerParams& params,
                    const std::atomic<bool>* cancel = nullptr, const ProgressFn& progress = {});

    /// Builds the derived structures for these parameters now (also done lazily by plan),
    /// the steep-free parts too on a map with steep cells (PreparedTry::steep_free_parts).
    /// cancel: polled while the clearance grids are built; when set, throws common::Cancelled
    /// (the cache stays consistent: a later call builds what is missing).
    void prepare(const PlannerParams& params, common::StageTimes* times = nullptr,
                 const std::atomic<bool>* cancel = nullptr);
    /// Bytes of the cached structures of both tries (clearance and comfort grids, trail networks,
    /// wavefront rasters, block fields, idle search workspaces).
    std::size_t memory_bytes() const;

    /// How many grids (clearance and comfort, per rule) and trail networks (per rule) the caches
    /// keep; beyond that the least recently used is dropped.
    static constexpr std::size_t kCachedGrids = PreparedMap::kCachedGrids;
    static constexpr std::size_t kCachedNetworks = PreparedMap::kCachedNetworks;

  private:
    /// The structures one try with these params plans on (grid_only: the clearance grid alone),
    /// from m's cache or built now.
    PreparedTry acquire(PreparedMap& m, const PlannerParams& params, common::StageTimes* times,
                        const std::atomic<bool>* cancel, bool grid_only);
    /// Cells per class of the builder's map at its current generation (counted once per
    /// generation; takes mutex_): which ground the map has (is off-road cost uniform?) and
    /// whether it has steep cells.
    map::ClassCounts classes() const;
    /// One try on prep's structures (of m's rule; its workspace is leased from m), time_limit_s
    /// from its start; retry: the ground rule's second try (its failures say that the grid
    /// cannot prove what the first try found).
    PlanResult plan_with(PreparedMap& m, const PreparedTry& prep, const Pose& start,
                         const Pose& goal, const PlannerParams& params, double time_limit_s,
                         const std::atomic<bool>* cancel, const ProgressFn& progress, bool retry);
    const map::MapBuilder& builder_;
    /// Guards classes_ and classes_revision_.
    mutable std::mutex mutex_;
    mutable map::ClassCounts classes_{};
    mutable std::uint64_t classes_revision_ = UINT64_MAX;
    std::unique_ptr<PreparedMap> first_;  ///< centre-to-centre grids: the first try
    std::unique_ptr<PreparedMap>
        ground_;  ///< the ground rule's grids: every route's check, the retry
};

}  // namespace offroad::planner
