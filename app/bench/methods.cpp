#include "methods.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>

#include <nlohmann/json.hpp>

#include "offroad/collision/checker.hpp"
#include "offroad/common/error.hpp"
#include "offroad/common/stats.hpp"
#include "offroad/hybrid/hybrid_astar.hpp"
#include "offroad/local/local_grid.hpp"
#include "offroad/planner/defaults.hpp"
#include "offroad/planner/planner.hpp"
#include "offroad/route/export.hpp"
#include "offroad/route/metrics.hpp"
#include "offroad/search/grid_search.hpp"
#include "ompl_peers.hpp"

namespace offroad::bench {

namespace {

using common::InputError;

/// One query's result, before the metrics.
struct Outcome {
    bool found = false;
    double time_s = 0.0;
    double first_solution_s = -1.0;  ///< OMPL: first exact solution; -1 otherwise
    std::string status;
    route::Route route;
};

/// What a method needs: the loaded map, the options, the default vehicle.
struct Context {
    const cli::LoadedMap& m;
    const TableOptions& o;
    kinematics::Vehicle vehicle = planner::default_params().drivable_params.vehicle;
    const geo::GridSpec& spec() const { return m.builder->frame().grid(); }
    const map::IntermediateMap& map() const { return m.builder->map(); }
};

route::Route single_segment(std::vector<geo::XY> points, route::SegmentKind kind) {
    route::Route r;
    r.segments.push_back({kind, std::move(points), false});
    return r;
}

class Method {
  public:
    explicit Method(const Context& c) : c_(c) {}
    virtual ~Method() = default;
    Method(const Method&) = delete;
    Method& operator=(const Method&) = delete;
    /// The one-off preparation (grids, caches), timed by the caller.
    virtual void prepare() = 0;
    virtual Outcome query(const BenchPair& p) = 0;

  protected:
    const Context& c_;
};

/// The project's planner (proposed, proposed-no-trails, proposed+smooth).
class Proposed final : public Method {
  public:
    Proposed(const Context& c, bool trails, bool smooth) : Method(c), planner_(*c.m.builder) {
        params_ = planner::default_params();
        params_.clearance_m = c.o.clearance_m;
        params_.time_limit_s = c.o.time_limit_s;
        params_.use_trails = trails;
        params_.profile = c.m.profile;
        params_.drivable_params.smooth = smooth;
        params_.drivable_params.presmooth = smooth;
    }
    void prepare() override { planner_.prepare(params_); }
    Outcome query(const BenchPair& p) override {
        common::Stopwatch sw;
        auto r = planner_.plan({p.start_m, p.start.bearing_deg}, {p.goal_m, p.goal.bearing_deg},
                               params_);
        return {
            r.ok(), sw.elapsed_s(), -1.0,
            r.ok() ? std::string("ok") : std::string(planner::to_string(r.status)) + ": " + r.error,
            std::move(r.route)};
    }

  private:
    planner::Planner planner_;
    planner::PlannerParams params_;
};

/// Shared by the methods on the clearance grid (measured by --peer-grid).
class OnGrid : public Method {
  public:
    using Method::Method;
    void prepare() override {
        grid_ =
            search::OccupancyGrid::from_map(c_.map(), c_.o.clearance_m, nullptr, c_.o.peer_rule());
    }

  protected:
    search::Cell cell_of(const geo::XY& p) const {
        const auto g = c_.spec().planning_to_grid(p.x, p.y);
        return {static_cast<int>(std::floor(g.x)), static_cast<int>(std::floor(g.y))};
    }
    search::OccupancyGrid grid_;
};

/// 8-connected optimal grid search (the paper's A* and JPS baselines), the raw cell path.
class GridSearch final : public OnGrid {
  public:
    GridSearch(const Context& c, bool jps) : OnGrid(c), jps_(jps) {}
    Outcome query(const BenchPair& p) override {
        search::SearchLimits limits;
        limits.time_limit_s = c_.o.time_limit_s;
        common::Stopwatch sw;
        const auto r =
            jps_ ? search::jps(grid_, cell_of(p.start_m), cell_of(p.goal_m), ws_, limits)
                 : search::astar(grid_, cell_of(p.start_m), cell_of(p.goal_m), ws_, limits);
        Outcome out{r.status == search::SearchStatus::found,
                    sw.elapsed_s(),
                    -1.0,
                    std::string(search::to_string(r.status)),
                    {}};
        if (!out.found) return out;
        std::vector<geo::XY> pts;
        pts.reserve(r.path.size());
        for (const auto& cell : r.path)
            pts.push_back(c_.spec().grid_to_planning(cell.x + 0.5, cell.y + 0.5));
        if (pts.size() == 1) pts.push_back(pts.front());
        out.route = single_segment(std::move(pts), route::SegmentKind::offroad);
        return out;
    }

