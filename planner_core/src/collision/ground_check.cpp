#include "offroad/collision/ground_check.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "offroad/collision/ground_rule.hpp"
#include "offroad/map/intermediate_map.hpp"
#include "offroad/map/map_builder.hpp"
#include "offroad/map/rasterize.hpp"
#include "offroad/search/occupancy.hpp"

namespace offroad::collision {

namespace {

using geo::XY;

double segment_distance(const XY& p, const XY& a, const XY& b) {
    const double dx = b.x - a.x;
    const double dy = b.y - a.y;
    const double l2 = dx * dx + dy * dy;
    const double t =
        l2 > 0.0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / l2, 0.0, 1.0) : 0.0;
    return std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
}

bool blocking(map::FeatureClass c) {
    return c == map::FeatureClass::obstacle || c == map::FeatureClass::water ||
           c == map::FeatureClass::tree || c == map::FeatureClass::restricted;
}

/// Whether cell window w, grown by `pad` cells, contains point p (grid coordinates).
bool near(const map::CellWindow& w, const XY& p, double pad) {
    return p.x >= w.c0 - pad && p.x <= w.c1 + pad && p.y >= w.r0 - pad && p.y <= w.r1 + pad;
}

/// Distance in cells from p to a feature's true geometry (0 inside a polygon).
double feature_distance(const map::MapFeature& f, const XY& p, double cell_m) {
    double best = std::numeric_limits<double>::infinity();
    const double half = f.width_m / 2.0 / cell_m;
    for (const auto& q : f.points) best = std::min(best, std::hypot(p.x - q.x, p.y - q.y) - half);
    for (const auto& line : f.lines)
        for (std::size_t i = 0; i + 1 < line.size(); ++i)
            best = std::min(best, segment_distance(p, line[i], line[i + 1]) - half);
    for (const auto& poly : f.polygons) {
        if (poly.empty()) continue;
        bool inside = map::winding_number(poly.front(), p) != 0;
        for (std::size_t k = 1; k < poly.size() && inside; ++k)
            inside = map::winding_number(poly[k], p) == 0;
        if (inside) return 0.0;
        for (const auto& ring : poly)
            for (std::size_t i = 0; i < ring.size(); ++i)
                best = std::min(best, segment_distance(p, ring[i], ring[(i + 1) % ring.size()]));
    }
    return std::max(0.0, best);
}

}  // namespace

double distance_to_blocked_m(const map::IntermediateMap& m, const XY& p, double limit_m,
                             bool only_outside, map::CellClass* nearest) {
    const double s = m.cell_size_m();
    const int r = static_cast<int>(std::ceil(limit_m / s)) + 1;
    const int cx = static_cast<int>(std::floor(p.x));
    const int cy = static_cast<int>(std::floor(p.y));
    double best2 = limit_m * limit_m / (s * s);  // squared, in cells
    bool found = false;
    for (int y = cy - r; y <= cy + r; ++y) {
        const double ey = std::max({0.0, y - p.y, p.y - (y + 1)});
        if (ey * ey >= best2) continue;
        for (int x = cx - r; x <= cx + r; ++x) {
            const map::CellClass c = m.contains(x, y) ? m.at(x, y) : map::CellClass::outside;
            const bool geometry_free = c == map::CellClass::outside || c == map::CellClass::steep;
            if (only_outside ? !geometry_free : map::is_traversable(c)) continue;
            const double ex = std::max({0.0, x - p.x, p.x - (x + 1)});
            const double d2 = ex * ex + ey * ey;
            if (d2 < best2) {
                best2 = d2;
                found = true;
                if (nearest != nullptr) *nearest = c;
            }
        }
    }
    return found ? std::sqrt(best2) * s : std::max(limit_m, std::sqrt(best2) * s);
}

GroundCheck check_path(const std::vector<XY>& pts, const map::MapBuilder& builder,
                       const search::OccupancyGrid& ground_grid, double clearance_m) {
    GroundCheck out;
    const auto& m = builder.map();
    const auto& spec = m.grid();
    const double cell = spec.cell_size_m;
    const double step = sample_step_m(cell);
    const double need = clearance_m - kCheckTolerance_m;
    const double limit = clearance_m + cell;
    const double pad = clearance_m / cell + 2.0;  // cells around a feature that matter
    std::vector<const map::MapFeature*> blockers;
    std::vector<const map::MapFeature*> carvers;
    for (const auto& f : builder.features()) {
        if (blocking(f.cls))
            blockers.push_back(&f);
        else if (f.bridge)
            carvers.push_back(&f);
    }
    for (const auto& [id, f] : builder.user_areas())
        (f.cls == map::FeatureClass::passable ? carvers : blockers).push_back(&f);
    const auto on_ground = [&](const XY& g) {
        if (distance_to_blocked_m(m, g, limit) >= need) return true;
        if (builder.landcover() != nullptr) return false;  // its blocked cells have no geometry
        for (const auto* f : carvers)
            if (near(f->bounds, g, pad))
                return false;  // the cells decide where features are carved
        if (distance_to_blocked_m(m, g, limit, true) < need) return false;
        for (const auto* f : blockers)
            if (near(f->bounds, g, pad) && feature_distance(*f, g, cell) * cell < need)
                return false;
        return true;
    };
    const auto visit = [&](const XY& q) {
        const XY g = spec.planning_to_grid(q.x, q.y);
        if (ground_grid.free(static_cast<int>(std::floor(g.x)), static_cast<int>(std::floor(g.y))))
            return;
        ++out.measured;
        if (on_ground(g)) return;
        out.ok = false;
        out.worst_m = q;
    };
    // A segment whose every cell is free in the ground grid keeps the clearance as it is.
    const map::CellWindow all{-1, -1, ground_grid.width() + 1, ground_grid.height() + 1};
    const auto all_free = [&](const XY& a_m, const XY& b_m) {
        bool clear = true;
        map::fill_supercover(spec.planning_to_grid(a_m.x, a_m.y),
                             spec.planning_to_grid(b_m.x, b_m.y), all, [&](int r, int c0, int c1) {
                                 for (int c = c0; c < c1 && clear; ++c)
                                     clear = ground_grid.free(c, r);
                             });
        return clear;
    };
    if (pts.size() == 1) visit(pts.front());
    for (std::size_t i = 0; i + 1 < pts.size() && out.ok; ++i) {
        if (all_free(pts[i], pts[i + 1])) continue;
        const double len = std::hypot(pts[i + 1].x - pts[i].x, pts[i + 1].y - pts[i].y);
        const int n = std::max(1, static_cast<int>(std::ceil(len / step)));
        for (int k = i == 0 ? 0 : 1; k <= n && out.ok; ++k) {
            const double t = static_cast<double>(k) / n;
            visit({pts[i].x + t * (pts[i + 1].x - pts[i].x),
                   pts[i].y + t * (pts[i + 1].y - pts[i].y)});
        }
    }
    return out;
}

}  // namespace offroad::collision
