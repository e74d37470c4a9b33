// Terrain: elevations and Horn slopes (GDAL's DEM processing) of analytic surfaces, bilinear
// sampling, no-data and outside handling; DEM loading through a PlanningFrame compared with the
// gdalwarp + gdaldem binaries.

#include <array>
#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <random>
#include <vector>

#include <cpl_conv.h>
#include <gdal_priv.h>
#include <gtest/gtest.h>
#include <ogr_spatialref.h>

#include "offroad/common/error.hpp"
#include "offroad/geo/gdal_env.hpp"
#include "offroad/geo/raster.hpp"
#include "offroad/terrain/terrain.hpp"
#include "test_support.hpp"

namespace {

using offroad::common::Diagnostics;
using offroad::common::InputError;
using offroad::geo::GeoRaster;
using offroad::geo::PlanningFrame;
using offroad::geo::XY;
using offroad::terrain::DemOptions;
using offroad::terrain::Terrain;
using offroad::test::TempDir;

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

// ---- Terrain::load: DEM files warped into a planning frame ----

/// A single-band DEM GeoTIFF: pixel (c, r) holds z(x, y) at its centre's CRS coordinates.
struct DemSpec {
    int epsg = 32734;  ///< 0: no CRS written
    std::array<double, 6> gt{};
    int width = 0;
    int height = 0;
    GDALDataType type = GDT_Float32;
    std::optional<double> nodata;
};

void write_dem(const std::string& path, const DemSpec& spec,
               const std::function<double(double, double)>& z) {
    offroad::geo::ensure_gdal();
    GDALDriver* drv = GetGDALDriverManager()->GetDriverByName("GTiff");
    std::unique_ptr<GDALDataset> ds(
        drv->Create(path.c_str(), spec.width, spec.height, 1, spec.type, nullptr));
    ASSERT_TRUE(ds) << path;
    auto gt = spec.gt;
    ds->SetGeoTransform(gt.data());
    if (spec.epsg != 0) {
        OGRSpatialReference srs;
        srs.importFromEPSG(spec.epsg);
        ds->SetSpatialRef(&srs);
    }
    if (spec.nodata) ds->GetRasterBand(1)->SetNoDataValue(*spec.nodata);
    std::vector<double> values(static_cast<std::size_t>(spec.width) * spec.height);
    for (int r = 0; r < spec.height; ++r)
        for (int c = 0; c < spec.width; ++c)
            values[static_cast<std::size_t>(r * spec.width + c)] =
                z(gt[0] + (c + 0.5) * gt[1], gt[3] + (r + 0.5) * gt[5]);
    ASSERT_EQ(ds->GetRasterBand(1)->RasterIO(GF_Write, 0, 0, spec.width, spec.height, values.data(),
                                             spec.width, spec.height, GDT_Float64, 0, 0, nullptr),
              CE_None);
}

/// The map: a 200 m x 200 m byte raster in UTM 34S at 1 m (west 455000, north 6234000).
struct Map {
    TempDir dir{"terrain"};
    std::unique_ptr<GeoRaster> raster;
    std::unique_ptr<PlanningFrame> frame;
    explicit Map(double cell_m = 0.5) {
        offroad::test::RasterSpec spec;
        offroad::test::write_geotiff(dir.file("map.tif"), spec);
        raster = std::make_unique<GeoRaster>(dir.file("map.tif"));
        frame = std::make_unique<PlanningFrame>(PlanningFrame::for_raster(*raster, cell_m));
    }
    /// A planning point at (fx, fy) of the map's width/height from its north-west corner.
    XY point(double fx, double fy) const {
        const auto& g = frame->grid();
        return g.grid_to_planning(fx * g.width, fy * g.height);
    }
};

/// A UTM 34S DEM at 10 m covering the map with 300 m to spare on every side.
DemSpec utm_dem() {
    DemSpec d;
    d.gt = {454700.0, 10.0, 0.0, 6234300.0, 0.0, -10.0};
    d.width = 80;
    d.height = 80;
    return d;
}

/// A WGS 84 DEM of 0.0001 degree pixels (about 9 m x 11 m there) around the map.
DemSpec wgs84_dem(const Map& m) {
    const auto centre =
        m.frame->grid_to_wgs84(m.frame->grid().width / 2.0, m.frame->grid().height / 2.0);
    DemSpec d;
    d.epsg = 4326;
    d.gt = {centre->x - 0.004, 0.0001, 0.0, centre->y + 0.004, 0.0, -0.0001};
    d.width = 80;
    d.height = 80;
    return d;
}

/// z(x, y) of a surface in planning metres, as a function of the DEM's own CRS coordinates.
std::function<double(double, double)> in_crs(const Map& m, int epsg,
                                             const std::function<double(double, double)>& f) {
    return [&m, epsg, f](double a, double b) {
        if (epsg != 4326) return f(a, b);
        const auto p = m.frame->wgs84_to_planning(a, b);
        return f(p->x, p->y);
    };
}

std::string crs_wkt(const OGRSpatialReference& crs) {
    char* wkt = nullptr;
    const char* const opts[] = {"FORMAT=WKT2_2018", nullptr};
    crs.exportToWkt(&wkt, opts);
    std::string out = wkt;
    CPLFree(wkt);
    return out;
}

/// Band 1 of a raster file as floats (no data -> NaN).
std::vector<float> read_floats(const std::string& path, int& width, int& height) {
    std::unique_ptr<GDALDataset> ds(GDALDataset::Open(path.c_str(), GDAL_OF_RASTER));
    if (!ds) return {};
    width = ds->GetRasterXSize();
    height = ds->GetRasterYSize();
    std::vector<float> v(static_cast<std::size_t>(width) * height);
    if (ds->GetRasterBand(1)->RasterIO(GF_Read, 0, 0, width, height, v.data(), width, height,
                                       GDT_Float32, 0, 0, nullptr) != CE_None)
        return {};
    int has = 0;
    const double nd = ds->GetRasterBand(1)->GetNoDataValue(&has);
    if (has != 0 && !std::isnan(nd))
        for (float& x : v)
            if (x == static_cast<float>(nd)) x = std::numeric_limits<float>::quiet_NaN();
    return v;
}

/// What the command-line tools give on the Terrain's own grid: `gdalwarp` of the DEM to the
/// frame's CRS with the same extent and resolution, then `gdaldem slope -compute_edges`.
struct GdalReference {
    int width = 0, height = 0;
    std::vector<float> elevation, slope;
};

std::optional<GdalReference> gdal_reference(const std::string& dem, const Terrain& t,
                                            const PlanningFrame& frame, const TempDir& dir) {
    // `gdaldem --version` prints the version but exits 1 (GDAL 3.6); `command -v` finds both.
    if (std::system(
            "command -v gdalwarp > /dev/null 2>&1 && command -v gdaldem > /dev/null 2>&1") != 0)
        return std::nullopt;
    offroad::test::write_text(dir.file("crs.wkt"), crs_wkt(frame.crs()));
    char te[256];
    std::snprintf(te, sizeof te, "%.17g %.17g %.17g %.17g", t.west_m(),
                  t.north_m() - t.height() * t.pixel_m(), t.west_m() + t.width() * t.pixel_m(),
                  t.north_m());
    char tr[64];
    std::snprintf(tr, sizeof tr, "%.17g %.17g", t.pixel_m(), t.pixel_m());
    const std::string warped = dir.file("ref_dem.tif");
    const std::string slope = dir.file("ref_slope.tif");
    const auto warp = offroad::test::run_command(
        "gdalwarp -q -overwrite -of GTiff -r bilinear -ot Float32 -dstnodata nan -t_srs '" +
        dir.file("crs.wkt") + "' -te " + te + " -tr " + tr + " '" + dem + "' '" + warped + "'");
    EXPECT_EQ(warp.exit_code, 0) << warp.out;
    const auto dem_slope = offroad::test::run_command("gdaldem slope -q -compute_edges '" + warped +
                                                      "' '" + slope + "'");
    EXPECT_EQ(dem_slope.exit_code, 0) << dem_slope.out;
    GdalReference ref;
    int w2 = 0, h2 = 0;
    ref.elevation = read_floats(warped, ref.width, ref.height);
    ref.slope = read_floats(slope, w2, h2);
    EXPECT_EQ(ref.width, t.width());
    EXPECT_EQ(ref.height, t.height());
    if (ref.width != t.width() || ref.height != t.height() || w2 != ref.width) return std::nullopt;
    return ref;
}

/// Bilinear sample of a reference raster on the Terrain's grid at a planning point (interior).
double sample(const std::vector<float>& v, const Terrain& t, XY p) {
    const double fx = (p.x - t.west_m()) / t.pixel_m() - 0.5;
    const double fy = (t.north_m() - p.y) / t.pixel_m() - 0.5;
    const int c = static_cast<int>(std::floor(fx));
    const int r = static_cast<int>(std::floor(fy));
    const double tx = fx - c;
    const double ty = fy - r;
    const auto at = [&](int cc, int rr) {
        return static_cast<double>(v[static_cast<std::size_t>(rr * t.width() + cc)]);
    };
    const double top = at(c, r) + (at(c + 1, r) - at(c, r)) * tx;
    const double bottom = at(c, r + 1) + (at(c + 1, r + 1) - at(c, r + 1)) * tx;
    return top + (bottom - top) * ty;
}

/// Compares the loaded Terrain with gdalwarp + gdaldem at n random points of the map.
void expect_matches_gdal(const std::string& dem, const Terrain& t, const PlanningFrame& frame,
                         const TempDir& dir, int n, double slope_tol_deg, double elev_tol_m) {
    const auto ref = gdal_reference(dem, t, frame, dir);
    if (!ref) {
        GTEST_SKIP() << "gdalwarp/gdaldem binaries are missing; comparison skipped";
    }
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const auto& g = frame.grid();
    double worst_slope = 0.0, worst_elev = 0.0;
    int compared = 0;
    for (int i = 0; i < n; ++i) {
        const XY p = g.grid_to_planning(u(rng) * g.width, u(rng) * g.height);
        const auto s = t.slope_deg(p);
        const auto z = t.elevation_m(p);
        const double rs = sample(ref->slope, t, p);
        const double rz = sample(ref->elevation, t, p);
        ASSERT_EQ(s.has_value(), !std::isnan(rs)) << p.x << " " << p.y;
        ASSERT_EQ(z.has_value(), !std::isnan(rz)) << p.x << " " << p.y;
        if (!s || !z) continue;
        worst_slope = std::max(worst_slope, std::abs(*s - rs));
        worst_elev = std::max(worst_elev, std::abs(*z - rz));
        ++compared;
    }
    EXPECT_GT(compared, n / 2);
    EXPECT_LT(worst_slope, slope_tol_deg);
    EXPECT_LT(worst_elev, elev_tol_m);
}

struct Surface {
    const char* name;
    std::function<double(double, double)> z;      ///< planning metres -> metres
    std::function<double(double, double)> slope;  ///< analytic slope, degrees
};

std::vector<Surface> surfaces() {
    const double cx = 455100.0, cy = 6233900.0;  // the map's centre
    return {
        {"plane", [=](double x, double y) { return 400.0 + 0.2 * (x - cx) - 0.1 * (y - cy); },
         [](double, double) { return deg(std::atan(std::hypot(0.2, 0.1))); }},
        {"cone", [=](double x, double y) { return 600.0 - 0.3 * std::hypot(x - cx, y - cy); },
         [](double, double) { return deg(std::atan(0.3)); }},
        {"saddle",
         [=](double x, double y) {
             return 200.0 + 0.001 * ((x - cx) * (x - cx) - (y - cy) * (y - cy));
         },
         [=](double x, double y) { return deg(std::atan(0.002 * std::hypot(x - cx, y - cy))); }},
    };
}

void check_surfaces(int epsg) {
    for (const Surface& sf : surfaces()) {
        SCOPED_TRACE(std::string(sf.name) + " EPSG:" + std::to_string(epsg));
        const Map m;
        const std::string dem = m.dir.file(std::string(sf.name) + ".tif");
        write_dem(dem, epsg == 4326 ? wgs84_dem(m) : utm_dem(), in_crs(m, epsg, sf.z));
        Diagnostics diag;
        const Terrain t = Terrain::load(dem, *m.frame, {}, diag);
        EXPECT_TRUE(diag.warnings.empty()) << diag.warnings.front();
        EXPECT_EQ(t.source(), dem);
        EXPECT_DOUBLE_EQ(t.coverage(), 1.0);
        // About the DEM's own resolution (10 m; 0.0001 degree = 9.2 m east, 11.1 m north).
        EXPECT_NEAR(t.pixel_m(), epsg == 4326 ? 9.23 : 10.0, 0.05);
        // The warped grid covers the map plus two DEM pixels.
        const auto& g = m.frame->grid();
        EXPECT_NEAR(t.west_m(), g.origin_x - 2 * t.pixel_m(), 1e-6);
        EXPECT_NEAR(t.north_m(), g.origin_y + 2 * t.pixel_m(), 1e-6);
        EXPECT_GE(t.west_m() + t.width() * t.pixel_m(), g.origin_x + g.width * g.cell_size_m);
        // Analytic values away from the cone's apex (Horn is exact on the plane and saddle).
        for (const auto& [fx, fy] : std::vector<std::pair<double, double>>{
                 {0.05, 0.05}, {0.9, 0.2}, {0.2, 0.8}, {0.95, 0.95}, {0.15, 0.5}}) {
            const XY p = m.point(fx, fy);
            const auto z = t.elevation_m(p);
            const auto s = t.slope_deg(p);
            ASSERT_TRUE(z && s);
            // Bilinear is exact on the UTM plane; curved surfaces (and the plane seen through
            // a degree grid) differ by up to about k h^2 / (8 r) from the true surface.
            const bool exact = std::string(sf.name) == "plane" && epsg != 4326;
            EXPECT_NEAR(*z, sf.z(p.x, p.y), exact ? 0.01 : 0.3) << fx << " " << fy;
            EXPECT_NEAR(*s, sf.slope(p.x, p.y), 0.6) << fx << " " << fy;
        }
        expect_matches_gdal(dem, t, *m.frame, m.dir, 500, 0.05, 0.01);
    }
}

TEST(TerrainLoad, UtmSurfacesMatchAnalyticAndGdaldem) {
    check_surfaces(32734);
}

TEST(TerrainLoad, Wgs84SurfacesMatchAnalyticAndGdaldem) {
    check_surfaces(4326);
}

TEST(TerrainLoad, RasterWithoutCrsIsAnErrorNamingTheFile) {
    const Map m;
    DemSpec spec = utm_dem();
    spec.epsg = 0;
    const std::string dem = m.dir.file("nocrs.tif");
    write_dem(dem, spec, [](double, double) { return 1.0; });
    Diagnostics diag;
    try {
        Terrain::load(dem, *m.frame, {}, diag);
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(dem), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("no coordinate reference system"), std::string::npos)
            << e.what();
    }
}

