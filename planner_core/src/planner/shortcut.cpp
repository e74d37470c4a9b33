#include "offroad/planner/shortcut.hpp"

#include "offroad/map/rasterize.hpp"

namespace offroad::planner {

bool line_of_sight(const search::OccupancyGrid& grid, const geo::XY& a, const geo::XY& b) {
    bool clear = true;
    const map::CellWindow all{-1, -1, grid.width() + 1, grid.height() + 1};
    map::fill_supercover(a, b, all, [&](int r, int c0, int c1) {
        for (int c = c0; c < c1 && clear; ++c) clear = grid.free(c, r);
    });
    return clear;
}

std::vector<geo::XY> shortcut_path(const std::vector<geo::XY>& points, const search::OccupancyGrid& grid,
                                   std::size_t max_lookahead) {
    if (points.size() <= 2) return points;
    std::vector<geo::XY> out{points.front()};
    std::size_t i = 0;
    while (i + 1 < points.size()) {
        // The next point is always reachable (the input path is collision-free); probe further
        // points and keep the farthest one in sight.
        std::size_t best = i + 1;
        const std::size_t limit = std::min(points.size() - 1, i + max_lookahead);
        for (std::size_t j = i + 2; j <= limit; ++j)
            if (line_of_sight(grid, points[i], points[j])) best = j;
        out.push_back(points[best]);
        i = best;
    }
    return out;
}

}  // namespace offroad::planner
