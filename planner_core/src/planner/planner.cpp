#include "offroad/planner/planner.hpp"

#include "offroad/collision/ground_check.hpp"
#include "offroad/collision/passages.hpp"
#include "offroad/common/error.hpp"
#include "offroad/planner/leg_search.hpp"
#include "offroad/planner/stages.hpp"
#include "offroad/search/cost_search.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <exception>
#include <functional>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <unordered_map>
#include <utility>

namespace offroad::planner {

namespace {
/// Side of the cost searches' blocks, cells: CostSearchOptions' default (cost_search.hpp, with
/// what was measured), what LegPricing's options assume of the cached fields.
constexpr int kFieldBlockCells = search::CostSearchOptions{}.block_cells;
/// The comfort grid's field's: 16 cells. The comfort re-search runs on the search grid's field
/// first; its own field only serves where that corridor misses, and blocks of 8 would cost
/// about 65 MB more on Swellendam's 85 M cells.
constexpr int kComfortFieldBlockCells = 16;
}  // namespace

using geo::XY;
using search::Cell;
using search::SearchStatus;

std::string_view to_string(PlanStatus s) {
    switch (s) {
        case PlanStatus::ok:
            return "ok";
        case PlanStatus::start_blocked:
            return "start_blocked";
        case PlanStatus::goal_blocked:
            return "goal_blocked";
        case PlanStatus::unreachable:
            return "unreachable";
        case PlanStatus::time_limit:
            return "time_limit";
        case PlanStatus::cancelled:
            return "cancelled";
    }
    return "?";
}

Planner::Planner(const map::MapBuilder& builder)
    : builder_(builder),
      first_(std::make_unique<PreparedMap>(builder, search::CellDistance::centres, false)),
      ground_(std::make_unique<PreparedMap>(builder, search::CellDistance::cell_squares, true)) {}
Planner::~Planner() = default;

void Planner::prepare(const PlannerParams& p, common::StageTimes* times,
                      const std::atomic<bool>* cancel) {
    const PreparedTry t = acquire(*first_, p, times, cancel, false);
    acquire(*ground_, p, times, cancel, true);  // its clearance grid checks every route
    // The steep-free parts tell a pair only the slope separates at once: built here (timed as
    // grid_parts), not in the first such query.
    if (t.steep_free_parts && classes()[static_cast<std::size_t>(map::CellClass::steep)] > 0) {
        if (cancel != nullptr && cancel->load()) throw common::Cancelled();
        const common::Stopwatch clock;
        t.steep_free_parts();
        if (times != nullptr) times->add(time_key(TimeKey::grid_parts), clock.elapsed_s());
    }
}

std::size_t Planner::memory_bytes() const {
    return first_->memory_bytes() + ground_->memory_bytes();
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

/// "20°": the builder's slope limit in messages.
std::string degrees(double deg) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g\u00b0", deg);
    return buf;
}

std::string steeper_than(double max_slope_deg) {
    return "ground steeper than " + degrees(max_slope_deg);
}

std::string what_blocks(map::CellClass c, double max_slope_deg) {
    switch (c) {
        case map::CellClass::steep:
            return steeper_than(max_slope_deg);
        case map::CellClass::obstacle:
            return "a building or other obstacle";
        case map::CellClass::water:
            return "water";
        case map::CellClass::tree:
            return "a tree";
        case map::CellClass::restricted:
            return "a restricted (keep-out) area";
        case map::CellClass::barrier:
            return "a railway or motorway (crossed only on bridges, in tunnels and at level "
                   "crossings)";
        case map::CellClass::outside:
            return "no map data (outside the raster)";
        default:
            return "free ground";
    }
}

/// Why a pose's cell is not usable, or "" if it is. pose: the pose in grid coordinates.
std::string diagnose(const map::IntermediateMap& m, const search::OccupancyGrid& grid,
                     const XY& pose, double clearance_m, double max_slope_deg) {
    const Cell cell{static_cast<int>(std::floor(pose.x)), static_cast<int>(std::floor(pose.y))};
    if (!m.contains(cell.x, cell.y)) return "is outside the map";
    const map::CellClass cls = m.at(cell.x, cell.y);
    if (cls == map::CellClass::steep) return "is on " + steeper_than(max_slope_deg);
    if (!map::is_traversable(cls)) return "is inside " + what_blocks(cls, max_slope_deg);
    if (grid.free(cell.x, cell.y)) return "";
    // Traversable but too close to something: the nearest blocked cell, measured from the pose to
    // the nearest point of that cell (what the map knows of the obstacle's edge).
    map::CellClass best_cls = map::CellClass::outside;
    const double best = collision::distance_to_blocked_m(
        m, pose, clearance_m + 2.0 * m.cell_size_m(), false, &best_cls);
    char buf[200];
    if (best > clearance_m)
        std::snprintf(
            buf, sizeof buf,
            "is %.1f m from %s, but its %.3g m cell is not: at this cell size the clearance of "
            "%.1f m cannot be proven there (a finer --cell-size may)",
            best, what_blocks(best_cls, max_slope_deg).c_str(), m.cell_size_m(), clearance_m);
    else
        std::snprintf(buf, sizeof buf, "is %.1f m from %s, closer than the %.1f m clearance", best,
                      what_blocks(best_cls, max_slope_deg).c_str(), clearance_m);
    return buf;
}

/// A candidate route as polylines in grid coordinates, each piece with its kind.
struct Piece {
    route::SegmentKind kind;
    std::vector<XY> pts;
    bool sealed = false;  ///< route::Segment::sealed
};
using Pieces = std::vector<Piece>;

/// The grids and networks of the cache one try plans on. Not owned.
struct TryGrids {
    const search::OccupancyGrid& grid;
    const collision::PassageSet& passages;  ///< of grid: its search grid and narrow passages
    const search::OccupancyGrid* comfort;   ///< nullptr: comfort clearance off
    const trails::TrailNetwork* network;    ///< nullptr: without trails
    const trails::WavefrontRouter* wavefront;
    search::CellDistance rule;
    const search::GridComponents* parts = nullptr;  ///< of passages' search grid
    /// PreparedTry::steep_free_parts (empty: flood fills instead).
    std::function<std::shared_ptr<const search::GridComponents>()> steep_free_parts = {};
};

/// How one query prices its off-road legs and its network steps.
struct QueryCost {
    terrain::TravelCost cost;  ///< the query's (profile, objective, the map's terrain)
    LegPricing pricing;        ///< legs: uniform (JPS/A*) or cost_search on the cache's field
    /// Lower bound of an off-road leg's cost per cell of octile distance (the direct route's
    /// bound): the uniform per-cell cost, else cell x the least off-road per-metre cost.
    double lb_per_cell = 1.0;
    double max_slope_deg = 20.0;  ///< the builder's slope limit (messages)
    bool has_steep = false;       ///< the map has steep cells
    /// The drivable stage's Hybrid A* pieces: the same profile and objective by ground speed
    /// alone (no terrain). A piece repairs a corner over a few tens of metres, where the grade
    /// changes little; priced with it, a piece loses the search by length on ground of one speed
    /// (hybrid::CostModel) and on the Andorra window one route's corners ran out of time.
    terrain::TravelCost piece_cost;
};

/// One try of a query on one cache's grids: its inputs, its clock (every search and the drivable
/// stage get what is left of its time limit), the leg searcher, the candidate routes found so far
/// and the result being filled.
struct Try {
    Try(const map::MapBuilder& builder, const TryGrids& grids, search::SearchWorkspace& workspace,
        const PlannerParams& params, const Pose& start, const Pose& goal, double time_limit_s,
        const std::atomic<bool>* cancel, const Planner::ProgressFn& progress, bool retry,
        const QueryCost& qc, PlanResult& res)
        : builder(builder),
          grids(grids),
          q(qc),
          p(params),
          start(start),
          goal(goal),
          cancel(cancel),
          progress(progress),
          retry(retry),
          res(res),
          deadline_s(time_limit_s),
          legs(grids.grid, grids.comfort, builder.frame().grid().cell_size_m, workspace, params,
               SearchBudget{&clock, time_limit_s, cancel}, qc.pricing, &grids.passages),
          sg(builder.frame().grid().planning_to_grid(start.position_m.x, start.position_m.y)),
          gg(builder.frame().grid().planning_to_grid(goal.position_m.x, goal.position_m.y)),
          sc(cell_of(sg)),
          gc(cell_of(gg)) {}

