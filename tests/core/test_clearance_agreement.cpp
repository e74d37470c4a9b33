// The stages agree at exactly the clearance: on one synthetic map, the occupancy grid
// (OccupancyGrid::from_map), the local grids cut from it (collision::LocalChecker), Hybrid A*, the
// smoother's step guard and its verification (smoothing::path_clear) all refuse cells whose
// distance is the clearance itself, and all accept them when the clearance is a little less.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "offroad/collision/checker.hpp"
#include "offroad/hybrid/hybrid_astar.hpp"
#include "offroad/local/local_grid.hpp"
#include "offroad/map/classes.hpp"
#include "offroad/map/intermediate_map.hpp"
#include "offroad/search/occupancy.hpp"
#include "offroad/smoothing/smoother.hpp"
#include "offroad/smoothing/voronoi_field.hpp"

namespace {

using namespace offroad;
using geo::XY;

constexpr double kCell = 0.5;
/// The gap's middle cells are exactly this far (square to square) from the wall: 3 cells.
constexpr double kExact = 1.5;
/// A little less: the gap cells are then kExact - kLess = clearance + 0.05 m.
constexpr double kLess = 1.45;

/// 80 x 60 cells of 0.5 m (planning x in [0, 40], y in [0, 30]), all free except `blocked`
/// (map cells (column, row); row 0 is the north edge).
map::IntermediateMap make_map(const std::vector<std::pair<int, int>>& blocked) {
    geo::GridSpec spec;
    spec.width = 80;
    spec.height = 60;
    spec.cell_size_m = kCell;
    spec.origin_x = 0.0;
    spec.origin_y = 30.0;
    map::IntermediateMap m(spec);
    for (auto& c : m.mutable_cells()) c = static_cast<std::uint8_t>(map::CellClass::free);
    for (const auto& [c, r] : blocked)
        m.mutable_cells()[static_cast<std::size_t>(r * spec.width + c)] =
            static_cast<std::uint8_t>(map::CellClass::obstacle);
    return m;
}

/// A wall down map column 40 (x in [20, 20.5)) with a gap of 7 cells (rows 26..32): the gap's
/// middle cell (row 29, y in [15, 15.5)) is 3 cells from the wall ends, so kExact.
map::IntermediateMap gap_map() {
    std::vector<std::pair<int, int>> cells;
    for (int r = 0; r < 60; ++r)
        if (r < 26 || r > 32) cells.emplace_back(40, r);
    return make_map(cells);
}
constexpr double kGapY = 15.25;  // planning y of the gap's middle row centre

/// The whole map as a local grid, one cell of padding (outside the map: blocked).
local::LocalGrid local_of(const map::IntermediateMap& m) {
    return local::cut_local_box(m, 0.0, 0.0, 40.0, 30.0, kCell);
}

TEST(ClearanceAgreement, OccupancyGridAndLocalGridDecideEveryCellAlike) {
    const auto m = gap_map();
    const auto lg = local_of(m);
    const auto& spec = m.grid();
    for (const double r : {kLess, kExact, 1.0, 1.2, 2.0}) {
        const auto og = search::OccupancyGrid::from_map(m, r);
        const collision::LocalChecker lc(lg, r);
        int free = 0;
        for (int v = 0; v < spec.height; ++v)
            for (int u = 0; u < spec.width; ++u) {
                const XY p = lg.to_local(spec.grid_to_planning(u + 0.5, v + 0.5));
                ASSERT_EQ(og.free(u, v), lc.point_free(p.x, p.y))
                    << "cell " << u << ", " << v << " at clearance " << r;
                free += og.free(u, v) ? 1 : 0;
            }
        EXPECT_GT(free, 1000) << r;
    }
    // The gap's middle cell: blocked at exactly its distance, free a little below.
    EXPECT_FALSE(search::OccupancyGrid::from_map(m, kExact).free(40, 29));
    EXPECT_TRUE(search::OccupancyGrid::from_map(m, kLess).free(40, 29));
    const XY mid = lg.to_local({20.25, kGapY});
    EXPECT_FLOAT_EQ(lg.distance_at(mid.x, mid.y), static_cast<float>(kExact));
    // The string puller's test (line_of_sight = collision::segment_free_cells) agrees: the
    // straight line through the gap's middle row is clear only at the smaller clearance.
    const XY a = spec.planning_to_grid(10.0, kGapY), b = spec.planning_to_grid(30.0, kGapY);
    EXPECT_FALSE(collision::segment_free_cells(search::OccupancyGrid::from_map(m, kExact), a, b));
    EXPECT_TRUE(collision::segment_free_cells(search::OccupancyGrid::from_map(m, kLess), a, b));
}

hybrid::HybridRequest across_gap(const local::LocalGrid& lg, double clearance_m, XY from,
                                 double from_rad, XY to) {
    hybrid::HybridRequest r;
    r.grid = &lg;
    const XY s = lg.to_local(from), g = lg.to_local(to);
    r.start = {s.x, s.y, from_rad};
    r.goal = {g.x, g.y, 0.0};
    r.clearance_m = clearance_m;
    return r;
}

TEST(ClearanceAgreement, HybridAStarPassesTheGapOnlyWhenItIsWiderThanTheClearance) {
    const auto m = gap_map();
    const auto lg = local_of(m);
    // Aligned with the gap (the analytic shot goes straight through) and from off the gap's
    // line (the search has to thread it).
    const struct {
        XY from;
        double heading;
    } starts[] = {{{8.0, kGapY}, 0.0}, {{6.0, 9.0}, 0.6}};
    for (const auto& st : starts) {
        const auto exact =
            hybrid::hybrid_astar(across_gap(lg, kExact, st.from, st.heading, {32.0, kGapY}));
        EXPECT_NE(exact.status, hybrid::HybridStatus::found)
            << "through cells at exactly the clearance";
        EXPECT_TRUE(exact.path.empty());
        const auto req = across_gap(lg, kLess, st.from, st.heading, {32.0, kGapY});
        const auto wide = hybrid::hybrid_astar(req);
        ASSERT_EQ(wide.status, hybrid::HybridStatus::found) << wide.message;
        const collision::LocalChecker lc(lg, kLess);
        bool in_gap = false;
        for (const auto& p : wide.path) {
            EXPECT_TRUE(lc.point_free(p.x_m, p.y_m));
            const XY q = lg.to_planning({p.x_m, p.y_m});
            if (q.x >= 20.0 && q.x < 20.5) {
                in_gap = true;
                EXPECT_GT(q.y, 15.0);  // the one row of the wall column with room
                EXPECT_LT(q.y, 15.5);
            }
        }
        EXPECT_TRUE(in_gap);
    }
}

TEST(ClearanceAgreement, VerifierRefusesAPathThroughCellsAtExactlyTheClearance) {
    const auto m = gap_map();
    const auto lg = local_of(m);
    const std::vector<XY> through{lg.to_local({10.0, kGapY}), lg.to_local({30.0, kGapY})};
    double mind = -1.0;
    EXPECT_FALSE(smoothing::path_clear(lg, through, kExact, &mind));
    EXPECT_FLOAT_EQ(static_cast<float>(mind), static_cast<float>(kExact));
    EXPECT_TRUE(smoothing::path_clear(lg, through, kLess, &mind));
    EXPECT_FLOAT_EQ(static_cast<float>(mind), static_cast<float>(kExact));
    // One row off the middle the wall is closer: refused at the smaller clearance too.
    const std::vector<XY> off{lg.to_local({10.0, kGapY + kCell}),
                              lg.to_local({30.0, kGapY + kCell})};
    EXPECT_FALSE(smoothing::path_clear(lg, off, kLess));
}

/// A wall along the south edge (rows 50..59: y in [0, 5)) with a flat plateau on it (columns
/// 30..49, rows 40..49: x in [15, 25), y in [5, 10)). Row 36 (y in [11.5, 12)) is 3 cells above
/// the plateau's top: over the plateau its cells are exactly kExact from it, and no cell of that
/// row is closer (only 1.5 and farther), so a path in row 36 meets cells at exactly the
/// clearance and nothing nearer. The path's ends are in row 36 far to either side of the
/// plateau, its middle bows 1 m north; with no obstacle term the smoother straightens it
/// towards row 36 until the guard stops it.
map::IntermediateMap plateau_map() {
    std::vector<std::pair<int, int>> cells;
    for (int r = 50; r < 60; ++r)
        for (int c = 0; c < 80; ++c) cells.emplace_back(c, r);
    for (int r = 40; r < 50; ++r)
        for (int c = 30; c < 50; ++c) cells.emplace_back(c, r);
    return make_map(cells);
}
constexpr double kRow36Y = 11.75;

TEST(ClearanceAgreement, SmootherGuardKeepsOutOfCellsAtExactlyTheClearance) {
    const auto m = plateau_map();
    const auto lg = local_of(m);
    const auto field = smoothing::build_voronoi_field(lg, 1.0, 5.0);
    const XY over = lg.to_local({20.25, kRow36Y});
    ASSERT_FLOAT_EQ(lg.distance_at(over.x, over.y), static_cast<float>(kExact));
    smoothing::SmoothInput in;
    for (const XY p : {XY{3.0, kRow36Y}, XY{20.0, kRow36Y + 1.0}, XY{37.0, kRow36Y}})
        in.points_m.push_back(lg.to_local(p));
    in.fix_start_heading = false;
    in.fix_end_heading = false;
    smoothing::SmootherParams prm;
    prm.w_obstacle = 0.0;  // nothing keeps the path off the plateau but the guard
    prm.max_iterations = 2000;
    prm.tolerance = 0.0;  // run until no step decreases J
    prm.abs_tolerance_per_point = 0.0;
    // How many cells the path passes through at distance <= limit_m.
    const auto count_close = [&](const std::vector<XY>& pts, double limit_m) {
        int n = 0;
        for (std::size_t k = 0; k + 1 < pts.size(); ++k)
            collision::traverse_cells(lg.cell_m, pts[k], pts[k + 1], [&](int i, int j) {
                const double d = lg.distance_m[static_cast<std::size_t>(j * lg.width + i)];
                n += d <= limit_m ? 1 : 0;
                return true;
            });
        return n;
    };
    // With a guard at a little less than kExact the smoothed path enters the cells at exactly
    // kExact (the pull is real), and the verification at kExact refuses it.
    in.clearance_m = kLess;
    const auto less = smoothing::smooth_path(field, lg, in, prm);
    ASSERT_GT(count_close(less.points_m, kExact + 1e-4), 0) << less.iterations;
    EXPECT_EQ(count_close(less.points_m, kLess + 1e-4), 0);
    EXPECT_TRUE(less.feasible);
    EXPECT_TRUE(smoothing::path_clear(lg, less.points_m, kLess));
    EXPECT_FALSE(smoothing::path_clear(lg, less.points_m, kExact));
    // With the guard at kExact it never enters them, and its own verification agrees.
    in.clearance_m = kExact;
    ASSERT_TRUE(smoothing::path_clear(lg, in.points_m, kExact));
    const auto guarded = smoothing::smooth_path(field, lg, in, prm);
    EXPECT_EQ(count_close(guarded.points_m, kExact + 1e-4), 0);
    EXPECT_TRUE(guarded.feasible);
    EXPECT_GT(guarded.min_clearance_m, kExact);
    EXPECT_LT(guarded.cost_after, guarded.cost_before);  // it did smooth
}

}  // namespace