TEST(TerrainLoad, UnreadableFileIsAnErrorNamingTheFile) {
    const Map m;
    const std::string text = m.dir.file("dem.txt");
    offroad::test::write_text(text, "not a raster\n");
    Diagnostics diag;
    for (const std::string& f : {text, m.dir.file("missing.tif")}) {
        try {
            Terrain::load(f, *m.frame, {}, diag);
            FAIL() << "no error for " << f;
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(f), std::string::npos) << e.what();
            EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
        }
    }
}

TEST(TerrainLoad, DemElsewhereIsAnError) {
    const Map m;
    DemSpec spec = utm_dem();
    spec.gt[0] += 50000.0;  // 50 km east of the map
    const std::string dem = m.dir.file("far.tif");
    write_dem(dem, spec, [](double, double) { return 1.0; });
    Diagnostics diag;
    DemOptions partial;
    partial.allow_partial = true;
    EXPECT_THROW(Terrain::load(dem, *m.frame, partial, diag), InputError);
}

TEST(TerrainLoad, HalfCoverIsAnErrorOrWithAllowPartialAWarningAndUnknownGround) {
    const Map m;
    DemSpec spec = utm_dem();
    spec.width = 40;  // east edge at 455100 = the middle of the map
    const std::string dem = m.dir.file("half.tif");
    write_dem(dem, spec, [](double x, double) { return 0.05 * x; });
    Diagnostics diag;
    try {
        Terrain::load(dem, *m.frame, {}, diag);
        FAIL() << "no error";
    } catch (const InputError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("DEM " + dem + " covers only 4"), std::string::npos) << what;
        EXPECT_NE(what.find("--allow-partial-dem"), std::string::npos) << what;
    }
    DemOptions partial;
    partial.allow_partial = true;
    const Terrain t = Terrain::load(dem, *m.frame, partial, diag);
    ASSERT_EQ(diag.warnings.size(), 1U);
    EXPECT_NE(diag.warnings[0].find("covers only 4"), std::string::npos) << diag.warnings[0];
    EXPECT_NEAR(t.coverage(), 0.5, 0.03);
    for (double fy : {0.1, 0.5, 0.9}) {
        EXPECT_TRUE(t.elevation_m(m.point(0.3, fy)).has_value());
        EXPECT_TRUE(t.slope_deg(m.point(0.3, fy)).has_value());
        EXPECT_FALSE(t.elevation_m(m.point(0.7, fy)).has_value());
        EXPECT_FALSE(t.slope_deg(m.point(0.7, fy)).has_value());
    }
}

