// Terrain: elevations and Horn slopes (GDAL's DEM processing) of analytic surfaces, bilinear
// sampling, no-data and outside handling; DEM loading through a PlanningFrame compared with the
// gdalwarp + gdaldem binaries.

#include <cmath>
#include <functional>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "offroad/terrain/terrain.hpp"

namespace {

using offroad::geo::XY;
using offroad::terrain::Terrain;

constexpr double kPi = 3.14159265358979323846;
constexpr double kWest = 455000.0;
constexpr double kNorth = 6234000.0;

double deg(double rad) {
    return rad * 180.0 / kPi;
}

/// A size x size DEM of pixel p whose pixel centres hold f(x, y), x/y in metres from the DEM's
/// centre (east, north).
Terrain surface(int size, double p, const std::function<double(double, double)>& f) {
    std::vector<float> z(static_cast<std::size_t>(size) * static_cast<std::size_t>(size));
    const double half = size * p / 2.0;
    for (int r = 0; r < size; ++r)
        for (int c = 0; c < size; ++c)
            z[static_cast<std::size_t>(r * size + c)] =
                static_cast<float>(f((c + 0.5) * p - half, half - (r + 0.5) * p));
    return Terrain::from_elevation(std::move(z), size, size, kWest, kNorth, p);
}

/// The planning point of local coordinates (x, y) from the centre of a size x size DEM.
XY at(int size, double p, double x, double y) {
    return {kWest + size * p / 2.0 + x, kNorth - size * p / 2.0 + y};
}

/// Every pixel of a plane's slope raster is its analytic slope, edges included
/// (-compute_edges extrapolates the missing row or column linearly), except the four corner
/// pixels: there GDAL extrapolates only one of the two directions and repeats the corner value
/// for the other, which halves that component. They stay between half and all of the slope.
void expect_plane_slope(const Terrain& t, double expected_deg) {
    const int w = t.width();
    const int h = t.height();
    for (int r = 0; r < h; ++r)
        for (int c = 0; c < w; ++c) {
            const float s = t.slope_raster()[static_cast<std::size_t>(r * w + c)];
            if ((c == 0 || c == w - 1) && (r == 0 || r == h - 1)) {
                EXPECT_GE(s, deg(std::atan(std::tan(expected_deg * kPi / 180.0) / 2.0)) - 1e-3);
                EXPECT_LE(s, expected_deg + 1e-3);
            } else {
                EXPECT_NEAR(s, expected_deg, 1e-3) << c << " " << r;
            }
        }
}

TEST(Terrain, PlaneHasItsAnalyticSlopeEverywhereButTheCorners) {
    const double a = 0.12;
    const double b = -0.05;
    const auto t = surface(40, 2.0, [&](double x, double y) { return 300.0 + a * x + b * y; });
    const double expected = deg(std::atan(std::hypot(a, b)));
    ASSERT_EQ(t.slope_raster().size(), 40U * 40U);
    expect_plane_slope(t, expected);
    EXPECT_EQ(t.width(), 40);
    EXPECT_EQ(t.height(), 40);
    EXPECT_DOUBLE_EQ(t.pixel_m(), 2.0);
    EXPECT_DOUBLE_EQ(t.west_m(), kWest);
    EXPECT_DOUBLE_EQ(t.north_m(), kNorth);
    EXPECT_DOUBLE_EQ(t.coverage(), 1.0);
    EXPECT_EQ(t.source(), "");
    EXPECT_GE(t.memory_bytes(), 2U * 40U * 40U * sizeof(float));
    // Sampled anywhere, edges included.
    for (const XY q : {at(40, 2.0, 0.3, 0.7), at(40, 2.0, -35.9, 39.9), at(40, 2.0, 39.9, -35.9)}) {
        const auto s = t.slope_deg(q);
        ASSERT_TRUE(s.has_value());
        EXPECT_NEAR(*s, expected, 1e-3);
    }
}

TEST(Terrain, SteepPlaneSlopeIsNotSmall) {
    // 45 degrees: a wrong scale (e.g. the pixel size ignored) would show.
    const auto t = surface(20, 5.0, [](double x, double) { return x; });
    expect_plane_slope(t, 45.0);
}

TEST(Terrain, BilinearIsExactOnAPlane) {
    const auto f = [](double x, double y) { return 120.0 + 0.3 * x - 0.7 * y; };
    const int n = 30;
    const double p = 3.0;
    const auto t = surface(n, p, f);
    for (double x = -44.9; x < 45.0; x += 3.7)
        for (double y = -44.9; y < 45.0; y += 2.9) {
            const auto z = t.elevation_m(at(n, p, x, y));
            ASSERT_TRUE(z.has_value()) << x << " " << y;
            EXPECT_NEAR(*z, f(x, y), 1e-3) << x << " " << y;
        }
    // Exactly at a pixel centre: the stored value.
    const auto z = t.elevation_m({kWest + 1.5 * p, kNorth - 2.5 * p});
    ASSERT_TRUE(z.has_value());
    EXPECT_FLOAT_EQ(static_cast<float>(*z), t.elevation_raster()[2 * n + 1]);
}

TEST(Terrain, BilinearIsNotNearestNeighbour) {
    // Between two pixel centres the value is their mean, not either of them.
    std::vector<float> z{0.0F, 10.0F, 0.0F, 10.0F};
    const auto t = Terrain::from_elevation(z, 2, 2, 0.0, 2.0, 1.0);
    const auto mid = t.elevation_m({1.0, 1.0});
    ASSERT_TRUE(mid.has_value());
    EXPECT_NEAR(*mid, 5.0, 1e-9);
    const auto quarter = t.elevation_m({0.75, 1.5});
    ASSERT_TRUE(quarter.has_value());
    EXPECT_NEAR(*quarter, 2.5, 1e-9);
}

TEST(Terrain, ConeHasConstantSlopeAwayFromTheApex) {
    const double k = 0.4;  // rise per metre: atan(0.4) = 21.8 degrees
    const int n = 101;
    const double p = 1.0;
    const auto t = surface(n, p, [&](double x, double y) { return 500.0 - k * std::hypot(x, y); });
    const double expected = deg(std::atan(k));
    int checked = 0;
    for (int r = 1; r < n - 1; ++r)
        for (int c = 1; c < n - 1; ++c) {
            const double x = (c + 0.5) * p - n * p / 2.0;
            const double y = n * p / 2.0 - (r + 0.5) * p;
            if (std::hypot(x, y) < 8.0) continue;
            EXPECT_NEAR(t.slope_raster()[static_cast<std::size_t>(r * n + c)], expected, 0.3)
                << c << " " << r;
            ++checked;
        }
    EXPECT_GT(checked, 9000);
    // At the apex Horn's differences cancel: the slope there is far below the flanks'.
    const auto apex = t.slope_deg(at(n, p, 0.0, 0.0));
    ASSERT_TRUE(apex.has_value());
    EXPECT_LT(*apex, expected - 5.0);
}

TEST(Terrain, SaddleSlopeGrowsAsAtanOfTwoARadius) {
    const double a = 0.002;
    const int n = 101;
    const double p = 2.0;
    const auto t = surface(n, p, [&](double x, double y) { return 50.0 + a * (x * x - y * y); });
    // Interior pixels: Horn's central differences are exact on a quadratic.
    for (int r = 1; r < n - 1; ++r)
        for (int c = 1; c < n - 1; ++c) {
            const double x = (c + 0.5) * p - n * p / 2.0;
            const double y = n * p / 2.0 - (r + 0.5) * p;
            EXPECT_NEAR(t.slope_raster()[static_cast<std::size_t>(r * n + c)],
                        deg(std::atan(2.0 * a * std::hypot(x, y))), 2e-3)
                << c << " " << r;
        }
    // Sampled between centres: bilinear of the exact pixel slopes, within a small tolerance.
    for (const auto& [x, y] : std::vector<std::pair<double, double>>{{30.3, -20.1}, {-70.0, 5.5}}) {
        const auto s = t.slope_deg(at(n, p, x, y));
        ASSERT_TRUE(s.has_value());
        EXPECT_NEAR(*s, deg(std::atan(2.0 * a * std::hypot(x, y))), 0.05);
    }
}

TEST(Terrain, NoDataGivesNulloptAroundItAndValuesElsewhere) {
    const int n = 20;
    const double p = 1.0;
    std::vector<float> z(n * n);
    for (int r = 0; r < n; ++r)
        for (int c = 0; c < n; ++c) z[static_cast<std::size_t>(r * n + c)] = 0.1F * c;
    z[5 * n + 7] = std::numeric_limits<float>::quiet_NaN();  // column 7, row 5
    const auto t = Terrain::from_elevation(z, n, n, 0.0, n * p, p);
    EXPECT_NEAR(t.coverage(), 1.0 - 1.0 / (n * n), 1e-12);
    // The NaN pixel itself and points whose 4 neighbours include it.
    for (const XY q : {XY{7.5, 14.5}, XY{7.1, 14.9}, XY{7.9, 14.1}, XY{6.6, 14.6}, XY{8.4, 13.6}}) {
        EXPECT_FALSE(t.elevation_m(q).has_value()) << q.x << " " << q.y;
        EXPECT_FALSE(t.slope_deg(q).has_value()) << q.x << " " << q.y;
    }
    EXPECT_TRUE(std::isnan(t.slope_raster()[5 * n + 7]));
    // One pixel further: the four neighbours all have data.
    const auto z2 = t.elevation_m({9.5, 14.5});
    ASSERT_TRUE(z2.has_value());
    EXPECT_NEAR(*z2, 0.9, 1e-6);
    // Neighbours of the hole still get a slope (-compute_edges), a plausible one.
    const float next = t.slope_raster()[5 * n + 8];
    EXPECT_FALSE(std::isnan(next));
    EXPECT_GE(next, 0.0F);
    EXPECT_LE(next, deg(std::atan(0.1)) + 1e-3);
    const auto far = t.slope_deg({15.5, 3.5});
    ASSERT_TRUE(far.has_value());
    EXPECT_NEAR(*far, deg(std::atan(0.1)), 1e-3);
}

TEST(Terrain, OutsideTheRasterIsNullopt) {
    const auto t = surface(10, 2.0, [](double x, double) { return x; });
    const double e = kWest + 20.0;
    const double s = kNorth - 20.0;
    for (const XY q : {XY{kWest - 0.01, kNorth - 5.0}, XY{e + 0.01, kNorth - 5.0},
                       XY{kWest + 5.0, kNorth + 0.01}, XY{kWest + 5.0, s - 0.01}, XY{-1e9, 1e9},
                       XY{std::nan(""), kNorth - 5.0}}) {
        EXPECT_FALSE(t.elevation_m(q).has_value()) << q.x << " " << q.y;
        EXPECT_FALSE(t.slope_deg(q).has_value()) << q.x << " " << q.y;
    }
    // Just inside each edge: values.
    for (const XY q : {XY{kWest + 0.01, kNorth - 5.0}, XY{e - 0.01, kNorth - 5.0},
                       XY{kWest + 5.0, kNorth - 0.01}, XY{kWest + 5.0, s + 0.01}})
        EXPECT_TRUE(t.elevation_m(q).has_value()) << q.x << " " << q.y;
}

TEST(Terrain, FromElevationRejectsAMismatchedSize) {
    EXPECT_THROW(Terrain::from_elevation(std::vector<float>(5), 2, 2, 0.0, 0.0, 1.0),
                 std::invalid_argument);
    EXPECT_THROW(Terrain::from_elevation(std::vector<float>(4), 2, 2, 0.0, 0.0, 0.0),
                 std::invalid_argument);
}

}  // namespace
