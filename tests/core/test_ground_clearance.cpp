// The ground rule (collision/ground_rule.hpp): routes keep the clearance from the true obstacle
// geometry at any cell size — local distance fields are lower bounds for every point of a cell,
// the default cell size follows the clearance, and a hand-made map with a building corner inside
// a coarse cell next to the straight path is planned around it, checked against the vectors.

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <sstream>

#include <gtest/gtest.h>

#include "offroad/collision/ground_check.hpp"
#include "offroad/collision/ground_rule.hpp"
#include "offroad/common/diagnostics.hpp"
#include "offroad/geo/raster.hpp"
#include "offroad/local/local_grid.hpp"
#include "offroad/map/map_builder.hpp"
#include "offroad/planner/cell_size.hpp"
#include "offroad/planner/planner.hpp"
#include "offroad/route/export.hpp"
#include "offroad/terrain/terrain.hpp"
#include "route_checker.hpp"
#include "test_support.hpp"

namespace {

using offroad::geo::XY;

// Synthetic raster: 200 x 200 px of 1 m in UTM 34S; world (x, y) = (X0 + u, Y0 - v).
constexpr double X0 = 455000.0;
constexpr double Y0 = 6234000.0;

TEST(GroundRule, SampleStepKeepsTheToleranceAtEveryCellSize) {
    for (const double cell : {0.05, 0.2, 0.5, 1.0, 2.31, 4.0, 10.0}) {
        const double step = offroad::collision::sample_step_m(cell);
        EXPECT_LE(step, 0.1 * cell + 1e-12) << cell;
        EXPECT_LE(step / 2.0, offroad::collision::kSampleTolerance_m + 1e-12) << cell;
        EXPECT_GT(step, 0.0);
    }
    EXPECT_LE(offroad::collision::kSampleTolerance_m, 0.1);  // the issue's bound
}

// Every point of a local cell is at least the cell's stored distance from every point of every
// blocked cell (brute force over random maps and random points), and the bound is attained.
TEST(GroundRule, LocalDistanceIsALowerBoundForEveryPointOfTheCell) {
    std::mt19937 rng(5);
    for (int trial = 0; trial < 20; ++trial) {
        offroad::geo::GridSpec spec;
        spec.width = 30;
        spec.height = 24;
        spec.cell_size_m = trial % 2 == 0 ? 0.5 : 2.31;
        spec.origin_x = 0.0;
        spec.origin_y = spec.height * spec.cell_size_m;
        offroad::map::IntermediateMap m(spec);
        std::bernoulli_distribution blocked(0.05);
        for (auto& c : m.mutable_cells())
            c = static_cast<std::uint8_t>(blocked(rng) ? offroad::map::CellClass::obstacle
                                                       : offroad::map::CellClass::free);
        const auto lg = offroad::local::cut_local_box(m, 0.0, 0.0, spec.width * spec.cell_size_m,
                                                      spec.height * spec.cell_size_m, 0.0, false);
        ASSERT_EQ(lg.width, spec.width);
        ASSERT_EQ(lg.height, spec.height);
        std::uniform_real_distribution<double> unit(0.0, 1.0);
        for (int j = 0; j < lg.height; ++j) {
            for (int i = 0; i < lg.width; ++i) {
                const double stored = lg.distance_m[static_cast<std::size_t>(j * lg.width + i)];
                double exact = 1e18;  // square-to-square distance to the nearest blocked cell
                for (int bj = 0; bj < lg.height; ++bj)
                    for (int bi = 0; bi < lg.width; ++bi)
                        if (lg.blocked[static_cast<std::size_t>(bj * lg.width + bi)] != 0)
                            exact = std::min(exact, std::hypot(std::max(std::abs(bi - i) - 1, 0),
                                                               std::max(std::abs(bj - j) - 1, 0)) *
                                                        lg.cell_m);
                if (exact > 1e17) continue;
                EXPECT_NEAR(stored, exact, 1e-4) << i << "," << j;
                // Random points of the cell against random points of the blocked cells.
                for (int k = 0; k < 4; ++k) {
                    const double px = (i + unit(rng)) * lg.cell_m;
                    const double py = (j + unit(rng)) * lg.cell_m;
                    for (int bj = 0; bj < lg.height; ++bj)
                        for (int bi = 0; bi < lg.width; ++bi) {
                            if (lg.blocked[static_cast<std::size_t>(bj * lg.width + bi)] == 0)
                                continue;
                            const double qx = std::clamp(px, bi * lg.cell_m, (bi + 1) * lg.cell_m);
                            const double qy = std::clamp(py, bj * lg.cell_m, (bj + 1) * lg.cell_m);
                            ASSERT_GE(std::hypot(px - qx, py - qy), stored - 1e-4);
                        }
                }
            }
        }
    }
}

TEST(GroundRule, DefaultCellSizeFollowsTheClearance) {
    using offroad::planner::choose_cell_size;
    // A coarse orthophoto is planned at clearance / 2.
    auto c = choose_cell_size(2.31, std::nullopt, 1.2);
    EXPECT_DOUBLE_EQ(c.cell_m, 0.6);
    EXPECT_FALSE(c.user_given);
    EXPECT_TRUE(c.warning.empty());
    EXPECT_NE(c.reason.find("clearance 1.2 m / 2"), std::string::npos) << c.reason;
    // A raster within [clearance / 8, clearance / 2] keeps its resolution.
    c = choose_cell_size(0.5, std::nullopt, 1.2);
    EXPECT_DOUBLE_EQ(c.cell_m, 0.5);
    EXPECT_NE(c.reason.find("the raster's resolution"), std::string::npos) << c.reason;
    c = choose_cell_size(0.2, std::nullopt, 1.2);
    EXPECT_DOUBLE_EQ(c.cell_m, 0.2);
    // A drone image finer than needed is planned at clearance / 8.
    c = choose_cell_size(0.03, std::nullopt, 1.2);
    EXPECT_DOUBLE_EQ(c.cell_m, 0.15);
    EXPECT_NE(c.reason.find("finer than needed"), std::string::npos) << c.reason;
    // A wider vehicle allows coarser cells; centimetres are floored.
    EXPECT_DOUBLE_EQ(choose_cell_size(2.31, std::nullopt, 1.25).cell_m, 0.62);
    // The user's value wins; coarser than clearance / 2 it warns with the consequence.
    c = choose_cell_size(0.5, 2.31, 1.2);
    EXPECT_DOUBLE_EQ(c.cell_m, 2.31);
    EXPECT_TRUE(c.user_given);
    EXPECT_NE(c.warning.find("coarser than 0.6 m"), std::string::npos) << c.warning;
    EXPECT_NE(c.warning.find("gaps narrower than"), std::string::npos) << c.warning;
    EXPECT_TRUE(choose_cell_size(0.5, 0.6, 1.2).warning.empty());
    EXPECT_TRUE(choose_cell_size(0.5, 0.25, 1.2).warning.empty());
}

std::string world_ring(const std::vector<std::array<double, 2>>& grid_pts) {
    std::vector<std::array<double, 2>> pts;
    for (const auto& p : grid_pts) pts.push_back({X0 + p[0], Y0 - p[1]});
    pts.push_back(pts.front());
    return R"({"type":"Polygon","coordinates":[)" + offroad::test::coords(pts) + "]}";
}

// The synthetic raster and one building, south-east corner at (u 103.6 m, v 83.6 m), written
// into dir: (raster path, buildings path).
std::pair<std::string, std::string> corner_building_files(const offroad::test::TempDir& dir) {
    const std::string raster_path = dir.file("base.tif");
    offroad::test::write_geotiff(raster_path, {});
    const std::string buildings = dir.file("buildings.geojson");
    offroad::test::write_text(
        buildings, offroad::test::feature_collection(
                       {{R"({"building":"yes"})",
                         world_ring({{90, 70}, {103.6, 70}, {103.6, 83.6}, {90, 83.6}})}}));
    return {raster_path, buildings};
}

// A building whose south-east corner (u 103.6 m, v 83.6 m) lies inside a 4 m cell (column 25,
// row 20), next to a straight start-goal line 0.9 m south of it (v = 84.5 m, in the free row 21).
// Measured centre to centre the row-21 cells are 4 m from the blocked ones and look free at
// 1.2 m, so the straight line would pass 0.9 m from the building. By the ground rule the route
// swerves and keeps >= 1.1 m from the true polygon at every cell size.
TEST(GroundRule, BuildingCornerInsideACoarseCellNextToThePath) {
    offroad::test::TempDir dir("ground");
    const auto [raster_path, buildings] = corner_building_files(dir);
    const offroad::geo::GeoRaster raster(raster_path);
    const offroad::test::VectorRouteChecker checker({{buildings, 0.0, false}}, {}, 32734);
    ASSERT_EQ(checker.obstacle_count(), 1u);
    for (const double cell : {4.0, 2.31, 1.0, 0.5}) {
        offroad::map::MapBuilder builder(raster, cell);
        offroad::common::Diagnostics d;
        builder.add_layer({buildings, std::nullopt, std::nullopt}, d);
        builder.build();
        const auto& frame = builder.frame();
        const auto sm = frame.grid().grid_to_planning(20.0 / cell, 84.5 / cell);
        const auto gm = frame.grid().grid_to_planning(180.0 / cell, 84.5 / cell);
        const auto s = frame.planning_to_wgs84(sm.x, sm.y);
        const auto g = frame.planning_to_wgs84(gm.x, gm.y);
        ASSERT_TRUE(s && g);
        offroad::route::RouteInfo info;
        info.start = {s->x, s->y, 90.0};
        info.goal = {g->x, g->y, 90.0};
        // The straight line is what the checker must reject (0.9 m from the corner).
        offroad::route::Route straight;
        straight.segments.push_back({offroad::route::SegmentKind::offroad, {sm, gm}});
        const std::string line_path = dir.file("straight.geojson");
        offroad::route::write_geojson(straight, frame, info, line_path);
        EXPECT_NE(checker.check(line_path, 1.2, 0.1, s->x, s->y, g->x, g->y), "") << cell;
        offroad::planner::Planner planner(builder);
        for (const bool drivable : {false, true}) {
            offroad::planner::PlannerParams p;
            p.use_trails = false;
            p.drivable = drivable;
            p.drivable_params.smooth = drivable;
            const auto r = planner.plan({sm, 90.0}, {gm, 90.0}, p);
            ASSERT_TRUE(r.ok()) << cell << ": " << r.error;
            const std::string path = dir.file("route.geojson");
            offroad::route::write_geojson(r.route, frame, info, path);
            EXPECT_EQ(checker.check(path, 1.2, 0.1, s->x, s->y, g->x, g->y), "")
                << "cell " << cell << (drivable ? " drivable" : " global");
            EXPECT_LT(r.route.length_m(), 175.0) << cell;  // a swerve, not a detour round the block
            // At 4 m cells the first try runs straight along row 21 and fails the ground check.
            if (cell == 4.0) {
                EXPECT_TRUE(r.ground_replanned);
            }
        }
    }
}

// check_path measures the true polygon where the cells are too coarse to decide: paths 0.9, 1.1
// and 1.14 m from the building are rejected, 1.18 and 1.4 m accepted (clearance 1.2 m, tolerance
// 0.04 m), although all of them run through cells the ground rule's grid blocks.
TEST(GroundRule, CheckPathMeasuresTheTrueGeometry) {
    offroad::test::TempDir dir("ground-check");
    const auto [raster_path, buildings] = corner_building_files(dir);
    const offroad::geo::GeoRaster raster(raster_path);
    offroad::map::MapBuilder builder(raster, 1.0);
    offroad::common::Diagnostics d;
    builder.add_layer({buildings, std::nullopt, std::nullopt}, d);
    builder.build();
    const auto ground = offroad::search::OccupancyGrid::from_map(builder.map(), 1.2);
    const auto& g = builder.frame().grid();
    const auto path_at = [&](double v) {
        return std::vector<XY>{g.grid_to_planning(20.0, v), g.grid_to_planning(180.0, v)};
    };
    const struct {
        double v;
        bool ok;
    } cases[] = {{84.5, false}, {84.7, false}, {84.74, false}, {84.78, true}, {85.0, true}};
    for (const auto& c : cases) {
        const auto r = offroad::collision::check_path(path_at(c.v), builder, ground, 1.2);
        EXPECT_EQ(r.ok, c.ok) << "v " << c.v;
        EXPECT_GT(r.measured, 0) << "v " << c.v;  // every case crosses blocked ground-grid cells
        if (!r.ok) {
            const XY w = g.planning_to_grid(r.worst_m.x, r.worst_m.y);
            EXPECT_NEAR(w.y, c.v, 1e-6);
            EXPECT_GT(w.x, 88.0);
            EXPECT_LT(w.x, 106.0);
        }
    }
    // Far from everything nothing is measured.
    const auto far = offroad::collision::check_path(path_at(150.0), builder, ground, 1.2);
    EXPECT_TRUE(far.ok);
    EXPECT_EQ(far.measured, 0);
    // The cells alone: to the building's cells (row 83 ends at v 84) the 85.0 path is 1.0 m.
    EXPECT_NEAR(offroad::collision::distance_to_blocked_m(builder.map(), {100.0, 85.0}, 5.0), 1.0,
                1e-9);
}

}  // namespace

