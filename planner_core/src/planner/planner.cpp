#include "offroad/planner/planner.hpp"

#include "offroad/collision/ground_check.hpp"
#include "offroad/common/error.hpp"
#include "offroad/planner/shortcut.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <numbers>
#include <queue>

namespace offroad::planner {

using geo::XY;
using search::Cell;
using search::SearchStatus;

std::string_view to_string(PlanStatus s) {
    switch (s) {
        case PlanStatus::ok: return "ok";
        case PlanStatus::start_blocked: return "start_blocked";
        case PlanStatus::goal_blocked: return "goal_blocked";
        case PlanStatus::unreachable: return "unreachable";
        case PlanStatus::time_limit: return "time_limit";
        case PlanStatus::cancelled: return "cancelled";
    }
    return "?";
}

struct Planner::Cache {
    /// How the grids of this cache measure clearance: centres (the first try) or cell squares
    /// (the ground rule, the retry).
    search::CellDistance rule = search::CellDistance::cell_squares;
    const char* prefix = "";  ///< stage-name prefix of its one-off timings ("" or "ground_")
    std::uint64_t grid_revision = UINT64_MAX;
    double clearance_m = -1.0;
    std::unique_ptr<search::OccupancyGrid> grid;
    double comfort_m = -1.0;
    std::unique_ptr<search::OccupancyGrid> comfort;  ///< at comfort_clearance_m, when enabled
    bool network_fresh = false;
    trails::NetworkParams network_params;
    std::unique_ptr<trails::TrailNetwork> network;
    int downsample = 0;
    std::unique_ptr<trails::WavefrontRouter> wavefront;
    search::SearchWorkspace workspace;
};

Planner::Planner(const map::MapBuilder& builder)
    : builder_(builder), first_(std::make_unique<Cache>()), ground_(std::make_unique<Cache>()) {
    first_->rule = search::CellDistance::centres;
    ground_->prefix = "ground_";
}
Planner::~Planner() = default;

void Planner::prepare(const PlannerParams& p, common::StageTimes* times, const std::atomic<bool>* cancel) {
    prepare_cache(*first_, p, times, cancel, false);
    prepare_cache(*ground_, p, times, cancel, true);  // its clearance grid checks every route
}

void Planner::prepare_cache(Cache& c, const PlannerParams& p, common::StageTimes* times,
                            const std::atomic<bool>* cancel, bool grid_only) {
    common::Stopwatch sw;
    const auto took = [&](const char* what) {
        if (times != nullptr) times->add(std::string(c.prefix) + what, sw.elapsed_s());
        sw.restart();
    };
    if (!c.grid || c.grid_revision != builder_.revision() || c.clearance_m != p.clearance_m) {
        c.grid = std::make_unique<search::OccupancyGrid>(
            search::OccupancyGrid::from_map(builder_.map(), p.clearance_m, cancel, c.rule));
        c.grid_revision = builder_.revision();
        c.clearance_m = p.clearance_m;
        c.network.reset();
        c.wavefront.reset();
        took("clearance_grid");
        c.comfort.reset();
    }
    if (grid_only) return;
    if (p.comfort_clearance_m > p.clearance_m) {
        if (!c.comfort || c.comfort_m != p.comfort_clearance_m) {
            c.comfort = std::make_unique<search::OccupancyGrid>(
                search::OccupancyGrid::from_map(builder_.map(), p.comfort_clearance_m, cancel, c.rule));
            c.comfort_m = p.comfort_clearance_m;
            took("comfort_grid");
        }
    } else {
        c.comfort.reset();
    }
    if (!p.use_trails) return;
    const bool same_net = c.network && c.network_params.include_roads == p.network.include_roads &&
                          c.network_params.point_spacing_m == p.network.point_spacing_m &&
                          c.network_params.junction_snap_m == p.network.junction_snap_m;
    if (!same_net) {
        c.network = std::make_unique<trails::TrailNetwork>(builder_, *c.grid, p.network);
        c.network_params = p.network;
        c.wavefront.reset();
        took("trail_network");
    }
    if (p.trail_method == trails::TrailMethod::wavefront &&
        (!c.wavefront || c.downsample != p.wavefront_downsample)) {
        c.wavefront = std::make_unique<trails::WavefrontRouter>(*c.network, *c.grid, p.wavefront_downsample);
        c.downsample = p.wavefront_downsample;
        took("wavefront_raster");
    }
}

std::size_t Planner::memory_bytes() const {
    std::size_t b = 0;
    for (const Cache* c : {first_.get(), ground_.get()}) {
        b += c->workspace.memory_bytes();
        if (c->grid) b += c->grid->memory_bytes();
        if (c->comfort) b += c->comfort->memory_bytes();
        if (c->network) b += c->network->memory_bytes();
        if (c->wavefront) b += c->wavefront->memory_bytes();
    }
    return b;
}

namespace {

std::string where(const geo::PlanningFrame& frame, const XY& p_m) {
    char buf[64];
    if (const auto ll = frame.planning_to_wgs84(p_m.x, p_m.y))
        std::snprintf(buf, sizeof buf, "(%.6f, %.6f)", ll->x, ll->y);
    else
        std::snprintf(buf, sizeof buf, "(x %.1f m, y %.1f m)", p_m.x, p_m.y);
    return buf;
}

std::string what_blocks(map::CellClass c) {
    switch (c) {
        case map::CellClass::obstacle: return "a building or other obstacle";
        case map::CellClass::water: return "water";
        case map::CellClass::tree: return "a tree";
        case map::CellClass::restricted: return "a restricted (keep-out) area";
        case map::CellClass::outside: return "no map data (outside the raster)";
        default: return "free ground";
    }
}

/// Why a pose's cell is not usable, or "" if it is. pose: the pose in grid coordinates.
std::string diagnose(const map::IntermediateMap& m, const search::OccupancyGrid& grid, const XY& pose,
                     double clearance_m) {
    const Cell cell{static_cast<int>(std::floor(pose.x)), static_cast<int>(std::floor(pose.y))};
    if (!m.contains(cell.x, cell.y)) return "is outside the map";
    const map::CellClass cls = m.at(cell.x, cell.y);
    if (!map::is_traversable(cls)) return "is inside " + what_blocks(cls);
    if (grid.free(cell.x, cell.y)) return "";
    // Traversable but too close to something: the nearest blocked cell, measured from the pose to
    // the nearest point of that cell (what the map knows of the obstacle's edge).
    map::CellClass best_cls = map::CellClass::outside;
    const double best = collision::distance_to_blocked_m(m, pose, clearance_m + 2.0 * m.cell_size_m(),
                                                         false, &best_cls);
    char buf[200];
    if (best > clearance_m)
        std::snprintf(buf, sizeof buf,
                      "is %.1f m from %s, but its %.3g m cell is not: at this cell size the clearance of "
                      "%.1f m cannot be proven there (a finer --cell-size may)",
                      best, what_blocks(best_cls).c_str(), m.cell_size_m(), clearance_m);
    else
        std::snprintf(buf, sizeof buf, "is %.1f m from %s, closer than the %.1f m clearance", best,
                      what_blocks(best_cls).c_str(), clearance_m);
    return buf;
}

double octile_step(const Cell& a, const Cell& b) {
    return (a.x != b.x && a.y != b.y) ? std::numbers::sqrt2 : 1.0;
}

double path_cells(const std::vector<Cell>& path) {
    double len = 0.0;
    for (std::size_t i = 1; i < path.size(); ++i) len += octile_step(path[i - 1], path[i]);
    return len;
}

/// Shortest 8-connected path (no corner cutting) in `grid` from `from` to the nearest cell that
/// is free in `target`, within `radius` cells of it; {from} when it is free there already, empty
/// when there is none in reach.
std::vector<Cell> escape_path(const search::OccupancyGrid& grid, const search::OccupancyGrid& target,
                              const Cell& from, int radius) {
    if (target.free(from.x, from.y)) return {from};
    if (grid.blocked(from.x, from.y)) return {};
    const int side = 2 * radius + 1;
    const auto idx = [&](int x, int y) {
        return static_cast<std::size_t>(y - from.y + radius) * side + static_cast<std::size_t>(x - from.x + radius);
    };
    std::vector<double> dist(static_cast<std::size_t>(side) * side, std::numeric_limits<double>::infinity());
    std::vector<int> parent(dist.size(), -1);
    using Item = std::pair<double, std::size_t>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
    dist[idx(from.x, from.y)] = 0.0;
    open.push({0.0, idx(from.x, from.y)});
    while (!open.empty()) {
        const auto [d, k] = open.top();
        open.pop();
        if (d > dist[k]) continue;
        const int x = from.x - radius + static_cast<int>(k % side);
        const int y = from.y - radius + static_cast<int>(k / side);
        if (target.free(x, y)) {
            std::vector<Cell> out;
            for (int q = static_cast<int>(k); q >= 0; q = parent[static_cast<std::size_t>(q)])
                out.push_back({from.x - radius + q % side, from.y - radius + q / side});
            std::reverse(out.begin(), out.end());
            return out;
        }
        for (int dy = -1; dy <= 1; ++dy) {
            for (int dx = -1; dx <= 1; ++dx) {
                if (dx == 0 && dy == 0) continue;
                const int nx = x + dx;
                const int ny = y + dy;
                if (std::abs(nx - from.x) > radius || std::abs(ny - from.y) > radius) continue;
                if (grid.blocked(nx, ny)) continue;
                if (dx != 0 && dy != 0 && (grid.blocked(x + dx, y) || grid.blocked(x, y + dy))) continue;
                const double nd = d + ((dx != 0 && dy != 0) ? std::numbers::sqrt2 : 1.0);
                const std::size_t nk = idx(nx, ny);
                if (nd < dist[nk]) {
                    dist[nk] = nd;
                    parent[nk] = static_cast<int>(k);
                    open.push({nd, nk});
                }
            }
        }
    }
    return {};
}

/// Cell path -> polyline of its turning points (cell centres), grid coordinates.
std::vector<XY> corners(const std::vector<Cell>& path) {
    std::vector<XY> out;
    for (std::size_t i = 0; i < path.size(); ++i) {
        if (i > 0 && i + 1 < path.size()) {
            const int dx0 = path[i].x - path[i - 1].x;
            const int dy0 = path[i].y - path[i - 1].y;
            const int dx1 = path[i + 1].x - path[i].x;
            const int dy1 = path[i + 1].y - path[i].y;
            if (dx0 == dx1 && dy0 == dy1) continue;
        }
        out.push_back({path[i].x + 0.5, path[i].y + 0.5});
    }
    return out;
}

/// A leg as a polyline from exactly `from` (inside the path's first cell) to exactly `to`
/// (inside its last cell) through the path's turning points.
std::vector<XY> leg_polyline(const std::vector<Cell>& path, const XY& from, const XY& to) {
    std::vector<XY> c = corners(path);
    std::vector<XY> out{from};
    for (std::size_t i = 1; i + 1 < c.size(); ++i) out.push_back(c[i]);
    out.push_back(to);
    return out;
}

/// An off-road search result and whether its path keeps the comfort clearance.
struct Leg {
    search::SearchResult r;
    bool comfort = false;
    double optimum_cells = 0.0;  ///< length of the shortest path at the required clearance
    std::vector<Cell> plain_path;  ///< when comfort: the shortest path at the required clearance
};

Cell cell_of(const XY& g) {
    return {static_cast<int>(std::floor(g.x)), static_cast<int>(std::floor(g.y))};
}

}  // namespace

std::vector<std::pair<std::string, std::string>> export_parameters(const PlannerParams& p, double cell_size_m) {
    const auto& v = p.drivable_params.vehicle;
    const char* method = !p.use_trails ? "none" : p.trail_method == trails::TrailMethod::graph ? "graph" : "wavefront";
    return {{"search", p.search == SearchMethod::jps ? "jps" : "astar"},
            {"trail_method", method},
            {"use_trails", p.use_trails ? "true" : "false"},
            {"clearance_m", std::to_string(p.clearance_m)},
            {"vehicle", std::string(kinematics::to_string(v.model))},
            {"min_turning_radius_m", std::to_string(v.min_turning_radius_m())},
            {"reverse", v.reverse ? "true" : "false"},
            {"drivable", p.drivable ? "true" : "false"},
            {"comfort_clearance_m", std::to_string(p.comfort_clearance_m)},
            {"comfort_detour", std::to_string(p.comfort_detour)},
            {"offroad_cost_factor", std::to_string(p.offroad_cost_factor)},
            {"cell_size_m", std::to_string(cell_size_m)},
            {"time_limit_s", std::to_string(p.time_limit_s)}};
}

std::vector<std::pair<std::string, double>> export_metrics(const PlanResult& r) {
    return {{"plan_time_s", r.times.get("total")},
            {"csd", r.metrics.csd},
            {"mod_m", r.metrics.mod_m},
            {"max_abs_curvature", r.metrics.max_abs_curvature},
            {"cusps", static_cast<double>(r.metrics.cusps)},
            {"hybrid_astar_pieces", static_cast<double>(r.drivable.hybrid_pieces)},
            {"hybrid_astar_length_m", r.drivable.hybrid_length_m}};
}

PlanResult Planner::plan(const Pose& start, const Pose& goal, const PlannerParams& p,
                         const std::atomic<bool>* cancel, const ProgressFn& progress) {
    common::Stopwatch total;
    PlanResult res;
    if (progress) progress("prepare");
    try {
        prepare(p, &res.times, cancel);
    } catch (const common::Cancelled&) {
        res.status = PlanStatus::cancelled;
        res.error = "planning was cancelled";
        return res;
    }
    // First try on the centre-to-centre grids; the route is kept when it keeps the clearance on
    // the ground (collision::check_path: exact distances to the features' true geometry), else
    // the query is planned again with the ground rule in every stage.
    const common::StageTimes& one_off = res.times;  // the grids and networks built just now
    PlanResult first = plan_with(*first_, start, goal, p, p.time_limit_s, cancel, progress, false);
    for (const auto& [stage, sec] : one_off.stages()) first.times.add(stage, sec);
    if (!first.ok()) return first;
    common::Stopwatch sw;
    const auto check = collision::check_path(first.route.polyline_m(), builder_, *ground_->grid, p.clearance_m);
    first.times.add("ground_check", sw.elapsed_s());
    if (check.ok) {
        first.times.add("total", sw.elapsed_s());
        return first;
    }
    if (progress) progress("ground_replan");
    PlanResult again = plan_with(*ground_, start, goal, p, std::max(0.0, p.time_limit_s - total.elapsed_s()), cancel,
                                 progress, true);
    again.times.add("first_try", first.times.get("total") + sw.elapsed_s());
    again.times.add("total", first.times.get("total") + sw.elapsed_s());
    for (const auto& [stage, sec] : one_off.stages()) again.times.add(stage, sec);
    again.times.add("ground_check", first.times.get("ground_check"));
    again.ground_replanned = true;
    return again;
}

PlanResult Planner::plan_with(Cache& c, const Pose& start, const Pose& goal, const PlannerParams& p,
                              double time_limit_s, const std::atomic<bool>* cancel, const ProgressFn& progress,
                              bool retry) {
    PlanResult res;
    const auto stage = [&](std::string_view name) {
        if (progress) progress(name);
    };
    if (retry) {
        try {
            prepare_cache(c, p, &res.times, cancel, false);
        } catch (const common::Cancelled&) {
            res.status = PlanStatus::cancelled;
            res.error = "planning was cancelled";
            return res;
        }
    }
    const auto& frame = builder_.frame();
    const auto& grid_spec = frame.grid();
    const auto& m = builder_.map();
    const double factor = std::max(1.0, p.offroad_cost_factor);
    common::Stopwatch total;
    const double deadline = time_limit_s;
    auto limits = [&]() {
        search::SearchLimits l;
        l.time_limit_s = std::max(0.0, deadline - total.elapsed_s());
        l.cancel = cancel;
        return l;
    };
    auto run = [&](const search::OccupancyGrid& g, Cell a, Cell b, const search::SearchLimits& l) {
        auto r = p.search == SearchMethod::jps ? search::jps(g, a, b, c.workspace, l)
                                               : search::astar(g, a, b, c.workspace, l);
        res.expanded += r.expanded;
        return r;
    };
    // The shortest path at the required clearance; then, when enabled, a path at the comfort
    // clearance (escaping from the start's and goal's obstacle vicinity on the required grid),
    // taken when it is at most comfort_detour longer.
    const int escape_radius = c.comfort ? static_cast<int>(std::ceil(2.0 * (p.comfort_clearance_m - p.clearance_m) /
                                                                     grid_spec.cell_size_m)) + 4
                                        : 0;
    auto search = [&](Cell a, Cell b) {
        Leg out{run(*c.grid, a, b, limits()), false, 0.0, {}};
        out.optimum_cells = out.r.length_cells;
        if (out.r.status != SearchStatus::found || !c.comfort) return out;
        const auto ea = escape_path(*c.grid, *c.comfort, a, escape_radius);
        const auto eb = escape_path(*c.grid, *c.comfort, b, escape_radius);
        if (ea.empty() || eb.empty()) return out;
        const double ends = path_cells(ea) + path_cells(eb);
        auto l = limits();
        l.max_cost_cells = (1.0 + p.comfort_detour) * out.r.length_cells - ends + 1e-9;
        if (l.max_cost_cells < 0.0) return out;
        auto rc = run(*c.comfort, ea.back(), eb.back(), l);
        if (rc.status != SearchStatus::found) return out;
        std::vector<Cell> path = ea;
        path.insert(path.end(), rc.path.begin() + 1, rc.path.end());
        for (auto it = eb.rbegin() + 1; it != eb.rend(); ++it) path.push_back(*it);
        out.plain_path = std::move(out.r.path);
        out.r.path = std::move(path);
        out.r.length_cells = rc.length_cells + ends;
        out.comfort = true;
        return out;
    };
    auto polyline = [&](const std::vector<Cell>& path, const search::OccupancyGrid& g, const XY& from, const XY& to) {
        auto pts = leg_polyline(path, from, to);
        if (!p.shortcut_legs) return pts;
        auto out = shortcut_path(pts, g);
        if (p.tighten_passes > 0) out = tighten_path(std::move(out), g, p.tighten_passes);
        return out;
    };
    // A comfort path is string-pulled on the comfort grid (its escapes keep their cells), and
    // kept when, as a polyline, it is at most comfort_detour longer than the plain one.
    auto leg = [&](const Leg& l, const XY& from, const XY& to) {
        if (!l.comfort) return polyline(l.r.path, *c.grid, from, to);
        auto comfy = polyline(l.r.path, *c.comfort, from, to);
        auto plain = polyline(l.plain_path, *c.grid, from, to);
        return route::polyline_length(comfy) <= (1.0 + p.comfort_detour) * route::polyline_length(plain) ? comfy : plain;
    };
    auto fail = [&](PlanStatus s, std::string why) {
        res.status = s;
        res.error = std::move(why);
        res.route = {};
        res.times.add("total", total.elapsed_s());
        return res;
    };

    const auto cancelled = [&] { return cancel != nullptr && cancel->load(); };
    if (cancelled()) return fail(PlanStatus::cancelled, "planning was cancelled");

    const XY sg = grid_spec.planning_to_grid(start.position_m.x, start.position_m.y);
    const XY gg = grid_spec.planning_to_grid(goal.position_m.x, goal.position_m.y);
    const Cell sc = cell_of(sg);
    const Cell gc = cell_of(gg);
    if (auto why = diagnose(m, *c.grid, sg, p.clearance_m); !why.empty())
        return fail(PlanStatus::start_blocked, "start " + where(frame, start.position_m) + " " + why);
    if (auto why = diagnose(m, *c.grid, gg, p.clearance_m); !why.empty())
        return fail(PlanStatus::goal_blocked, "goal " + where(frame, goal.position_m) + " " + why);

    // Candidate routes as polylines in grid coordinates, each piece with its kind.
    struct Piece {
        route::SegmentKind kind;
        std::vector<XY> pts;
    };
    std::vector<Piece> best_route;
    double best_len = std::numeric_limits<double>::infinity();
    SearchStatus worst = SearchStatus::no_path;
    auto note_failure = [&](SearchStatus s) {
        if (s == SearchStatus::time_limit || s == SearchStatus::cancelled) worst = s;
    };

    if (p.use_trails && c.network && c.network->usable_count() > 0) {
        stage("snap");
        common::Stopwatch sw;
        const auto ss = trails::snap_to_network(*c.network, sg, gg, p.snap);
        const auto gs = trails::snap_to_network(*c.network, gg, sg, p.snap);
        res.start_candidates = ss.points;
        res.goal_candidates = gs.points;
        res.times.add("snap", sw.elapsed_s());
        sw.restart();
        stage("legs");
        trails::TrailQuery q;
        std::vector<Leg> start_legs;
        std::vector<Leg> goal_legs;
        for (std::size_t i = 0; i < ss.nodes.size(); ++i) {
            if (ss.nodes[i] == UINT32_MAX) continue;
            auto r = search(sc, cell_of(ss.points[i]));
            note_failure(r.r.status);
            if (r.r.status != SearchStatus::found) continue;
            q.start_nodes.push_back(ss.nodes[i]);
            q.start_cost_cells.push_back(factor * r.r.length_cells);
            start_legs.push_back(std::move(r));
        }
        for (std::size_t j = 0; j < gs.nodes.size(); ++j) {
            if (gs.nodes[j] == UINT32_MAX) continue;
            auto r = search(cell_of(gs.points[j]), gc);
            note_failure(r.r.status);
            if (r.r.status != SearchStatus::found) continue;
            q.goal_nodes.push_back(gs.nodes[j]);
            q.goal_cost_cells.push_back(factor * r.r.length_cells);
            goal_legs.push_back(std::move(r));
        }
        res.times.add("legs", sw.elapsed_s());
        sw.restart();
        if (cancelled()) return fail(PlanStatus::cancelled, "planning was cancelled");
        if (!q.start_nodes.empty() && !q.goal_nodes.empty()) {
            stage("trail_routing");
            const trails::TrailPath tp = p.trail_method == trails::TrailMethod::graph
                                             ? trails::route_on_graph(*c.network, q)
                                             : c.wavefront->route(q);
            res.expanded += tp.expanded;
            if (tp.found) {
                // Join exactly at the network points; begin and end exactly at the poses.
                auto leg_s = leg(start_legs[tp.start_choice], sg, tp.points.front());
                auto leg_g = leg(goal_legs[tp.goal_choice], tp.points.back(), gg);
                best_route = {{route::SegmentKind::offroad, std::move(leg_s)},
                              {route::SegmentKind::trail, tp.points},
                              {route::SegmentKind::offroad, std::move(leg_g)}};
                best_len = tp.total_cells;
                res.used_trails = true;
            }
        }
        res.times.add("trail_routing", sw.elapsed_s());
    }
    // Purely off-road, or as a comparison when it may be shorter than the trail route.
    const bool try_direct = !p.use_trails || best_route.empty() ||
                            (p.compare_direct && factor * search::octile_distance(sc, gc) < best_len);
    if (cancelled()) return fail(PlanStatus::cancelled, "planning was cancelled");
    // The direct route, kept as a fallback when the trail route cannot be made drivable.
    std::vector<Piece> direct_route;
    bool direct_tried = false;
    const auto plan_direct = [&] {
        stage("direct");
        common::Stopwatch sw;
        direct_tried = true;
        const auto r = search(sc, gc);
        note_failure(r.r.status);
        if (r.r.status == SearchStatus::found) {
            res.grid_length_m = r.optimum_cells * m.cell_size_m();
            direct_route = {{route::SegmentKind::offroad, leg(r, sg, gg)}};
        }
        res.times.add("direct", sw.elapsed_s());
        return r.r.status == SearchStatus::found ? factor * r.r.length_cells
                                                 : std::numeric_limits<double>::infinity();
    };
    if (try_direct) {
        const double direct_len = plan_direct();
        if (direct_len < best_len) {
            best_route = direct_route;
            best_len = direct_len;
            res.used_trails = false;
        }
    }
    // A cancelled plan never returns a route, even when some search finished before the flag.
    if (cancelled()) return fail(PlanStatus::cancelled, "planning was cancelled");
    if (best_route.empty()) {
        if (worst == SearchStatus::cancelled) return fail(PlanStatus::cancelled, "planning was cancelled");
        if (worst == SearchStatus::time_limit) {
            char buf[96];
            std::snprintf(buf, sizeof buf, "no route within the %g s time limit", p.time_limit_s);
            return fail(PlanStatus::time_limit, buf);
        }
        char buf[64];
        std::snprintf(buf, sizeof buf, " with %.2f m clearance", p.clearance_m);
        std::string why = "goal " + where(frame, goal.position_m) + " is unreachable from start " +
                          where(frame, start.position_m) + buf;
        // A passage the vehicle may fit through on the ground but this grid cannot prove free
        // (the ground rule's cost) is reported as such: the first try found a path there.
        if (retry) {
            std::snprintf(buf, sizeof buf, "%.3g m", m.cell_size_m());
            why += std::string(": at ") + buf +
                   " cells the only connections pass gaps the grid cannot prove wide enough (a finer "
                   "--cell-size may find one)";
        }
        return fail(PlanStatus::unreachable, why);
    }
    // To planning metres.
    const auto to_route = [&](const std::vector<Piece>& pieces) {
        route::Route out;
        for (const auto& piece : pieces) {
            route::Segment seg;
            seg.kind = piece.kind;
            for (const auto& q : piece.pts) seg.points_m.push_back(grid_spec.grid_to_planning(q.x, q.y));
            if (seg.points_m.size() >= 2 && seg.length_m() > 0.0) out.segments.push_back(std::move(seg));
        }
        return out;
    };
    res.route = to_route(best_route);
    if (p.drivable && res.route.segments.size() > 0) {
        stage("drivable");
        std::optional<double> h0;
        std::optional<double> h1;
        if (start.bearing_deg) h0 = frame.bearing_to_heading(start.position_m.x, start.position_m.y, *start.bearing_deg);
        if (goal.bearing_deg) h1 = frame.bearing_to_heading(goal.position_m.x, goal.position_m.y, *goal.bearing_deg);
        auto dp = p.drivable_params;
        dp.hybrid.cancel = cancel;
        dp.clearance_m = p.clearance_m;  // the clearance grid's, so every check agrees
        dp.comfort_grid = c.comfort.get();
        dp.local_rule = c.rule;
        if (c.comfort && dp.hybrid.proximity_m <= 0.0) dp.hybrid.proximity_m = p.comfort_clearance_m;
        // The drivable stage gets what is left of the query's time limit: a trail route half of
        // it (the rest is for its fallback, the direct route), the direct route all of it.
        const auto make = [&](const route::Route& global, double share) {
            dp.time_limit_s = std::max(0.0, share * (deadline - total.elapsed_s()));
            DrivableResult dr;
            try {
                dr = make_drivable(global, m, *c.grid, h0, h1, dp);
            } catch (const std::exception& e) {
                dr.ok = false;
                dr.error = e.what();
            }
            res.drivable = dr.stats;
            res.times.add("corner_detection", dr.stats.corner_s);
            res.times.add("hybrid_astar", dr.stats.hybrid_s);
            res.times.add("assemble", dr.stats.smoothing_s);
            return dr;
        };
        DrivableResult dr = make(res.route, res.used_trails ? 0.5 : 1.0);
        // A trail route that cannot be made drivable (a turn the vehicle cannot make where the
        // network meets the ends) falls back to the purely off-road route, when there is one.
        if (!dr.ok && res.used_trails && !cancelled()) {
            if (!direct_tried) plan_direct();
            if (!direct_route.empty()) {
                DrivableResult alt = make(to_route(direct_route), 1.0);
                if (alt.ok) {
                    dr = std::move(alt);
                    res.used_trails = false;
                }
            }
        }
        if (cancelled()) return fail(PlanStatus::cancelled, "planning was cancelled");
        if (!dr.ok)
            return fail(PlanStatus::unreachable,
                        "no drivable route: " + dr.error +
                            (retry ? " (planned again with the ground rule: the first route came closer than the "
                                     "clearance to an obstacle at these cells; a finer --cell-size may help)"
                                   : ""));
        res.route = std::move(dr.route);
    }
    if (res.route.segments.empty()) {  // start and goal in the same spot
        route::Segment seg;
        seg.kind = route::SegmentKind::offroad;
        seg.points_m = {start.position_m, goal.position_m};
        res.route.segments.push_back(std::move(seg));
    }
    res.status = PlanStatus::ok;
    res.times.add("total", total.elapsed_s());
    res.metrics = route::measure(res.route, m);
    return res;
}

}  // namespace offroad::planner
