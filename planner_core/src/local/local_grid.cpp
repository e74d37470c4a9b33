#include "offroad/local/local_grid.hpp"

#include <algorithm>
#include <cmath>

#include "offroad/common/error.hpp"
#include "offroad/search/distance_transform.hpp"

namespace offroad::local {

using geo::XY;

XY LocalGrid::to_planning(const XY& p) const {
    const double c = std::cos(axis_rad);
    const double s = std::sin(axis_rad);
    return {origin_m.x + c * p.x - s * p.y, origin_m.y + s * p.x + c * p.y};
}

XY LocalGrid::to_local(const XY& q) const {
    const double c = std::cos(axis_rad);
    const double s = std::sin(axis_rad);
    const double dx = q.x - origin_m.x;
    const double dy = q.y - origin_m.y;
    return {c * dx + s * dy, -s * dx + c * dy};
}

float LocalGrid::distance_at(double x_m, double y_m) const {
    if (!contains(x_m, y_m)) return 0.0f;
    const int i = static_cast<int>(x_m / cell_m);
    const int j = static_cast<int>(y_m / cell_m);
    return distance_m[static_cast<std::size_t>(j) * static_cast<std::size_t>(width) +
                      static_cast<std::size_t>(i)];
}

bool LocalGrid::blocked_at(double x_m, double y_m) const {
    if (!contains(x_m, y_m)) return true;
    const int i = static_cast<int>(x_m / cell_m);
    const int j = static_cast<int>(y_m / cell_m);
    return blocked[static_cast<std::size_t>(j) * static_cast<std::size_t>(width) +
                   static_cast<std::size_t>(i)] != 0;
}

map::CellClass LocalGrid::class_at(double x_m, double y_m) const {
    if (!contains(x_m, y_m)) return map::CellClass::outside;
    const int i = static_cast<int>(x_m / cell_m);
    const int j = static_cast<int>(y_m / cell_m);
    return class_of(static_cast<std::size_t>(j) * static_cast<std::size_t>(width) +
                    static_cast<std::size_t>(i));
}

float LocalGrid::distance_interpolated(double x_m, double y_m, float* ddx, float* ddy) const {
    // Cell centres at ((i + 0.5) c, (j + 0.5) c).
    const double fx = std::clamp(x_m / cell_m - 0.5, 0.0, static_cast<double>(width - 1));
    const double fy = std::clamp(y_m / cell_m - 0.5, 0.0, static_cast<double>(height - 1));
    const int i0 = std::min(static_cast<int>(fx), std::max(0, width - 2));
    const int j0 = std::min(static_cast<int>(fy), std::max(0, height - 2));
    const int i1 = std::min(i0 + 1, width - 1);
    const int j1 = std::min(j0 + 1, height - 1);
    const double tx = fx - i0;
    const double ty = fy - j0;
    auto at = [&](int i, int j) {
        return static_cast<double>(
            distance_m[static_cast<std::size_t>(j) * static_cast<std::size_t>(width) +
                       static_cast<std::size_t>(i)]);
    };
    const double d00 = at(i0, j0);
    const double d10 = at(i1, j0);
    const double d01 = at(i0, j1);
    const double d11 = at(i1, j1);
    const double d = (1 - ty) * ((1 - tx) * d00 + tx * d10) + ty * ((1 - tx) * d01 + tx * d11);
    if (ddx != nullptr)
        *ddx = static_cast<float>(((1 - ty) * (d10 - d00) + ty * (d11 - d01)) / cell_m);
    if (ddy != nullptr)
        *ddy = static_cast<float>(((1 - tx) * (d01 - d00) + tx * (d11 - d10)) / cell_m);
    if (!contains(x_m, y_m)) return 0.0f;
    return static_cast<float>(d);
}

namespace {

void finish(LocalGrid& g, bool border_is_obstacle, search::CellDistance rule) {
    g.rule = rule;
    if (border_is_obstacle) {
        for (int i = 0; i < g.width; ++i) {
            g.blocked[static_cast<std::size_t>(i)] = 1;
            g.blocked[static_cast<std::size_t>(g.height - 1) * static_cast<std::size_t>(g.width) +
                      static_cast<std::size_t>(i)] = 1;
        }
        for (int j = 0; j < g.height; ++j) {
            g.blocked[static_cast<std::size_t>(j) * static_cast<std::size_t>(g.width)] = 1;
            g.blocked[static_cast<std::size_t>(j) * static_cast<std::size_t>(g.width) +
                      static_cast<std::size_t>(g.width - 1)] = 1;
        }
    }
    // Ground rule (collision/ground_rule.hpp): the distance from the cell's nearest point to the
    // nearest point of a blocked cell is the centre distance to the blocked set dilated by one
    // cell in the 8 directions. Cells beyond the grid are not obstacles unless border_is_obstacle.
    std::vector<std::uint8_t> dilated;
    const std::vector<std::uint8_t>* source = &g.blocked;
    if (rule == search::CellDistance::cell_squares) {
        // The 3 x 3 dilation, separably: along the rows, then along the columns.
        const auto w = static_cast<std::size_t>(g.width);
        const auto h = static_cast<std::size_t>(g.height);
        std::vector<std::uint8_t> rows(g.blocked.size(), 0);
        for (std::size_t j = 0; j < h; ++j) {
            const std::uint8_t* b = g.blocked.data() + j * w;
            std::uint8_t* r = rows.data() + j * w;
            for (std::size_t i = 0; i < w; ++i)
                r[i] = static_cast<std::uint8_t>((b[i] != 0) || (i > 0 && b[i - 1] != 0) ||
                                                 (i + 1 < w && b[i + 1] != 0));
        }
        dilated.assign(g.blocked.size(), 0);
        for (std::size_t j = 0; j < h; ++j) {
            const std::uint8_t* up = j > 0 ? rows.data() + (j - 1) * w : nullptr;
            const std::uint8_t* mid = rows.data() + j * w;
            const std::uint8_t* down = j + 1 < h ? rows.data() + (j + 1) * w : nullptr;
            std::uint8_t* d = dilated.data() + j * w;
            for (std::size_t i = 0; i < w; ++i)
                d[i] = static_cast<std::uint8_t>(mid[i] | (up != nullptr ? up[i] : 0) |
                                                 (down != nullptr ? down[i] : 0));
        }
        source = &dilated;
    }
    const auto sq = search::squared_edt(*source, g.width, g.height);
    g.distance_m.resize(sq.size());
    for (std::size_t k = 0; k < sq.size(); ++k)
        g.distance_m[k] =
            std::isinf(sq[k]) ? 1e9f : static_cast<float>(std::sqrt(sq[k]) * g.cell_m);
}

}  // namespace

LocalGrid cut_local_grid(const map::IntermediateMap& map, const XY& origin_m, double axis_rad,
                         double length_m, double width_m, bool border_is_obstacle,
                         search::CellDistance rule) {
    LocalGrid g;
    g.cell_m = map.cell_size_m();
    g.origin_m = origin_m;
    g.axis_rad = axis_rad;
    g.width = std::max(1, static_cast<int>(std::ceil(length_m / g.cell_m)));
    g.height = std::max(1, static_cast<int>(std::ceil(width_m / g.cell_m)));
    if (static_cast<double>(g.width) * g.height > 2896.0 * 2896.0)
        throw common::InputError("local grid of " + std::to_string(g.width) + " x " +
                                 std::to_string(g.height) + " cells is too large");
    g.blocked.assign(static_cast<std::size_t>(g.width) * static_cast<std::size_t>(g.height), 1);
    g.cls.assign(g.blocked.size(), static_cast<std::uint8_t>(map::CellClass::outside));
    const auto& spec = map.grid();
    const double c = std::cos(axis_rad);
    const double s = std::sin(axis_rad);
    const double inv_cell = 1.0 / spec.cell_size_m;
    const auto cells = map.cells();
    const auto mw = static_cast<std::size_t>(spec.width);
    for (int j = 0; j < g.height; ++j) {
        // The centre of local cell (i, j) in map cell units: (row_x + c lx, row_y - s lx) / cell.
        const double ly = (j + 0.5) * g.cell_m;
        const double row_x = origin_m.x - s * ly - spec.origin_x;
        const double row_y = spec.origin_y - (origin_m.y + c * ly);
        const std::size_t row = static_cast<std::size_t>(j) * static_cast<std::size_t>(g.width);
        for (int i = 0; i < g.width; ++i) {
            const double lx = (i + 0.5) * g.cell_m;
            const double ux = (row_x + c * lx) * inv_cell;
            const double uy = (row_y - s * lx) * inv_cell;
            if (!(ux >= 0.0 && uy >= 0.0 && ux < spec.width && uy < spec.height)) continue;
            const std::uint8_t code =
                cells[static_cast<std::size_t>(uy) * mw + static_cast<std::size_t>(ux)];
            g.cls[row + static_cast<std::size_t>(i)] = code;
            g.blocked[row + static_cast<std::size_t>(i)] = map::is_traversable(code) ? 0 : 1;
        }
    }
    finish(g, border_is_obstacle, rule);
    return g;
}

LocalGrid cut_local_box(const map::IntermediateMap& map, double min_x_m, double min_y_m,
                        double max_x_m, double max_y_m, double pad_m, bool border_is_obstacle,
                        search::CellDistance rule) {
    // Snap the box to the map's cells so that local cells coincide with map cells (no resampling).
    const auto& spec = map.grid();
    const XY a =
        spec.planning_to_grid(min_x_m - pad_m, max_y_m + pad_m);  // top-left in grid coords
    const XY b = spec.planning_to_grid(max_x_m + pad_m, min_y_m - pad_m);
    const int c0 = static_cast<int>(std::floor(a.x));
    const int r0 = static_cast<int>(std::floor(a.y));
    const int c1 = static_cast<int>(std::ceil(b.x));
    const int r1 = static_cast<int>(std::ceil(b.y));
    // Local frame: axis east, y north; local (0,0) = south-west corner of cell (c0, r1 - 1).
    const XY origin = spec.grid_to_planning(c0, r1);
    return cut_local_grid(map, origin, 0.0, (c1 - c0) * spec.cell_size_m,
                          (r1 - r0) * spec.cell_size_m, border_is_obstacle, rule);
}

}  // namespace offroad::local
