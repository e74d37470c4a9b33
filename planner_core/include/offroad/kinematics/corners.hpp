#pragma once
// Corner detection (paper §3.5, eq. 3, Fig. 9) and dynamic map slicing (Fig. 10): which pieces of
// a polyline the vehicle cannot drive as they are, and the oriented rectangle of the map that
// Hybrid A* re-plans each piece in. Planning metres throughout.

#include <array>
#include <cstddef>
#include <vector>

#include "offroad/geo/frame.hpp"

namespace offroad::kinematics {

/// The turning circle of radius rho tangent to both legs of the vertex Q (between P and R).
struct Corner {
    std::size_t vertex = 0;  ///< index of Q in the polyline
    double alpha_rad = 0.0;  ///< interior angle RQP (pi = straight on, 0 = reversal)
    double s_m = 0.0;        ///< |QA| = rho / (sin(alpha/2) + eps), A the circle's centre
    double tangent_m = 0.0;  ///< |QQ1| = |QQ2| = s cos(alpha/2), the tangent points' distance
    geo::XY centre;          ///< A, on the bisector of the angle
    geo::XY q1;              ///< tangent point on QP
    geo::XY q2;              ///< tangent point on QR
    bool fits = true;        ///< Q1 and Q2 lie within the room each leg has for this corner
};

/// eq. 3 at Q with neighbours P and R. eps: the paper's small constant [1e-4].
Corner corner_at(const geo::XY& p, const geo::XY& q, const geo::XY& r, double rho_m, double eps = 1e-4);

/// A stretch of the polyline to re-plan: from arc length s_start to s_end (metres from the first
/// point), bounded by tangent points Q1 of its first flagged corner and Q2 of its last.
struct Piece {
    double s_start_m = 0.0;
    double s_end_m = 0.0;
    geo::XY start;           ///< Q1
    geo::XY end;             ///< Q2
    double start_heading_rad = 0.0;  ///< path tangent at Q1 (direction P -> Q)
    double end_heading_rad = 0.0;    ///< path tangent at Q2 (direction Q -> R)
    std::vector<std::size_t> corners;  ///< vertices it covers
};

/// Every corner whose turning circle does not fit: a leg shared with another corner offers each
/// of them half its length, a leg ending at the polyline's first or last point all of it.
/// Pieces that overlap or touch are merged. Corners that fit are left alone (a fillet arc of
/// radius rho drives them). Vertices where the path does not turn (alpha within 1e-9 of pi) are
/// ignored.
std::vector<Corner> detect_corners(const std::vector<geo::XY>& polyline, double rho_m);
std::vector<Piece> corner_pieces(const std::vector<geo::XY>& polyline, double rho_m);

/// The slice of Fig. 10 around a piece from s to t: u = (t - s)/|t - s|, v = (-u_y, u_x),
/// d1 = s + v dy - u dx, d2 = s - v dy - u dx, d3 = t - v dy + u dx, d4 = t + v dy + u dx.
/// When |t - s| < min_length_m, u is the given fallback direction (the path tangent).
struct Slice {
    std::array<geo::XY, 4> corners;  ///< d1, d2, d3, d4
    geo::XY origin;                  ///< d2: the local frame's (0, 0)
    double axis_rad = 0.0;           ///< direction of u
    double length_m = 0.0;           ///< |t - s| + 2 dx
    double width_m = 0.0;            ///< 2 dy
};
Slice slice_for(const geo::XY& s, const geo::XY& t, double dx_m, double dy_m, double fallback_axis_rad,
                double min_length_m = 1e-6);

}  // namespace offroad::kinematics