namespace {

// A river (v 90..110 m, every u) crossed by a track bridge along u = 100 m, 4.6 m wide: its true
// deck edges are at u 97.7 and 102.3 m, while the 1 m cells painted by centre make the deck
// u 98..102. Paths along the bridge at u = 100 + offset are judged against the river minus the
// true deck: 1.1 m off-centre keeps 1.2 m from the water (although 0.9 m from its cells), 1.2 m
// off-centre keeps only 1.1 m, and a path beside the bridge is in the water.
TEST(GroundRule, CheckPathMeasuresTheRiverMinusTheTrueBridgeDeck) {
    offroad::test::TempDir dir("ground-check-bridge");
    const std::string raster_path = dir.file("base.tif");
    offroad::test::write_geotiff(raster_path, {});
    const std::string layer = dir.file("features.geojson");
    const std::string bridge_line =
        R"({"type":"LineString","coordinates":)" +
        offroad::test::coords({{X0 + 100.0, Y0 - 70.0}, {X0 + 100.0, Y0 - 130.0}}) + "}";
    offroad::test::write_text(
        layer,
        offroad::test::feature_collection(
            {{R"({"natural":"water"})", world_ring({{0, 90}, {200, 90}, {200, 110}, {0, 110}})},
             {R"({"highway":"track","bridge":"yes","width":"4.6"})", bridge_line}}));
    const offroad::geo::GeoRaster raster(raster_path);
    offroad::map::MapBuilder builder(raster, 1.0);
    offroad::common::Diagnostics d;
    builder.add_layer({layer, std::nullopt, std::nullopt}, d);
    builder.build();
    // The cells: the deck is columns 98..101; columns 97 and 102 are water.
    ASSERT_EQ(builder.map().at(98, 100), offroad::map::CellClass::trail);
    ASSERT_EQ(builder.map().at(101, 100), offroad::map::CellClass::trail);
    ASSERT_EQ(builder.map().at(97, 100), offroad::map::CellClass::water);
    ASSERT_EQ(builder.map().at(102, 100), offroad::map::CellClass::water);
    const auto ground = offroad::search::OccupancyGrid::from_map(builder.map(), 1.2);
    const auto& g = builder.frame().grid();
    const struct {
        double offset;
        bool ok;
    } cases[] = {{0.0, true},    {1.1, true},  {-1.1, true}, {1.2, false},
                 {-1.25, false}, {1.5, false}, {3.0, false}};
    for (const auto& c : cases) {
        const std::vector<XY> path{g.grid_to_planning(100.0 + c.offset, 75.0),
                                   g.grid_to_planning(100.0 + c.offset, 125.0)};
        const auto r = offroad::collision::check_path(path, builder, ground, 1.2);
        EXPECT_EQ(r.ok, c.ok) << "offset " << c.offset;
        EXPECT_GT(r.measured, 0) << "offset " << c.offset;
        if (!r.ok) {
            const XY w = g.planning_to_grid(r.worst_m.x, r.worst_m.y);
            EXPECT_GT(w.y, 88.0) << "offset " << c.offset;
            EXPECT_LT(w.y, 112.0) << "offset " << c.offset;
        }
    }
}

// Steep ground is the slope sampled at cell centres: its clearance is measured to the centre of
// a steep cell, other blocked cells to their squares. On a 30 degree ramp (u 80..120 m) limited
// to 20 degrees, a point 1.3 m west of the first steep cell's centre is 1.3 m from it.
TEST(GroundRule, SteepCellsAreMeasuredToTheirSamplePoint) {
    offroad::test::TempDir dir("ground-check-steep");
    const std::string raster_path = dir.file("base.tif");
    offroad::test::write_geotiff(raster_path, {});
    const offroad::geo::GeoRaster raster(raster_path);
    offroad::map::MapBuilder builder(raster, 1.0);
    constexpr int n = 120;
    std::vector<float> z(static_cast<std::size_t>(n) * n);
    for (int r = 0; r < n; ++r)
        for (int c = 0; c < n; ++c)
            z[static_cast<std::size_t>(r) * n + c] = static_cast<float>(
                std::tan(M_PI / 6.0) * std::clamp(-19.0 + 2.0 * c - 80.0, 0.0, 40.0));
    builder.set_terrain(
        std::make_shared<const offroad::terrain::Terrain>(offroad::terrain::Terrain::from_elevation(
            std::move(z), n, n, X0 - 20.0, Y0 + 20.0, 2.0)),
        20.0);
    builder.build();
    const auto& m = builder.map();
    const int row = 100;
    int first = -1;
    for (int x = 0; x < m.width() && first < 0; ++x)
        if (m.at(x, row) == offroad::map::CellClass::steep) first = x;
    ASSERT_GT(first, 60);
    ASSERT_LT(first, 100);
    for (int y = row - 3; y <= row + 3; ++y)  // a straight edge: the same column nearby
        ASSERT_EQ(m.at(first, y), offroad::map::CellClass::steep);
    for (int x = first - 5; x < first; ++x) ASSERT_TRUE(offroad::map::is_traversable(m.at(x, row)));
    const XY p{first + 0.5 - 1.3, row + 0.5};
    EXPECT_NEAR(offroad::collision::distance_to_blocked_m(m, p, 5.0), 1.3, 1e-9);
    EXPECT_NEAR(offroad::collision::distance_to_blocked_m(m, p, 5.0, true), 1.3, 1e-9);
}

}  // namespace
