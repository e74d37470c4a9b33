#include "offroad/planner/drivable.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "offroad/collision/checker.hpp"
#include "offroad/collision/ground_rule.hpp"
#include "offroad/common/stats.hpp"
#include "offroad/planner/drivable/assembly.hpp"
#include "offroad/planner/drivable/chunk_smoothing.hpp"
#include "offroad/planner/drivable/fillets.hpp"
#include "offroad/planner/drivable/pieces.hpp"
#include "offroad/planner/drivable/solve_piece.hpp"
#include "offroad/planner/drivable/tagged.hpp"
#include "offroad/route/metrics.hpp"

namespace offroad::planner {

using geo::XY;

namespace {

using drivable::Fillet;
using drivable::Piece;
using drivable::Tagged;

/// The inputs of the stage's steps after the checks of make_drivable (nothing owned).
struct StageInputs {
    const map::IntermediateMap& map;
    const collision::GridChecker& grid;
    const DrivableParams& p;
    double rho;
    double clearance;
    /// The stretches of the path in cells the grid blocks (narrow passages): sorted, disjoint.
    const std::vector<drivable::Range>& fixed;
};

/// The stretches of t whose points (sampled every 5 mm where a segment touches a blocked cell)
/// lie in cells the grid blocks —
/// the path's way through narrow passages — each from its last free sample before to its first
/// free sample after (moved off a vertex, so that a piece ending there takes the passage's
/// heading), and its sealed stretches (t.sealed), runs less than 4 cells + 2 m apart joined,
/// sorted and disjoint.
std::vector<drivable::Range> fixed_ranges(const Tagged& t, const search::OccupancyGrid& grid,
                                          const geo::GridSpec& spec) {
    std::vector<drivable::Range> out;
    const auto blocked = [&](double a) {
        const XY q = t.point_at(a);
        const XY g = spec.planning_to_grid(q.x, q.y);
        return grid.blocked(static_cast<int>(std::floor(g.x)), static_cast<int>(std::floor(g.y)));
    };
    const auto off_vertex = [&](double a, double dir) {
        for (const double s : t.s)
            if (std::abs(s - a) < 1e-6) return a + dir * 1e-4;
        return a;
    };
    double run_start = -1.0;  // the last free sample before a blocked run, when in one
    double last_free = 0.0;
    for (std::size_t i = 0; i + 1 < t.pts.size(); ++i) {
        const double len = t.s[i + 1] - t.s[i];
        // A segment whose cells are all free needs no samples but its ends; one that touches a
        // blocked cell is sampled every 5 mm, so that a cell corner it clips is not missed.
        const XY a = spec.planning_to_grid(t.pts[i].x, t.pts[i].y);
        const XY b = spec.planning_to_grid(t.pts[i + 1].x, t.pts[i + 1].y);
        const bool all_free = collision::segment_free_cells(grid, a, b);
        const int n = all_free ? 1 : std::max(1, static_cast<int>(std::ceil(len / 0.005)));
        for (int k = i == 0 ? 0 : 1; k <= n; ++k) {
            const double a = t.s[i] + len * k / n;
            if (blocked(a)) {
                if (run_start < 0.0) run_start = last_free;
            } else {
                if (run_start >= 0.0) {
                    out.push_back({off_vertex(run_start, 1.0), off_vertex(a, -1.0)});
                    run_start = -1.0;
                }
                last_free = a;
            }
        }
    }
    if (run_start >= 0.0) out.push_back({off_vertex(run_start, 1.0), t.length()});
    // The sealed stretches (route::Segment::sealed: tunnels, motorways), kept as they are too.
    for (std::size_t i = 0; i + 1 < t.pts.size(); ++i) {
        if (i >= t.sealed.size() || !t.sealed[i]) continue;
        const double a = t.s[i];
        std::size_t j = i;
        while (j + 1 < t.pts.size() && j < t.sealed.size() && t.sealed[j]) ++j;
        out.push_back({a + 1e-4, t.s[j] - 1e-4});
        i = j;
    }
    std::sort(out.begin(), out.end(),
              [](const drivable::Range& x, const drivable::Range& y) { return x.a < y.a; });
    // Runs a few cells apart are one passage (the grid frees cells in the middle of a deck):
    // no piece in between.
    const double join = 4.0 * spec.cell_size_m + 2.0;
    std::vector<drivable::Range> merged;
    for (const auto& r : out) {
        if (!merged.empty() && r.a - merged.back().b < join)
            merged.back().b = std::max(merged.back().b, r.b);
        else
            merged.push_back(r);
    }
    return merged;
}

/// The error of a piece that cannot be solved or extended any more.
std::string corner_error(const Tagged& t, const Piece& pc, const std::string& why) {
    char buf[160];
    const XY q = t.point_at(0.5 * (pc.r.a + pc.r.b));
    std::snprintf(buf, sizeof buf,
                  "no kinematically feasible path for the corner at (x %.1f m, y %.1f m)", q.x,
                  q.y);
    return buf + (why.empty() ? std::string() : " (" + why + ")");
}

/// Fillets for the vertices outside the pieces, long pieces cut and short ones sized to their
/// turn, until no piece grows (at most 6 rounds). Returns the fillets.
std::vector<Fillet> fit_pieces(const Tagged& t, const drivable::EndPoses& ends,
                               const StageInputs& st, std::vector<Piece>& pieces) {
    std::vector<Fillet> fillets;
    for (int fit = 0;; ++fit) {
        fillets = drivable::make_fillets(t, st.rho, st.grid, pieces);
        drivable::clamp_to_fixed(pieces, st.fixed);
        drivable::split_long(pieces, t, st.p.max_piece_m);
        const bool grew = drivable::size_pieces(pieces, ends, st.p.vehicle, st.rho);
        drivable::clamp_to_fixed(pieces, st.fixed);
        if (fit == 5 || !grew) break;
        drivable::merge_pieces(pieces);
    }
    return fillets;
}

enum class Round { solved, extended, failed };

/// Solves every unsolved piece; a piece that fails is extended along the path, unless the
/// search was cancelled, it covers the whole path, it was extended max_extensions times or the
/// time limit is used up (then res.error says which corner failed and why).
Round solve_round(const Tagged& t, const drivable::PieceSearch& search, std::vector<Piece>& pieces,
                  DrivableResult& res) {
    const DrivableParams& p = search.params;
    const double total = t.length();
    bool any_failed = false;
    for (auto& pc : pieces) {
        if (pc.solved) continue;
        ++res.stats.pieces;
        const auto o = drivable::solve_piece(pc, search);
        res.stats.regrowths += o.regrowths;
        if (o.solved()) continue;
        any_failed = true;
        const bool whole = pc.r.a <= 1e-9 && pc.r.b >= total - 1e-9;
        if (o.failure == drivable::PieceFailure::cancelled || whole ||
            pc.level >= p.max_extensions || search.budget.elapsed_s() >= p.time_limit_s) {
            res.error = corner_error(t, pc, o.why);
            return Round::failed;
        }
        drivable::extend_piece(pc, o.failure == drivable::PieceFailure::detour, p.extension_m,
                               total);
        ++res.stats.extensions;
    }
    return any_failed ? Round::extended : Round::solved;  // the caller clamps extended pieces
}

/// Steps 1-2: the pieces of t (merged), fitted and solved by Hybrid A* on dynamic slices (paper
/// §3.5), round after round: a piece that fails in every slice is extended along the path (its
/// ends move away from the tight spot, e.g. to both sides of a narrow bridge) and the fillets are
/// redone around it. Fills the piece and fillet stats (and res.error on failure).
bool place_pieces(const Tagged& t, const drivable::EndPoses& ends, const StageInputs& st,
                  std::vector<Piece>& pieces, std::vector<Fillet>& fillets, DrivableResult& res) {
    drivable::merge_pieces(pieces);
    const common::Stopwatch budget;
    const drivable::PieceSearch search{t,    ends,   st.map,       st.grid,
                                       st.p, st.rho, st.clearance, budget};
    double corner_s = 0.0;
    double hybrid_s = 0.0;
    common::Stopwatch sw;
    for (;;) {
        sw.restart();
        fillets = fit_pieces(t, ends, st, pieces);
        corner_s += sw.elapsed_s();
        sw.restart();
        const Round round = solve_round(t, search, pieces, res);
        hybrid_s += sw.elapsed_s();
        res.stats.corner_s = corner_s;
        res.stats.hybrid_s = hybrid_s;
        if (round == Round::failed) return false;
        if (round == Round::solved) break;
        drivable::clamp_to_fixed(pieces, st.fixed);  // extended into a passage: cut at its ends
        drivable::merge_pieces(pieces);
    }
    res.stats.fillets = static_cast<int>(fillets.size());
    for (const auto& pc : pieces) {
        res.stats.slice_cells.push_back(pc.slice);
        res.stats.hybrid_length_m += pc.length_m;
        ++res.stats.hybrid_pieces;
    }
    return true;
}

/// Trace: the segments of the route that pass within 1.6 m of a blocked cell centre.
void trace_close_segments(const route::Route& r, const map::IntermediateMap& map) {
    double s0 = 0.0;
    for (const auto& seg : r.segments) {
        route::Route one;
        one.segments.push_back(seg);
        const auto mm = route::measure(one, map, 0.2);
        if (mm.mod_m < 1.6)
            std::fprintf(stderr, "segment %s at %.1f m, %.1f m long: MOD %.2f\n",
                         std::string(route::to_string(seg.kind)).c_str(), s0, seg.length_m(),
                         mm.mod_m);
        s0 += seg.length_m();
    }
}

/// Step 0 (paper §3.7): Voronoi-field smoothing of the off-road stretches of t first; the
/// corners, fillets and Hybrid A* pieces then make the result drivable whatever the smoother
/// achieved for curvature.
void presmooth_path(Tagged& t, const StageInputs& st, DrivableResult& res) {
    std::optional<collision::GridChecker> comfort;
    if (st.p.comfort_grid != nullptr) comfort.emplace(*st.p.comfort_grid, st.map.grid());
    drivable::ChunkSmoother smoother(st.map, st.grid, st.rho, st.clearance, st.p.smoother,
                                     st.p.local_rule, st.p.travel_cost);
    Tagged u = drivable::presmooth(t, smoother, comfort ? &*comfort : nullptr, st.p.smooth_chunk_m);
    if (u.pts.size() >= 2) t = std::move(u);
    res.stats.smoothed_stretches += smoother.smoothed();
    res.stats.smoothing_rejected += smoother.rejected();
}

/// params with the stage's budget raised to its floor: max(time_limit_s, min_time_limit_s).
DrivableParams with_budget_floor(const DrivableParams& params) {
    DrivableParams p = params;
    p.time_limit_s = std::max(params.time_limit_s, params.min_time_limit_s);
    return p;
}

}  // namespace

DrivableResult make_drivable(const route::Route& global, const map::IntermediateMap& map,
                             const search::OccupancyGrid& grid, std::optional<double> start_heading,
                             std::optional<double> goal_heading, const DrivableParams& params) {
    const DrivableParams p = with_budget_floor(params);
    DrivableResult res;
    const double rho = p.vehicle.min_turning_radius_m();
    const double clearance = p.clearance_m >= 0.0 ? p.clearance_m : p.vehicle.clearance_m();
    if (global.empty()) {
        res.error = "empty route";
        return res;
    }
    if (rho <= 0.0) {  // turns on the spot: corners are stops, the polyline is drivable as it is
        res.ok = true;
        res.route = global;
        return res;
    }
    Tagged t = drivable::tagged_from_route(global);
    if (t.pts.size() < 2) {
        res.error = "route has fewer than two distinct points";
        return res;
    }
    const collision::GridChecker checker(grid, map.grid(), p.passages);
    const std::vector<drivable::Range> fixed = fixed_ranges(t, grid, map.grid());
    if (drivable::trace_enabled())
        for (const auto& f : fixed) {
            const XY a = t.point_at(f.a);
            const XY b = t.point_at(f.b);
            std::fprintf(stderr, "drivable: fixed [%.2f, %.2f] m (%.2f, %.2f) -> (%.2f, %.2f)\n",
                         f.a, f.b, a.x, a.y, b.x, b.y);
        }
    const StageInputs st{map, checker, p, rho, clearance, fixed};
    common::Stopwatch sw;
    if (p.presmooth) {
        presmooth_path(t, st, res);
        res.stats.smoothing_s += sw.elapsed_s();
    }
    const drivable::EndPoses ends{t, start_heading, goal_heading};
    std::vector<Piece> pieces =
        drivable::detect_pieces(t, rho, start_heading, goal_heading, p.heading_tolerance_rad);
    drivable::clamp_to_fixed(pieces, fixed);
    std::vector<Fillet> fillets;
    if (!place_pieces(t, ends, st, pieces, fillets, res)) return res;

    // Steps 3-6: assembly, with the optional smoothing of the stretches between the pieces kept
    // only when the route keeps the curvature bound (else assembled again without it).
    sw.restart();
    drivable::ChunkSmoother post(map, checker, rho, clearance, p.smoother, p.local_rule,
                                 p.travel_cost);
    bool smoothed = false;
    res.route = drivable::assemble_checked(t, fillets, pieces, p.smooth ? &post : nullptr,
                                           p.smooth_chunk_m, rho, smoothed);
    if (smoothed) {
        res.stats.smoothed_stretches += post.smoothed();
        res.stats.smoothing_rejected += post.rejected();
    } else if (p.smooth && drivable::trace_enabled()) {
        std::fprintf(stderr,
                     "drivable: curvature over 1.15 / rho after smoothing: assembled "
                     "again without it\n");
    }
    res.stats.smoothing_s += sw.elapsed_s();
    if (drivable::trace_enabled()) trace_close_segments(res.route, map);
    res.ok = true;
    return res;
}

}  // namespace offroad::planner
