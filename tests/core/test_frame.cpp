// Planning frame: CRS choice, grid extent, exact pixel <-> WGS 84 <-> grid round trips.

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "offroad/geo/frame.hpp"
#include "offroad/geo/raster.hpp"
#include "test_support.hpp"

namespace {

using offroad::geo::GeoRaster;
using offroad::geo::PlanningFrame;
using offroad::test::RasterSpec;
using offroad::test::TempDir;

// Round trips pixel -> WGS84 -> pixel and WGS84 -> pixel -> WGS84 at random positions.
void expect_round_trips(const std::string& path, std::uint32_t seed) {
    const GeoRaster raster(path);
    const PlanningFrame frame = PlanningFrame::for_raster(raster, std::nullopt);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> ux(0.0, raster.width());
    std::uniform_real_distribution<double> uy(0.0, raster.height());
    double worst_deg = 0.0;
    double worst_px = 0.0;
    for (int i = 0; i < 2000; ++i) {
        const double px = ux(rng);
        const double py = uy(rng);
        const auto ll = frame.pixel_to_wgs84(px, py);
        ASSERT_TRUE(ll);
        const auto back = frame.wgs84_to_pixel(ll->x, ll->y);
        ASSERT_TRUE(back);
        worst_px = std::max({worst_px, std::abs(back->x - px), std::abs(back->y - py)});
        const auto ll2 = frame.pixel_to_wgs84(back->x, back->y);
        ASSERT_TRUE(ll2);
        worst_deg = std::max({worst_deg, std::abs(ll2->x - ll->x), std::abs(ll2->y - ll->y)});
        // Grid <-> WGS84 too.
        const auto g = frame.wgs84_to_grid(ll->x, ll->y);
        ASSERT_TRUE(g);
        const auto ll3 = frame.grid_to_wgs84(g->x, g->y);
        ASSERT_TRUE(ll3);
        worst_deg = std::max({worst_deg, std::abs(ll3->x - ll->x), std::abs(ll3->y - ll->y)});
    }
    EXPECT_LE(worst_deg, 1e-9) << path;
    EXPECT_LE(worst_px, 1e-6) << path;
}

TEST(Frame, ProjectedRasterUsesItsOwnCrsAndPixels) {
    TempDir dir("frame-utm");
    RasterSpec spec;  // 200 x 200, 1 m, EPSG:32734
    offroad::test::write_geotiff(dir.file("utm.tif"), spec);
    const GeoRaster raster(dir.file("utm.tif"));
    const auto frame = PlanningFrame::for_raster(raster, std::nullopt);
    EXPECT_EQ(frame.crs().GetEPSGGeogCS(), 4326);
    EXPECT_NE(frame.crs_name().find("32734"), std::string::npos);
    EXPECT_EQ(frame.grid().width, 200);
    EXPECT_EQ(frame.grid().height, 200);
    EXPECT_DOUBLE_EQ(frame.grid().cell_size_m, 1.0);
    EXPECT_DOUBLE_EQ(frame.grid().origin_x, 455000.0);
    EXPECT_DOUBLE_EQ(frame.grid().origin_y, 6234000.0);
    // Pixel centres are cell centres.
    const auto p = frame.pixel_to_planning(10.5, 20.5);
    ASSERT_TRUE(p);
    const auto g = frame.grid().planning_to_grid(p->x, p->y);
    EXPECT_NEAR(g.x, 10.5, 1e-9);
    EXPECT_NEAR(g.y, 20.5, 1e-9);
    // A cell-size override keeps the extent.
    const auto coarse = PlanningFrame::for_raster(raster, 0.5);
    EXPECT_EQ(coarse.grid().width, 400);
    EXPECT_EQ(coarse.grid().height, 400);
}

TEST(Frame, GeographicRasterGetsSquareMetricCellsInALocalTransverseMercator) {
    TempDir dir("frame-geo");
    RasterSpec spec;
    spec.width = 300;
    spec.height = 400;
    spec.epsg = 4326;
    spec.geotransform = std::array<double, 6>{20.50, 0.000025, 0.0, -34.00, 0.0, -0.000025};
    offroad::test::write_geotiff(dir.file("geo.tif"), spec);
    const GeoRaster raster(dir.file("geo.tif"));
    EXPECT_TRUE(raster.is_geographic());
    const auto frame = PlanningFrame::for_raster(raster, std::nullopt);
    EXPECT_NE(frame.crs_name().find("Local Transverse Mercator"), std::string::npos);
    EXPECT_TRUE(frame.crs().IsProjected());
    // Scale 1 at the centre: 0.01 deg of latitude there is the WGS 84 meridian arc
    // M * 0.01 deg, M = a (1 - e^2) / (1 - e^2 sin^2 phi)^1.5 = 6355403 m/rad: 1109.23 m.
    const auto n = frame.wgs84_to_planning(20.50375, -34.00500);
    const auto s = frame.wgs84_to_planning(20.50375, -34.01500);
    ASSERT_TRUE(n && s);
    EXPECT_NEAR(n->y - s->y, 1109.23, 0.05);
    // 0.000025 deg at 34 S: about 2.31 m east-west, 2.77 m north-south.
    EXPECT_NEAR(frame.raster_pixel_width_m(), 2.31, 0.02);
    EXPECT_NEAR(frame.raster_pixel_height_m(), 2.77, 0.02);
    EXPECT_DOUBLE_EQ(frame.grid().cell_size_m,
                     std::min(frame.raster_pixel_width_m(), frame.raster_pixel_height_m()));
    // The grid covers every raster corner.
    for (const auto& corner : {std::array<double, 2>{0, 0}, {300, 0}, {300, 400}, {0, 400}}) {
        const auto p = frame.pixel_to_planning(corner[0], corner[1]);
        ASSERT_TRUE(p);
        const auto g = frame.grid().planning_to_grid(p->x, p->y);
        EXPECT_GE(g.x, -1e-6);
        EXPECT_GE(g.y, -1e-6);
        EXPECT_LE(g.x, frame.grid().width + 1e-6);
        EXPECT_LE(g.y, frame.grid().height + 1e-6);
    }
    // The raster's geotransform is honoured exactly in lon/lat.
    const auto ll = frame.pixel_to_wgs84(100.0, 200.0);
    ASSERT_TRUE(ll);
    EXPECT_NEAR(ll->x, 20.50 + 100 * 0.000025, 1e-10);
    EXPECT_NEAR(ll->y, -34.00 - 200 * 0.000025, 1e-10);
}

TEST(Frame, RoundTripsSyntheticRasters) {
    TempDir dir("frame-rt");
    RasterSpec utm;
    offroad::test::write_geotiff(dir.file("utm.tif"), utm);
    expect_round_trips(dir.file("utm.tif"), 1);
    RasterSpec geo;
    geo.epsg = 4326;
    geo.geotransform = std::array<double, 6>{20.50, 0.00001, 0.0, -34.00, 0.0, -0.00001};
    offroad::test::write_geotiff(dir.file("geo.tif"), geo);
    expect_round_trips(dir.file("geo.tif"), 2);
}

TEST(Frame, RoundTripsSwellendamWgs84) {
    OFFROAD_REQUIRE_SHARED(path, "swellendam/ortho_3420B_wgs84.tif");
    expect_round_trips(path, 3);
}

TEST(Frame, RoundTripsSwellendamUtm) {
    OFFROAD_REQUIRE_SHARED(path, "swellendam/ortho_3420B_utm34s.tif");
    expect_round_trips(path, 4);
}

TEST(Frame, SwellendamCopiesAgreeOnLocation) {
    OFFROAD_REQUIRE_SHARED(wgs, "swellendam/ortho_3420B_wgs84.tif");
    OFFROAD_REQUIRE_SHARED(utm, "swellendam/ortho_3420B_utm34s.tif");
    const GeoRaster a(wgs);
    const GeoRaster b(utm);
    const auto fa = PlanningFrame::for_raster(a, 0.5);
    const auto fb = PlanningFrame::for_raster(b, 0.5);
    // Ground distances agree between the local TM frame of the WGS 84 copy and the UTM frame of
    // the UTM copy, to the UTM scale error (< 0.05 % here), and each frame round-trips exactly.
    const auto a1 = fa.wgs84_to_planning(20.505, -34.01);
    const auto a2 = fa.wgs84_to_planning(20.520, -34.06);
    const auto b1 = fb.wgs84_to_planning(20.505, -34.01);
    const auto b2 = fb.wgs84_to_planning(20.520, -34.06);
    ASSERT_TRUE(a1 && a2 && b1 && b2);
    const double da = std::hypot(a2->x - a1->x, a2->y - a1->y);
    const double db = std::hypot(b2->x - b1->x, b2->y - b1->y);
    EXPECT_NEAR(da / db, 1.0, 5e-4);
    EXPECT_NEAR(da, 5716.5, 2.0);  // 0.05 deg of latitude and 0.015 deg of longitude at 34 S
    // About 5000 x 16900 cells at 0.5 m.
    EXPECT_NEAR(fa.grid().width, 5100, 150);
    EXPECT_NEAR(fa.grid().height, 16900, 150);
}

}  // namespace
