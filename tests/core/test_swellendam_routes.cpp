// Issue 3 acceptance on the real Swellendam data (skipped when ../shared/data is absent): 100
// random pairs >= 1 km apart in free space, 0.5 m cells, clearance 1.2 m, with trails (both
// methods) and without: >= 99 % routed, every route clear of the original buildings, dams and
// park by the clearance (within 0.1 m: the ground rule), starting and ending at the given points.

#include <cstdio>

#include <gtest/gtest.h>

#include "offroad/geo/raster.hpp"
#include "offroad/map/map_builder.hpp"
#include "offroad/planner/cell_size.hpp"
#include "offroad/planner/pair_sampler.hpp"
#include "offroad/planner/planner.hpp"
#include "offroad/route/export.hpp"
#include "route_checker.hpp"
#include "test_support.hpp"

namespace {

using offroad::planner::PlannerParams;

/// The route written as GeoJSON to `path` and checked against the vectors in strict mode (0.1 m):
/// "" or the checker's problem.
std::string export_and_check(const offroad::route::Route& route,
                             const offroad::map::MapBuilder& builder,
                             const offroad::planner::SampledPair& pr,
                             const offroad::test::VectorRouteChecker& checker,
                             const std::string& path, double clearance_m,
                             double max_curvature = 0.0) {
    const auto s = builder.frame().planning_to_wgs84(pr.start_m.x, pr.start_m.y);
    const auto g = builder.frame().planning_to_wgs84(pr.goal_m.x, pr.goal_m.y);
    if (!s || !g) return "pair ends cannot be projected";
    offroad::route::RouteInfo info;
    info.start = {s->x, s->y, pr.start_bearing_deg};
    info.goal = {g->x, g->y, pr.goal_bearing_deg};
    offroad::route::write_geojson(route, builder.frame(), info, path);
    return checker.check(path, clearance_m, 0.1, s->x, s->y, g->x, g->y, 1.0, max_curvature);
}

/// Loads the Swellendam layers (the park as restricted) into the builder and builds the map.
void add_swellendam_layers(offroad::map::MapBuilder& builder, const std::string& dir) {
    offroad::common::Diagnostics d;
    for (const char* f : {"trails", "roads", "water", "buildings"})
        builder.add_layer({dir + "/" + f + ".geojson", std::nullopt, std::nullopt}, d);
    builder.add_layer(
        {dir + "/protected_areas.geojson", offroad::map::FeatureClass::restricted, std::nullopt},
        d);
    builder.build();
}

TEST(SwellendamRoutes, HundredPairsRoutedAndClearOfTheRealObstacles) {
    OFFROAD_REQUIRE_SHARED(raster_path, "swellendam/ortho_3420B_wgs84.tif");
    const std::string dir = offroad::test::shared_data("swellendam");
    const offroad::geo::GeoRaster raster(raster_path);
    offroad::map::MapBuilder builder(raster, 0.5);
    add_swellendam_layers(builder, dir);
    const offroad::test::VectorRouteChecker checker(
        {{dir + "/buildings.geojson", 0.0, false},
         {dir + "/water.geojson", 0.0, false},
         {dir + "/protected_areas.geojson", 0.0, false}},
        {}, 32734);

    const double clearance = 1.2;
    const auto grid = offroad::search::OccupancyGrid::from_map(builder.map(), clearance);
    const auto pairs =
        offroad::planner::sample_pairs(grid, builder.frame().grid(), 100, 1000.0, 2026);
    ASSERT_EQ(pairs.size(), 100u);

    offroad::planner::Planner planner(builder);
    offroad::test::TempDir tmp("sw-routes");
    struct Mode {
        const char* name;
        bool trails;
        offroad::trails::TrailMethod method;
    };
    for (const Mode mode : {Mode{"graph", true, offroad::trails::TrailMethod::graph},
                            Mode{"wavefront", true, offroad::trails::TrailMethod::wavefront},
                            Mode{"no-trails", false, offroad::trails::TrailMethod::graph}}) {
        PlannerParams p;
        p.clearance_m = clearance;
        p.use_trails = mode.trails;
        p.trail_method = mode.method;
        p.drivable =
            false;  // this test is about the global routes (the drivable stage has its own)
        int found = 0;
        int checked_bad = 0;
        for (std::size_t i = 0; i < pairs.size(); ++i) {
            const auto& pr = pairs[i];
            const auto r = planner.plan({pr.start_m, pr.start_bearing_deg},
                                        {pr.goal_m, pr.goal_bearing_deg}, p);
            if (!r.ok()) {
                ADD_FAILURE() << mode.name << " pair " << i << ": "
                              << r.error;  // reported; 1 % allowed below
                continue;
            }
            ++found;
            const std::string problem = export_and_check(
                r.route, builder, pr, checker,
                tmp.file(std::string(mode.name) + "_" + std::to_string(i) + ".geojson"), clearance);
            if (!problem.empty()) {
                ++checked_bad;
                ADD_FAILURE() << mode.name << " pair " << i << ": " << problem;
            }
        }
        EXPECT_GE(found, 99) << mode.name;
        EXPECT_EQ(checked_bad, 0) << mode.name;
    }
}

// Issue 14: the clearance holds on the ground at every cell size. The Swellendam orthophoto with
// its layers, 100 seeded pairs (drivable bearings), the default vehicle (clearance 1.2 m),
// drivable routes at 0.25, 0.5, 1, 2.31 and 4 m cells and at the default cell size, with trails and
// without, without and with the app's smoothing: every route keeps >= 1.1 m (clearance - 0.1 m)
// from the original buildings, dams and park by the independent check, with |curvature| <=
// 1.15 / rho_min at 1 m; a pair that is not planned says which pose or what stopped it.
// (bench/cell_size_bench.sh measures the same on its own pairs.)
TEST(SwellendamRoutes, ClearanceHoldsOnTheGroundAtEveryCellSize) {
    OFFROAD_REQUIRE_SHARED(raster_path, "swellendam/ortho_3420B_wgs84.tif");
    const std::string dir = offroad::test::shared_data("swellendam");
    const offroad::geo::GeoRaster raster(raster_path);
    const offroad::test::VectorRouteChecker checker(
        {{dir + "/buildings.geojson", 0.0, false},
         {dir + "/water.geojson", 0.0, false},
         {dir + "/protected_areas.geojson", 0.0, false}},
        {}, 32734);
    const double clearance = 1.2;
    std::vector<offroad::planner::SampledPair> pairs;
    offroad::test::TempDir tmp("sw-cells");
    const auto choice = offroad::planner::choose_cell_size(raster, std::nullopt, clearance);
    EXPECT_NEAR(choice.cell_m, 0.6, 1e-9) << choice.reason;
    for (const double cell : {0.5, 0.25, 1.0, 2.31, 4.0, choice.cell_m}) {
        offroad::map::MapBuilder builder(raster, cell);
        add_swellendam_layers(builder, dir);
        offroad::planner::Planner planner(builder);
        if (pairs.empty()) {  // sampled once, on the 0.5 m map
            const auto grid = offroad::search::OccupancyGrid::from_map(builder.map(), clearance);
            pairs =
                offroad::planner::sample_pairs(grid, builder.frame().grid(), 100, 1000.0, 1, 4.33);
            ASSERT_EQ(pairs.size(), 100u);
        }
        for (const bool trails : {true, false}) {
            for (const bool smooth : {false, true}) {
                PlannerParams p;
                p.clearance_m = clearance;
                p.use_trails = trails;
                p.drivable = true;
                p.drivable_params.smooth = smooth;
                const double kmax = 1.15 / p.drivable_params.vehicle.min_turning_radius_m();
                int found = 0;
                for (std::size_t i = 0; i < pairs.size(); ++i) {
                    const auto& pr = pairs[i];
                    const std::string label =
                        "cell " + std::to_string(cell) + (trails ? " trails" : " no-trails") +
                        (smooth ? " smooth" : "") + " pair " + std::to_string(i);
                    const auto r = planner.plan({pr.start_m, pr.start_bearing_deg},
                                                {pr.goal_m, pr.goal_bearing_deg}, p);
                    if (!r.ok()) {
                        // Not planned: the reason names the pose or what stopped it.
                        EXPECT_TRUE(r.error.rfind("start ", 0) == 0 ||
                                    r.error.rfind("goal ", 0) == 0 ||
                                    r.error.rfind("no drivable route", 0) == 0)
                            << label << ": " << r.error;
                        std::printf("%s: %s\n", label.c_str(), r.error.c_str());
                        continue;
                    }
                    ++found;
                    EXPECT_EQ(export_and_check(r.route, builder, pr, checker,
                                               tmp.file("route.geojson"), clearance, kmax),
                              "")
                        << label;
                }
                std::printf("cell %.2f m %s%s: %d of %zu found\n", cell,
                            trails ? "trails" : "no-trails", smooth ? " smooth" : "", found,
                            pairs.size());
                // Where the cells are no coarser than the default, every pair is planned.
                if (cell <= choice.cell_m + 1e-9) {
                    EXPECT_EQ(found, static_cast<int>(pairs.size())) << cell;
                }
            }
        }
    }
}

}  // namespace
