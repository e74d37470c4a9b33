#include "offroad/planner/shortcut.hpp"

#include <algorithm>
#include <cmath>

#include "offroad/collision/checker.hpp"

namespace offroad::planner {

namespace {

/// Relative slack of the cost comparisons (sampling rounding of equal stretches).
constexpr double kCostSlack = 1e-9;

bool not_costlier(double replacement, double replaced) {
    return replacement <= replaced * (1.0 + kCostSlack);
}

}  // namespace

bool line_of_sight(const search::OccupancyGrid& grid, const geo::XY& a, const geo::XY& b) {
    return collision::segment_free_cells(grid, a, b);
}

std::vector<geo::XY> shortcut_path(const std::vector<geo::XY>& points,
                                   const search::OccupancyGrid& grid, std::size_t max_lookahead) {
    return shortcut_path(points, grid, SegmentCost{}, max_lookahead);
}

std::vector<geo::XY> shortcut_path(const std::vector<geo::XY>& points,
                                   const search::OccupancyGrid& grid, const SegmentCost& cost,
                                   std::size_t max_lookahead) {
    if (points.size() <= 2) return points;
    // With a cost: prefix sums of the input's segment costs, so a stretch's cost is a difference.
    std::vector<double> prefix;
    if (cost) {
        prefix.assign(points.size(), 0.0);
        for (std::size_t k = 1; k < points.size(); ++k)
            prefix[k] = prefix[k - 1] + cost(points[k - 1], points[k]);
    }
    const auto takes = [&](std::size_t i, std::size_t j) {
        return line_of_sight(grid, points[i], points[j]) &&
               (!cost || not_costlier(cost(points[i], points[j]), prefix[j] - prefix[i]));
    };
    std::vector<geo::XY> out{points.front()};
    std::size_t i = 0;
    while (i + 1 < points.size()) {
        // The next point is always reachable (the input path is collision-free).
        std::size_t best = i + 1;
        const std::size_t limit = std::min(points.size() - 1, i + max_lookahead);
        if (!cost) {
            // Probed from the farthest down: the first in sight is the farthest in sight.
            for (std::size_t j = limit; j >= i + 2; --j) {
                if (!line_of_sight(grid, points[i], points[j])) continue;
                best = j;
                break;
            }
        } else {
            // With a cost most far shortcuts are costlier, and probing them all costs O(n^2)
            // segment walks: gallop ahead while the shortcut is taken (1, 2, 4, ... points more),
            // then bisect between the last taken and the first refused.
            std::size_t step = 1;
            std::size_t bad = limit + 1;
            while (best < limit) {
                const std::size_t j = std::min(limit, best + step);
                if (!takes(i, j)) {
                    bad = j;
                    break;
                }
                best = j;
                step *= 2;
            }
            while (bad - best > 1) {
                const std::size_t mid = best + (bad - best) / 2;
                (takes(i, mid) ? best : bad) = mid;
            }
        }
        out.push_back(points[best]);
        i = best;
    }
    return out;
}

std::vector<geo::XY> tighten_path(std::vector<geo::XY> pts, const search::OccupancyGrid& grid,
                                  int passes, double min_cut_cells) {
    return tighten_path(std::move(pts), grid, SegmentCost{}, passes, min_cut_cells);
}

std::vector<geo::XY> tighten_path(std::vector<geo::XY> pts, const search::OccupancyGrid& grid,
                                  const SegmentCost& cost, int passes, double min_cut_cells) {
    const auto lerp = [](const geo::XY& a, const geo::XY& b, double t) {
        return geo::XY{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
    };
    // Whether replacing a-b-c by a-c is not costlier (always, without a cost).
    const auto cheaper = [&cost](const geo::XY& a, const geo::XY& b, const geo::XY& c) {
        return !cost || not_costlier(cost(a, c), cost(a, b) + cost(b, c));
    };
    for (int pass = 0; pass < passes && pts.size() > 2; ++pass) {
        bool changed = false;
        std::vector<geo::XY> out{pts.front()};
        for (std::size_t i = 1; i + 1 < pts.size(); ++i) {
            const geo::XY& a = out.back();
            const geo::XY& b = pts[i];
            const geo::XY& c = pts[i + 1];
            if (line_of_sight(grid, a, c) && cheaper(a, b, c)) {  // b is not needed
                changed = true;
                continue;
            }
            // Cut the corner at b: p on b->a, q on b->c at the same fraction t <= 1/2 (the
            // neighbours' cuts keep the other halves), as far as the segment p-q stays clear.
            const double shorter =
                std::min(std::hypot(a.x - b.x, a.y - b.y), std::hypot(c.x - b.x, c.y - b.y));
            double lo = 0.0;
            double hi = 0.5;
            if (!line_of_sight(grid, lerp(b, a, hi), lerp(b, c, hi))) {
                for (int k = 0; k < 10; ++k) {
                    const double mid = 0.5 * (lo + hi);
                    if (line_of_sight(grid, lerp(b, a, mid), lerp(b, c, mid)))
                        lo = mid;
                    else
                        hi = mid;
                }
            } else {
                lo = hi;
            }
            if (lo * shorter < min_cut_cells || !cheaper(lerp(b, a, lo), b, lerp(b, c, lo))) {
                out.push_back(b);
                continue;
            }
            out.push_back(lerp(b, a, lo));
            out.push_back(lerp(b, c, lo));
            changed = true;
        }
        out.push_back(pts.back());
        pts = std::move(out);
        if (!changed) break;
    }
    return pts;
}

}  // namespace offroad::planner
