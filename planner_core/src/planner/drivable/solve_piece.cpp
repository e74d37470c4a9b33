#include "offroad/planner/drivable/solve_piece.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "offroad/hybrid/cost_model.hpp"
#include "offroad/kinematics/corners.hpp"

namespace offroad::planner::drivable {

using geo::XY;

local::LocalGrid cut_slice(const map::IntermediateMap& map, const XY& q1, const XY& q2,
                           double offset_m, double h1_rad, search::CellDistance rule) {
    const auto sl = kinematics::slice_for(q1, q2, offset_m, offset_m, h1_rad);
    const Box box = bounds(sl.corners);
    return local::cut_local_box(map, box.x0, box.y0, box.x1, box.y1, 0.0,
                                /*border_is_obstacle=*/true, rule);
}

double stretch_berth_m(const Tagged& t, const Range& r, const local::LocalGrid& lg,
                       double proximity_m, double clearance_m) {
    const collision::LocalChecker local(lg, clearance_m);
    double berth = proximity_m;
    for (double sa = r.a; sa <= r.b && berth > clearance_m; sa += 0.1) {
        const XY l = lg.to_local(t.point_at(sa));
        if (lg.contains(l.x, l.y)) berth = std::min(berth, local.distance_m(l.x, l.y));
    }
    return berth;
}

hybrid::HybridResult search_with_berth(const hybrid::HybridRequest& req,
                                       const hybrid::HybridParams& hp, bool hard_first,
                                       double hard_margin_m, std::size_t hard_expansions) {
    hybrid::HybridResult hr;
    if (hard_first) {
        auto hard = req;
        hard.clearance_m = req.berth_m - hard_margin_m;
        auto hhp = hp;
        hhp.max_expansions = hard_expansions;
        hr = hybrid::hybrid_astar(hard, hhp);
        if (trace_enabled())
            std::fprintf(stderr, "drivable: hard berth %.2f m: %s %zu exp\n", hard.clearance_m,
                         std::string(hybrid::to_string(hr.status)).c_str(), hr.expansions);
    }
    if (hr.status != hybrid::HybridStatus::found) hr = hybrid::hybrid_astar(req, hp);
    return hr;
}

void merge_short_runs(const std::vector<XY>& pts, std::vector<bool>& rev) {
    for (std::size_t k = 0; k + 1 < pts.size();) {
        std::size_t e = k;
        double len = 0.0;
        while (e + 1 < pts.size() && rev[e] == rev[k]) {
            len += dist_m(pts[e], pts[e + 1]);
            ++e;
        }
        if (len < 0.05 && (k > 0 || e + 1 < pts.size())) {
            const bool dir = k > 0 ? rev[k - 1] : rev[e];
            for (std::size_t q = k; q < e; ++q) rev[q] = dir;
        }
        k = e;
    }
}

void drop_short_end_runs(std::vector<XY>& pts, std::vector<bool>& rev) {
    const std::size_t n = pts.size();
    if (n < 3) return;
    // The last run: segments k .. n-2 in one direction, after a run in the other.
    std::size_t k = n - 2;
    while (k > 0 && rev[k - 1] == rev[n - 2]) --k;
    double len = 0.0;
    for (std::size_t q = k; q + 1 < n; ++q) len += dist_m(pts[q], pts[q + 1]);
    if (k > 0 && len < 0.05) {
        pts.erase(pts.begin() + static_cast<std::ptrdiff_t>(k), pts.end() - 1);
        rev.erase(rev.begin() + static_cast<std::ptrdiff_t>(k), rev.end() - 1);
        rev.back() = false;  // the last point leaves nowhere: forwards, as take_path marks it
    }
    // The first run: segments 0 .. e-1 in one direction, before a run in the other.
    std::size_t e = 1;
    while (e + 1 < pts.size() && rev[e] == rev[0]) ++e;
    if (e + 1 >= pts.size()) return;  // one run
    len = 0.0;
    for (std::size_t q = 0; q < e; ++q) len += dist_m(pts[q], pts[q + 1]);
    if (len < 0.05) {
        pts.erase(pts.begin() + 1, pts.begin() + static_cast<std::ptrdiff_t>(e) + 1);
        rev.erase(rev.begin(), rev.begin() + static_cast<std::ptrdiff_t>(e));
    }
}

void extend_piece(Piece& pc, bool refused_detour, double extension_m, double total_m) {
    ++pc.level;
    if (!refused_detour) ++pc.infeasible;
    const double ext = extension_m * std::pow(2.0, pc.level - 1);
    pc.r = {std::max(0.0, pc.r.a - ext), std::min(total_m, pc.r.b + ext)};
}

namespace {

/// The ends of a piece: points and headings (planning frame).
struct PieceEnds {
    XY q1, q2;
    double h1, h2;
};

hybrid::HybridRequest request_in(const local::LocalGrid& lg, const PieceEnds& e,
                                 const PieceSearch& s) {
    hybrid::HybridRequest req;
    req.grid = &lg;
    const XY l1 = lg.to_local(e.q1);
    const XY l2 = lg.to_local(e.q2);
    req.start = {l1.x, l1.y, wrap_angle(lg.to_local_heading(e.h1))};
    req.goal = {l2.x, l2.y, wrap_angle(lg.to_local_heading(e.h2))};
    req.vehicle = s.params.vehicle;
    req.clearance_m = s.clearance_m;
    req.travel_cost = s.params.travel_cost;
    return req;
}

/// Whether a found path is refused as a detour (see DrivableParams::detour_levels): longer than
/// the shortest curve between the ends by more than the allowance; when the search minimised a
/// non-uniform travel cost, costlier than that curve (costed on the slice's ground, obstacles
/// ignored: CostModel::curve_cost_ignoring_obstacles) by more than the allowance x the curve's
/// mean cost per metre, so a longer path over faster ground is kept.
bool is_detour(const hybrid::HybridResult& hr, const hybrid::HybridRequest& req, const Piece& pc,
               const PieceSearch& s, const PieceEnds& e) {
    const DrivableParams& p = s.params;
    const double allowance_m = std::max(p.detour_min_m, p.detour_fraction * (pc.r.b - pc.r.a));
    if (!hr.cost_aware) {
        const double shortest =
            shortest_curve_m(p.vehicle, s.rho_m, {e.q1.x, e.q1.y, e.h1}, {e.q2.x, e.q2.y, e.h2});
        return hr.length_m > shortest + allowance_m;
    }
    const kinematics::Curve curve =
        p.vehicle.reverse ? kinematics::reeds_shepp_shortest(req.start, req.goal, s.rho_m)
                          : kinematics::dubins_shortest(req.start, req.goal, s.rho_m);
    const double len = curve.length_m();
    if (!curve.valid || !(len > 0.0)) return false;
    const double curve_cost =
        hybrid::CostModel(*req.grid, *req.travel_cost, hybrid::NetworkPricing::as_open)
            .curve_cost_ignoring_obstacles(curve);
    return hr.travel_cost > curve_cost + curve_cost / len * allowance_m;
}

/// The search parameters of a piece's try: short searches first (a piece whose ends sit in a
/// tight spot is solved sooner by extending it than by searching longer; each extension doubles
/// the allowance); the berth from obstacles is a preference that a piece which found no path
/// twice (a refused detour does not count), or a regrown slice, searches without.
hybrid::HybridParams params_for(const Piece& pc, int attempt, double left_s,
                                const DrivableParams& p) {
    auto hp = p.hybrid;
    hp.max_expansions = p.piece_expansions << pc.level;
    hp.time_limit_s = std::min(p.search_time_limit_s, left_s);
    if (pc.infeasible > 1 || attempt > 0) hp.proximity_m = 0.0;
    return hp;
}

void trace_search(const Piece& pc, const PieceEnds& e, double total, const local::LocalGrid& lg,
                  const hybrid::HybridResult& hr) {
    std::fprintf(stderr,
                 "drivable: piece [%.1f, %.1f] m of %.1f (level %d) at (%.1f, "
                 "%.1f, %.0f deg)->(%.1f, %.1f, %.0f deg) slice %dx%d: %s len %.1f %zu exp %.3f "
                 "s %s\n",
                 pc.r.a, pc.r.b, total, pc.level, e.q1.x, e.q1.y, e.h1 * 180.0 / M_PI, e.q2.x,
                 e.q2.y, e.h2 * 180.0 / M_PI, lg.width, lg.height,
                 std::string(hybrid::to_string(hr.status)).c_str(), hr.length_m, hr.expansions,
                 hr.seconds, hr.message.c_str());
}

void trace_blocked(const std::vector<XY>& pts, const collision::GridChecker& grid,
                   const local::LocalGrid& lg) {
    for (std::size_t k = 0; k < pts.size(); ++k) {
        const XY l = lg.to_local(pts[k]);
        if (!grid.point_free(pts[k]))
            std::fprintf(stderr, "  blocked point %zu/%zu (%.2f, %.2f) local dist %.3f\n", k,
                         pts.size(), pts[k].x, pts[k].y, lg.distance_at(l.x, l.y));
    }
}

/// The path of a found search in planning metres, with the direction of the segment leaving
/// each point (the last forwards), short runs merged, its ends exactly the piece's.
void take_path(Piece& pc, const hybrid::HybridResult& hr, const local::LocalGrid& lg,
               const PieceEnds& e) {
    pc.pts.clear();
    pc.rev.clear();
    for (std::size_t k = 0; k < hr.path.size(); ++k) {
        const auto& pp = hr.path[k];
        pc.pts.push_back(lg.to_planning({pp.x_m, pp.y_m}));
        pc.rev.push_back(k + 1 < hr.path.size() ? hr.path[k + 1].reverse : false);
    }
    drop_short_end_runs(pc.pts, pc.rev);
    merge_short_runs(pc.pts, pc.rev);
    pc.pts.front() = e.q1;
    pc.pts.back() = e.q2;
}

/// One try of a piece in a slice offset_m wide; `retry` is set when a larger slice may help.
PieceOutcome try_slice(Piece& pc, const PieceSearch& s, const PieceEnds& e, int attempt,
                       double offset_m, double left_s, bool& retry) {
    const DrivableParams& p = s.params;
    const auto lg = cut_slice(s.map, e.q1, e.q2, offset_m, e.h1, p.local_rule);
    auto req = request_in(lg, e, s);
    const auto hp = params_for(pc, attempt, left_s, p);
    if (hp.proximity_m > s.clearance_m)
        req.berth_m = stretch_berth_m(s.path, pc.r, lg, hp.proximity_m, s.clearance_m);
    const bool hard_first =
        pc.level == 0 && attempt == 0 && req.berth_m > s.clearance_m + p.hard_berth_margin_m;
    const auto hr = search_with_berth(req, hp, hard_first, p.hard_berth_margin_m,
                                      std::max<std::size_t>(1, p.piece_expansions / 4));
    if (trace_enabled()) trace_search(pc, e, s.path.length(), lg, hr);
    retry = false;
    if (hr.status == hybrid::HybridStatus::cancelled) return {PieceFailure::cancelled, "cancelled"};
    if (hr.status != hybrid::HybridStatus::found) {
        // The slice is regrown (paper) when the search ran out of states in it. A search
        // stopped by its limit would not do better in a larger slice either.
        retry = hr.status != hybrid::HybridStatus::limit;
        return {PieceFailure::search, std::string(hybrid::to_string(hr.status)) +
                                          (hr.message.empty() ? "" : ": " + hr.message)};
    }
    // A path far longer than the shortest curve between the ends (a loop round an obstacle the
    // piece is too short to swing wide of) is refused on the first tries: the extended piece
    // usually has a much shorter one. Later tries take any path.
    if (pc.level < p.detour_levels && is_detour(hr, req, pc, s, e))
        return {PieceFailure::detour, "detour"};
    take_path(pc, hr, lg, e);
    if (!s.grid.samples_free(pc.pts)) {
        if (trace_enabled()) trace_blocked(pc.pts, s.grid, lg);
        retry = true;
        return {PieceFailure::blocked,
                "Hybrid A* path enters a cell blocked in the clearance grid"};
    }
    pc.slice = {lg.width, lg.height};
    pc.length_m = hr.length_m;
    pc.solved = true;
    return {};
}

}  // namespace

PieceOutcome solve_piece(Piece& pc, const PieceSearch& s) {
    const DrivableParams& p = s.params;
    const PieceEnds e{s.path.point_at(pc.r.a), s.path.point_at(pc.r.b),
                      s.ends.pose_at(pc.r.a, false).theta_rad,
                      s.ends.pose_at(pc.r.b, true).theta_rad};
    double offset = std::max(p.slice_offset_cells * s.map.grid().cell_size_m, p.slice_min_offset_m);
    PieceOutcome last{PieceFailure::search, ""};  // no try at all (max_regrowths < 0)
    int regrowths = 0;
    for (int attempt = 0; attempt <= p.max_regrowths; ++attempt) {
        const double left = p.time_limit_s - s.budget.elapsed_s();
        if (left <= 0.0) {
            last = {PieceFailure::time_limit, "time limit of the drivable stage reached"};
            break;
        }
        if (attempt > 0) {
            ++regrowths;
            offset *= p.slice_growth;
        }
        bool retry = false;
        last = try_slice(pc, s, e, attempt, offset, left, retry);
        if (last.solved() || !retry) break;
    }
    last.regrowths = regrowths;
    return last;
}

}  // namespace offroad::planner::drivable