  private:
    bool jps_;
    search::SearchWorkspace ws_;
};

/// OMPL RRT* / Informed RRT* (2-D) and RRT* in a Dubins space (each query in a child process).
class Ompl final : public OnGrid {
  public:
    Ompl(const Context& c, OmplPlanner planner, bool dubins)
        : OnGrid(c), planner_(planner), dubins_(dubins) {}
    Outcome query(const BenchPair& p) override {
        OmplQuery q{&grid_,
                    &c_.spec(),
                    p.start_m,
                    p.goal_m,
                    p.start_heading_rad,
                    p.goal_heading_rad,
                    c_.o.time_limit_s,
                    dubins_ ? c_.vehicle.min_turning_radius_m() : 0.0,
                    planner_};
        const OmplOutcome r = dubins_ ? ompl_plan_guarded(q) : ompl_plan(q);
        Outcome out{r.found, r.time_s, r.first_solution_s, r.status, {}};
        if (r.found && r.points_m.size() >= 2)
            out.route = single_segment(r.points_m, dubins_ ? route::SegmentKind::hybrid_astar
                                                           : route::SegmentKind::offroad);
        out.found = out.found && !out.route.empty();
        return out;
    }

  private:
    OmplPlanner planner_;
    bool dubins_;
};

/// Our Hybrid A* over the whole map at once (no corridor, no slices), the time limit per query.
/// A map over the LocalGrid cap (2896 x 2896 cells) gets, per query, the pair's bounding box
/// grown by 150 m (else 20 m) instead, cut inside the query's time; a pair whose box is still
/// over the cap fails. Its grid measures clearance by --peer-grid.
class HybridWhole final : public Method {
  public:
    using Method::Method;
    void prepare() override {
        const auto& s = c_.spec();
        try {
            whole_ = local::cut_local_box(
                c_.map(), s.origin_x, s.origin_y - s.height * s.cell_size_m,
                s.origin_x + s.width * s.cell_size_m, s.origin_y, 0.0, true, c_.o.peer_rule());
            has_whole_ = true;
        } catch (const InputError&) {
            has_whole_ = false;  // over the cap: per-query boxes
        }
    }
    Outcome query(const BenchPair& p) override {
        common::Stopwatch sw;
        local::LocalGrid box;
        if (!has_whole_ && !cut_box(p, box))
            return {false, sw.elapsed_s(), -1.0, "pair box over the LocalGrid cap", {}};
        const local::LocalGrid& grid = has_whole_ ? whole_ : box;
        hybrid::HybridRequest req;
        req.grid = &grid;
        const auto a = grid.to_local(p.start_m);
        const auto b = grid.to_local(p.goal_m);
        req.start = {a.x, a.y, grid.to_local_heading(p.start_heading_rad)};
        req.goal = {b.x, b.y, grid.to_local_heading(p.goal_heading_rad)};
        req.vehicle = c_.vehicle;
        req.clearance_m = c_.o.clearance_m;
        hybrid::HybridParams hp;
        hp.time_limit_s = std::max(0.01, c_.o.time_limit_s - sw.elapsed_s());
        hp.max_expansions = 100'000'000;  // the time limit decides
        const auto r = hybrid::hybrid_astar(req, hp);
        Outcome out{r.status == hybrid::HybridStatus::found,
                    sw.elapsed_s(),
                    -1.0,
                    std::string(hybrid::to_string(r.status)) +
                        (r.message.empty() ? "" : ": " + r.message) +
                        (has_whole_ ? "" : " (pair box)"),
                    {}};
        if (!out.found) return out;
        std::vector<geo::XY> pts;
        for (const auto& q : r.path) pts.push_back(grid.to_planning({q.x_m, q.y_m}));
        out.route = single_segment(std::move(pts), route::SegmentKind::hybrid_astar);
        return out;
    }

