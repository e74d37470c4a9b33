// Tests for search::GridComponents (search/components.hpp): the parts of a grid's free cells
// equal a plain flood fill's (4-connected, which is 8-connected without corner cutting) on
// random grids; blocked cells and cells off the grid are in no part.

#include <cstdint>
#include <queue>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "offroad/search/components.hpp"
#include "offroad/search/occupancy.hpp"

namespace {

using offroad::search::GridComponents;
using offroad::search::OccupancyGrid;

/// Flood-fill labels of the free cells (4-connected), -1 for blocked ones.
std::vector<int> flood_labels(const OccupancyGrid& g) {
    std::vector<int> label(static_cast<std::size_t>(g.width()) * g.height(), -1);
    int next = 0;
    for (int y = 0; y < g.height(); ++y)
        for (int x = 0; x < g.width(); ++x) {
            if (g.blocked(x, y) || label[static_cast<std::size_t>(y) * g.width() + x] >= 0)
                continue;
            std::queue<std::pair<int, int>> q;
            q.push({x, y});
            label[static_cast<std::size_t>(y) * g.width() + x] = next;
            while (!q.empty()) {
                const auto [cx, cy] = q.front();
                q.pop();
                const int dx[] = {1, -1, 0, 0};
                const int dy[] = {0, 0, 1, -1};
                for (int k = 0; k < 4; ++k) {
                    const int nx = cx + dx[k];
                    const int ny = cy + dy[k];
                    if (nx < 0 || ny < 0 || nx >= g.width() || ny >= g.height() ||
                        g.blocked(nx, ny))
                        continue;
                    int& l = label[static_cast<std::size_t>(ny) * g.width() + nx];
                    if (l < 0) {
                        l = next;
                        q.push({nx, ny});
                    }
                }
            }
            ++next;
        }
    return label;
}

TEST(GridComponents, PartsEqualAFloodFillOnRandomGrids) {
    std::mt19937 rng(7);
    // Widths across word boundaries (63, 64, 65, 130) and densities from open to a maze.
    for (const int w : {1, 5, 63, 64, 65, 130}) {
        for (const double p : {0.0, 0.2, 0.4, 0.45, 0.6, 1.0}) {
            const int h = 37;
            std::vector<std::uint8_t> bytes(static_cast<std::size_t>(w) * h);
            std::bernoulli_distribution blocked(p);
            for (auto& b : bytes) b = blocked(rng) ? 1 : 0;
            const OccupancyGrid g = OccupancyGrid::from_cells(bytes, w, h);
            const GridComponents parts(g);
            const std::vector<int> want = flood_labels(g);
            int want_count = 0;
            for (const int l : want) want_count = std::max(want_count, l + 1);
            EXPECT_EQ(parts.count(), static_cast<std::size_t>(want_count)) << w << " " << p;
            // Same partition: a bijection between the labels.
            std::vector<std::uint32_t> map_to(static_cast<std::size_t>(want_count),
                                              GridComponents::kNone);
            for (int y = 0; y < h; ++y)
                for (int x = 0; x < w; ++x) {
                    const int l = want[static_cast<std::size_t>(y) * w + x];
                    const std::uint32_t got = parts.part(x, y);
                    if (l < 0) {
                        EXPECT_EQ(got, GridComponents::kNone) << x << "," << y;
                        continue;
                    }
                    ASSERT_NE(got, GridComponents::kNone) << x << "," << y;
                    auto& m = map_to[static_cast<std::size_t>(l)];
                    if (m == GridComponents::kNone) m = got;
                    EXPECT_EQ(m, got) << "w " << w << " p " << p << " at " << x << "," << y;
                }
        }
    }
}

TEST(GridComponents, ADiagonalGapIsNoConnectionAndOffTheGridIsNoPart) {
    // Two free cells touching only at a corner: a diagonal step would cut the corner.
    const std::vector<std::uint8_t> bytes{0, 1,  //
                                          1, 0};
    const OccupancyGrid g = OccupancyGrid::from_cells(bytes, 2, 2);
    const GridComponents parts(g);
    EXPECT_EQ(parts.count(), 2u);
    EXPECT_NE(parts.part(0, 0), parts.part(1, 1));
    EXPECT_EQ(parts.part(1, 0), GridComponents::kNone);
    EXPECT_EQ(parts.part(-1, 0), GridComponents::kNone);
    EXPECT_EQ(parts.part(0, 2), GridComponents::kNone);
    EXPECT_EQ(parts.part(2, 1), GridComponents::kNone);
}

}  // namespace
