#include "offroad/planner/drivable.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "offroad/common/stats.hpp"
#include "offroad/kinematics/corners.hpp"
#include "offroad/local/local_grid.hpp"
#include "offroad/planner/shortcut.hpp"
#include "offroad/smoothing/voronoi_field.hpp"

namespace offroad::planner {

using geo::XY;
using route::SegmentKind;

namespace {

double dist(const XY& a, const XY& b) { return std::hypot(b.x - a.x, b.y - a.y); }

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

void merge(std::vector<Range>& r) {
    std::sort(r.begin(), r.end(), [](const Range& x, const Range& y) { return x.a < y.a; });
    std::vector<Range> out;
    for (const auto& x : r) {
        if (!out.empty() && x.a <= out.back().b + 1e-9) out.back().b = std::max(out.back().b, x.b);
        else out.push_back(x);
    }
    r = std::move(out);
}

double wrap(double a) {
    while (a > M_PI) a -= 2 * M_PI;
    while (a <= -M_PI) a += 2 * M_PI;
    return a;
}

bool clear_polyline(const search::OccupancyGrid& grid, const geo::GridSpec& spec, const std::vector<XY>& pts_m) {
    for (std::size_t i = 0; i + 1 < pts_m.size(); ++i) {
        const XY a = spec.planning_to_grid(pts_m[i].x, pts_m[i].y);
        const XY b = spec.planning_to_grid(pts_m[i + 1].x, pts_m[i + 1].y);
        if (!line_of_sight(grid, a, b)) return false;
    }
    return true;
}

/// Whether every point of the polyline, sampled every tenth of a cell, lies in a free cell.
bool clear_points(const search::OccupancyGrid& grid, const geo::GridSpec& spec, const std::vector<XY>& pts_m) {
    const double step = 0.1 * spec.cell_size_m;
    for (std::size_t i = 0; i + 1 < pts_m.size(); ++i) {
        const double len = dist(pts_m[i], pts_m[i + 1]);
        const int n = std::max(1, static_cast<int>(std::ceil(len / step)));
        for (int k = 0; k <= n; ++k) {
            const double t = static_cast<double>(k) / n;
            const XY q = spec.planning_to_grid(pts_m[i].x + t * (pts_m[i + 1].x - pts_m[i].x),
                                               pts_m[i].y + t * (pts_m[i + 1].y - pts_m[i].y));
            if (grid.blocked(static_cast<int>(std::floor(q.x)), static_cast<int>(std::floor(q.y)))) return false;
        }
    }
    return true;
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
        for (std::size_t i = 0; i < seg.points_m.size(); ++i)
            t.push(seg.points_m[i], seg.kind);
    if (t.pts.size() < 2) {
        res.error = "route has fewer than two distinct points";
        return res;
    }
    t.finish();
    const double total = t.length();
    const auto& spec = map.grid();
    common::Stopwatch sw;

    // 1. Pieces: corners the circle does not fit, the route's ends when their bearings differ from
    // the path, and (iteratively) fillets that would not fit or would collide.
    std::vector<Range> pieces;
    for (const auto& pc : kinematics::corner_pieces(t.pts, rho)) pieces.push_back({pc.s_start_m, pc.s_end_m});
    if (start_heading && std::abs(wrap(*start_heading - t.heading_at(0.0))) > p.heading_tolerance_rad) {
        const double dh = std::abs(wrap(*start_heading - t.heading_at(0.0)));
        pieces.push_back({0.0, std::min(total, rho / std::tan(std::max(1e-3, (M_PI - dh) / 2)) + rho)});
    }
    if (goal_heading && std::abs(wrap(*goal_heading - t.heading_at(total))) > p.heading_tolerance_rad) {
        const double dh = std::abs(wrap(*goal_heading - t.heading_at(total)));
        pieces.push_back({std::max(0.0, total - rho / std::tan(std::max(1e-3, (M_PI - dh) / 2)) - rho), total});
    }
    merge(pieces);
    // Fillets for the other vertices, checked for room inside their stretch and for collisions.
    struct Fillet {
        std::size_t vertex;
        std::vector<XY> arc;
    };
    std::vector<Fillet> fillets;
    for (int round = 0; round < 50; ++round) {
        fillets.clear();
        bool changed = false;
        for (std::size_t i = 1; i + 1 < t.pts.size(); ++i) {
            const double si = t.s[i];
            bool inside = false;
            double lo = 0.0;
            double hi = total;
            for (const auto& r : pieces) {
                if (si >= r.a - 1e-9 && si <= r.b + 1e-9) inside = true;
                if (r.b <= si) lo = std::max(lo, r.b);
                if (r.a >= si) hi = std::min(hi, r.a);
            }
            if (inside) continue;
            const auto c = kinematics::corner_at(t.pts[i - 1], t.pts[i], t.pts[i + 1], rho);
            if (std::abs(c.alpha_rad - M_PI) < 1e-9) continue;
            // Room: within the neighbouring vertices' halves (as the detector) and the stretch.
            const double room_in = std::min(si - lo, (si - t.s[i - 1]) * (i - 1 == 0 ? 1.0 : 0.5));
            const double room_out = std::min(hi - si, (t.s[i + 1] - si) * (i + 1 == t.pts.size() - 1 ? 1.0 : 0.5));
            bool ok = c.tangent_m <= room_in + 1e-9 && c.tangent_m <= room_out + 1e-9;
            Fillet f{i, {}};
            if (ok) {
                // Arc from q1 to q2 around the centre, the short way, every <= 0.25 m.
                const double a0 = std::atan2(c.q1.y - c.centre.y, c.q1.x - c.centre.x);
                const double a1 = std::atan2(c.q2.y - c.centre.y, c.q2.x - c.centre.x);
                const double sweep = wrap(a1 - a0);
                const int n = std::max(2, static_cast<int>(std::ceil(std::abs(sweep) * rho / 0.25)));
                for (int k = 0; k <= n; ++k) {
                    const double a = a0 + sweep * k / n;
                    f.arc.push_back({c.centre.x + rho * std::cos(a), c.centre.y + rho * std::sin(a)});
                }
                f.arc.front() = c.q1;
                f.arc.back() = c.q2;
                ok = clear_polyline(grid, spec, f.arc);
            }
            if (!ok) {
                pieces.push_back({std::max(0.0, si - std::max(c.tangent_m, 1.0)), std::min(total, si + std::max(c.tangent_m, 1.0))});
                changed = true;
                continue;
            }
            fillets.push_back(std::move(f));
        }
        if (!changed) break;
        merge(pieces);
    }
    res.stats.corner_s = sw.elapsed_s();
    res.stats.fillets = static_cast<int>(fillets.size());

    // 2. Hybrid A* on a dynamic slice for every piece.
    sw.restart();
    struct Solved {
        Range r;
        std::vector<XY> pts;
    };
    std::vector<Solved> solved;
    for (const auto& r : pieces) {
        ++res.stats.pieces;
        const XY q1 = t.point_at(r.a);
        const XY q2 = t.point_at(r.b);
        const double h1 = (r.a <= 1e-9 && start_heading) ? *start_heading : t.heading_at(r.a);
        const double h2 = (r.b >= total - 1e-9 && goal_heading) ? *goal_heading : t.heading_at(r.b - 1e-9);
        double offset = std::max(p.slice_offset_cells * spec.cell_size_m, p.slice_min_offset_m);
        bool done = false;
        std::string why;
        for (int attempt = 0; attempt <= p.max_regrowths && !done; ++attempt) {
            if (attempt > 0) {
                ++res.stats.regrowths;
                offset *= p.slice_growth;
            }
            // The paper's oriented slice, cut as its axis-aligned bounding box snapped to the map's
            // cells: the slice then holds exactly the map's cells and distances, so a pose that is
            // clear on the global path is clear in the slice too.
            const auto sl = kinematics::slice_for(q1, q2, offset, offset, h1);
            double x0 = sl.corners[0].x, x1 = x0, y0 = sl.corners[0].y, y1 = y0;
            for (const auto& cnr : sl.corners) {
                x0 = std::min(x0, cnr.x);
                x1 = std::max(x1, cnr.x);
                y0 = std::min(y0, cnr.y);
                y1 = std::max(y1, cnr.y);
            }
            const auto lg = local::cut_local_box(map, x0, y0, x1, y1, 0.0, /*border_is_obstacle=*/true);
            hybrid::HybridRequest req;
            req.grid = &lg;
            const XY l1 = lg.to_local(q1);
            const XY l2 = lg.to_local(q2);
            req.start = {l1.x, l1.y, wrap(lg.to_local_heading(h1))};
            req.goal = {l2.x, l2.y, wrap(lg.to_local_heading(h2))};
            req.vehicle = p.vehicle;
            req.clearance_m = clearance;
            const auto hr = hybrid::hybrid_astar(req, p.hybrid);
            if (hr.status != hybrid::HybridStatus::found) {
                why = std::string(hybrid::to_string(hr.status)) + (hr.message.empty() ? "" : ": " + hr.message);
                continue;
            }
            Solved s{r, {}};
            for (const auto& pp : hr.path) s.pts.push_back(lg.to_planning({pp.x_m, pp.y_m}));
            s.pts.front() = q1;
            s.pts.back() = q2;
            if (!clear_points(grid, spec, s.pts)) {
                why = "Hybrid A* path enters a cell blocked in the clearance grid";
                continue;
            }
            res.stats.slice_cells.emplace_back(lg.width, lg.height);
            res.stats.hybrid_length_m += hr.length_m;
            ++res.stats.hybrid_pieces;
            solved.push_back(std::move(s));
            done = true;
        }
        if (!done) {
            const auto ll = q1;
            char buf[160];
            std::snprintf(buf, sizeof buf, "no kinematically feasible path for the corner at (x %.1f m, y %.1f m)", ll.x, ll.y);
            res.error = buf + (why.empty() ? std::string() : " (" + why + ")");
            res.stats.hybrid_s = sw.elapsed_s();
            return res;
        }
    }
    res.stats.hybrid_s = sw.elapsed_s();

    // 3. Assemble: stretches with fillets between the solved pieces.
    sw.restart();
    std::size_t next_fillet = 0;
    double cursor = 0.0;
    auto add_points = [&](std::vector<std::pair<XY, SegmentKind>>& out, const XY& pt, SegmentKind k) {
        if (!out.empty() && dist(out.back().first, pt) < 1e-9) return;
        out.push_back({pt, k});
    };
    std::vector<std::pair<XY, SegmentKind>> flat;
    auto emit_stretch = [&](double a, double b) {
        if (b - a <= 1e-9) return;
        add_points(flat, t.point_at(a), t.kind[t.segment_at(a)]);
        for (std::size_t i = 1; i + 1 < t.pts.size(); ++i) {
            if (t.s[i] <= a + 1e-9 || t.s[i] >= b - 1e-9) continue;
            const SegmentKind k_in = t.kind[i - 1];
            while (next_fillet < fillets.size() && fillets[next_fillet].vertex < i) ++next_fillet;
            if (next_fillet < fillets.size() && fillets[next_fillet].vertex == i) {
                for (const auto& q : fillets[next_fillet].arc) add_points(flat, q, k_in);
                flat.back().second = t.kind[i];
            } else {
                add_points(flat, t.pts[i], t.kind[i]);
            }
        }
        add_points(flat, t.point_at(b), t.kind[t.segment_at(b - 1e-9)]);
    };
    for (const auto& s : solved) {
        emit_stretch(cursor, s.r.a);
        if (!flat.empty() && dist(flat.back().first, s.pts.front()) < 1e-9) flat.back().second = SegmentKind::hybrid_astar;
        for (const auto& q : s.pts) add_points(flat, q, SegmentKind::hybrid_astar);
        cursor = s.r.b;
        if (!flat.empty()) flat.back().second = t.kind[t.segment_at(std::min(cursor, total - 1e-9))];
    }
    emit_stretch(cursor, total);

    // 4. Smoothing of the stretches between Hybrid A* pieces, in chunks of at most smooth_chunk_m,
    // each with fixed ends and end headings; a chunk is replaced only when the smoother verified it.
    if (p.smooth && flat.size() > 3) {
        std::vector<std::pair<XY, SegmentKind>> out;
        std::size_t i = 0;
        while (i + 1 < flat.size()) {
            if (flat[i].second == SegmentKind::hybrid_astar) {
                out.push_back(flat[i]);
                ++i;
                continue;
            }
            // A run of non-Hybrid segments from i, cut at smooth_chunk_m.
            std::size_t j = i;
            double run = 0.0;
            while (j + 1 < flat.size() && flat[j].second != SegmentKind::hybrid_astar && run < p.smooth_chunk_m) {
                run += dist(flat[j].first, flat[j + 1].first);
                ++j;
            }
            std::vector<XY> chunk;
            for (std::size_t k = i; k <= j; ++k) chunk.push_back(flat[k].first);
            bool replaced = false;
            double bx0 = chunk[0].x, bx1 = bx0, by0 = chunk[0].y, by1 = by0;
            for (const auto& q : chunk) {
                bx0 = std::min(bx0, q.x);
                bx1 = std::max(bx1, q.x);
                by0 = std::min(by0, q.y);
                by1 = std::max(by1, q.y);
            }
            // Long straight segments need no smoothing (and would make a huge region): skip them.
            const bool small = std::max(bx1 - bx0, by1 - by0) <= 2.0 * p.smooth_chunk_m;
            if (small && chunk.size() >= 4 && run > 4.0 * p.smoother.spacing_m) {
                const auto lg = local::cut_local_box(map, bx0, by0, bx1, by1, p.smoother.d_max_m + 2.0, true);
                const auto field = smoothing::build_voronoi_field(lg, p.smoother.alpha, p.smoother.d_max_m);
                smoothing::SmoothInput in;
                for (const auto& q : chunk) in.points_m.push_back(lg.to_local(q));
                in.kappa_max = 1.0 / rho;
                in.clearance_m = clearance;
                const auto sr = smoothing::smooth_path(field, lg, in, p.smoother);
                if (sr.feasible) {
                    std::vector<XY> back;
                    for (const auto& q : sr.points_m) back.push_back(lg.to_planning(q));
                    back.front() = chunk.front();
                    back.back() = chunk.back();
                    if (clear_points(grid, spec, back)) {
                        for (std::size_t k = 0; k + 1 < back.size(); ++k) out.push_back({back[k], SegmentKind::smoothed});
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

    // 5. Segments by kind (a point's kind is that of the segment leaving it).
    route::Route out;
    for (std::size_t i = 0; i + 1 < flat.size(); ++i) {
        const SegmentKind k = flat[i].second;
        if (out.segments.empty() || out.segments.back().kind != k) {
            route::Segment seg;
            seg.kind = k;
            seg.points_m.push_back(flat[i].first);
            out.segments.push_back(std::move(seg));
        }
        out.segments.back().points_m.push_back(flat[i + 1].first);
    }
    res.stats.smoothing_s = sw.elapsed_s();
    res.route = std::move(out);
    res.ok = true;
    return res;
}

}  // namespace offroad::planner
