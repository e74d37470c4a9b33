// RouteReport: ETA, metres per ground class, climb/descent and grades of a route, measured on a
// hand-made intermediate map and a ramp DEM, against hand computations.

#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "offroad/map/intermediate_map.hpp"
#include "offroad/route/route.hpp"
#include "offroad/terrain/profile.hpp"
#include "offroad/terrain/route_report.hpp"
#include "offroad/terrain/terrain.hpp"

namespace {

using offroad::geo::XY;
using offroad::map::CellClass;
using offroad::map::IntermediateMap;
using offroad::route::Route;
using offroad::route::Segment;
using offroad::route::SegmentKind;
using offroad::terrain::RouteReport;
using offroad::terrain::Terrain;
using offroad::terrain::VehicleProfile;
namespace terrain = offroad::terrain;

/// 100 x 100 m at 1 m cells, west 0, north 100: trail where x < 50, forest east of it.
IntermediateMap trail_then_forest() {
    offroad::geo::GridSpec g;
    g.width = 100;
    g.height = 100;
    g.cell_size_m = 1.0;
    g.origin_x = 0.0;
    g.origin_y = 100.0;
    IntermediateMap m(g);
    for (int r = 0; r < m.height(); ++r)
        for (int c = 0; c < m.width(); ++c)
            m.mutable_cells()[m.index(c, r)] =
                static_cast<std::uint8_t>(c < 50 ? CellClass::trail : CellClass::forest);
    return m;
}

/// The same extent as the map, 1 m pixels: z = slope * x, NaN where x >= nodata_from_x_m.
Terrain ramp(double slope, double nodata_from_x_m = 1e9) {
    std::vector<float> z(100 * 100);
    for (int r = 0; r < 100; ++r)
        for (int c = 0; c < 100; ++c) {
            const double x = c + 0.5;
            z[static_cast<std::size_t>(r * 100 + c)] = x >= nodata_from_x_m
                                                           ? std::numeric_limits<float>::quiet_NaN()
                                                           : static_cast<float>(slope * x);
        }
    return Terrain::from_elevation(std::move(z), 100, 100, 0.0, 100.0, 1.0);
}

Route straight(XY a, XY b) {
    Route r;
    r.segments.push_back({SegmentKind::offroad, {a, b}});
    return r;
}

double length_of(const RouteReport& report, const std::string& name) {
    for (const auto& [n, m] : report.length_by_ground_m)
        if (n == name) return m;
    return -1.0;
}

TEST(RouteReport, EtaOverTwoClassesIsTheHandComputation) {
    const IntermediateMap m = trail_then_forest();
    const VehicleProfile p = terrain::preset("car4x4");  // trail 30 km/h, forest 6 km/h
    const RouteReport r = terrain::report_route(straight({10, 50}, {90, 50}), m, nullptr, p);
    // 40 m at 30 km/h + 40 m at 6 km/h = 4.8 s + 24 s.
    EXPECT_NEAR(r.eta_s, 40.0 / (30.0 / 3.6) + 40.0 / (6.0 / 3.6), 1e-9);
    EXPECT_NEAR(r.eta_s, 28.8, 1e-9);
    ASSERT_EQ(r.length_by_ground_m.size(), 2u);
    EXPECT_EQ(r.length_by_ground_m[0].first, "trail");  // class order
    EXPECT_EQ(r.length_by_ground_m[1].first, "forest");
    EXPECT_NEAR(r.length_by_ground_m[0].second, 40.0, 1e-9);
    EXPECT_NEAR(r.length_by_ground_m[1].second, 40.0, 1e-9);
    ASSERT_EQ(r.samples.size(), 81u);  // every metre, both ends
    EXPECT_EQ(r.samples.front().cls, CellClass::trail);
    EXPECT_EQ(r.samples.back().cls, CellClass::forest);
    EXPECT_DOUBLE_EQ(r.samples.back().distance_m, 80.0);
    EXPECT_DOUBLE_EQ(r.samples[5].position_m.x, 15.0);
    EXPECT_DOUBLE_EQ(r.samples[5].position_m.y, 50.0);

    // The other profile gives its own speeds: tracked trail 25, forest 8 km/h.
    const RouteReport t =
        terrain::report_route(straight({10, 50}, {90, 50}), m, nullptr, terrain::preset("tracked"));
    EXPECT_NEAR(t.eta_s, 40.0 / (25.0 / 3.6) + 40.0 / (8.0 / 3.6), 1e-9);
}

TEST(RouteReport, StepsAddUpToTheRouteLength) {
    const IntermediateMap m = trail_then_forest();
    Route route;  // 30 m north-east then 40 m east (a corner), then 10 m south
    route.segments.push_back({SegmentKind::trail, {{10, 20}, {28, 44}}});
    route.segments.push_back({SegmentKind::hybrid_astar, {{28, 44}, {68, 44}, {68, 34}}});
    const RouteReport r = terrain::report_route(route, m, nullptr, terrain::preset("car4x4"), 7.0);
    ASSERT_FALSE(r.samples.empty());
    EXPECT_NEAR(r.samples.back().distance_m, 80.0, 1e-9);
    EXPECT_NEAR(r.samples.back().position_m.x, 68.0, 1e-9);
    EXPECT_NEAR(r.samples.back().position_m.y, 34.0, 1e-9);
    EXPECT_EQ(r.samples.size(), 13u);  // 0, 7, ..., 77, 80
    double sum = 0.0;
    for (const auto& [name, metres] : r.length_by_ground_m) sum += metres;
    EXPECT_NEAR(sum, 80.0, 1e-9);
    // The sample at 35 m lies on the second segment, 5 m east of the corner.
    EXPECT_NEAR(r.samples[5].position_m.x, 33.0, 1e-9);
    EXPECT_NEAR(r.samples[5].position_m.y, 44.0, 1e-9);
}

TEST(RouteReport, RampClimbAndReverseDescent) {
    const IntermediateMap m = trail_then_forest();
    const VehicleProfile p = terrain::preset("car4x4");
    const Terrain dem = ramp(0.1);  // 10 % rising eastwards
    const RouteReport up = terrain::report_route(straight({10, 50}, {90, 50}), m, &dem, p);
    ASSERT_TRUE(up.has_elevation);
    EXPECT_NEAR(up.climb_m, 8.0, 1e-4);
    EXPECT_NEAR(up.descent_m, 0.0, 1e-9);
    EXPECT_NEAR(up.max_grade_pct, 10.0, 1e-3);
    EXPECT_NEAR(up.max_slope_deg, std::atan(0.1) * 180.0 / std::numbers::pi, 1e-3);
    ASSERT_TRUE(up.samples.front().elevation_m && up.samples.back().elevation_m);
    EXPECT_NEAR(*up.samples.front().elevation_m, 1.0, 1e-4);
    EXPECT_NEAR(*up.samples.back().elevation_m, 9.0, 1e-4);
    EXPECT_DOUBLE_EQ(up.samples.front().grade_pct, 0.0);
    EXPECT_NEAR(up.samples[10].grade_pct, 10.0, 1e-3);
    // Every step climbs 10 %: the level ETA divided by the factor.
    EXPECT_NEAR(up.eta_s, 28.8 / p.grade_factor(0.1), 1e-3);

    const RouteReport down = terrain::report_route(straight({90, 50}, {10, 50}), m, &dem, p);
    ASSERT_TRUE(down.has_elevation);
    EXPECT_NEAR(down.climb_m, 0.0, 1e-9);
    EXPECT_NEAR(down.descent_m, 8.0, 1e-4);
    EXPECT_NEAR(down.max_grade_pct, 10.0, 1e-3);
    EXPECT_NEAR(down.samples[10].grade_pct, -10.0, 1e-3);
    EXPECT_LT(down.eta_s, up.eta_s);
    EXPECT_GT(down.eta_s, 28.8);  // a 10 % descent still slows a little
    EXPECT_NEAR(down.eta_s, 28.8 / p.grade_factor(-0.1), 1e-3);
}

TEST(RouteReport, NoTerrainMeansNoElevation) {
    const IntermediateMap m = trail_then_forest();
    const RouteReport r =
        terrain::report_route(straight({10, 50}, {90, 50}), m, nullptr, terrain::preset("car4x4"));
    EXPECT_FALSE(r.has_elevation);
    EXPECT_EQ(r.climb_m, 0.0);
    EXPECT_EQ(r.descent_m, 0.0);
    EXPECT_EQ(r.max_grade_pct, 0.0);
    EXPECT_EQ(r.max_slope_deg, 0.0);
    for (const auto& s : r.samples) EXPECT_FALSE(s.elevation_m.has_value());

    const auto metrics = terrain::report_metrics(r);
    ASSERT_EQ(metrics.size(), 5u);
    const char* names[] = {"eta_s", "climb_m", "descent_m", "max_grade_pct", "max_slope_deg"};
    for (std::size_t i = 0; i < 5; ++i) EXPECT_EQ(metrics[i].first, names[i]);
    EXPECT_DOUBLE_EQ(metrics[0].second, r.eta_s);
    EXPECT_EQ(metrics[1].second, 0.0);
}

TEST(RouteReport, NoDataStepsHaveNoGrade) {
    const IntermediateMap m = trail_then_forest();
    const VehicleProfile p = terrain::preset("car4x4");
    const Terrain dem = ramp(0.1, 50.0);  // no data east of x = 50
    const RouteReport r = terrain::report_route(straight({10, 50}, {90, 50}), m, &dem, p);
    ASSERT_TRUE(r.has_elevation);
    // About 4 m climbed up to x = 50 (bilinear sampling gives up a pixel next to no data).
    EXPECT_GT(r.climb_m, 3.0);
    EXPECT_LE(r.climb_m, 4.0 + 1e-4);
    EXPECT_EQ(r.descent_m, 0.0);
    EXPECT_FALSE(r.samples.back().elevation_m.has_value());
    EXPECT_EQ(r.samples.back().grade_pct, 0.0);
    // The forest half counts at level speed: 40 m / (6 km/h).
    EXPECT_GT(r.eta_s, 28.8);
    EXPECT_LT(r.eta_s, 4.8 / p.grade_factor(0.1) + 24.0 + 1e-6);
}

TEST(RouteReport, OffTheMapIsOutsideAtOneKmh) {
    const IntermediateMap m = trail_then_forest();
    const RouteReport r =
        terrain::report_route(straight({10, 50}, {10, 130}), m, nullptr, terrain::preset("car4x4"));
    EXPECT_NEAR(length_of(r, "trail"), 50.0, 1e-9);
    EXPECT_NEAR(length_of(r, "outside"), 30.0, 1e-9);
    EXPECT_NEAR(r.eta_s, 50.0 / (30.0 / 3.6) + 30.0 / (1.0 / 3.6), 1e-9);
    EXPECT_EQ(r.samples.back().cls, CellClass::outside);
}

TEST(RouteReport, EmptyAndBadInput) {
    const IntermediateMap m = trail_then_forest();
    const RouteReport empty = terrain::report_route(Route{}, m, nullptr, terrain::preset("car4x4"));
    EXPECT_TRUE(empty.samples.empty());
    EXPECT_EQ(empty.eta_s, 0.0);
    EXPECT_TRUE(empty.length_by_ground_m.empty());
    EXPECT_THROW(
        terrain::report_route(straight({1, 1}, {2, 2}), m, nullptr, terrain::preset("car4x4"), 0.0),
        std::invalid_argument);
}

}  // namespace
