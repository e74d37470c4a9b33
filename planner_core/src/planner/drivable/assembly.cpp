#include "offroad/planner/drivable/assembly.hpp"

#include <algorithm>
#include <cmath>

#include "offroad/planner/drivable/chunk_smoothing.hpp"
#include "offroad/route/metrics.hpp"

namespace offroad::planner::drivable {

using geo::XY;
using route::SegmentKind;

namespace {

/// Appends stretches and pieces to a list of flat points, walking the fillets in order.
class Flattener {
  public:
    Flattener(const Tagged& t, const std::vector<Fillet>& fillets) : t_(t), fillets_(fillets) {}

    /// The stretch [a, b] of the path (nothing when b - a <= 1e-9 m), fillets at its vertices.
    void stretch(double a, double b) {
        if (b - a <= 1e-9) return;
        add(t_.point_at(a), t_.kind[t_.segment_at(a)]);
        for (std::size_t i = 1; i + 1 < t_.pts.size(); ++i) {
            if (t_.s[i] <= a + 1e-9 || t_.s[i] >= b - 1e-9) continue;
            const SegmentKind k_in = t_.kind[i - 1];
            while (next_fillet_ < fillets_.size() && fillets_[next_fillet_].vertex < i)
                ++next_fillet_;
            if (next_fillet_ < fillets_.size() && fillets_[next_fillet_].vertex == i) {
                for (const auto& q : fillets_[next_fillet_].arc) add(q, k_in);
                flat_.back().kind = t_.kind[i];
            } else {
                add(t_.pts[i], t_.kind[i]);
            }
        }
        add(t_.point_at(b), t_.kind[t_.segment_at(b - 1e-9)]);
    }

    /// A solved piece's path; the point at its end takes the kind of the path after it.
    void piece(const Piece& s) {
        if (!flat_.empty() && dist_m(flat_.back().p, s.pts.front()) < 1e-9)
            flat_.back().kind = SegmentKind::hybrid_astar;
        for (std::size_t k = 0; k < s.pts.size(); ++k) {
            add(s.pts[k], SegmentKind::hybrid_astar);
            flat_.back().reverse = s.rev[k];
        }
        flat_.back().reverse = false;  // the path after the piece is driven forwards
        const double cursor = s.r.b;
        if (!flat_.empty())
            flat_.back().kind = t_.kind[t_.segment_at(std::min(cursor, t_.length() - 1e-9))];
    }

    std::vector<FlatPoint> take() { return std::move(flat_); }

  private:
    void add(const XY& pt, SegmentKind k) {
        if (!flat_.empty() && dist_m(flat_.back().p, pt) < 1e-9) return;
        flat_.push_back({pt, k, false});
    }

    const Tagged& t_;
    const std::vector<Fillet>& fillets_;
    std::size_t next_fillet_ = 0;
    std::vector<FlatPoint> flat_;
};

}  // namespace

std::vector<FlatPoint> flatten(const Tagged& t, const std::vector<Fillet>& fillets,
                               const std::vector<Piece>& pieces) {
    Flattener f(t, fillets);
    double cursor = 0.0;
    for (const auto& s : pieces) {  // sorted, disjoint, all solved
        f.stretch(cursor, s.r.a);
        f.piece(s);
        cursor = s.r.b;
    }
    f.stretch(cursor, t.length());
    return f.take();
}

void drop_close_points(std::vector<FlatPoint>& flat) {
    if (flat.size() <= 2) return;
    std::vector<FlatPoint> kept{flat.front()};
    for (std::size_t i = 1; i + 1 < flat.size(); ++i)
        if (dist_m(kept.back().p, flat[i].p) >= 0.02 || flat[i].reverse != kept.back().reverse)
            kept.push_back(flat[i]);
    if (kept.size() > 1 && dist_m(kept.back().p, flat.back().p) < 0.02) kept.pop_back();
    kept.push_back(flat.back());
    flat = std::move(kept);
}

route::Route to_segments(const std::vector<FlatPoint>& flat) {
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
    return out;
}

route::Route assemble_route(const Tagged& t, const std::vector<Fillet>& fillets,
                            const std::vector<Piece>& pieces, ChunkSmoother* post_smoother,
                            double chunk_m) {
    std::vector<FlatPoint> flat = flatten(t, fillets, pieces);
    if (post_smoother != nullptr) flat = smooth_between_pieces(flat, *post_smoother, chunk_m);
    drop_close_points(flat);
    return to_segments(flat);
}

bool curvature_within_bound(const route::Route& r, double rho) {
    const auto k = route::route_curvatures(r, 1.0);
    double kmax = 0.0;
    for (const double v : k) kmax = std::max(kmax, std::abs(v));
    return !(kmax > 1.15 / rho);
}

route::Route assemble_checked(const Tagged& t, const std::vector<Fillet>& fillets,
                              const std::vector<Piece>& pieces, ChunkSmoother* post_smoother,
                              double chunk_m, double rho, bool& smoothed) {
    smoothed = false;
    if (post_smoother != nullptr) {
        route::Route r = assemble_route(t, fillets, pieces, post_smoother, chunk_m);
        if (curvature_within_bound(r, rho)) {
            smoothed = true;
            return r;
        }
    }
    return assemble_route(t, fillets, pieces, nullptr, chunk_m);
}

}  // namespace offroad::planner::drivable
