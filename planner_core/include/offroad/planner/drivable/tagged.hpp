#pragma once
// The drivable stage's view of a route: one polyline with the kind of each segment and the arc
// length at each point (Tagged), and the small geometry helpers the stage's steps share.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "offroad/geo/frame.hpp"
#include "offroad/route/route.hpp"

namespace offroad::planner::drivable {

/// Distance between two points (metres).
double dist_m(const geo::XY& a, const geo::XY& b);

/// The angle in (-pi, pi].
double wrap_angle(double a_rad);

/// Whether the OFFROAD_TRACE_DRIVABLE environment variable is set (traces go to stderr).
bool trace_enabled();

/// An interval [a, b] of arc length along the tagged path (metres).
struct Range {
    double a;
    double b;
};

/// Axis-aligned bounds of some points.
struct Box {
    double x0, y0, x1, y1;
};

/// The bounds of a non-empty range of XY.
template <class Points>
Box bounds(const Points& pts) {
    Box b{pts.begin()->x, pts.begin()->y, pts.begin()->x, pts.begin()->y};
    for (const geo::XY& q : pts) {
        b.x0 = std::min(b.x0, q.x);
        b.x1 = std::max(b.x1, q.x);
        b.y0 = std::min(b.y0, q.y);
        b.y1 = std::max(b.y1, q.y);
    }
    return b;
}

/// The route as one polyline with the kind of the segment leaving each point. Build it with
/// push() and then finish() (which computes the arc lengths); the queries need >= 2 points.
struct Tagged {
    std::vector<geo::XY> pts;
    std::vector<route::SegmentKind> kind;  ///< kind[i]: segment pts[i] -> pts[i+1]
    std::vector<std::uint8_t> sealed;      ///< sealed[i]: that segment is (route::Segment::sealed)
    std::vector<double> s;                 ///< arc length at each point (after finish())

    /// Appends p with the kind of the segment leaving it (and whether that segment is sealed); a
    /// point within 1e-9 m of the last one is not added again, it only gives the last point its
    /// kind k.
    void push(const geo::XY& p, route::SegmentKind k, bool on_sealed = false);
    /// Computes the arc lengths s.
    void finish();
    double length() const { return s.empty() ? 0.0 : s.back(); }
    /// Index of the segment containing arc length a: the later one at a vertex, the first one
    /// before the start and the last one at or after the end.
    std::size_t segment_at(double a) const;
    /// The point at arc length a (clamped to the path).
    geo::XY point_at(double a) const;
    /// The heading (radians, CCW from +x) of the segment containing arc length a (clamped): at a
    /// vertex the heading of the segment leaving it.
    double heading_at(double a) const;
};

/// The points of every segment of the route, in order, joined (see Tagged::push), finished.
Tagged tagged_from_route(const route::Route& r);

}  // namespace offroad::planner::drivable
