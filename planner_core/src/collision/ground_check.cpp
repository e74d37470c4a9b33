#include "offroad/collision/ground_check.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

// Boost.Geometry's buffer and overlay code trips GCC 12's -Wmaybe-uninitialized (false positives).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <boost/geometry.hpp>
#include <boost/geometry/geometries/box.hpp>
#include <boost/geometry/geometries/linestring.hpp>
#include <boost/geometry/geometries/multi_polygon.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>
#pragma GCC diagnostic pop

#include "offroad/collision/ground_rule.hpp"
#include "offroad/map/intermediate_map.hpp"
#include "offroad/map/map_builder.hpp"
#include "offroad/map/rasterize.hpp"
#include "offroad/map/tag_rules.hpp"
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

/// Whether the feature blocks on the ground (its class blocks and it is not on a bridge or
/// underground: map::on_ground).
bool blocking(const map::MapFeature& f) {
    return map::effect_of(f.cls).blocks && !f.closed && map::on_ground(f.cls, f.bridge, f.tunnel);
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

namespace bg = boost::geometry;
using BPoint = bg::model::d2::point_xy<double>;
using BPolygon = bg::model::polygon<BPoint>;
using BMulti = bg::model::multi_polygon<BPolygon>;
using BLine = bg::model::linestring<BPoint>;
using BBox = bg::model::box<BPoint>;

/// Points per full circle of the buffered lines and points; the buffer distance is divided by
/// cos(pi / n) so the polygon contains the true round buffer (distances never read long).
constexpr int kCirclePoints = 72;

/// Whether `carver` (a bridge or a passable area) clears cells of blocker class `blocker`
/// (map::carves, the rule map::MapBuilder paints by: bridges carve water, passable areas
/// obstacles, water, trees).
bool carves(const map::MapFeature& carver, map::FeatureClass blocker) {
    return map::carves(carver.cls, carver.bridge, carver.tunnel, blocker);
}

/// The true area of feature f (grid coordinates) that may lie in box b: its polygons clipped to
/// b (not for a bridge: a bridge is its line only), its points and the segments that reach b
/// buffered by half its width, as possibly overlapping polygons.
std::vector<BPolygon> area_near(const map::MapFeature& f, const BBox& b, double cell_m) {
    std::vector<BPolygon> out;
    const double half = f.width_m / 2.0 / cell_m;
    if (half > 0.0) {
        const bg::strategy::buffer::distance_symmetric<double> dist(half /
                                                                    std::cos(M_PI / kCirclePoints));
        const bg::strategy::buffer::side_straight side;
        const bg::strategy::buffer::join_round join(kCirclePoints);
        const bg::strategy::buffer::end_round end(kCirclePoints);
        const bg::strategy::buffer::point_circle circle(kCirclePoints);
        const auto reaches = [&](const XY& a, const XY& c) {
            return std::max(a.x, c.x) + half >= b.min_corner().x() &&
                   std::min(a.x, c.x) - half <= b.max_corner().x() &&
                   std::max(a.y, c.y) + half >= b.min_corner().y() &&
                   std::min(a.y, c.y) - half <= b.max_corner().y();
        };
        const auto add = [&](const auto& geometry) {
            BMulti piece;
            bg::buffer(geometry, piece, dist, side, join, end, circle);
            for (auto& poly : piece) out.push_back(std::move(poly));
        };
        for (const auto& q : f.points)
            if (reaches(q, q)) add(BPoint(q.x, q.y));
        for (const auto& line : f.lines)
            for (std::size_t i = 0; i + 1 < line.size(); ++i)
                if (reaches(line[i], line[i + 1]))
                    add(BLine{{line[i].x, line[i].y}, {line[i + 1].x, line[i + 1].y}});
    }
    if (f.bridge) return out;
    for (const auto& poly : f.polygons) {
        if (poly.empty()) continue;
        BPolygon bp;
        for (const auto& q : poly.front()) bg::append(bp.outer(), BPoint(q.x, q.y));
        bp.inners().resize(poly.size() - 1);
        for (std::size_t k = 1; k < poly.size(); ++k)
            for (const auto& q : poly[k]) bg::append(bp.inners()[k - 1], BPoint(q.x, q.y));
        bg::correct(bp);
        BMulti clipped;
        bg::intersection(bp, b, clipped);
        for (auto& piece : clipped) out.push_back(std::move(piece));
    }
    return out;
}

/// Takes from `rest` (pieces of a blocker of class cls, clipped to box) the true area of every
/// carver that clears that class and that `use` takes.
template <class Use>
void subtract_decks(std::vector<BPolygon>& rest, map::FeatureClass cls,
                    const std::vector<const map::MapFeature*>& carvers, const BBox& box,
                    double cell_m, const Use& use) {
    for (const auto* c : carvers) {
        if (rest.empty()) return;
        if (!carves(*c, cls) || !use(*c)) continue;
        for (const auto& deck : area_near(*c, box, cell_m)) {
            std::vector<BPolygon> next;
            for (const auto& piece : rest) {
                BMulti left;
                bg::difference(piece, deck, left);
                for (auto& l : left) next.push_back(std::move(l));
            }
            rest = std::move(next);
        }
    }
}

}  // namespace

struct BlockingArea::Impl {
    const map::MapBuilder* builder = nullptr;
    bool cells_only = false;  ///< land cover: the blocked cells' squares decide
    std::vector<BPolygon> area;
};

