#include "offroad/route/metrics.hpp"

#include <algorithm>
#include <cmath>

#include "offroad/local/local_grid.hpp"

namespace offroad::route {

using geo::XY;

std::vector<XY> resample(const std::vector<XY>& poly, double step_m) {
    std::vector<XY> out;
    if (poly.empty()) return out;
    out.push_back(poly.front());
    double carry = 0.0;  // distance travelled since the last sample
    for (std::size_t i = 1; i < poly.size(); ++i) {
        const XY& a = poly[i - 1];
        const XY& b = poly[i];
        const double len = std::hypot(b.x - a.x, b.y - a.y);
        double t = step_m - carry;
        while (t <= len) {
            out.push_back({a.x + (b.x - a.x) * t / len, a.y + (b.y - a.y) * t / len});
            t += step_m;
        }
        carry = len - (t - step_m);
    }
    const XY& last = poly.back();
    if (std::hypot(out.back().x - last.x, out.back().y - last.y) > 1e-9) out.push_back(last);
    return out;
}

std::vector<double> curvatures(const std::vector<XY>& p) {
    std::vector<double> k;
    for (std::size_t i = 1; i + 1 < p.size(); ++i) {
        const double ax = p[i].x - p[i - 1].x;
        const double ay = p[i].y - p[i - 1].y;
        const double bx = p[i + 1].x - p[i].x;
        const double by = p[i + 1].y - p[i].y;
        const double la = std::hypot(ax, ay);
        const double lb = std::hypot(bx, by);
        if (la < 1e-12 || lb < 1e-12) continue;
        const double turn = std::atan2(ax * by - ay * bx, ax * bx + ay * by);
        k.push_back(turn / (0.5 * (la + lb)));
    }
    return k;
}

std::vector<double> route_curvatures(const Route& route, double step_m) {
    std::vector<double> k;
    for (const auto& run : route.direction_runs_m()) {
        const auto part = curvatures(resample(run, step_m));
        k.insert(k.end(), part.begin(), part.end());
    }
    return k;
}

namespace {

/// min(MOD, cap_m) of route points spacing_m apart: windows of about 4 caps of route (at least
/// 20 m), each with an exact (centre-to-centre) distance field padded by the cap, so every blocked
/// cell within the cap of a point is in the point's window.
double capped_mod_m(const std::vector<XY>& dense, double spacing_m, const map::IntermediateMap& map,
                    double cap_m) {
    double mod = cap_m;
    const double window_m = std::max(20.0, 4.0 * cap_m);
    const std::size_t chunk = static_cast<std::size_t>(window_m / spacing_m) + 1;
    for (std::size_t s = 0; s < dense.size(); s += chunk) {
        const std::size_t e = std::min(dense.size(), s + chunk);
        double x0 = dense[s].x, x1 = x0, y0 = dense[s].y, y1 = y0;
        for (std::size_t i = s; i < e; ++i) {
            x0 = std::min(x0, dense[i].x);
            x1 = std::max(x1, dense[i].x);
            y0 = std::min(y0, dense[i].y);
            y1 = std::max(y1, dense[i].y);
        }
        // MOD is a measure, not a check: centre-to-centre distances (within a cell of the truth).
        const auto g = local::cut_local_box(map, x0, y0, x1, y1, cap_m + map.cell_size_m(), false,
                                            search::CellDistance::centres);
        for (std::size_t i = s; i < e; ++i) {
            const XY l = g.to_local(dense[i]);
            mod = std::min(mod, static_cast<double>(g.distance_at(l.x, l.y)));
        }
    }
    return mod;
}

}  // namespace

RouteMetrics measure(const Route& route, const map::IntermediateMap& map, double step_m,
                     double mod_cap_m) {
    RouteMetrics m;
    m.length_m = route.length_m();
    m.cusps = route.cusps();
    const auto k = route_curvatures(route, step_m);
    if (!k.empty()) {
        double mean = 0.0;
        for (const double v : k) mean += v;
        mean /= static_cast<double>(k.size());
        double var = 0.0;
        for (const double v : k) {
            var += (v - mean) * (v - mean);
            m.max_abs_curvature = std::max(m.max_abs_curvature, std::abs(v));
        }
        m.csd = std::sqrt(var / static_cast<double>(k.size()));
    }
    const double spacing_m = std::min(step_m, map.cell_size_m());
    const auto dense = resample(route.polyline_m(), spacing_m);
    // MOD: first with a short cap (small windows: cheap), and only when no blocked cell is that
    // close to the route, again with the full cap. Either pass gives min(MOD, its cap) exactly.
    constexpr double kFirstCap_m = 3.0;
    m.mod_m = capped_mod_m(dense, spacing_m, map, std::min(kFirstCap_m, mod_cap_m));
    if (mod_cap_m > kFirstCap_m && m.mod_m >= kFirstCap_m)
        m.mod_m = capped_mod_m(dense, spacing_m, map, mod_cap_m);
    return m;
}

}  // namespace offroad::route