TEST(TerrainLoad, NoDataInsideTheMapIsAWarningAndUnknownGround) {
    for (const bool nan_nodata : {true, false}) {
        SCOPED_TRACE(nan_nodata ? "NaN no-data" : "Int16 -32768 no-data (as SRTM .hgt)");
        const Map m;
        DemSpec spec = utm_dem();
        if (!nan_nodata) spec.type = GDT_Int16;
        spec.nodata = nan_nodata ? std::numeric_limits<double>::quiet_NaN() : -32768.0;
        const double hole = nan_nodata ? std::numeric_limits<double>::quiet_NaN() : -32768.0;
        const std::string dem = m.dir.file("holes.tif");
        // A 40 m x 40 m hole in the map's south-west quarter.
        write_dem(dem, spec, [&](double x, double y) {
            return x > 455030 && x < 455070 && y > 6233830 && y < 6233870 ? hole : 100.0;
        });
        Diagnostics diag;
        const Terrain t = Terrain::load(dem, *m.frame, {}, diag);
        ASSERT_EQ(diag.warnings.size(), 1U);
        EXPECT_NE(diag.warnings[0].find("no data at"), std::string::npos) << diag.warnings[0];
        EXPECT_NE(diag.warnings[0].find(dem), std::string::npos) << diag.warnings[0];
        EXPECT_FALSE(t.elevation_m({455050.0, 6233850.0}).has_value());
        EXPECT_FALSE(t.slope_deg({455050.0, 6233850.0}).has_value());
        const auto z = t.elevation_m({455150.0, 6233950.0});
        ASSERT_TRUE(z.has_value());
        EXPECT_NEAR(*z, 100.0, 1e-3);  // never the no-data value
        EXPECT_LT(t.coverage(), 0.99);
        EXPECT_GT(t.coverage(), 0.9);
    }
}

TEST(TerrainLoad, SwellendamSrtmMatchesGdalwarpAndGdaldem) {
    OFFROAD_REQUIRE_SHARED(ortho, "swellendam/ortho_3420B_wgs84.tif");
    OFFROAD_REQUIRE_SHARED(dem, "swellendam/srtm_dem_wgs84.tif");
    const GeoRaster raster(ortho);
    const auto frame = PlanningFrame::for_raster(raster, 0.5);
    Diagnostics diag;
    const Terrain t = Terrain::load(dem, frame, {}, diag);
    EXPECT_TRUE(diag.warnings.empty()) << diag.warnings.front();
    EXPECT_GT(t.coverage(), 0.999);
    EXPECT_NEAR(t.pixel_m(), 77.4, 1.0);  // 0.000839 degree east at 34 S
    const TempDir dir("terrain-swellendam");
    expect_matches_gdal(dem, t, frame, dir, 1000, 0.5, 1.0);
    // Real relief: the map is not flat.
    float steepest = 0.0F;
    for (const float s : t.slope_raster())
        if (!std::isnan(s)) steepest = std::max(steepest, s);
    EXPECT_GT(steepest, 5.0F);
}

}  // namespace