BlockingArea::BlockingArea(const map::MapBuilder& builder, const XY& min_g, const XY& max_g,
                           double reach_cells)
    : impl_(std::make_unique<Impl>()) {
    impl_->builder = &builder;
    impl_->cells_only = builder.landcover() != nullptr;
    if (impl_->cells_only) return;
    const double cell = builder.map().cell_size_m();
    const BBox box{{min_g.x - reach_cells, min_g.y - reach_cells},
                   {max_g.x + reach_cells, max_g.y + reach_cells}};
    const XY mid{0.5 * (min_g.x + max_g.x), 0.5 * (min_g.y + max_g.y)};
    // Half the box's diagonal: every point of the box is within it of mid.
    const double half = 0.5 * std::hypot(max_g.x - min_g.x, max_g.y - min_g.y) + reach_cells;
    std::vector<const map::MapFeature*> blockers;
    std::vector<const map::MapFeature*> carvers;
    const auto touches = [&](const map::MapFeature& f) { return near(f.bounds, mid, half + 1.0); };
    for (const auto& f : builder.features()) {
        if (!touches(f)) continue;
        if (blocking(f))
            blockers.push_back(&f);
        else if (f.bridge && !f.closed)  // a bridge closed to the vehicle carves nothing
            carvers.push_back(&f);
    }
    for (const auto& [id, f] : builder.user_areas())
        if (touches(f)) (f.cls == map::FeatureClass::passable ? carvers : blockers).push_back(&f);
    try {
        for (const auto* b : blockers) {
            std::vector<BPolygon> rest = area_near(*b, box, cell);
            subtract_decks(rest, b->cls, carvers, box, cell,
                           [](const map::MapFeature&) { return true; });
            for (auto& piece : rest) impl_->area.push_back(std::move(piece));
        }
    } catch (const std::exception&) {
        impl_->cells_only = true;  // a geometry Boost.Geometry cannot process: the cells decide
    }
}

BlockingArea::~BlockingArea() = default;
BlockingArea::BlockingArea(BlockingArea&&) noexcept = default;
BlockingArea& BlockingArea::operator=(BlockingArea&&) noexcept = default;

double BlockingArea::distance_m(const XY& p, double limit_m) const {
    const auto& m = impl_->builder->map();
    if (impl_->cells_only) return distance_to_blocked_m(m, p, limit_m);
    double best = distance_to_blocked_m(m, p, limit_m, true);  // outside the map, steep cells
    const double cell = m.cell_size_m();
    const BPoint q(p.x, p.y);
    for (const auto& piece : impl_->area) {
        if (best <= 0.0) break;
        best = std::min(best, bg::distance(q, piece) * cell);
    }
    return best;
}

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
            // Steep ground is a sampled field (the slope at each cell centre), not a feature with
            // an edge somewhere in the cell: its clearance is measured to the sample point.
            const bool sample = c == map::CellClass::steep;
            const double ex = sample ? x + 0.5 - p.x : std::max({0.0, x - p.x, p.x - (x + 1)});
            const double eyc = sample ? y + 0.5 - p.y : ey;
            const double d2 = ex * ex + eyc * eyc;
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
                       const search::OccupancyGrid& ground_grid, double clearance_m,
                       const std::function<bool(const XY&)>& off_surface) {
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
        if (blocking(f))
            blockers.push_back(&f);
        else if (f.bridge && !f.closed)  // a bridge closed to the vehicle carves nothing
            carvers.push_back(&f);
    }
    for (const auto& [id, f] : builder.user_areas())
        (f.cls == map::FeatureClass::passable ? carvers : blockers).push_back(&f);
    const auto carved = [&](const map::MapFeature& blocker, const XY& g) {
        for (const auto* c : carvers)
            if (carves(*c, blocker.cls) && near(c->bounds, g, pad)) return true;
        return false;
    };
    // Near a bridge or a passable area the blockers' true areas less the carvers' are made once
    // per tile of 16 m (a route over a long deck measures thousands of points there).
    const double tile = std::max(1.0, 16.0 / cell);
    std::map<std::pair<long, long>, BlockingArea> tiles;
    const auto carved_area = [&](const XY& g) -> const BlockingArea& {
        const std::pair<long, long> k{static_cast<long>(std::floor(g.x / tile)),
                                      static_cast<long>(std::floor(g.y / tile))};
        auto it = tiles.find(k);
        if (it == tiles.end()) {
            const XY lo{k.first * tile, k.second * tile};
            it = tiles
                     .emplace(k, BlockingArea(builder, lo, {lo.x + tile, lo.y + tile},
                                              limit / cell + 2.0))
                     .first;
        }
        return it->second;
    };
    const auto on_ground = [&](const XY& g) {
        if (distance_to_blocked_m(m, g, limit) >= need) return true;
        if (builder.landcover() != nullptr) return false;  // its blocked cells have no geometry
        if (distance_to_blocked_m(m, g, limit, true) < need) return false;
        bool any_carved = false;
        for (const auto* f : blockers) {
            if (!near(f->bounds, g, pad)) continue;
            if (carved(*f, g)) {
                any_carved = true;
                break;
            }
            if (feature_distance(*f, g, cell) * cell < need) return false;
        }
        return !any_carved || carved_area(g).distance_m(g, limit) >= need;
    };
    const auto visit = [&](const XY& q) {
        const XY g = spec.planning_to_grid(q.x, q.y);
        if (ground_grid.free(static_cast<int>(std::floor(g.x)), static_cast<int>(std::floor(g.y))))
            return;
        if (off_surface && off_surface(g)) return;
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
