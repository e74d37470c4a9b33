#include "offroad/kinematics/corners.hpp"

#include <algorithm>
#include <cmath>

namespace offroad::kinematics {

using geo::XY;

namespace {

double dist(const XY& a, const XY& b) { return std::hypot(b.x - a.x, b.y - a.y); }

XY unit(const XY& from, const XY& to) {
    const double d = dist(from, to);
    if (d <= 0.0) return {1.0, 0.0};
    return {(to.x - from.x) / d, (to.y - from.y) / d};
}

}  // namespace

Corner corner_at(const XY& p, const XY& q, const XY& r, double rho_m, double eps) {
    Corner c;
    const XY a = unit(q, p);  // Q -> P
    const XY b = unit(q, r);  // Q -> R
    const double cosang = std::clamp(a.x * b.x + a.y * b.y, -1.0, 1.0);
    c.alpha_rad = std::acos(cosang);
    const double half = c.alpha_rad / 2.0;
    c.s_m = rho_m / (std::sin(half) + eps);
    c.tangent_m = c.s_m * std::cos(half);
    // Bisector direction: a + b normalised (undefined for a straight line: then any normal).
    XY bis{a.x + b.x, a.y + b.y};
    const double bl = std::hypot(bis.x, bis.y);
    if (bl < 1e-12) bis = {-a.y, a.x};
    else bis = {bis.x / bl, bis.y / bl};
    c.centre = {q.x + c.s_m * bis.x, q.y + c.s_m * bis.y};
    c.q1 = {q.x + c.tangent_m * a.x, q.y + c.tangent_m * a.y};
    c.q2 = {q.x + c.tangent_m * b.x, q.y + c.tangent_m * b.y};
    return c;
}

std::vector<Corner> detect_corners(const std::vector<XY>& poly, double rho_m) {
    std::vector<Corner> out;
    const std::size_t n = poly.size();
    for (std::size_t i = 1; i + 1 < n; ++i) {
        Corner c = corner_at(poly[i - 1], poly[i], poly[i + 1], rho_m);
        c.vertex = i;
        if (std::abs(c.alpha_rad - M_PI) < 1e-9) continue;
        const double room_in = dist(poly[i - 1], poly[i]) * (i - 1 == 0 ? 1.0 : 0.5);
        const double room_out = dist(poly[i], poly[i + 1]) * (i + 1 == n - 1 ? 1.0 : 0.5);
        c.fits = c.tangent_m <= room_in && c.tangent_m <= room_out;
        if (!c.fits) out.push_back(c);
    }
    return out;
}

std::vector<Piece> corner_pieces(const std::vector<XY>& poly, double rho_m) {
    const auto corners = detect_corners(poly, rho_m);
    std::vector<double> s(poly.size(), 0.0);
    for (std::size_t i = 1; i < poly.size(); ++i) s[i] = s[i - 1] + dist(poly[i - 1], poly[i]);
    const double total = poly.empty() ? 0.0 : s.back();
    auto point_at = [&](double arc) {
        arc = std::clamp(arc, 0.0, total);
        const auto it = std::upper_bound(s.begin(), s.end(), arc);
        std::size_t k = it == s.begin() ? 0 : static_cast<std::size_t>(it - s.begin()) - 1;
        k = std::min(k, poly.size() - 2);
        const double seg = s[k + 1] - s[k];
        const double t = seg > 0.0 ? (arc - s[k]) / seg : 0.0;
        return std::make_pair(XY{poly[k].x + t * (poly[k + 1].x - poly[k].x), poly[k].y + t * (poly[k + 1].y - poly[k].y)},
                              std::atan2(poly[k + 1].y - poly[k].y, poly[k + 1].x - poly[k].x));
    };
    std::vector<Piece> pieces;
    for (const auto& c : corners) {
        const double a = std::max(0.0, s[c.vertex] - c.tangent_m);
        const double b = std::min(total, s[c.vertex] + c.tangent_m);
        if (!pieces.empty() && a <= pieces.back().s_end_m) {
            pieces.back().s_end_m = std::max(pieces.back().s_end_m, b);
            pieces.back().corners.push_back(c.vertex);
            continue;
        }
        Piece p;
        p.s_start_m = a;
        p.s_end_m = b;
        p.corners.push_back(c.vertex);
        pieces.push_back(p);
    }
    for (auto& p : pieces) {
        std::tie(p.start, p.start_heading_rad) = point_at(p.s_start_m);
        // The heading at the end: direction of the segment that contains s_end (just before it).
        std::tie(p.end, p.end_heading_rad) = point_at(std::max(p.s_start_m, p.s_end_m - 1e-9));
        p.end = point_at(p.s_end_m).first;
    }
    return pieces;
}

Slice slice_for(const XY& s, const XY& t, double dx_m, double dy_m, double fallback_axis_rad,
                double min_length_m) {
    Slice out;
    const double len = dist(s, t);
    XY u = len >= min_length_m ? XY{(t.x - s.x) / len, (t.y - s.y) / len}
                               : XY{std::cos(fallback_axis_rad), std::sin(fallback_axis_rad)};
    const XY v{-u.y, u.x};
    out.corners[0] = {s.x + v.x * dy_m - u.x * dx_m, s.y + v.y * dy_m - u.y * dx_m};
    out.corners[1] = {s.x - v.x * dy_m - u.x * dx_m, s.y - v.y * dy_m - u.y * dx_m};
    out.corners[2] = {t.x - v.x * dy_m + u.x * dx_m, t.y - v.y * dy_m + u.y * dx_m};
    out.corners[3] = {t.x + v.x * dy_m + u.x * dx_m, t.y + v.y * dy_m + u.y * dx_m};
    out.origin = out.corners[1];
    out.axis_rad = std::atan2(u.y, u.x);
    out.length_m = len + 2.0 * dx_m;
    out.width_m = 2.0 * dy_m;
    return out;
}

}  // namespace offroad::kinematics
