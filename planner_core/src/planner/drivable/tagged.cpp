#include "offroad/planner/drivable/tagged.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace offroad::planner::drivable {

using geo::XY;

double dist_m(const XY& a, const XY& b) {
    return std::hypot(b.x - a.x, b.y - a.y);
}

double wrap_angle(double a) {
    while (a > M_PI) a -= 2 * M_PI;
    while (a <= -M_PI) a += 2 * M_PI;
    return a;
}

bool trace_enabled() {
    static const bool trace = std::getenv("OFFROAD_TRACE_DRIVABLE") != nullptr;
    return trace;
}

void Tagged::push(const XY& p, route::SegmentKind k, bool on_sealed) {
    if (!pts.empty() && dist_m(pts.back(), p) < 1e-9) {
        kind.back() = k;
        sealed.back() = on_sealed ? 1 : 0;
        return;
    }
    pts.push_back(p);
    kind.push_back(k);
    sealed.push_back(on_sealed ? 1 : 0);
}

void Tagged::finish() {
    s.assign(pts.size(), 0.0);
    for (std::size_t i = 1; i < pts.size(); ++i) s[i] = s[i - 1] + dist_m(pts[i - 1], pts[i]);
}

std::size_t Tagged::segment_at(double a) const {
    const auto it = std::upper_bound(s.begin(), s.end(), a);
    std::size_t k = it == s.begin() ? 0 : static_cast<std::size_t>(it - s.begin()) - 1;
    return std::min(k, pts.size() - 2);
}

XY Tagged::point_at(double a) const {
    a = std::clamp(a, 0.0, length());
    const std::size_t k = segment_at(a);
    const double seg = s[k + 1] - s[k];
    const double t = seg > 0 ? (a - s[k]) / seg : 0.0;
    return {pts[k].x + t * (pts[k + 1].x - pts[k].x), pts[k].y + t * (pts[k + 1].y - pts[k].y)};
}

double Tagged::heading_at(double a) const {
    const std::size_t k = segment_at(std::clamp(a, 0.0, length()));
    return std::atan2(pts[k + 1].y - pts[k].y, pts[k + 1].x - pts[k].x);
}

Tagged tagged_from_route(const route::Route& r) {
    Tagged t;
    for (const auto& seg : r.segments)
        for (std::size_t i = 0; i < seg.points_m.size(); ++i)
            t.push(seg.points_m[i], seg.kind, seg.sealed);
    t.finish();
    return t;
}

}  // namespace offroad::planner::drivable
