#pragma once
// Dubins and Reeds–Shepp shortest curves of bounded curvature between two poses (paper §3.6).

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace offroad::kinematics {

/// A pose in a right-handed metric frame; theta counter-clockwise from +x.
struct Pose2 {
    double x_m = 0.0;
    double y_m = 0.0;
    double theta_rad = 0.0;
};

/// One point of a sampled path. `theta_rad` is the vehicle heading (also when it drives backwards),
/// wrapped to (-pi, pi]. `curvature` is d(theta)/ds of the piece that ends at this point (the first
/// point carries the first piece's), s the signed arc length, so it is the steering curvature
/// (positive = steering left, also in reverse); `reverse` tells whether that piece is driven
/// backwards.
struct PathPoint {
    double x_m = 0.0;
    double y_m = 0.0;
    double theta_rad = 0.0;
    double curvature = 0.0;
    bool reverse = false;
};

enum class CurveFamily { dubins, reeds_shepp };

/// Steering of one curve segment.
enum class SegmentKind { left, straight, right };

/// One segment: an arc of radius rho_m (left / right) or a straight. `length_m` is signed:
/// negative = driven backwards (Reeds–Shepp only).
struct CurveSegment {
    SegmentKind kind = SegmentKind::straight;
    double length_m = 0.0;
};

/// Angle wrapped to (-pi, pi].
double wrap_angle(double a_rad);

/// The pose reached from p after a signed arc length s (negative = backwards) at constant
/// curvature (1/m, positive = left): heading theta + curvature * s.
Pose2 advance(const Pose2& p, double curvature, double signed_length_m);

/// A shortest curve between two poses: up to five segments. Invalid (valid == false, no segments)
/// when rho_m <= 0 or an input is not finite.
struct Curve {
    CurveFamily family = CurveFamily::dubins;
    Pose2 start;
    Pose2 goal;
    double rho_m = 0.0;
    bool valid = false;
    std::array<CurveSegment, 5> segments{};
    int segment_count = 0;

    /// Total arc length (sum of |segment lengths|), metres; 0 when invalid.
    double length_m() const;
    /// The word, e.g. "L+S+R+" or "L+R-S-L-" (+ forwards, - backwards); "" when invalid.
    std::string word() const;
    /// The pose reached by integrating the segments from `start` (equals `goal` to rounding).
    Pose2 end_pose() const;
    /// Signed curvature of a segment (+1/rho left, -1/rho right, 0 straight).
    double curvature_of(const CurveSegment& s) const;

    /// Points along the curve: the first is `start` exactly, the last `goal` exactly (headings
    /// wrapped), every segment boundary (cusps included) is a point, consecutive points are at
    /// most step_m apart in arc length. A zero-length curve gives the single point `goal`.
    /// Empty when invalid. Throws std::invalid_argument when step_m is not > 0.
    std::vector<PathPoint> sample(double step_m) const;

    /// As sample(), but calls visit(const PathPoint&) for each point in order, stopping as soon
    /// as it returns false. Returns true when every point was visited and accepted (false when
    /// invalid). No allocation: used for collision checks.
    template <class Visit>
    bool visit(double step_m, Visit&& visit_point) const;

    /// As visit(), but visit_point returns a double: negative stops the walk (visit_skipping then
    /// returns false); r >= 0 lets the points within r metres of arc after this one go unvisited
    /// (the last point, `goal`, is always visited). A collision check whose distance field
    /// proves the next r metres clear uses it to skip samples without changing its answer.
    template <class Visit>
    bool visit_skipping(double step_m, Visit&& visit_point) const;
};

/// Shortest forward-only Dubins curve (words LSL, RSR, LSR, RSL, RLR, LRL; Shkel & Lumelsky),
/// minimum turning radius rho_m.
Curve dubins_shortest(const Pose2& a, const Pose2& b, double rho_m);
/// Shortest Reeds–Shepp curve (forwards and backwards; Reeds & Shepp 1990): the families CSC,
/// CCC, CCCC, CCSC, CCSCC with their time-flip, reflection and backwards variants (the paper's 48
/// words). Minimum turning radius rho_m.
Curve reeds_shepp_shortest(const Pose2& a, const Pose2& b, double rho_m);

/// Lengths only (same results as ...shortest(...).length_m(), faster: no endpoint verification,
/// no curve built); +infinity when rho_m <= 0. Used as search heuristics.
double dubins_length(const Pose2& a, const Pose2& b, double rho_m);
double reeds_shepp_length(const Pose2& a, const Pose2& b, double rho_m);

// --- implementation of the template ---

template <class Visit>
bool Curve::visit(double step_m, Visit&& visit_point) const {
    return visit_skipping(step_m, [&](const PathPoint& p) { return visit_point(p) ? 0.0 : -1.0; });
}

template <class Visit>
bool Curve::visit_skipping(double step_m, Visit&& visit_point) const {
    if (!(step_m > 0.0)) throw std::invalid_argument("Curve::sample: step_m must be > 0");
    if (!valid) return false;
    int first = -1;
    int last = -1;
    for (int k = 0; k < segment_count; ++k) {
        if (segments[static_cast<std::size_t>(k)].length_m != 0.0) {
            if (first < 0) first = k;
            last = k;
        }
    }
    if (first < 0) {
        const PathPoint g{goal.x_m, goal.y_m, wrap_angle(goal.theta_rad), 0.0, false};
        return visit_point(g) >= 0.0;
    }
    double skip_m = 0.0;  // arc length after the last visited point that needs no visit
    {
        const CurveSegment& s0 = segments[static_cast<std::size_t>(first)];
        const PathPoint p0{start.x_m, start.y_m, wrap_angle(start.theta_rad), curvature_of(s0), s0.length_m < 0.0};
        skip_m = visit_point(p0);
        if (skip_m < 0.0) return false;
    }
    Pose2 seg_start = start;
    for (int k = first; k <= last; ++k) {
        const CurveSegment& seg = segments[static_cast<std::size_t>(k)];
        if (seg.length_m == 0.0) continue;
        const double kappa = curvature_of(seg);
        const bool rev = seg.length_m < 0.0;
        const double n_real = std::ceil(std::abs(seg.length_m) / step_m - 1e-9);
        const int n = n_real < 1.0 ? 1 : static_cast<int>(n_real);
        const double spacing_m = std::abs(seg.length_m) / n;
        const Pose2 seg_end = advance(seg_start, kappa, seg.length_m);
        for (int i = 1; i <= n; ++i) {
            const bool final_point = i == n && k == last;
            skip_m -= spacing_m;
            if (skip_m >= 0.0 && !final_point) continue;
            PathPoint pt;
            if (final_point) {
                pt = {goal.x_m, goal.y_m, wrap_angle(goal.theta_rad), kappa, rev};
            } else {
                const Pose2 q = i == n ? seg_end : advance(seg_start, kappa, seg.length_m * i / n);
                pt = {q.x_m, q.y_m, wrap_angle(q.theta_rad), kappa, rev};
            }
            skip_m = visit_point(pt);
            if (skip_m < 0.0) return false;
        }
        seg_start = seg_end;
    }
    return true;
}

}  // namespace offroad::kinematics
