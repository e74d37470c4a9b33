#include "offroad/collision/checker.hpp"

#include <algorithm>

#include "offroad/collision/ground_rule.hpp"
#include "offroad/collision/passages.hpp"
#include "offroad/map/rasterize.hpp"

namespace offroad::collision {

using geo::XY;

bool GridChecker::point_free(const XY& p_m) const {
    const XY q = spec_.planning_to_grid(p_m.x, p_m.y);
    if (grid_.free(static_cast<int>(std::floor(q.x)), static_cast<int>(std::floor(q.y))))
        return true;
    return passages_ != nullptr && passages_->covers(q);
}

bool GridChecker::segment_free_cells(const XY& a_cells, const XY& b_cells) const {
    if (collision::segment_free_cells(grid_, a_cells, b_cells)) return true;
    if (passages_ == nullptr || !passages_->any_opened()) return false;
    // Through a passage: every point sampled sample_step_m apart in a free cell or a tube.
    const double step = sample_step_m(spec_.cell_size_m) / spec_.cell_size_m;
    const double len = std::hypot(b_cells.x - a_cells.x, b_cells.y - a_cells.y);
    const int n = std::max(1, static_cast<int>(std::ceil(len / step)));
    for (int k = 0; k <= n; ++k) {
        const double t = static_cast<double>(k) / n;
        const XY q{a_cells.x + t * (b_cells.x - a_cells.x),
                   a_cells.y + t * (b_cells.y - a_cells.y)};
        if (!grid_.free(static_cast<int>(std::floor(q.x)), static_cast<int>(std::floor(q.y))) &&
            !passages_->covers(q))
            return false;
    }
    return true;
}

bool segment_free_cells(const search::OccupancyGrid& grid, const XY& a_cells, const XY& b_cells) {
    bool clear = true;
    const map::CellWindow all{-1, -1, grid.width() + 1, grid.height() + 1};
    map::fill_supercover(a_cells, b_cells, all, [&](int r, int c0, int c1) {
        for (int c = c0; c < c1 && clear; ++c) clear = grid.free(c, r);
    });
    return clear;
}

bool GridChecker::polyline_free(std::span<const XY> pts_m) const {
    for (std::size_t i = 0; i + 1 < pts_m.size(); ++i) {
        const XY a = spec_.planning_to_grid(pts_m[i].x, pts_m[i].y);
        const XY b = spec_.planning_to_grid(pts_m[i + 1].x, pts_m[i + 1].y);
        if (!segment_free_cells(a, b)) return false;
    }
    return true;
}

bool GridChecker::samples_free(std::span<const XY> pts_m) const {
    const double step = sample_step_m(spec_.cell_size_m);
    for (std::size_t i = 0; i + 1 < pts_m.size(); ++i) {
        const XY& a = pts_m[i];
        const XY& b = pts_m[i + 1];
        const double len = std::hypot(b.x - a.x, b.y - a.y);
        const int n = std::max(1, static_cast<int>(std::ceil(len / step)));
        for (int k = 0; k <= n; ++k) {
            const double t = static_cast<double>(k) / n;
            if (!point_free({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)})) return false;
        }
    }
    return true;
}

namespace {
/// The stored distance of local cell (i, j); 0 outside the grid.
double cell_distance(const local::LocalGrid& g, int i, int j) {
    if (i < 0 || j < 0 || i >= g.width || j >= g.height) return 0.0;
    return static_cast<double>(
        g.distance_m[static_cast<std::size_t>(j) * static_cast<std::size_t>(g.width) +
                     static_cast<std::size_t>(i)]);
}
}  // namespace

bool LocalChecker::segment_free(const XY& a_m, const XY& b_m) const {
    return traverse_cells(grid_.cell_m, a_m, b_m, [&](int i, int j) {
        if (i < 0 || j < 0 || i >= grid_.width || j >= grid_.height) return false;
        return clears(cell_distance(grid_, i, j), clearance_m_);
    });
}

bool LocalChecker::polyline_free(std::span<const XY> pts_m, double* min_distance_m) const {
    bool ok = true;
    double mind = std::numeric_limits<double>::infinity();
    const auto visit = [&](int i, int j) {
        const double d = cell_distance(grid_, i, j);
        mind = std::min(mind, d);
        if (i < 0 || j < 0 || i >= grid_.width || j >= grid_.height || !clears(d, clearance_m_))
            ok = false;
        return true;
    };
    if (pts_m.size() == 1) traverse_cells(grid_.cell_m, pts_m[0], pts_m[0], visit);
    for (std::size_t k = 0; k + 1 < pts_m.size(); ++k)
        traverse_cells(grid_.cell_m, pts_m[k], pts_m[k + 1], visit);
    if (min_distance_m != nullptr) *min_distance_m = mind;
    return ok && !pts_m.empty();
}

}  // namespace offroad::collision