    const map::MapBuilder& builder;
    const TryGrids grids;
    const QueryCost& q;
    const PlannerParams& p;
    const Pose& start;
    const Pose& goal;
    const std::atomic<bool>* cancel;
    const Planner::ProgressFn& progress;
    const bool retry;  ///< the ground rule's second try
    PlanResult& res;
    common::Stopwatch clock;  ///< started with the try (after a second try's own preparation)
    const double deadline_s;  ///< the try's time limit, seconds on clock
    LegSearcher legs;
    const XY sg;  ///< start, grid coordinates
    const XY gg;  ///< goal, grid coordinates
    const Cell sc;
    const Cell gc;
    Pieces best;  ///< the cheapest candidate route so far
    double best_len = std::numeric_limits<double>::infinity();
    SearchStatus worst = SearchStatus::no_path;  ///< time_limit or cancelled when a search ended so
    Pieces direct;  ///< the direct route, kept as the fallback of a trail route's drivable stage
    bool direct_tried = false;

    void stage(PlanStage s) const {
        if (progress) progress(to_string(s));
    }
    bool cancelled() const { return cancel != nullptr && cancel->load(); }
    void note_failure(SearchStatus s) {
        if (s == SearchStatus::time_limit || s == SearchStatus::cancelled) worst = s;
    }
    /// Ends the try without a route.
    PlanResult fail(PlanStatus s, std::string why) {
        res.status = s;
        res.error = std::move(why);
        res.route = {};
        close();
        return res;
    }
    PlanResult fail_cancelled() { return fail(PlanStatus::cancelled, "planning was cancelled"); }
    /// The try's totals: expansions of every search and its time.
    void close() {
        res.expanded += legs.expanded();
        res.times.add(time_key(TimeKey::total), clock.elapsed_s());
    }
    /// Pieces in grid coordinates -> a route in planning metres (empty pieces dropped).
    route::Route to_route(const Pieces& pieces) const {
        const auto& grid_spec = builder.frame().grid();
        route::Route out;
        for (const auto& piece : pieces) {
            route::Segment seg;
            seg.kind = piece.kind;
            seg.sealed = piece.sealed;
            for (const auto& q : piece.pts)
                seg.points_m.push_back(grid_spec.grid_to_planning(q.x, q.y));
            if (seg.points_m.size() >= 2 && seg.length_m() > 0.0)
                out.segments.push_back(std::move(seg));
        }
        return out;
    }
};

/// Whether no path can join the try's ends, known without a search: their cells lie in different
/// parts of the search grid (search::GridComponents) and no sealed way of the network (a tunnel,
/// a motorway: off the grid) joins those parts. False whenever unsure (an end or a sealed line's
/// end in no part).
bool ends_apart(const Try& t) {
    if (t.grids.parts == nullptr) return false;
    const search::GridComponents& parts = *t.grids.parts;
    constexpr std::uint32_t kNone = search::GridComponents::kNone;
    const std::uint32_t a = parts.part(t.sc.x, t.sc.y);
    const std::uint32_t b = parts.part(t.gc.x, t.gc.y);
    if (a == kNone || b == kNone) return false;
    if (a == b) return false;
    const trails::TrailNetwork* net = t.p.use_trails ? t.grids.network : nullptr;
    if (net == nullptr) return true;
    // Union-find over the grid's parts and the network's groups of sealed steps, joined where a
    // gate (a surface node where sealed steps begin) lies in a part.
    std::unordered_map<std::uint64_t, std::uint64_t> up;  // part p: p; group g: 2^32 + g
    const auto find = [&up](std::uint64_t x) {
        up.try_emplace(x, x);
        while (up[x] != x) x = up[x] = up[up[x]];
        return x;
    };
    for (const auto& gate : net->sealed_gates()) {
        const XY& q = net->node(gate.node);
        const std::uint32_t p =
            parts.part(static_cast<int>(std::floor(q.x)), static_cast<int>(std::floor(q.y)));
        if (p == kNone) return false;  // a portal the grid does not hold: unsure
        up[find(p)] = find((std::uint64_t{1} << 32) + gate.group);
    }
    return find(a) != find(b);
}

/// Why the start or the goal cannot be planned from, as the try's failure; nullopt when both can.
std::optional<PlanResult> blocked_end(Try& t) {
    const auto& m = t.builder.map();
    const auto& frame = t.builder.frame();
    const double slope = t.q.max_slope_deg;
    if (auto why = diagnose(m, t.grids.grid, t.sg, t.p.clearance_m, slope); !why.empty())
        return t.fail(PlanStatus::start_blocked,
                      "start " + where(frame, t.start.position_m) + " " + why);
    if (auto why = diagnose(m, t.grids.grid, t.gg, t.p.clearance_m, slope); !why.empty())
        return t.fail(PlanStatus::goal_blocked,
                      "goal " + where(frame, t.goal.position_m) + " " + why);
    return std::nullopt;
}

/// The legs of one end's network candidates (Algorithm 1's points): from the start to each, or
/// from each to the goal; those found are added to the trail query with their cost.
std::vector<Leg> candidate_legs(Try& t, const trails::SnapResult& snap, bool at_start,
                                trails::TrailQuery& q) {
    std::vector<Leg> legs;
    for (std::size_t i = 0; i < snap.nodes.size(); ++i) {
        if (snap.nodes[i] == UINT32_MAX) continue;
        auto r = at_start ? t.legs.search(t.sc, cell_of(snap.points[i]))
                          : t.legs.search(cell_of(snap.points[i]), t.gc);
        t.note_failure(r.r.status);
        if (!r.found()) continue;
        (at_start ? q.start_nodes : q.goal_nodes).push_back(snap.nodes[i]);
        (at_start ? q.start_cost_cells : q.goal_cost_cells).push_back(r.cost);
        legs.push_back(std::move(r));
    }
    return legs;
}

/// The trail path as trail pieces: one per run of surface steps or of sealed steps (tunnels,
/// motorways), consecutive pieces sharing their join point.
void append_trail_pieces(const trails::TrailPath& tp, Pieces& out) {
    if (tp.points.empty()) return;
    const std::size_t steps = tp.points.size() - 1;
    const auto sealed = [&](std::size_t k) {
        return k < tp.sealed_steps.size() && tp.sealed_steps[k] != 0;
    };
    std::size_t k = 0;
    do {
        Piece piece{route::SegmentKind::trail, {tp.points[k]}, sealed(k)};
        while (k < steps && sealed(k) == piece.sealed) piece.pts.push_back(tp.points[++k]);
        if (piece.pts.size() == 1) piece.pts.push_back(tp.points[k]);  // a one-point path
        out.push_back(std::move(piece));
    } while (k < steps);
}

/// The time objective's cost of a network step: its length at the speed of its kind (the class of
/// the cell under its midpoint: road or ford, else trail), with the grade along it when there is a
/// terrain. A sealed step (a tunnel, a motorway: not the surface under it) is priced at its
/// way's class (road or trail), a tunnel's or bridge's with its line's end-node grade
/// (trails::Edge::grade), a motorway's on the ground with the DEM's. The length objective keeps
/// plain length (no step cost).
trails::NetworkStepCost network_step_cost(const Try& t) {
    if (t.q.cost.objective() != terrain::Objective::time) return {};
    const auto& network = *t.grids.network;
    const auto& m = t.builder.map();
    const double cell_m = m.cell_size_m();
    const terrain::TravelCost* cost = &t.q.cost;
    return [&network, &m, cell_m, cost](std::uint32_t a, const trails::Edge& step) {
        const double length_cells = step.length_cells;
        const XY& pa = network.node(a);
        const XY& pb = network.node(step.to);
        const auto& g = m.grid();
        if (step.sealed) {
            const auto kind = step.road ? map::CellClass::road : map::CellClass::trail;
            if (std::isnan(step.grade) && cost->terrain() != nullptr)
                return cost->step(kind, g.grid_to_planning(pa.x, pa.y),
                                  g.grid_to_planning(pb.x, pb.y));
            const double len_m = length_cells * cell_m;
            const double per = cost->per_m(kind);
            const double rise_m = std::isnan(step.grade) ? 0.0 : step.grade * len_m;
            return cost->step_between(per, per, len_m, 0.0, rise_m);
        }
        const int cx = static_cast<int>(std::floor(0.5 * (pa.x + pb.x)));
        const int cy = static_cast<int>(std::floor(0.5 * (pa.y + pb.y)));
        const map::CellClass under = m.contains(cx, cy) ? m.at(cx, cy) : map::CellClass::trail;
        const auto kind = under == map::CellClass::road || under == map::CellClass::ford
                              ? under
                              : map::CellClass::trail;
        if (cost->terrain() == nullptr) return length_cells * cell_m * cost->per_m(kind);
        return cost->step(kind, g.grid_to_planning(pa.x, pa.y), g.grid_to_planning(pb.x, pb.y));
    };
}

/// Route via trails: snaps both poses to the network (Algorithm 1), searches the off-road legs
/// to the candidates, routes on the network between the legs found (by the objective: trail
/// length + factor x leg lengths, or travel time) and makes the route found the best candidate.
/// false when cancelled after the legs.
bool route_via_trails(Try& t) {
    const auto& network = *t.grids.network;
    t.stage(PlanStage::snap);
    common::Stopwatch sw;
    const auto ss = trails::snap_to_network(network, t.sg, t.gg, t.p.snap);
    const auto gs = trails::snap_to_network(network, t.gg, t.sg, t.p.snap);
    t.res.start_candidates = ss.points;
    t.res.goal_candidates = gs.points;
    t.res.times.add(time_key(TimeKey::snap), sw.elapsed_s());
    sw.restart();
    t.stage(PlanStage::legs);
    trails::TrailQuery q;
    q.step_cost = network_step_cost(t);
    if (t.q.cost.objective() == terrain::Objective::time)
        q.wavefront_per_cell =
            t.builder.map().cell_size_m() * t.q.cost.per_m(map::CellClass::trail);
    const std::vector<Leg> start_legs = candidate_legs(t, ss, true, q);
    const std::vector<Leg> goal_legs = candidate_legs(t, gs, false, q);
    t.res.times.add(time_key(TimeKey::legs), sw.elapsed_s());
    sw.restart();
    if (t.cancelled()) return false;
    if (!q.start_nodes.empty() && !q.goal_nodes.empty()) {
        t.stage(PlanStage::trail_routing);
        const trails::TrailPath tp = t.p.trail_method == trails::TrailMethod::graph
                                         ? trails::route_on_graph(network, q)
                                         : t.grids.wavefront->route(q);
        t.res.expanded += tp.expanded;
        if (tp.found) {
            // Join exactly at the network points; begin and end exactly at the poses.
            auto leg_s = t.legs.polyline(start_legs[tp.start_choice], t.sg, tp.points.front());
            auto leg_g = t.legs.polyline(goal_legs[tp.goal_choice], tp.points.back(), t.gg);
            t.best = {{route::SegmentKind::offroad, std::move(leg_s)}};
            append_trail_pieces(tp, t.best);
            t.best.push_back({route::SegmentKind::offroad, std::move(leg_g)});
            t.best_len = tp.total_cells;
            t.res.used_trails = true;
        }
    }
    t.res.times.add(time_key(TimeKey::trail_routing), sw.elapsed_s());
    return true;
}

/// The direct route: one off-road leg from the start to the goal, kept in t.direct (the
/// fallback of a trail route's drivable stage). Returns its cost (the leg's), or infinity.
double plan_direct(Try& t) {
    t.stage(PlanStage::direct);
    common::Stopwatch sw;
    t.direct_tried = true;
    const auto r = t.legs.search(t.sc, t.gc);
    t.note_failure(r.r.status);
    if (r.found()) {
        t.res.grid_length_m = r.optimum_cells * t.builder.map().cell_size_m();
        t.direct = {{route::SegmentKind::offroad, t.legs.polyline(r, t.sg, t.gg)}};
    }
    t.res.times.add(time_key(TimeKey::direct), sw.elapsed_s());
    return r.found() ? r.cost : std::numeric_limits<double>::infinity();
}

/// Purely off-road, or as a comparison when its lower bound (lb_per_cell x the octile distance)
/// is below the trail route's cost: the direct route, taken when it is cheaper.
void consider_direct(Try& t) {
    const bool try_direct =
        !t.p.use_trails || t.best.empty() ||
        (t.p.compare_direct && t.q.lb_per_cell * search::octile_distance(t.sc, t.gc) < t.best_len);
    if (!try_direct) return;
    const double direct_len = plan_direct(t);
    if (direct_len < t.best_len) {
        t.best = t.direct;
        t.best_len = direct_len;
        t.res.used_trails = false;
    }
}

/// Whether a cell is passable when steep ground is not blocked: free in the grid, steep, or a
/// traversable cell with a steep cell within the clearance (+ 1 cell) — blocked, maybe, only by
/// the steep ground's clearance.
bool passable_without_steep(const Try& t, int x, int y, int reach) {
    if (t.grids.grid.free(x, y)) return true;
    const auto& m = t.builder.map();
    if (!m.contains(x, y)) return false;
    const auto cls = m.at(x, y);
    if (cls == map::CellClass::steep) return true;
    if (!map::is_traversable(cls)) return false;
    for (int yy = std::max(0, y - reach); yy <= std::min(m.height() - 1, y + reach); ++yy)
        for (int xx = std::max(0, x - reach); xx <= std::min(m.width() - 1, x + reach); ++xx)
            if (m.at(xx, yy) == map::CellClass::steep) return true;
    return false;
}

/// Whether the start's and the goal's cells would be connected (8-connected flood fill) if steep
/// ground were free: then only slope separates them. Gives up (false) after 40 M cells.
bool connected_without_steep(const Try& t) {
    // From the precomputed parts of the steep-free grid when the ends are in one (legal steps:
    // no corner cutting, as the searches).
    if (t.grids.steep_free_parts) {
        if (const auto parts = t.grids.steep_free_parts()) {
            const std::uint32_t a = parts->part(t.sc.x, t.sc.y);
            const std::uint32_t b = parts->part(t.gc.x, t.gc.y);
            if (a != search::GridComponents::kNone && b != search::GridComponents::kNone)
                return a == b;
        }
    }
    const auto& m = t.builder.map();
    const int reach = static_cast<int>(std::ceil(t.p.clearance_m / m.cell_size_m())) + 1;
    std::vector<std::uint64_t> seen((m.grid().cell_count() + 63) / 64, 0);
    const auto visit = [&seen, &m](int x, int y) {
        const std::size_t i = m.index(x, y);
        const bool was = ((seen[i >> 6] >> (i & 63)) & 1U) != 0;
        seen[i >> 6] |= std::uint64_t{1} << (i & 63);
        return !was;
    };
    // Breadth first: the queue holds the fill's front only (a depth-first stack grew to hundreds
    // of MB on an 85 M-cell map).
    std::deque<Cell> queue{t.sc};
    visit(t.sc.x, t.sc.y);
    std::size_t count = 0;
    while (!queue.empty() && ++count < 40'000'000) {
        const Cell c = queue.front();
        queue.pop_front();
        if (c == t.gc) return true;
        for (int dy = -1; dy <= 1; ++dy) {
            for (int dx = -1; dx <= 1; ++dx) {
                const int x = c.x + dx;
                const int y = c.y + dy;
                if (!m.contains(x, y) || !passable_without_steep(t, x, y, reach)) continue;
                if (visit(x, y)) queue.push_back({x, y});
            }
        }
    }
    return false;
}

/// The cells reachable from `from` in the search grid (4-connected, as 8-connected moves without
/// corner cutting), as a bit set; gives up after 40 M cells (what it reached so far).
std::vector<std::uint64_t> reachable(const search::OccupancyGrid& g, const Cell& from) {
    const auto w = static_cast<std::size_t>(g.width());
    std::vector<std::uint64_t> seen((g.cell_count() + 63) / 64, 0);
    const auto visit = [&](int x, int y) {
        const std::size_t i = static_cast<std::size_t>(y) * w + static_cast<std::size_t>(x);
        const bool was = ((seen[i >> 6] >> (i & 63)) & 1U) != 0;
        seen[i >> 6] |= std::uint64_t{1} << (i & 63);
        return !was;
    };
    if (g.blocked(from.x, from.y)) return seen;
    std::deque<Cell> queue{from};
    visit(from.x, from.y);
    std::size_t count = 0;
    while (!queue.empty() && ++count < 40'000'000) {
        const Cell c = queue.front();
        queue.pop_front();
        for (const auto& [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
            const int x = c.x + dx;
            const int y = c.y + dy;
            if (g.free(x, y) && visit(x, y)) queue.push_back({x, y});
        }
    }
    return seen;
}

/// The widest passage the vehicle does not fit through whose two ends lie one in the start's
/// part of the search grid and one in the goal's; nullopt when none does.
std::optional<NarrowPassage> blocking_passage(const Try& t) {
    const auto& set = t.grids.passages;
    const collision::Passage* best = nullptr;
    for (const auto& p : set.passages())
        if (!p.passable && (best == nullptr || p.min_clearance_m > best->min_clearance_m))
            best = &p;
    if (best == nullptr) return std::nullopt;  // no narrow passage at all: no fill needed
    // Which cells the start and the goal reach: the search grid's precomputed parts (the same
    // 4-connected partition), else two flood fills.
    const auto& g = set.search_grid();
    std::vector<std::uint64_t> from_start;
    std::vector<std::uint64_t> from_goal;
    if (t.grids.parts == nullptr) {
        from_start = reachable(g, t.sc);
        from_goal = reachable(g, t.gc);
    }
    const auto in = [&](const std::vector<std::uint64_t>& bits, const Cell& from, const Cell& c) {
        if (!g.contains(c.x, c.y)) return false;
        if (t.grids.parts != nullptr) {
            const std::uint32_t p = t.grids.parts->part(c.x, c.y);
            return p != search::GridComponents::kNone && p == t.grids.parts->part(from.x, from.y);
        }
        const std::size_t i = static_cast<std::size_t>(c.y) * static_cast<std::size_t>(g.width()) +
                              static_cast<std::size_t>(c.x);
        return ((bits[i >> 6] >> (i & 63)) & 1U) != 0;
    };
    best = nullptr;
    for (const auto& p : set.passages()) {
        if (p.passable) continue;
        const bool joins = (in(from_start, t.sc, p.end_a) && in(from_goal, t.gc, p.end_b)) ||
                           (in(from_start, t.sc, p.end_b) && in(from_goal, t.gc, p.end_a));
        if (joins && (best == nullptr || p.min_clearance_m > best->min_clearance_m)) best = &p;
    }
    if (best == nullptr) return std::nullopt;
    const auto& spec = t.builder.frame().grid();
    return NarrowPassage{std::string(collision::to_string(best->kind)),
                         spec.grid_to_planning(best->narrowest.x, best->narrowest.y),
                         best->width_m(), 2.0 * t.p.clearance_m};
}

/// The try's failure when no candidate route was found: cancelled, time limit or unreachable.
PlanResult no_route(Try& t) {
    if (t.worst == SearchStatus::cancelled) return t.fail_cancelled();
    char buf[96];
    if (t.worst == SearchStatus::time_limit) {
        std::snprintf(buf, sizeof buf, "no route within the %g s time limit", t.p.time_limit_s);
        return t.fail(PlanStatus::time_limit, buf);
    }
    const auto& frame = t.builder.frame();
    std::snprintf(buf, sizeof buf, " with %.2f m clearance", t.p.clearance_m);
    if (t.q.has_steep && connected_without_steep(t))
        return t.fail(PlanStatus::unreachable,
                      "goal " + where(frame, t.goal.position_m) +
                          " is unreachable: the only connections climb more than " +
                          degrees(t.q.max_slope_deg) + " (from start " +
                          where(frame, t.start.position_m) + ")");
    std::string why = "goal " + where(frame, t.goal.position_m) + " is unreachable from start " +
                      where(frame, t.start.position_m) + buf;
    if (auto narrow = blocking_passage(t)) {
        char w[96];
        std::snprintf(w, sizeof w, ", %.1f m wide; the vehicle needs %.1f m", narrow->width_m,
                      narrow->need_m);
        why += ": the only connections cross the " + narrow->kind + " at " +
               where(frame, narrow->position_m) + w;
        t.res.narrowest_passage = std::move(narrow);
        return t.fail(PlanStatus::unreachable, why);
    }
    // A passage the vehicle may fit through on the ground but this grid cannot prove free
    // (the ground rule's cost) is reported as such: the first try found a path there.
    if (t.retry) {
        std::snprintf(buf, sizeof buf, "%.3g m", t.builder.map().cell_size_m());
        why += std::string(": at ") + buf +
               " cells the only connections pass gaps the grid cannot prove wide enough (a finer "
               "--cell-size may find one)";
    }
    return t.fail(PlanStatus::unreachable, why);
}

/// The drivable stage's parameters for this try: the try's clearance, comfort grid and rule.
DrivableParams drivable_params(const Try& t) {
    auto dp = t.p.drivable_params;
    dp.hybrid.cancel = t.cancel;
    dp.clearance_m = t.p.clearance_m;  // the clearance grid's, so every check agrees
    dp.comfort_grid = t.grids.comfort;
    dp.passages = &t.grids.passages;
    dp.local_rule = t.grids.rule;
    dp.travel_cost = &t.q.piece_cost;
    if (t.grids.comfort && dp.hybrid.proximity_m <= 0.0)
        dp.hybrid.proximity_m = t.p.comfort_clearance_m;
    return dp;
}

/// make_drivable on `global` with `share` of what is left of the try's time limit; its stats and
/// times go to the result (a later call's replace the stats and add to the times).
DrivableResult drive(Try& t, DrivableParams& dp, const route::Route& global, double share) {
    const auto& frame = t.builder.frame();
    std::optional<double> h0;
    std::optional<double> h1;
    if (t.start.bearing_deg)
        h0 = frame.bearing_to_heading(t.start.position_m.x, t.start.position_m.y,
                                      *t.start.bearing_deg);
    if (t.goal.bearing_deg)
        h1 =
            frame.bearing_to_heading(t.goal.position_m.x, t.goal.position_m.y, *t.goal.bearing_deg);
    dp.time_limit_s = std::max(0.0, share * (t.deadline_s - t.clock.elapsed_s()));
    DrivableResult dr;
    try {
        dr = make_drivable(global, t.builder.map(), t.grids.grid, h0, h1, dp);
    } catch (const std::exception& e) {
        dr.ok = false;
        dr.error = e.what();
    }
    t.res.drivable = dr.stats;
    t.res.times.add(time_key(TimeKey::corner_detection), dr.stats.corner_s);
    t.res.times.add(time_key(TimeKey::hybrid_astar), dr.stats.hybrid_s);
    t.res.times.add(time_key(TimeKey::assemble), dr.stats.smoothing_s);
    return dr;
}

/// The drivable stage: makes t.res.route kinematically feasible. It gets what is left of the
/// try's time limit: a trail route half of it (the rest is for its fallback), the direct route
/// all of it. A trail route that cannot be made drivable (a turn the vehicle cannot make where
/// the network meets the ends) falls back to the direct route, when there is one. Returns the
/// try's failure, or nullopt when t.res.route is now the drivable route.
std::optional<PlanResult> drivable_stage(Try& t) {
    t.stage(PlanStage::drivable);
    auto dp = drivable_params(t);
    DrivableResult dr = drive(t, dp, t.res.route, t.res.used_trails ? 0.5 : 1.0);
    if (!dr.ok && t.res.used_trails && !t.cancelled()) {
        if (!t.direct_tried) plan_direct(t);
        if (!t.direct.empty()) {
            DrivableResult alt = drive(t, dp, t.to_route(t.direct), 1.0);
            if (alt.ok) {
                dr = std::move(alt);
                t.res.used_trails = false;
            }
        }
    }
    if (t.cancelled()) return t.fail_cancelled();
    if (!dr.ok)
        return t.fail(
            PlanStatus::unreachable,
            "no drivable route: " + dr.error +
                (t.retry ? " (planned again with the ground rule: the first route came closer "
                           "than the clearance to an obstacle at these cells; a finer "
                           "--cell-size may help)"
                         : ""));
    t.res.route = std::move(dr.route);
    return std::nullopt;
}

/// The try's route found: ok, with its total time and metrics (start and goal in the same spot:
/// one segment between them).
PlanResult finish(Try& t) {
    if (t.res.route.segments.empty()) {
        route::Segment seg;
        seg.kind = route::SegmentKind::offroad;
        seg.points_m = {t.start.position_m, t.goal.position_m};
        t.res.route.segments.push_back(std::move(seg));
    }
    t.res.status = PlanStatus::ok;
    t.close();
    t.res.metrics = route::measure(t.res.route, t.builder.map());
    t.res.report =
        terrain::report_route(t.res.route, t.builder.map(), t.builder.terrain(), t.p.profile);
    return t.res;
}

/// Whether off-road cost is uniform on this map: the cost says so, or (no grade) every ground
/// class the map has costs what open ground costs.
bool uniform_on_map(const terrain::TravelCost& cost, const map::ClassCounts& counts) {
    if (cost.uniform_offroad()) return true;
    if (cost.objective() == terrain::Objective::time && cost.terrain() != nullptr) return false;
    const double open = cost.per_m(map::CellClass::free);
    for (int i = 0; i < map::kCellClassCount; ++i) {
        const auto c = static_cast<map::CellClass>(i);
        if (c == map::CellClass::free || !map::ground_of(c)) continue;
        if (counts[static_cast<std::size_t>(i)] > 0 && cost.per_m(c) != open) return false;
    }
    return true;
}

/// The query's cost: TravelCost of the profile, objective and terrain; uniform legs cost
/// per_cell (length: the offroad factor; time: cell x per_m(free)); otherwise the field is
/// needed (the caller sets pricing.field).
QueryCost make_query_cost(const PlannerParams& p, const map::MapBuilder& builder,
                          const map::ClassCounts& counts) {
    QueryCost qc{terrain::TravelCost(p.profile, p.objective,
                                     p.grade_in_searches ? builder.terrain() : nullptr,
                                     p.offroad_cost_factor),
                 {},
                 1.0,
                 builder.max_slope_deg(),
                 counts[static_cast<std::size_t>(map::CellClass::steep)] > 0,
                 terrain::TravelCost(p.profile, p.objective, nullptr, p.offroad_cost_factor)};
    const double cell_m = builder.map().cell_size_m();
    if (p.objective == terrain::Objective::length)
        qc.pricing.per_cell = std::max(1.0, p.offroad_cost_factor);
    else
        qc.pricing.per_cell = cell_m * qc.cost.per_m(map::CellClass::free);
    qc.lb_per_cell = qc.pricing.per_cell;
    if (!uniform_on_map(qc.cost, counts)) {
        double least = std::numeric_limits<double>::infinity();
        for (int i = 0; i < map::kCellClassCount; ++i) {
            const auto c = static_cast<map::CellClass>(i);
            if (map::is_traversable(c))
                least = std::min(least, qc.cost.per_m(search::leg_class(c)));
        }
        qc.lb_per_cell = cell_m * least;
        qc.pricing.cost = &qc.cost;  // re-pointed by the caller once qc is in place
        qc.pricing.exact = p.exact_legs;
    }
    return qc;
}

}  // namespace

std::vector<std::pair<std::string, std::string>> export_parameters(const PlannerParams& p,
                                                                   double cell_size_m) {
    const auto& v = p.drivable_params.vehicle;
    const char* method = !p.use_trails                                  ? "none"
                         : p.trail_method == trails::TrailMethod::graph ? "graph"
                                                                        : "wavefront";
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

map::ClassCounts Planner::classes() const {
    const std::lock_guard lock(mutex_);
    if (classes_revision_ != builder_.revision()) {
        classes_ = builder_.map().count_classes();
        classes_revision_ = builder_.revision();
    }
    return classes_;
}

PreparedTry Planner::acquire(PreparedMap& m, const PlannerParams& p, common::StageTimes* times,
                             const std::atomic<bool>* cancel, bool grid_only) {
    PrepareRequest r;
    r.clearance_m = p.clearance_m;
    r.comfort_clearance_m = p.comfort_clearance_m;
    r.grid_only = grid_only;
    r.cost_field = make_query_cost(p, builder_, classes()).pricing.cost != nullptr;  // not uniform
    r.field_block_cells = kFieldBlockCells;
    r.comfort_field_block_cells = kComfortFieldBlockCells;
    r.trails = p.use_trails;
    r.network = p.network;
    if (p.trail_method == trails::TrailMethod::wavefront)
        r.wavefront_downsample = p.wavefront_downsample;
    return m.acquire(r, times, cancel);
}

PlanResult Planner::plan(const Pose& start, const Pose& goal, const PlannerParams& p,
                         const std::atomic<bool>* cancel, const ProgressFn& progress) {
    common::Stopwatch total;
    PlanResult res;
    const auto cancelled = [] {
        PlanResult r;
        r.status = PlanStatus::cancelled;
        r.error = "planning was cancelled";
        return r;
    };
    if (progress) progress(to_string(PlanStage::prepare));
    PreparedTry first_prep;
    PreparedTry ground_prep;
    try {
        first_prep = acquire(*first_, p, &res.times, cancel, false);
        ground_prep = acquire(*ground_, p, &res.times, cancel, true);
    } catch (const common::Cancelled&) {
        return cancelled();
    }
    // First try on the centre-to-centre grids; the route is kept when it keeps the clearance on
    // the ground (collision::check_path: exact distances to the features' true geometry), else
    // the query is planned again with the ground rule in every stage.
    const common::StageTimes& one_off = res.times;  // the grids and networks built just now
    PlanResult first =
        plan_with(*first_, first_prep, start, goal, p, p.time_limit_s, cancel, progress, false);
    for (const auto& [stage, sec] : one_off.stages()) first.times.add(stage, sec);
    if (!first.ok()) return first;
    common::Stopwatch sw;
    // A route's stretches in a tunnel or on a motorway (sealed network steps) are off the
    // surface: within 0.5 m of such a step (a fillet's offset) a point is not measured.
    std::function<bool(const XY&)> off_surface;
    if (const auto* net = first_prep.network.get(); net != nullptr) {
        const double tol_cells = 0.5 / builder_.map().cell_size_m();
        off_surface = [net, tol_cells](const XY& g) { return net->on_sealed_step(g, tol_cells); };
    }
    const auto check = collision::check_path(first.route.polyline_m(), builder_, *ground_prep.grid,
                                             p.clearance_m, off_surface);
    first.times.add(time_key(TimeKey::ground_check), sw.elapsed_s());
    if (check.ok) {
        first.times.add(time_key(TimeKey::total), sw.elapsed_s());
        return first;
    }
    if (progress) progress(to_string(PlanStage::ground_replan));
    const double left_s = std::max(0.0, p.time_limit_s - total.elapsed_s());
    common::StageTimes retry_prep;  // the ground rule's comfort grid and networks, when new
    try {
        ground_prep = acquire(*ground_, p, &retry_prep, cancel, false);
    } catch (const common::Cancelled&) {
        return cancelled();
    }
    PlanResult again =
        plan_with(*ground_, ground_prep, start, goal, p, left_s, cancel, progress, true);
    for (const auto& [stage, sec] : retry_prep.stages()) again.times.add(stage, sec);
    again.times.add(time_key(TimeKey::first_try),
                    first.times.get(time_key(TimeKey::total)) + sw.elapsed_s());
    again.times.add(time_key(TimeKey::total),
                    first.times.get(time_key(TimeKey::total)) + sw.elapsed_s());
    for (const auto& [stage, sec] : one_off.stages()) again.times.add(stage, sec);
    again.times.add(time_key(TimeKey::ground_check),
                    first.times.get(time_key(TimeKey::ground_check)));
    again.ground_replanned = true;
    return again;
}

// One try, as its list of stages: the ends, the route via trails, the direct route, the drivable
// stage.
PlanResult Planner::plan_with(PreparedMap& m, const PreparedTry& prep, const Pose& start,
                              const Pose& goal, const PlannerParams& p, double time_limit_s,
                              const std::atomic<bool>* cancel, const ProgressFn& progress,
                              bool retry) {
    PlanResult res;
    QueryCost qc = make_query_cost(p, builder_, classes());
    if (qc.pricing.cost != nullptr) {  // not uniform: cost_search on the grid's field
        qc.pricing.cost = &qc.cost;
        qc.pricing.field = prep.field.get();
        qc.pricing.comfort_field = prep.comfort_field.get();
        qc.pricing.comfort_parts = prep.comfort_parts.get();
    }
    const TryGrids grids{*prep.grid,         *prep.passages,       prep.comfort.get(),
                         prep.network.get(), prep.wavefront.get(), m.rule(),
                         prep.parts.get(),   prep.steep_free_parts};
    PreparedMap::Lease workspace(m, prep.generation);
    Try t(builder_, grids, workspace.get(), p, start, goal, time_limit_s, cancel, progress, retry,
          qc, res);
    if (t.cancelled()) return t.fail_cancelled();
    if (auto blocked = blocked_end(t)) return *blocked;
    if (ends_apart(t)) return no_route(t);  // no search can join them: say why at once
    if (p.use_trails && prep.network && prep.network->usable_count() > 0 && !route_via_trails(t))
        return t.fail_cancelled();
    if (t.cancelled()) return t.fail_cancelled();
    consider_direct(t);
    // A cancelled plan never returns a route, even when some search finished before the flag.
    if (t.cancelled()) return t.fail_cancelled();
    if (t.best.empty()) return no_route(t);
    res.route = t.to_route(t.best);
    if (p.drivable && !res.route.segments.empty()) {
        if (auto failed = drivable_stage(t)) return *failed;
    }
    return finish(t);
}

}  // namespace offroad::planner
