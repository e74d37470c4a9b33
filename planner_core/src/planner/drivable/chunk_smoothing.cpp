#include "offroad/planner/drivable/chunk_smoothing.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "offroad/hybrid/cost_model.hpp"
#include "offroad/local/local_grid.hpp"
#include "offroad/smoothing/voronoi_field.hpp"

namespace offroad::planner::drivable {

using geo::XY;
using route::SegmentKind;

SmoothedChunk smooth_chunk(const map::IntermediateMap& map, const std::vector<XY>& chunk,
                           double rho, double clearance, const smoothing::SmootherParams& prm,
                           search::CellDistance rule, const terrain::TravelCost* cost) {
    const Box b = bounds(chunk);
    const auto lg =
        local::cut_local_box(map, b.x0, b.y0, b.x1, b.y1, prm.d_max_m + 2.0, true, rule);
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
    out.clear = collision::LocalChecker(lg, clearance).polyline_free(out.result.points_m);
    if (cost != nullptr) {
        const hybrid::CostModel model(lg, *cost);
        if (!model.uniform()) {
            out.costed = true;
            out.cost_before = model.polyline_cost(in.points_m);
            out.cost_after = model.polyline_cost(out.result.points_m);
        }
    }
    return out;
}

std::optional<std::vector<XY>> ChunkSmoother::smooth(const std::vector<XY>& chunk,
                                                     const Accept& accept, const char* label) {
    SmoothedChunk sc = smooth_chunk(map_, chunk, rho_m_, clearance_m_, prm_, rule_, cost_);
    // Under a non-uniform travel cost the smoothed chunk must not be dearer than the chunk.
    const bool ok = accept(sc) && (!sc.costed || sc.cost_after <= sc.cost_before) &&
                    grid_.samples_free(sc.points_m);
    if (trace_enabled()) {
        const auto& sr = sc.result;
        double len = 0.0;
        for (std::size_t k = 0; k + 1 < chunk.size(); ++k) len += dist_m(chunk[k], chunk[k + 1]);
        std::fprintf(stderr,
                     "%s: %.1f m %zu pts -> %zu, feasible %d maxk %.3f (max %.3f) clear %.2f "
                     "J %.3f->%.3f it %d %s\n",
                     label, len, chunk.size(), sc.points_m.size(), sr.feasible ? 1 : 0,
                     sr.max_abs_curvature, 1.0 / rho_m_, sr.min_clearance_m, sr.cost_before,
                     sr.cost_after, sr.iterations, ok ? "accepted" : "rejected");
    }
    if (!ok) {
        ++rejected_;
        return std::nullopt;
    }
    ++smoothed_;
    return std::move(sc.points_m);
}

namespace {

/// The original points of [a, b] of t with kind k for the segment leaving each, into u.
void emit_range(const Tagged& t, Tagged& u, double a, double b, SegmentKind k) {
    u.push(t.point_at(a), k);
    for (std::size_t v = 1; v + 1 < t.pts.size(); ++v)
        if (t.s[v] > a + 1e-9 && t.s[v] < b - 1e-9) u.push(t.pts[v], t.kind[v]);
    u.push(t.point_at(b), k);
}

/// The presmoothing's rule: the smoother lowered the cost and the result is clear in its grid.
bool presmooth_accepts(const SmoothedChunk& sc) {
    return sc.result.cost_after < sc.result.cost_before && sc.clear;
}

/// Presmooths the offroad run from vertex i to vertex j of t into u (see presmooth).
void presmooth_run(const Tagged& t, std::size_t i, std::size_t j, ChunkSmoother& smoother,
                   const collision::GridChecker* comfort, double chunk_m, Tagged& u) {
    const double a = t.s[i];
    const double b = t.s[j];
    const int n = std::max(1, static_cast<int>(std::ceil((b - a) / chunk_m - 1e-9)));
    for (int c = 0; c < n; ++c) {
        const double ca = a + (b - a) * c / n;
        const double cb = c + 1 == n ? b : a + (b - a) * (c + 1) / n;
        std::vector<XY> chunk{t.point_at(ca)};
        for (std::size_t v = i + 1; v < j; ++v)
            if (t.s[v] > ca + 1e-9 && t.s[v] < cb - 1e-9) chunk.push_back(t.pts[v]);
        chunk.push_back(t.point_at(cb));
        // A straight chunk at the comfort clearance gains nothing from smoothing.
        const bool straight_clear =
            chunk.size() == 2 && comfort != nullptr &&
            comfort->segment_free_cells(comfort->spec().planning_to_grid(chunk[0].x, chunk[0].y),
                                        comfort->spec().planning_to_grid(chunk[1].x, chunk[1].y));
        std::optional<std::vector<XY>> back;
        if (!straight_clear && cb - ca > 4.0 * smoother.params().spacing_m)
            back = smoother.smooth(chunk, presmooth_accepts, "presmooth");
        if (back) {
            for (std::size_t k = 0; k + 1 < back->size(); ++k)
                u.push((*back)[k], SegmentKind::smoothed);
        } else {
            emit_range(t, u, ca, cb, SegmentKind::offroad);  // its end is re-pushed next
        }
    }
}

}  // namespace

Tagged presmooth(const Tagged& t, ChunkSmoother& smoother, const collision::GridChecker* comfort,
                 double chunk_m) {
    Tagged u;
    std::size_t i = 0;
    while (i + 1 < t.pts.size()) {
        std::size_t j = i;
        while (j + 1 < t.pts.size() && t.kind[j] == t.kind[i]) ++j;
        if (t.kind[i] != SegmentKind::offroad) {
            for (std::size_t v = i; v < j; ++v) u.push(t.pts[v], t.kind[v]);
        } else {
            presmooth_run(t, i, j, smoother, comfort, chunk_m, u);
        }
        i = j;
    }
    u.push(t.pts.back(), t.kind.back());
    u.finish();
    return u;
}

namespace {

/// Whether the turn at b between a-b and b-c is within what the vehicle turns over half of
/// each segment (a zero-length segment makes no turn).
bool join_ok(const XY& a, const XY& b, const XY& c, double rho) {
    const double l1 = dist_m(a, b);
    const double l2 = dist_m(b, c);
    if (l1 < 1e-9 || l2 < 1e-9) return true;
    const double turn =
        std::abs(wrap_angle(std::atan2(c.y - b.y, c.x - b.x) - std::atan2(b.y - a.y, b.x - a.x)));
    return turn <= 0.5 * (l1 + l2) / rho + 1e-9;
}

/// The smoothed chunk flat[i..j] of smooth_between_pieces when it is accepted.
std::optional<std::vector<XY>> smooth_flat_chunk(const std::vector<FlatPoint>& flat, std::size_t i,
                                                 std::size_t j, double run, ChunkSmoother& smoother,
                                                 double chunk_m) {
    std::vector<XY> chunk;
    for (std::size_t k = i; k <= j; ++k) chunk.push_back(flat[k].p);
    // Long straight segments need no smoothing (and would make a huge region): skip them.
    const Box box = bounds(chunk);
    const bool small = std::max(box.x1 - box.x0, box.y1 - box.y0) <= 2.0 * chunk_m;
    if (!small || chunk.size() < 4 || !(run > 4.0 * smoother.params().spacing_m))
        return std::nullopt;
    const double rho = smoother.rho_m();
    // The joins with the unsmoothed neighbours must not turn sharper than the vehicle can (a
    // chunk may end on a vertex of the path).
    const auto accept = [&](const SmoothedChunk& sc) {
        const auto& back = sc.points_m;
        return sc.result.feasible && back.size() >= 2 &&
               (i == 0 || join_ok(flat[i - 1].p, back[0], back[1], rho)) &&
               (j + 1 >= flat.size() ||
                join_ok(back[back.size() - 2], back.back(), flat[j + 1].p, rho));
    };
    return smoother.smooth(chunk, accept, "smooth");
}

}  // namespace

std::vector<FlatPoint> smooth_between_pieces(const std::vector<FlatPoint>& flat,
                                             ChunkSmoother& smoother, double chunk_m) {
    if (flat.size() <= 3) return flat;
    std::vector<FlatPoint> out;
    std::size_t i = 0;
    while (i + 1 < flat.size()) {
        if (flat[i].kind == SegmentKind::hybrid_astar) {
            out.push_back(flat[i]);
            ++i;
            continue;
        }
        // A run of non-Hybrid segments from i, cut at chunk_m.
        std::size_t j = i;
        double run = 0.0;
        while (j + 1 < flat.size() && flat[j].kind != SegmentKind::hybrid_astar && run < chunk_m) {
            run += dist_m(flat[j].p, flat[j + 1].p);
            ++j;
        }
        if (const auto back = smooth_flat_chunk(flat, i, j, run, smoother, chunk_m)) {
            for (std::size_t k = 0; k + 1 < back->size(); ++k)
                out.push_back({(*back)[k], SegmentKind::smoothed, false});
        } else {
            for (std::size_t k = i; k < j; ++k) out.push_back(flat[k]);
        }
        i = j;
    }
    out.push_back(flat.back());
    return out;
}

}  // namespace offroad::planner::drivable
