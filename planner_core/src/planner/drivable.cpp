#include "offroad/planner/drivable.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "offroad/collision/ground_rule.hpp"
#include "offroad/common/stats.hpp"
#include "offroad/kinematics/corners.hpp"
#include "offroad/kinematics/curves.hpp"
#include "offroad/local/local_grid.hpp"
#include "offroad/planner/shortcut.hpp"
#include "offroad/route/metrics.hpp"
#include "offroad/smoothing/voronoi_field.hpp"

namespace offroad::planner {

using geo::XY;
using route::SegmentKind;

namespace {

double dist(const XY& a, const XY& b) {
    return std::hypot(b.x - a.x, b.y - a.y);
}

/// The route as one polyline with the kind of the segment leaving each point.
struct Tagged {
    std::vector<XY> pts;
    std::vector<SegmentKind> kind;  // kind[i]: segment pts[i] -> pts[i+1]
    std::vector<double> s;          // arc length at each point

    void push(const XY& p, SegmentKind k) {
        if (!pts.empty() && dist(pts.back(), p) < 1e-9) {
            kind.back() = k;
            return;
        }
        pts.push_back(p);
        kind.push_back(k);
    }
    void finish() {
        s.assign(pts.size(), 0.0);
        for (std::size_t i = 1; i < pts.size(); ++i) s[i] = s[i - 1] + dist(pts[i - 1], pts[i]);
    }
    double length() const { return s.empty() ? 0.0 : s.back(); }
    /// Segment index containing arc length a (the later one at a vertex when `after`).
    std::size_t segment_at(double a) const {
        const auto it = std::upper_bound(s.begin(), s.end(), a);
        std::size_t k = it == s.begin() ? 0 : static_cast<std::size_t>(it - s.begin()) - 1;
        return std::min(k, pts.size() - 2);
    }
    XY point_at(double a) const {
        a = std::clamp(a, 0.0, length());
        const std::size_t k = segment_at(a);
        const double seg = s[k + 1] - s[k];
        const double t = seg > 0 ? (a - s[k]) / seg : 0.0;
        return {pts[k].x + t * (pts[k + 1].x - pts[k].x), pts[k].y + t * (pts[k + 1].y - pts[k].y)};
    }
    double heading_at(double a) const {
        const std::size_t k = segment_at(std::clamp(a, 0.0, length()));
        return std::atan2(pts[k + 1].y - pts[k].y, pts[k + 1].x - pts[k].x);
    }
};

struct Range {
    double a;
    double b;
};

/// Axis-aligned bounds of some points (a non-empty range of XY).
struct Box {
    double x0, y0, x1, y1;
};
template <class Points>
Box bounds(const Points& pts) {
    Box b{pts.begin()->x, pts.begin()->y, pts.begin()->x, pts.begin()->y};
    for (const XY& q : pts) {
        b.x0 = std::min(b.x0, q.x);
        b.x1 = std::max(b.x1, q.x);
        b.y0 = std::min(b.y0, q.y);
        b.y1 = std::max(b.y1, q.y);
    }
    return b;
}

/// A point of the assembled route with the kind and direction of the segment leaving it.
struct FlatPoint {
    XY p;
    SegmentKind kind;
    bool reverse;  // driven backwards (Reeds-Shepp pieces)
};

double wrap(double a) {
    while (a > M_PI) a -= 2 * M_PI;
    while (a <= -M_PI) a += 2 * M_PI;
    return a;
}

bool clear_polyline(const search::OccupancyGrid& grid, const geo::GridSpec& spec,
                    const std::vector<XY>& pts_m) {
    for (std::size_t i = 0; i + 1 < pts_m.size(); ++i) {
        const XY a = spec.planning_to_grid(pts_m[i].x, pts_m[i].y);
        const XY b = spec.planning_to_grid(pts_m[i + 1].x, pts_m[i + 1].y);
        if (!line_of_sight(grid, a, b)) return false;
    }
    return true;
}

/// Whether every point of the polyline, sampled every collision::sample_step_m, lies in a free
/// cell (the ground rule: within collision::kSampleTolerance_m of the clearance in between).
bool clear_points(const search::OccupancyGrid& grid, const geo::GridSpec& spec,
                  const std::vector<XY>& pts_m) {
    const double step = collision::sample_step_m(spec.cell_size_m);
    for (std::size_t i = 0; i + 1 < pts_m.size(); ++i) {
        const double len = dist(pts_m[i], pts_m[i + 1]);
        const int n = std::max(1, static_cast<int>(std::ceil(len / step)));
        for (int k = 0; k <= n; ++k) {
            const double t = static_cast<double>(k) / n;
            const XY q = spec.planning_to_grid(pts_m[i].x + t * (pts_m[i + 1].x - pts_m[i].x),
                                               pts_m[i].y + t * (pts_m[i + 1].y - pts_m[i].y));
            if (grid.blocked(static_cast<int>(std::floor(q.x)), static_cast<int>(std::floor(q.y))))
                return false;
        }
    }
    return true;
}

/// One smoothing chunk (planning metres) smoothed in a local grid cut around its bounding box:
/// the smoother's result, its points back in planning metres (ends exactly the chunk's), and
/// whether they are clear by the clearance in that grid.
struct SmoothedChunk {
    smoothing::SmoothResult result;
    std::vector<XY> points_m;
    bool clear = false;
};

SmoothedChunk smooth_chunk(const map::IntermediateMap& map, const std::vector<XY>& chunk,
                           double rho, double clearance, const smoothing::SmootherParams& prm,
                           search::CellDistance rule) {
    const Box b = bounds(chunk);
    const auto lg = local::cut_local_box(map, b.x0, b.y0, b.x1, b.y1, prm.d_max_m + 2.0, true, rule);
    const auto field = smoothing::build_voronoi_field(lg, prm.alpha, prm.d_max_m);
    smoothing::SmoothInput in;
    for (const auto& q : chunk) in.points_m.push_back(lg.to_local(q));
    in.kappa_max = 1.0 / rho;
    in.clearance_m = clearance;
    SmoothedChunk out;
    out.result = smoothing::smooth_path(field, lg, in, prm);
    for (const auto& q : out.result.points_m) out.points_m.push_back(lg.to_planning(q));
    out.points_m.front() = chunk.front();
    out.points_m.back() = chunk.back();
    out.clear = smoothing::path_clear(lg, out.result.points_m, clearance);
    return out;
}

}  // namespace

DrivableResult make_drivable(const route::Route& global, const map::IntermediateMap& map,
                             const search::OccupancyGrid& grid, std::optional<double> start_heading,
                             std::optional<double> goal_heading, const DrivableParams& p) {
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
    Tagged t;
    for (const auto& seg : global.segments)
        for (std::size_t i = 0; i < seg.points_m.size(); ++i) t.push(seg.points_m[i], seg.kind);
    if (t.pts.size() < 2) {
        res.error = "route has fewer than two distinct points";
        return res;
    }
    t.finish();
    const auto& spec = map.grid();
    common::Stopwatch sw;
    static const bool trace = std::getenv("OFFROAD_TRACE_DRIVABLE") != nullptr;

    // 0. Voronoi-field smoothing of the off-road stretches first (paper §3.7), in chunks of at
    // most smooth_chunk_m with fixed ends and end headings (joins inside straight segments keep
    // the path C1). The smoother pulls grid paths away from obstacles towards the Voronoi edges
    // and spreads their turns; a chunk is replaced only when the result is clear by the clearance
    // in the clearance grid. The corners, fillets and Hybrid A* pieces below then make the
    // result drivable whatever the smoother achieved for curvature.
    if (p.presmooth) {
        Tagged u;
        std::size_t i = 0;
        const auto emit_range = [&](double a, double b, SegmentKind k) {
            // The original points of [a, b] with kind k for the segment leaving each.
            u.push(t.point_at(a), k);
            for (std::size_t v = 1; v + 1 < t.pts.size(); ++v)
                if (t.s[v] > a + 1e-9 && t.s[v] < b - 1e-9) u.push(t.pts[v], t.kind[v]);
            u.push(t.point_at(b), k);
        };
        while (i + 1 < t.pts.size()) {
            std::size_t j = i;
            while (j + 1 < t.pts.size() && t.kind[j] == t.kind[i]) ++j;
            const double a = t.s[i];
            const double b = t.s[j];
            if (t.kind[i] != SegmentKind::offroad) {
                for (std::size_t v = i; v < j; ++v) u.push(t.pts[v], t.kind[v]);
                i = j;
                continue;
            }
            const int n =
                std::max(1, static_cast<int>(std::ceil((b - a) / p.smooth_chunk_m - 1e-9)));
            for (int c = 0; c < n; ++c) {
                const double ca = a + (b - a) * c / n;
                const double cb = c + 1 == n ? b : a + (b - a) * (c + 1) / n;
                std::vector<XY> chunk{t.point_at(ca)};
                for (std::size_t v = i + 1; v < j; ++v)
                    if (t.s[v] > ca + 1e-9 && t.s[v] < cb - 1e-9) chunk.push_back(t.pts[v]);
                chunk.push_back(t.point_at(cb));
                bool replaced = false;
                // A straight chunk at the comfort clearance gains nothing from smoothing.
                const bool straight_clear =
                    chunk.size() == 2 && p.comfort_grid != nullptr &&
                    line_of_sight(*p.comfort_grid, spec.planning_to_grid(chunk[0].x, chunk[0].y),
                                  spec.planning_to_grid(chunk[1].x, chunk[1].y));
                if (!straight_clear && cb - ca > 4.0 * p.smoother.spacing_m) {
                    const auto sc = smooth_chunk(map, chunk, rho, clearance, p.smoother, p.local_rule);
                    const auto& sr = sc.result;
                    const auto& back = sc.points_m;
                    const bool ok = sr.cost_after < sr.cost_before && sc.clear &&
                                    clear_points(grid, spec, back);
                    if (trace)
                        std::fprintf(
                            stderr, "presmooth: %.1f m %zu pts -> %zu, maxk %.3f J %.3f->%.3f %s\n",
                            cb - ca, chunk.size(), back.size(), sr.max_abs_curvature,
                            sr.cost_before, sr.cost_after, ok ? "accepted" : "rejected");
                    if (ok) {
                        for (std::size_t k = 0; k + 1 < back.size(); ++k)
                            u.push(back[k], SegmentKind::smoothed);
                        replaced = true;
                        ++res.stats.smoothed_stretches;
                    } else {
                        ++res.stats.smoothing_rejected;
                    }
                }
                if (!replaced)
                    emit_range(ca, cb, SegmentKind::offroad);  // its end is re-pushed next
            }
            i = j;
        }
        u.push(t.pts.back(), t.kind.back());
        u.finish();
        if (u.pts.size() >= 2) t = std::move(u);
        res.stats.smoothing_s += sw.elapsed_s();
        sw.restart();
    }
    const double total = t.length();

    // 1. Pieces: corners the circle does not fit, the route's ends when their bearings differ from
    // the path, and (iteratively) fillets that would not fit or would collide.
    struct Piece {
        Range r;
        int level = 0;       // how often it was extended along the path after a failure
        int infeasible = 0;  // of those failures, how many found no path (not a refused detour)
        bool solved = false;
        bool sized = false;     // its ends were fitted to its turn (see size_pieces)
        std::vector<XY> pts;    // the Hybrid A* path, planning metres, when solved
        std::vector<bool> rev;  // rev[i]: the path leaving pts[i] is driven backwards
        std::pair<int, int> slice{0, 0};
        double length_m = 0.0;
    };
    const auto piece_of = [](double a, double b) {
        Piece pc;
        pc.r = {a, b};
        return pc;
    };
    std::vector<Piece> pieces;
    for (const auto& pc : kinematics::corner_pieces(t.pts, rho))
        pieces.push_back(piece_of(pc.s_start_m, pc.s_end_m));
    if (start_heading &&
        std::abs(wrap(*start_heading - t.heading_at(0.0))) > p.heading_tolerance_rad) {
        const double dh = std::abs(wrap(*start_heading - t.heading_at(0.0)));
        pieces.push_back(
            piece_of(0.0, std::min(total, rho * std::min(3.0, 1.0 + std::tan(dh / 2)))));
    }
    if (goal_heading &&
        std::abs(wrap(*goal_heading - t.heading_at(total))) > p.heading_tolerance_rad) {
        const double dh = std::abs(wrap(*goal_heading - t.heading_at(total)));
        pieces.push_back(
            piece_of(std::max(0.0, total - rho * std::min(3.0, 1.0 + std::tan(dh / 2))), total));
    }
    // Sorts and merges overlapping or touching pieces; a merged piece is solved only if it is one
    // solved piece unchanged.
    const auto merge_pieces = [&]() {
        std::sort(pieces.begin(), pieces.end(),
                  [](const Piece& x, const Piece& y) { return x.r.a < y.r.a; });
        std::vector<Piece> out;
        for (auto& x : pieces) {
            if (!out.empty() && x.r.a <= out.back().r.b + 1e-9) {
                Piece& m = out.back();
                m.r.b = std::max(m.r.b, x.r.b);
                m.level = std::max(m.level, x.level);
                m.infeasible = std::max(m.infeasible, x.infeasible);
                m.solved = false;
                m.sized = false;
                m.pts.clear();
                m.rev.clear();
            } else {
                out.push_back(std::move(x));
            }
        }
        pieces = std::move(out);
    };
    merge_pieces();
    // Fillets for the other vertices, checked for room inside their stretch and for collisions.
    struct Fillet {
        std::size_t vertex;
        std::vector<XY> arc;
    };
    std::vector<Fillet> fillets;
    const auto make_fillets = [&]() {
        for (int round = 0; round < 50; ++round) {
            fillets.clear();
            bool changed = false;
            for (std::size_t i = 1; i + 1 < t.pts.size(); ++i) {
                const double si = t.s[i];
                bool inside = false;
                double lo = 0.0;
                double hi = total;
                for (const auto& pc : pieces) {
                    const Range& r = pc.r;
                    if (si >= r.a - 1e-9 && si <= r.b + 1e-9) inside = true;
                    if (r.b <= si) lo = std::max(lo, r.b);
                    if (r.a >= si) hi = std::min(hi, r.a);
                }
                if (inside) continue;
                const auto c = kinematics::corner_at(t.pts[i - 1], t.pts[i], t.pts[i + 1], rho);
                if (std::abs(c.alpha_rad - M_PI) < 1e-9) continue;
                // Room: within the neighbouring vertices' halves (as the detector) and the stretch.
                const double room_in =
                    std::min(si - lo, (si - t.s[i - 1]) * (i - 1 == 0 ? 1.0 : 0.5));
                const double room_out =
                    std::min(hi - si, (t.s[i + 1] - si) * (i + 1 == t.pts.size() - 1 ? 1.0 : 0.5));
                bool ok = c.tangent_m <= room_in + 1e-9 && c.tangent_m <= room_out + 1e-9;
                Fillet f{i, {}};
                if (ok) {
                    // Arc from q1 to q2 around the centre, the short way, every <= 0.25 m.
                    const double a0 = std::atan2(c.q1.y - c.centre.y, c.q1.x - c.centre.x);
                    const double a1 = std::atan2(c.q2.y - c.centre.y, c.q2.x - c.centre.x);
                    const double sweep = wrap(a1 - a0);
                    const int n =
                        std::max(2, static_cast<int>(std::ceil(std::abs(sweep) * rho / 0.25)));
                    for (int k = 0; k <= n; ++k) {
                        const double a = a0 + sweep * k / n;
                        f.arc.push_back(
                            {c.centre.x + rho * std::cos(a), c.centre.y + rho * std::sin(a)});
                    }
                    f.arc.front() = c.q1;
                    f.arc.back() = c.q2;
                    ok = clear_polyline(grid, spec, f.arc);
                }
                if (!ok) {
                    pieces.push_back(
                        piece_of(std::max(0.0, si - std::max(c.tangent_m, 1.0 * rho)),
                                 std::min(total, si + std::max(c.tangent_m, 1.0 * rho))));
                    changed = true;
                    continue;
                }
                fillets.push_back(std::move(f));
            }
            if (!changed) break;
            merge_pieces();
        }
    };

    // The poses at a piece's ends: the path's tangent, or the user's bearing at the route's ends.
    const auto pose_at = [&](double a, bool is_end) {
        const XY q = t.point_at(a);
        double h = 0.0;
        if (!is_end)
            h = (a <= 1e-9 && start_heading) ? *start_heading : t.heading_at(a);
        else
            h = (a >= total - 1e-9 && goal_heading) ? *goal_heading : t.heading_at(a - 1e-9);
        return kinematics::Pose2{q.x, q.y, h};
    };
    // The shortest curvature-bounded curve between two poses, obstacles ignored.
    const auto shortest_curve_m = [&](const kinematics::Pose2& a, const kinematics::Pose2& b) {
        return p.vehicle.reverse ? kinematics::reeds_shepp_length(a, b, rho)
                                 : kinematics::dubins_length(a, b, rho);
    };
    // A piece too short for the turn it makes (a sharp corner between close vertices, a bearing
    // against the path) would be solved by a loop: the shortest curve between its end poses is
    // far longer than the stretch. Its free ends move along the path, in steps of rho / 4 up to
    // 4 rho, to the first place where the curve's excess over the stretch is within 0.5 m of the
    // least excess found (or below 0.5 m). Obstacles are not looked at: this only sizes the
    // piece, Hybrid A* then finds the real path in it.
    const auto size_pieces = [&]() {
        bool changed = false;
        const auto excess = [&](double a, double b) {
            return shortest_curve_m(pose_at(a, false), pose_at(b, true)) - (b - a);
        };
        for (auto& pc : pieces) {
            if (pc.solved || pc.sized || pc.level > 0) continue;
            pc.sized = true;
            const int steps = 16;
            const double step = 0.25 * rho;
            std::vector<std::pair<Range, double>> cand;
            for (int k = 0; k <= steps; ++k) {
                const Range r{std::max(0.0, pc.r.a - k * step), std::min(total, pc.r.b + k * step)};
                cand.push_back({r, excess(r.a, r.b)});
                if (r.a <= 0.0 && r.b >= total) break;
            }
            double least = cand[0].second;
            for (const auto& c : cand) least = std::min(least, c.second);
            const double good = std::max(0.5, least + 0.5);
            for (const auto& c : cand) {
                if (c.second <= good) {
                    if (c.first.a < pc.r.a - 1e-9 || c.first.b > pc.r.b + 1e-9) {
                        pc.r = c.first;
                        changed = true;
                    }
                    break;
                }
            }
        }
        return changed;
    };

    // 2. Hybrid A* on a dynamic slice for every piece (paper §3.5): the slice grows by
    // slice_growth when Hybrid A* fails in it; when it still fails, the piece itself is extended
    // along the path (its ends move away from the tight spot, e.g. to both sides of a narrow
    // bridge) and the fillets are redone around it.
    common::Stopwatch budget;
    const auto solve = [&](Piece& pc, std::string& why) {
        const Range r = pc.r;
        const XY q1 = t.point_at(r.a);
        const XY q2 = t.point_at(r.b);
        const double h1 = pose_at(r.a, false).theta_rad;
        const double h2 = pose_at(r.b, true).theta_rad;
        double offset = std::max(p.slice_offset_cells * spec.cell_size_m, p.slice_min_offset_m);
        for (int attempt = 0; attempt <= p.max_regrowths; ++attempt) {
            const double left = p.time_limit_s - budget.elapsed_s();
            if (left <= 0.0) {
                why = "time limit of the drivable stage reached";
                return false;
            }
            if (attempt > 0) {
                ++res.stats.regrowths;
                offset *= p.slice_growth;
            }
            // The paper's oriented slice, cut as its axis-aligned bounding box snapped to the map's
            // cells: the slice then holds exactly the map's cells and distances, so a pose that is
            // clear on the global path is clear in the slice too.
            const auto sl = kinematics::slice_for(q1, q2, offset, offset, h1);
            const Box box = bounds(sl.corners);
            const auto lg = local::cut_local_box(map, box.x0, box.y0, box.x1, box.y1, 0.0,
                                                 /*border_is_obstacle=*/true, p.local_rule);
            hybrid::HybridRequest req;
            req.grid = &lg;
            const XY l1 = lg.to_local(q1);
            const XY l2 = lg.to_local(q2);
            req.start = {l1.x, l1.y, wrap(lg.to_local_heading(h1))};
            req.goal = {l2.x, l2.y, wrap(lg.to_local_heading(h2))};
            req.vehicle = p.vehicle;
            req.clearance_m = clearance;
            auto hp = p.hybrid;
            // Short searches first: a piece whose ends sit in a tight spot is solved sooner by
            // extending it than by searching longer; each extension doubles the allowance.
            hp.max_expansions = p.piece_expansions << pc.level;
            hp.time_limit_s = std::min(2.0, left);
            // The berth from obstacles is a preference: a piece that found no path twice (a
            // refused detour does not count) is searched for feasibility only.
            if (pc.infeasible > 1 || attempt > 0) hp.proximity_m = 0.0;
            if (hp.proximity_m > clearance) {
                // What the replaced stretch of path kept from obstacles: the analytic curve that
                // ends the search must keep as much (up to the proximity distance).
                double berth = hp.proximity_m;
                for (double sa = r.a; sa <= r.b && berth > clearance; sa += 0.1) {
                    const XY l = lg.to_local(t.point_at(sa));
                    if (lg.contains(l.x, l.y))
                        berth = std::min(berth, static_cast<double>(lg.distance_at(l.x, l.y)));
                }
                req.berth_m = berth;
            }
            // First try of a piece whose stretch kept a berth: that berth as a hard clearance (a
            // short search), so the new path keeps what the global route kept; then the berth as
            // a preference only.
            hybrid::HybridResult hr;
            if (pc.level == 0 && attempt == 0 && req.berth_m > clearance + p.hard_berth_margin_m) {
                auto hard = req;
                hard.clearance_m = req.berth_m - p.hard_berth_margin_m;
                auto hhp = hp;
                hhp.max_expansions = std::max<std::size_t>(1, p.piece_expansions / 4);
                hr = hybrid::hybrid_astar(hard, hhp);
                if (trace)
                    std::fprintf(stderr, "drivable: hard berth %.2f m: %s %zu exp\n",
                                 hard.clearance_m,
                                 std::string(hybrid::to_string(hr.status)).c_str(), hr.expansions);
            }
            if (hr.status != hybrid::HybridStatus::found) hr = hybrid::hybrid_astar(req, hp);
            if (trace)
                std::fprintf(stderr,
                             "drivable: piece [%.1f, %.1f] m of %.1f (level %d) at (%.1f, "
                             "%.1f)->(%.1f, %.1f) slice %dx%d: %s len %.1f %zu exp %.3f s %s\n",
                             r.a, r.b, total, pc.level, q1.x, q1.y, q2.x, q2.y, lg.width, lg.height,
                             std::string(hybrid::to_string(hr.status)).c_str(), hr.length_m,
                             hr.expansions, hr.seconds, hr.message.c_str());
            if (hr.status == hybrid::HybridStatus::cancelled) {
                why = "cancelled";
                return false;
            }
            if (hr.status != hybrid::HybridStatus::found) {
                why = std::string(hybrid::to_string(hr.status)) +
                      (hr.message.empty() ? "" : ": " + hr.message);
                // The slice is regrown (paper) when the search ran out of states in it.
                // A search stopped by its limit would not do better in a larger slice either.
                if (hr.status == hybrid::HybridStatus::limit) return false;
                continue;
            }
            // A path far longer than the shortest curve between the ends (a loop round an
            // obstacle the piece is too short to swing wide of) is refused on the first tries:
            // the extended piece usually has a much shorter one. Later tries take any path.
            if (pc.level < p.detour_levels) {
                const double shortest = shortest_curve_m({q1.x, q1.y, h1}, {q2.x, q2.y, h2});
                if (hr.length_m >
                    shortest + std::max(p.detour_min_m, p.detour_fraction * (r.b - r.a))) {
                    why = "detour";
                    return false;
                }
            }
            pc.pts.clear();
            pc.rev.clear();
            for (std::size_t k = 0; k < hr.path.size(); ++k) {
                const auto& pp = hr.path[k];
                pc.pts.push_back(lg.to_planning({pp.x_m, pp.y_m}));
                pc.rev.push_back(k + 1 < hr.path.size() ? hr.path[k + 1].reverse : false);
            }
            // A run in one direction shorter than 5 cm (a vanishing segment of a curve word) is
            // no manoeuvre: it takes its neighbour's direction, so that it makes no cusp.
            for (std::size_t k = 0; k + 1 < pc.pts.size();) {
                std::size_t e = k;
                double len = 0.0;
                while (e + 1 < pc.pts.size() && pc.rev[e] == pc.rev[k]) {
                    len += dist(pc.pts[e], pc.pts[e + 1]);
                    ++e;
                }
                if (len < 0.05 && (k > 0 || e + 1 < pc.pts.size())) {
                    const bool dir = k > 0 ? pc.rev[k - 1] : pc.rev[e];
                    for (std::size_t q = k; q < e; ++q) pc.rev[q] = dir;
                }
                k = e;
            }
            pc.pts.front() = q1;
            pc.pts.back() = q2;
            if (!clear_points(grid, spec, pc.pts)) {
                if (trace) {
                    for (std::size_t k = 0; k < pc.pts.size(); ++k) {
                        const XY g = spec.planning_to_grid(pc.pts[k].x, pc.pts[k].y);
                        const XY l = lg.to_local(pc.pts[k]);
                        if (grid.blocked(static_cast<int>(std::floor(g.x)),
                                         static_cast<int>(std::floor(g.y))))
                            std::fprintf(
                                stderr, "  blocked point %zu/%zu (%.2f, %.2f) local dist %.3f\n", k,
                                pc.pts.size(), pc.pts[k].x, pc.pts[k].y, lg.distance_at(l.x, l.y));
                    }
                }
                why = "Hybrid A* path enters a cell blocked in the clearance grid";
                continue;
            }
            pc.slice = {lg.width, lg.height};
            pc.length_m = hr.length_m;
            pc.solved = true;
            return true;
        }
        return false;
    };
    double corner_s = 0.0;
    double hybrid_s = 0.0;
    // A long chain of merged corners (a tree stand, a zig-zag) is one hard search; it is cut into
    // pieces of at most max_piece_m, joined in the middle of a path segment (where the path's
    // heading is well defined), each solved on its own. The pieces stay 1 um apart so that they
    // are not merged again; a piece that fails is extended into its neighbours as usual.
    const auto split_long = [&]() {
        if (!(p.max_piece_m > 0.0)) return;
        std::vector<Piece> out;
        for (auto& pc : pieces) {
            const double len = pc.r.b - pc.r.a;
            if (pc.solved || pc.level > 0 || len <= p.max_piece_m) {
                out.push_back(std::move(pc));
                continue;
            }
            const int n = static_cast<int>(std::ceil(len / p.max_piece_m));
            const std::size_t first = out.size();
            double a = pc.r.a;
            for (int k = 1; k < n; ++k) {
                const double target = pc.r.a + len * k / n;
                const std::size_t seg = t.segment_at(target);
                // Not within half a metre of a vertex (the heading must be the segment's).
                const double mid = (target - t.s[seg] >= 0.5 && t.s[seg + 1] - target >= 0.5)
                                       ? target
                                       : 0.5 * (t.s[seg] + t.s[seg + 1]);
                if (mid - a < 1.0 || pc.r.b - mid < 1.0) continue;
                out.push_back(piece_of(a, mid - 0.5e-6));
                a = mid + 0.5e-6;
            }
            out.push_back(piece_of(a, pc.r.b));
            for (std::size_t k = first; k < out.size(); ++k)
                out[k].sized = true;  // no re-growing into each other
        }
        pieces = std::move(out);
    };
    for (int round = 0;; ++round) {
        sw.restart();
        for (int fit = 0;; ++fit) {
            make_fillets();
            split_long();
            if (fit == 5 || !size_pieces()) break;
            merge_pieces();
        }
        corner_s += sw.elapsed_s();
        sw.restart();
        bool any_failed = false;
        for (auto& pc : pieces) {
            if (pc.solved) continue;
            ++res.stats.pieces;
            std::string why;
            if (solve(pc, why)) continue;
            any_failed = true;
            const bool whole = pc.r.a <= 1e-9 && pc.r.b >= total - 1e-9;
            if (why == "cancelled" || whole || pc.level >= p.max_extensions ||
                budget.elapsed_s() >= p.time_limit_s) {
                char buf[160];
                const XY q = t.point_at(0.5 * (pc.r.a + pc.r.b));
                std::snprintf(
                    buf, sizeof buf,
                    "no kinematically feasible path for the corner at (x %.1f m, y %.1f m)", q.x,
                    q.y);
                res.error = buf + (why.empty() ? std::string() : " (" + why + ")");
                res.stats.corner_s = corner_s;
                res.stats.hybrid_s = hybrid_s + sw.elapsed_s();
                return res;
            }
            ++pc.level;
            if (why != "detour") ++pc.infeasible;
            ++res.stats.extensions;
            const double ext = p.extension_m * std::pow(2.0, pc.level - 1);
            pc.r = {std::max(0.0, pc.r.a - ext), std::min(total, pc.r.b + ext)};
        }
        hybrid_s += sw.elapsed_s();
        if (!any_failed) break;
        merge_pieces();
    }
    res.stats.corner_s = corner_s;
    res.stats.hybrid_s = hybrid_s;
    res.stats.fillets = static_cast<int>(fillets.size());
    for (const auto& pc : pieces) {
        res.stats.slice_cells.push_back(pc.slice);
        res.stats.hybrid_length_m += pc.length_m;
        ++res.stats.hybrid_pieces;
    }

    // 3. Assemble: stretches with fillets between the solved pieces.
    sw.restart();
    std::size_t next_fillet = 0;
    double cursor = 0.0;
    auto add_points = [&](std::vector<FlatPoint>& out, const XY& pt, SegmentKind k) {
        if (!out.empty() && dist(out.back().p, pt) < 1e-9) return;
        out.push_back({pt, k, false});
    };
    std::vector<FlatPoint> flat;
    auto emit_stretch = [&](double a, double b) {
        if (b - a <= 1e-9) return;
        add_points(flat, t.point_at(a), t.kind[t.segment_at(a)]);
        for (std::size_t i = 1; i + 1 < t.pts.size(); ++i) {
            if (t.s[i] <= a + 1e-9 || t.s[i] >= b - 1e-9) continue;
            const SegmentKind k_in = t.kind[i - 1];
            while (next_fillet < fillets.size() && fillets[next_fillet].vertex < i) ++next_fillet;
            if (next_fillet < fillets.size() && fillets[next_fillet].vertex == i) {
                for (const auto& q : fillets[next_fillet].arc) add_points(flat, q, k_in);
                flat.back().kind = t.kind[i];
            } else {
                add_points(flat, t.pts[i], t.kind[i]);
            }
        }
        add_points(flat, t.point_at(b), t.kind[t.segment_at(b - 1e-9)]);
    };
    for (const auto& s : pieces) {  // sorted, disjoint, all solved
        emit_stretch(cursor, s.r.a);
        if (!flat.empty() && dist(flat.back().p, s.pts.front()) < 1e-9)
            flat.back().kind = SegmentKind::hybrid_astar;
        for (std::size_t k = 0; k < s.pts.size(); ++k) {
            add_points(flat, s.pts[k], SegmentKind::hybrid_astar);
            flat.back().reverse = s.rev[k];
        }
        flat.back().reverse = false;  // the path after the piece is driven forwards
        cursor = s.r.b;
        if (!flat.empty()) flat.back().kind = t.kind[t.segment_at(std::min(cursor, total - 1e-9))];
    }
    emit_stretch(cursor, total);

    // 4. Smoothing of the stretches between Hybrid A* pieces, in chunks of at most smooth_chunk_m,
    // each with fixed ends and end headings; a chunk is replaced only when the smoother verified
    // it.
    if (p.smooth && flat.size() > 3) {
        std::vector<FlatPoint> out;
        std::size_t i = 0;
        while (i + 1 < flat.size()) {
            if (flat[i].kind == SegmentKind::hybrid_astar) {
                out.push_back(flat[i]);
                ++i;
                continue;
            }
            // A run of non-Hybrid segments from i, cut at smooth_chunk_m.
            std::size_t j = i;
            double run = 0.0;
            while (j + 1 < flat.size() && flat[j].kind != SegmentKind::hybrid_astar &&
                   run < p.smooth_chunk_m) {
                run += dist(flat[j].p, flat[j + 1].p);
                ++j;
            }
            std::vector<XY> chunk;
            for (std::size_t k = i; k <= j; ++k) chunk.push_back(flat[k].p);
            bool replaced = false;
            // Long straight segments need no smoothing (and would make a huge region): skip them.
            const Box box = bounds(chunk);
            const bool small = std::max(box.x1 - box.x0, box.y1 - box.y0) <= 2.0 * p.smooth_chunk_m;
            if (small && chunk.size() >= 4 && run > 4.0 * p.smoother.spacing_m) {
                const auto sc = smooth_chunk(map, chunk, rho, clearance, p.smoother, p.local_rule);
                const auto& sr = sc.result;
                if (trace)
                    std::fprintf(stderr,
                                 "smooth: %zu pts %.1f m feasible %d maxk %.3f (max %.3f) clear "
                                 "%.2f J %.3f->%.3f it %d\n",
                                 chunk.size(), run, sr.feasible ? 1 : 0, sr.max_abs_curvature,
                                 1.0 / rho, sr.min_clearance_m, sr.cost_before, sr.cost_after,
                                 sr.iterations);
                if (sr.feasible) {
                    const auto& back = sc.points_m;
                    // The joins with the unsmoothed neighbours must not turn sharper than the
                    // vehicle can (a chunk may end on a vertex of the path).
                    const auto join_ok = [&](const XY& a, const XY& b, const XY& c) {
                        const double l1 = dist(a, b);
                        const double l2 = dist(b, c);
                        if (l1 < 1e-9 || l2 < 1e-9) return true;
                        const double turn = std::abs(wrap(std::atan2(c.y - b.y, c.x - b.x) -
                                                          std::atan2(b.y - a.y, b.x - a.x)));
                        return turn <= 0.5 * (l1 + l2) / rho + 1e-9;
                    };
                    const bool joins = back.size() >= 2 &&
                                       (i == 0 || join_ok(flat[i - 1].p, back[0], back[1])) &&
                                       (j + 1 >= flat.size() ||
                                        join_ok(back[back.size() - 2], back.back(), flat[j + 1].p));
                    if (joins && clear_points(grid, spec, back)) {
                        for (std::size_t k = 0; k + 1 < back.size(); ++k)
                            out.push_back({back[k], SegmentKind::smoothed, false});
                        replaced = true;
                        ++res.stats.smoothed_stretches;
                    }
                }
                if (!replaced) ++res.stats.smoothing_rejected;
            }
            if (!replaced)
                for (std::size_t k = i; k < j; ++k) out.push_back(flat[k]);
            i = j;
        }
        out.push_back(flat.back());
        flat = std::move(out);
    }

    // 5. Points closer than 2 cm to the previous one are dropped (a Dubins word's vanishing arc, a
    // fillet's end on a vertex): they carry no shape, and their direction is noise once the
    // route is written with ~1 cm precision. The ends stay exact.
    if (flat.size() > 2) {
        std::vector<FlatPoint> kept{flat.front()};
        for (std::size_t i = 1; i + 1 < flat.size(); ++i)
            if (dist(kept.back().p, flat[i].p) >= 0.02 || flat[i].reverse != kept.back().reverse)
                kept.push_back(flat[i]);
        if (kept.size() > 1 && dist(kept.back().p, flat.back().p) < 0.02) kept.pop_back();
        kept.push_back(flat.back());
        flat = std::move(kept);
    }
    // 6. Segments by kind (a point's kind is that of the segment leaving it).
    route::Route out;
    for (std::size_t i = 0; i + 1 < flat.size(); ++i) {
        const SegmentKind k = flat[i].kind;
        if (out.segments.empty() || out.segments.back().kind != k ||
            out.segments.back().reverse != flat[i].reverse) {
            route::Segment seg;
            seg.kind = k;
            seg.reverse = flat[i].reverse;
            seg.points_m.push_back(flat[i].p);
            out.segments.push_back(std::move(seg));
        }
        out.segments.back().points_m.push_back(flat[i + 1].p);
    }
    res.stats.smoothing_s += sw.elapsed_s();
    if (trace) {
        double s0 = 0.0;
        for (const auto& seg : out.segments) {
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
    res.route = std::move(out);
    res.ok = true;
    // Safety net for the optional smoothing after the pieces: measured as the route is judged
    // (resampled at 1 m), a curvature over 1.15 / rho_min means a smoothed chunk spoilt a join;
    // the route is then made again without that smoothing.
    if (p.smooth) {
        const auto k = route::route_curvatures(res.route, 1.0);
        double kmax = 0.0;
        for (const double v : k) kmax = std::max(kmax, std::abs(v));
        if (kmax > 1.15 / rho) {
            DrivableParams plain = p;
            plain.smooth = false;
            return make_drivable(global, map, grid, start_heading, goal_heading, plain);
        }
    }
    return res;
}

}  // namespace offroad::planner
