// Route metrics: curvature of resampled routes, CSD, MOD against a map with known obstacles.

#include <cmath>

#include <gtest/gtest.h>

#include "offroad/local/local_grid.hpp"
#include "offroad/map/intermediate_map.hpp"
#include "offroad/route/metrics.hpp"

namespace {

using offroad::geo::XY;

TEST(RouteMetrics, ResampleIsUniformAndKeepsEnds) {
    const std::vector<XY> poly{{0, 0}, {10.3, 0}, {10.3, 5.2}};
    const auto r = offroad::route::resample(poly, 1.0);
    EXPECT_DOUBLE_EQ(r.front().x, 0.0);
    EXPECT_DOUBLE_EQ(r.back().y, 5.2);
    for (std::size_t i = 1; i + 1 < r.size(); ++i) {
        // Points lie on the polyline at arc length i (within the corner's chord shortcut).
        EXPECT_LE(std::hypot(r[i].x - r[i - 1].x, r[i].y - r[i - 1].y), 1.0 + 1e-9);
    }
    EXPECT_EQ(r.size(), 17u);  // 15.5 m: samples at 0..15 and the end
}

TEST(RouteMetrics, CircleHasConstantCurvature) {
    std::vector<XY> circle;
    const double radius = 10.0;
    for (int i = 0; i <= 2000; ++i) {
        const double a = M_PI * i / 2000.0;
        circle.push_back({radius * std::cos(a), radius * std::sin(a)});
    }
    const auto pts = offroad::route::resample(circle, 1.0);
    const auto k = offroad::route::curvatures(pts);
    ASSERT_GT(k.size(), 20u);
    for (std::size_t i = 0; i + 1 < k.size(); ++i) EXPECT_NEAR(k[i], 1.0 / radius, 2e-3) << i;
}

TEST(RouteMetrics, ModAndCsdOnAMap) {
    offroad::geo::GridSpec spec;
    spec.width = 200;
    spec.height = 100;
    spec.cell_size_m = 0.5;
    spec.origin_x = 1000.0;
    spec.origin_y = 2000.0;
    offroad::map::IntermediateMap m(spec);
    auto cells = m.mutable_cells();
    std::fill(cells.begin(), cells.end(), static_cast<std::uint8_t>(offroad::map::CellClass::free));
    // A building row at grid row 20 (planning y = 2000 - 10.25 m centre).
    for (int c = 50; c < 150; ++c) cells[m.index(c, 20)] = static_cast<std::uint8_t>(offroad::map::CellClass::obstacle);
    offroad::route::Route r;
    offroad::route::Segment s;
    s.points_m = {{1010.0, 2000.0 - 15.25}, {1090.0, 2000.0 - 15.25}};  // 5 m below the building row centres
    r.segments.push_back(s);
    const auto met = offroad::route::measure(r, m);
    EXPECT_NEAR(met.length_m, 80.0, 1e-9);
    EXPECT_NEAR(met.mod_m, 5.0, 0.26);  // cell-centre distances, within half a cell
    EXPECT_NEAR(met.csd, 0.0, 1e-12);
    EXPECT_NEAR(met.max_abs_curvature, 0.0, 1e-12);
}

}  // namespace