  private:
    bool cut_box(const BenchPair& p, local::LocalGrid& box) const {
        for (const double pad_m : {150.0, 20.0}) {
            try {
                box = local::cut_local_box(
                    c_.map(), std::min(p.start_m.x, p.goal_m.x), std::min(p.start_m.y, p.goal_m.y),
                    std::max(p.start_m.x, p.goal_m.x), std::max(p.start_m.y, p.goal_m.y), pad_m,
                    true, c_.o.peer_rule());
                return true;
            } catch (const InputError&) {
            }
        }
        return false;
    }
    local::LocalGrid whole_;
    bool has_whole_ = false;
};

/// The straight segment: found when it keeps the clearance on the grid.
class Straight final : public OnGrid {
  public:
    using OnGrid::OnGrid;
    Outcome query(const BenchPair& p) override {
        common::Stopwatch sw;
        const std::vector<geo::XY> seg{p.start_m, p.goal_m};
        const bool free = collision::GridChecker(grid_, c_.spec()).polyline_free(seg);
        Outcome out{free, sw.elapsed_s(), -1.0, free ? "collision-free" : "blocked", {}};
        if (free) out.route = single_segment(seg, route::SegmentKind::offroad);
        return out;
    }
};

std::unique_ptr<Method> make_method(const std::string& name, const Context& c) {
    if (name == "proposed") return std::make_unique<Proposed>(c, true, false);
    if (name == "proposed-no-trails") return std::make_unique<Proposed>(c, false, false);
    if (name == "proposed+smooth") return std::make_unique<Proposed>(c, true, true);
    if (name == "jps") return std::make_unique<GridSearch>(c, true);
    if (name == "astar") return std::make_unique<GridSearch>(c, false);
    if (name == "rrtstar") return std::make_unique<Ompl>(c, OmplPlanner::rrtstar, false);
    if (name == "informed_rrtstar")
        return std::make_unique<Ompl>(c, OmplPlanner::informed_rrtstar, false);
    if (name == "dubins_rrtstar") return std::make_unique<Ompl>(c, OmplPlanner::rrtstar, true);
    if (name == "hybrid_astar_whole") return std::make_unique<HybridWhole>(c);
    if (name == "straight") return std::make_unique<Straight>(c);
    throw InputError("--method " + name + ": unknown method");
}

/// This process's peak resident set since its exec (VmHWM of /proc/self/status; getrusage's
/// ru_maxrss would include the parent's RSS at the fork), MB.
double vm_hwm_mb() {
    std::ifstream status("/proc/self/status");
    std::string line;
    while (std::getline(status, line))
        if (line.starts_with("VmHWM:")) return std::stod(line.substr(6)) / 1024.0;
    return std::nan("");
}

double max_rss_mb(int who) {
    rusage u{};
    getrusage(who, &u);
    return static_cast<double>(u.ru_maxrss) / 1024.0;  // kB on Linux
}

/// The JSON line of one query (metrics measured on the map) and its GeoJSON when found.
nlohmann::ordered_json record(const Context& c, std::size_t i, const BenchPair& p, const Outcome& r,
                              const std::filesystem::path& dir) {
    nlohmann::ordered_json j;
    j["index"] = i;
    j["found"] = r.found;
    j["time_s"] = r.time_s;
    j["first_solution_s"] = r.first_solution_s;
    j["status"] = r.status;
    j["straight_m"] = std::hypot(p.goal_m.x - p.start_m.x, p.goal_m.y - p.start_m.y);
    if (!r.found) return j;
    const auto metrics = route::measure(r.route, c.map());
    j["length_m"] = r.route.length_m();
    j["csd"] = metrics.csd;
    j["mod_m"] = metrics.mod_m;
    j["max_abs_curvature"] = metrics.max_abs_curvature;
    j["cusps"] = metrics.cusps;
    route::RouteInfo info;
    info.start = p.start;
    info.goal = p.goal;
    info.parameters = {{"method", c.o.method},
                       {"clearance_m", planner::format_default(c.o.clearance_m)},
                       {"time_limit_s", planner::format_default(c.o.time_limit_s)}};
    info.metrics = {{"plan_time_s", r.time_s},
                    {"csd", metrics.csd},
                    {"mod_m", metrics.mod_m},
                    {"max_abs_curvature", metrics.max_abs_curvature}};
    info.generator = "offroad-bench table";
    char name[48];
    std::snprintf(name, sizeof name, "route_%03zu.geojson", i);
    route::write_geojson(r.route, c.m.builder->frame(), info, (dir / name).string());
    return j;
}

}  // namespace

int run_method(const TableOptions& opts) {
    TableOptions o = opts;
    cli::MapOptions map_options = o.map;
    map_options.clearance_m = o.clearance_m;
    const cli::LoadedMap m = cli::load_map(map_options);
    const auto root = std::filesystem::path(o.out);
    const auto pairs = read_bench_pairs((root / "pairs.csv").string(), m.builder->frame(),
                                        static_cast<std::size_t>(-1));
    const auto dir = root / o.method;
    std::filesystem::create_directories(dir);
    ompl_init(static_cast<unsigned long>(o.seed));
    const Context c{m, o};
    const auto method = make_method(o.method, c);
    common::Stopwatch prep;
    method->prepare();
    const double prep_s = prep.elapsed_s();
    std::ofstream lines(dir / "queries.jsonl");
    if (!lines) throw InputError((dir / "queries.jsonl").string() + ": cannot be written");
    for (std::size_t i = 0; i < pairs.size(); ++i)
        lines << record(c, i, pairs[i], method->query(pairs[i]), dir).dump() << std::endl;
    nlohmann::ordered_json s;
    s["method"] = o.method;
    s["pairs"] = pairs.size();
    s["map_build_s"] = m.times.total_s();
    s["prep_s"] = prep_s;
    s["peak_rss_mb"] = vm_hwm_mb();
    s["children_peak_rss_mb"] = max_rss_mb(RUSAGE_CHILDREN);
    s["cells"] = c.spec().cell_count();
    s["cell_size_m"] = c.spec().cell_size_m;
    std::ofstream(dir / "summary.json") << s.dump(2) << "\n";
    return 0;
}

}  // namespace offroad::bench
