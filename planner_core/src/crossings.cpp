#include "offroad/map/crossings.hpp"

#include "offroad/map/rasterize.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace offroad::map {

namespace {

using geo::XY;

std::string kind_of(const MapFeature& f) {
    if (f.barrier_node) return f.barrier_node->kind;
    if (f.ford) return "ford";
    if (f.level_crossing) return "level_crossing";
    if (f.tunnel) return "tunnel";
    return "bridge";
}

}  // namespace

std::vector<RouteCrossing> route_crossings(const MapBuilder& builder,
                                           const std::vector<XY>& polyline_m) {
    std::vector<RouteCrossing> out;
    if (polyline_m.size() < 2) return out;
    const auto& grid = builder.frame().grid();
    double minx = std::numeric_limits<double>::infinity();
    double miny = minx;
    double maxx = -minx;
    double maxy = -minx;
    for (const auto& p : polyline_m) {
        minx = std::min(minx, p.x);
        miny = std::min(miny, p.y);
        maxx = std::max(maxx, p.x);
        maxy = std::max(maxy, p.y);
    }
    for (const auto& f : builder.features()) {
        // A deck on the surface, or a tunnel's way underground (sealed: in the network).
        const bool deck = (f.cls == FeatureClass::trail || f.cls == FeatureClass::road) &&
                          f.bridge && !f.junction && (!f.closed || (f.underground && f.sealed));
        // A barrier node is `closed` when it leaves its way open: a gate the vehicle passes.
        const bool gate = f.barrier_node && f.closed;
        if (!deck && !gate) continue;
        XY at;
        if (deck) {
            if (f.lines.empty() || f.lines.front().size() < 2) continue;
            const XY g = line_middle(f.lines.front()).at;
            at = grid.grid_to_planning(g.x, g.y);
        } else {
            if (f.points.empty()) continue;
            at = grid.grid_to_planning(f.points.front().x, f.points.front().y);
        }
        const double reach = f.width_m / 2.0 + 0.5;
        if (at.x < minx - reach || at.x > maxx + reach || at.y < miny - reach ||
            at.y > maxy + reach)
            continue;
        double best = std::numeric_limits<double>::infinity();
        double best_s = 0.0;
        double s = 0.0;
        for (std::size_t i = 0; i + 1 < polyline_m.size(); ++i) {
            const XY& a = polyline_m[i];
            const XY& b = polyline_m[i + 1];
            const double dx = b.x - a.x;
            const double dy = b.y - a.y;
            const double len2 = dx * dx + dy * dy;
            const double t =
                len2 > 0.0 ? std::clamp(((at.x - a.x) * dx + (at.y - a.y) * dy) / len2, 0.0, 1.0)
                           : 0.0;
            const double d = std::hypot(a.x + t * dx - at.x, a.y + t * dy - at.y);
            if (d < best) {
                best = d;
                best_s = s + t * std::sqrt(len2);
            }
            s += std::sqrt(len2);
        }
        if (best <= reach) out.push_back({kind_of(f), at, best_s});
    }
    std::sort(out.begin(), out.end(),
              [](const RouteCrossing& a, const RouteCrossing& b) { return a.along_m < b.along_m; });
    return out;
}

}  // namespace offroad::map
