// collision::GridChecker and LocalChecker: the one threshold rule and the path checks, with
// inputs that must be rejected beside ones that must pass.
#include <gtest/gtest.h>

#include "offroad/collision/checker.hpp"

namespace {

using offroad::geo::XY;
using namespace offroad;

TEST(CollisionChecker, ThresholdIsStrictlyMoreThanTheClearance) {
    EXPECT_FALSE(collision::clears(1.2, 1.2));
    EXPECT_FALSE(collision::clears(1.2 + 0.5 * collision::kDistanceEpsilon_m, 1.2));
    EXPECT_TRUE(collision::clears(1.2 + 2.0 * collision::kDistanceEpsilon_m, 1.2));
    EXPECT_FALSE(collision::clears(0.0, 0.0));
}

/// 10 x 10 cells of 1 m, origin (0, 10): grid row v is planning y = 10 - v.
geo::GridSpec spec10() {
    geo::GridSpec s;
    s.width = 10;
    s.height = 10;
    s.cell_size_m = 1.0;
    s.origin_x = 0.0;
    s.origin_y = 10.0;
    return s;
}

TEST(CollisionChecker, GridCheckerRejectsPathsThroughABlockedCell) {
    auto grid = search::OccupancyGrid(10, 10);
    grid.set_blocked(5, 5);  // covers planning x in [5, 6), y in (4, 5]
    const auto spec = spec10();
    const collision::GridChecker c(grid, spec);
    EXPECT_FALSE(c.point_free({5.5, 4.5}));
    EXPECT_TRUE(c.point_free({4.5, 4.5}));
    EXPECT_FALSE(c.point_free({-0.5, 4.5}));  // outside the grid
    const std::vector<XY> through{{0.5, 4.5}, {9.5, 4.5}};
    const std::vector<XY> beside{{0.5, 3.5}, {9.5, 3.5}};
    EXPECT_FALSE(c.polyline_free(through));
    EXPECT_FALSE(c.samples_free(through));
    EXPECT_TRUE(c.polyline_free(beside));
    EXPECT_TRUE(c.samples_free(beside));
    // A segment that only grazes the blocked cell's corner: the supercover counts it, the
    // samples (which never land exactly on it) may not.
    EXPECT_FALSE(c.segment_free_cells({4.0, 4.0}, {6.0, 6.0}));
}

local::LocalGrid line_grid(float d_mid) {
    local::LocalGrid g;
    g.width = 3;
    g.height = 1;
    g.cell_m = 1.0;
    g.blocked.assign(3, 0);
    g.distance_m = {5.0f, d_mid, 5.0f};
    return g;
}

TEST(CollisionChecker, LocalCheckerAgreesWithTheRuleAtExactlyTheClearance) {
    const auto at = line_grid(1.2f);
    const collision::LocalChecker c(at, 1.2);
    EXPECT_FALSE(c.point_free(1.5, 0.5));
    EXPECT_TRUE(c.point_free(0.5, 0.5));
    EXPECT_FALSE(c.segment_free({0.5, 0.5}, {2.5, 0.5}));
    double mind = -1.0;
    EXPECT_FALSE(c.polyline_free(std::vector<XY>{{0.5, 0.5}, {2.5, 0.5}}, &mind));
    EXPECT_FLOAT_EQ(mind, 1.2f);

    const auto above = line_grid(1.21f);
    const collision::LocalChecker c2(above, 1.2);
    EXPECT_TRUE(c2.point_free(1.5, 0.5));
    EXPECT_TRUE(c2.segment_free({0.5, 0.5}, {2.5, 0.5}));
    EXPECT_TRUE(c2.polyline_free(std::vector<XY>{{0.5, 0.5}, {2.5, 0.5}}));
    // Leaving the grid is never clear, and an empty path is not a clear path.
    EXPECT_FALSE(c2.point_free(3.5, 0.5));
    EXPECT_FALSE(c2.polyline_free(std::vector<XY>{{0.5, 0.5}, {3.5, 0.5}}, &mind));
    EXPECT_EQ(mind, 0.0);
    EXPECT_FALSE(c2.polyline_free(std::vector<XY>{}));
    // The smoother's step guard (segment_free) refuses a segment that leaves the grid, even into
    // what would be clear.
    EXPECT_FALSE(c2.segment_free({0.5, 0.5}, {-0.5, 0.5}));
    EXPECT_FALSE(c2.segment_free({2.5, 0.5}, {2.5, 1.5}));
}

TEST(CollisionChecker, SegmentFreeCellsIsTheGridCheckersSupercoverAndBlocksOutside) {
    auto grid = search::OccupancyGrid(10, 10);
    grid.set_blocked(5, 5);
    const auto spec = spec10();
    const collision::GridChecker c(grid, spec);
    for (const auto& [a, b] : std::vector<std::pair<XY, XY>>{{{0.5, 5.5}, {9.5, 5.5}},
                                                             {{0.5, 4.5}, {9.5, 4.5}},
                                                             {{4.0, 4.0}, {6.0, 6.0}},
                                                             {{2.2, 7.9}, {8.1, 1.3}},
                                                             {{5.5, 0.5}, {5.5, 9.5}}})
        EXPECT_EQ(collision::segment_free_cells(grid, a, b), c.segment_free_cells(a, b));
    EXPECT_FALSE(collision::segment_free_cells(grid, {0.5, 5.5}, {9.5, 5.5}));
    EXPECT_TRUE(collision::segment_free_cells(grid, {0.5, 4.5}, {9.5, 4.5}));
    // Leaving the grid counts as blocked (cells outside are not free).
    EXPECT_FALSE(collision::segment_free_cells(grid, {0.5, 4.5}, {10.5, 4.5}));
    EXPECT_FALSE(collision::segment_free_cells(grid, {-0.5, 0.5}, {-0.5, 0.5}));
}

}  // namespace
