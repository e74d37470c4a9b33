#include "offroad/map/crossings.hpp"

#include "offroad/map/rasterize.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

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

/// The distance from q to the polyline and the arc length of its nearest point there.
std::pair<double, double> nearest_on(const std::vector<XY>& polyline, const XY& q) {
    double best = std::numeric_limits<double>::infinity();
    double best_s = 0.0;
    double s = 0.0;
    for (std::size_t i = 0; i + 1 < polyline.size(); ++i) {
        const XY& a = polyline[i];
        const XY& b = polyline[i + 1];
        const double dx = b.x - a.x;
        const double dy = b.y - a.y;
        const double len2 = dx * dx + dy * dy;
        const double t =
            len2 > 0.0 ? std::clamp(((q.x - a.x) * dx + (q.y - a.y) * dy) / len2, 0.0, 1.0) : 0.0;
        const double d = std::hypot(a.x + t * dx - q.x, a.y + t * dy - q.y);
        if (d < best) {
            best = d;
            best_s = s + t * std::sqrt(len2);
        }
        s += std::sqrt(len2);
    }
    return {best, best_s};
}

}  // namespace

std::string_view to_string(StructureKind k) {
    switch (k) {
        case StructureKind::none:
            return "none";
        case StructureKind::bridge:
            return "bridge";
        case StructureKind::tunnel:
            return "tunnel";
        case StructureKind::level_crossing:
            return "level_crossing";
        case StructureKind::ford:
            return "ford";
        case StructureKind::gate:
            return "gate";
        case StructureKind::barrier:
            return "barrier_node";
    }
    return "none";
}

Rgba structure_colour(StructureKind k) {
    switch (k) {
        case StructureKind::none:
            return {0, 0, 0, 0};
        case StructureKind::bridge:
            return {255, 220, 0, 255};
        case StructureKind::tunnel:
            return {90, 60, 30, 200};
        case StructureKind::level_crossing:
            return {255, 255, 255, 255};
        case StructureKind::ford:
            return {0, 255, 255, 255};
        case StructureKind::gate:
            return {0, 200, 0, 255};
        case StructureKind::barrier:
            return {255, 0, 255, 255};
    }
    return {0, 0, 0, 0};
}

std::vector<MapStructure> map_structures(const MapBuilder& builder) {
    std::vector<MapStructure> out;
    for (const auto& f : builder.features()) {
        MapStructure s;
        s.width_m = f.width_m;
        if (f.barrier_node) {
            // `closed` on a barrier node: it leaves its way open (nothing painted).
            s.kind = f.closed ? StructureKind::gate : StructureKind::barrier;
            s.points = f.points;
        } else {
            const bool way = f.cls == FeatureClass::trail || f.cls == FeatureClass::road;
            const bool open_deck = way && f.bridge && !f.closed && !f.junction;
            const bool underground = way && f.underground && f.sealed;
            if (!open_deck && !underground) continue;
            if (f.ford)
                s.kind = StructureKind::ford;
            else if (f.level_crossing)
                s.kind = StructureKind::level_crossing;
            else if (f.tunnel)
                s.kind = StructureKind::tunnel;
            else
                s.kind = StructureKind::bridge;
            s.lines = f.lines;
        }
        out.push_back(std::move(s));
    }
    return out;
}

void paint_structures(const std::vector<MapStructure>& structures, const CellWindow& w,
                      double cell_size_m, std::span<std::uint8_t> out) {
    std::fill(out.begin(), out.end(), std::uint8_t{0});
    const int ww = w.c1 - w.c0;
    for (int k = 1; k < kStructureKindCount; ++k)
        for (const auto& s : structures) {
            if (static_cast<int>(s.kind) != k) continue;
            const double radius = std::max(0.5, s.width_m / 2.0 / cell_size_m);
            const SpanSink sink = [&](int r, int c0, int c1) {
                std::uint8_t* row = out.data() + static_cast<std::size_t>(r - w.r0) * ww - w.c0;
                for (int c = c0; c < c1; ++c) row[c] = static_cast<std::uint8_t>(k);
            };
            for (const auto& p : s.points) fill_capsule(p, p, radius, w, sink);
            for (const auto& line : s.lines)
                for (std::size_t i = 0; i + 1 < line.size(); ++i)
                    fill_capsule(line[i], line[i + 1], radius, w, sink);
        }
}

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
        const auto [best, best_s] = nearest_on(polyline_m, at);
        // A route over a tunnel does not use it: in it, the route passes both portals too.
        const auto near_route = [&](const XY& g) {
            return nearest_on(polyline_m, grid.grid_to_planning(g.x, g.y)).first <= reach;
        };
        if (f.underground &&
            !(near_route(f.lines.front().front()) && near_route(f.lines.front().back())))
            continue;
        if (best <= reach) out.push_back({kind_of(f), at, best_s});
    }
    std::sort(out.begin(), out.end(),
              [](const RouteCrossing& a, const RouteCrossing& b) { return a.along_m < b.along_m; });
    return out;
}

}  // namespace offroad::map
