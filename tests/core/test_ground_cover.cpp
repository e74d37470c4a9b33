// Ground cover and slope limits in the intermediate map: ground features and their priority, land
// cover under the vectors, steep cells from a DEM (the slope sampler against Terrain::slope_deg,
// set_max_slope re-marking), paint order against trails, passable and restricted areas, feature
// counts, and the written class grid.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <random>
#include <sstream>
#include <vector>

#include <unistd.h>

#include <gdal_priv.h>
#include <gtest/gtest.h>

#include "offroad/common/diagnostics.hpp"
#include "offroad/common/error.hpp"
#include "offroad/geo/gdal_env.hpp"
#include "offroad/geo/raster.hpp"
#include "offroad/map/grid_writer.hpp"
#include "offroad/map/map_builder.hpp"
#include "offroad/terrain/landcover.hpp"
#include "offroad/terrain/sampling.hpp"
#include "offroad/terrain/terrain.hpp"
#include "test_support.hpp"

namespace {

using offroad::common::Diagnostics;
using offroad::geo::GeoRaster;
using offroad::geo::XY;
using offroad::map::CellClass;
using offroad::map::FeatureClass;
using offroad::map::GroundClass;
using offroad::map::IntermediateMap;
using offroad::map::MapBuilder;
using offroad::terrain::LandCover;
using offroad::terrain::LandcoverMapping;
using offroad::terrain::Terrain;
using offroad::test::coords;
using offroad::test::feature_collection;
using offroad::test::RasterSpec;
using offroad::test::TempDir;

// Synthetic raster: 200 x 200 px of 1 m in UTM 34S; world (x, y) = (X0 + u, Y0 - v).
constexpr double X0 = 455000.0;
constexpr double Y0 = 6234000.0;

std::array<double, 2> W(double u, double v) {
    return {X0 + u, Y0 - v};
}

std::string line(const std::vector<std::array<double, 2>>& grid_points) {
    std::vector<std::array<double, 2>> pts;
    for (const auto& p : grid_points) pts.push_back(W(p[0], p[1]));
    return "{\"type\":\"LineString\",\"coordinates\":" + coords(pts) + "}";
}

/// An axis-aligned rectangle [u0, u1] x [v0, v1] in grid metres.
std::string rect(double u0, double v0, double u1, double v1) {
    std::vector<std::array<double, 2>> pts{W(u0, v0), W(u1, v0), W(u1, v1), W(u0, v1), W(u0, v0)};
    return "{\"type\":\"Polygon\",\"coordinates\":[" + coords(pts) + "]}";
}

std::string point(double u, double v) {
    const auto p = W(u, v);
    std::ostringstream s;
    s.precision(12);
    s << "{\"type\":\"Point\",\"coordinates\":[" << p[0] << "," << p[1] << "]}";
    return s.str();
}

struct Fixture {
    TempDir dir{"ground"};
    std::string raster_path;
    explicit Fixture(const RasterSpec& spec = {}) {
        raster_path = dir.file("base.tif");
        offroad::test::write_geotiff(raster_path, spec);
    }
    std::string layer(const std::string& name,
                      const std::vector<std::pair<std::string, std::string>>& features) {
        const std::string path = dir.file(name);
        offroad::test::write_text(path, feature_collection(features));
        return path;
    }
};

/// A DEM of 2 m pixels over grid metres [-20, 220] x [-20, 220]: flat, then a ramp of ramp_deg
/// rising east from u = 80 to u = 120, then flat. no_data: elevations at grid v > 170 and u in
/// [90, 110] are NaN.
std::shared_ptr<const Terrain> ramp_dem(double ramp_deg = 30.0, bool no_data = false) {
    constexpr int n = 120;
    constexpr double p = 2.0;
    std::vector<float> z(static_cast<std::size_t>(n) * n);
    const double rise = std::tan(ramp_deg * M_PI / 180.0);
    for (int r = 0; r < n; ++r) {
        for (int c = 0; c < n; ++c) {
            const double u = -20.0 + (c + 0.5) * p;
            const double v = -20.0 + (r + 0.5) * p;
            double e = rise * std::clamp(u - 80.0, 0.0, 40.0);
            if (no_data && v > 170.0 && u >= 90.0 && u <= 110.0) e = std::nan("");
            z[static_cast<std::size_t>(r) * n + c] = static_cast<float>(e);
        }
    }
    return std::make_shared<const Terrain>(
        Terrain::from_elevation(std::move(z), n, n, X0 - 20.0, Y0 + 20.0, p));
}

std::vector<std::uint8_t> bytes(const IntermediateMap& m) {
    return {m.cells().begin(), m.cells().end()};
}

std::size_t count(const IntermediateMap& m, CellClass c) {
    return m.count_classes()[static_cast<std::size_t>(c)];
}

LandcoverMapping test_mapping() {
    LandcoverMapping mapping;
    mapping.codes = {{10, CellClass::forest},
                     {30, CellClass::grass},
                     {50, CellClass::built},
                     {80, CellClass::water}};
    return mapping;
}

/// Land cover of 10 m pixels over the raster: code 10 for u < 50, 30 for 50..100, 80 for
/// 100..150, 99 (unmapped) beyond.
std::shared_ptr<const LandCover> striped_landcover() {
    constexpr int n = 20;
    std::vector<int> codes(static_cast<std::size_t>(n) * n);
    for (int r = 0; r < n; ++r)
        for (int c = 0; c < n; ++c)
            codes[static_cast<std::size_t>(r) * n + c] = c < 5    ? 10
                                                         : c < 10 ? 30
                                                         : c < 15 ? 80
                                                                  : 99;
    return std::make_shared<const LandCover>(
        LandCover::from_codes(std::move(codes), n, n, X0, Y0, 10.0, test_mapping()));
}

}  // namespace

// --- ground features ----------------------------------------------------------------------

TEST(GroundCover, ForestPolygonPaintsForestAndGroundLinesAreIgnored) {
    Fixture fx;
    const auto forest =
        fx.layer("f.geojson", {{R"({"landuse":"forest"})", rect(20, 20, 80, 80)},
                               {R"({"natural":"wood"})", line({{100.5, 10.5}, {190.5, 10.5}})},
                               {R"({"natural":"scrub"})", point(150.5, 150.5)}});
    const GeoRaster raster(fx.raster_path);
    MapBuilder b(raster, 1.0);
    Diagnostics d;
    const auto report = b.add_layer({forest, std::nullopt, std::nullopt}, d);
    EXPECT_EQ(report.features[static_cast<std::size_t>(FeatureClass::ground)], 1);
    EXPECT_EQ(report.ground[static_cast<std::size_t>(GroundClass::forest)], 1);
    EXPECT_EQ(report.ground_without_area, 2);
    EXPECT_EQ(report.unclassified, 0);
    ASSERT_EQ(d.warnings.size(), 1u);
    EXPECT_NE(d.warnings[0].find("2 ground-cover lines or points ignored"), std::string::npos)
        << d.warnings[0];
    EXPECT_EQ(b.feature_counts()[static_cast<std::size_t>(FeatureClass::ground)], 1);
    EXPECT_EQ(b.ground_counts()[static_cast<std::size_t>(GroundClass::forest)], 1);
    EXPECT_EQ(b.ground_counts()[static_cast<std::size_t>(GroundClass::scrub)], 0);
    b.build();
    const auto& m = b.map();
    EXPECT_EQ(count(m, CellClass::forest), 60u * 60u);  // cell centres inside [20, 80]^2
    EXPECT_EQ(m.at(20, 20), CellClass::forest);
    EXPECT_EQ(m.at(79, 79), CellClass::forest);
    EXPECT_EQ(m.at(19, 50), CellClass::free);
    EXPECT_EQ(m.at(150, 10), CellClass::free);   // the wood line painted nothing
    EXPECT_EQ(m.at(150, 150), CellClass::free);  // nor the scrub point
    EXPECT_TRUE(m.traversable(50, 50));
}

TEST(GroundCover, OverlapsFollowThePriorityNotTheLoadOrder) {
    Fixture fx;
    // Each pair overlaps in [50, 70] x [50, 70].
    const auto a = fx.layer("a.geojson", {{R"({"natural":"wetland"})", rect(50, 50, 90, 90)},
                                          {R"({"landuse":"grass"})", rect(110, 110, 150, 150)},
                                          {R"({"natural":"scree"})", rect(10, 110, 50, 150)}});
    const auto b =
        fx.layer("b.geojson", {{R"({"landuse":"forest"})", rect(30, 30, 70, 70)},
                               {R"({"landuse":"residential"})", rect(130, 130, 170, 170)},
                               {R"({"natural":"bare_rock"})", rect(30, 130, 70, 170)}});
    const GeoRaster raster(fx.raster_path);
    std::vector<std::vector<std::uint8_t>> results;
    for (const bool a_first : {true, false}) {
        MapBuilder builder(raster, 1.0);
        Diagnostics d;
        builder.add_layer({a_first ? a : b, std::nullopt, std::nullopt}, d);
        builder.add_layer({a_first ? b : a, std::nullopt, std::nullopt}, d);
        builder.build();
        const auto& m = builder.map();
        EXPECT_EQ(m.at(60, 60), CellClass::wetland);  // wetland over forest
        EXPECT_EQ(m.at(40, 40), CellClass::forest);
        EXPECT_EQ(m.at(80, 80), CellClass::wetland);
        EXPECT_EQ(m.at(140, 140), CellClass::built);  // built over grass
        EXPECT_EQ(m.at(120, 120), CellClass::grass);
        EXPECT_EQ(m.at(160, 160), CellClass::built);
        EXPECT_EQ(m.at(40, 140), CellClass::rock);  // rock over loose
        EXPECT_EQ(m.at(20, 120), CellClass::loose);
        results.push_back(bytes(m));
    }
    EXPECT_EQ(results[0], results[1]);
}

TEST(GroundCover, NetworkAndBlockersPaintOverGround) {
    Fixture fx;
    const auto ground =
        fx.layer("g.geojson", {{R"({"landuse":"forest"})", rect(10, 10, 190, 100)},
                               {R"({"natural":"wetland"})", rect(10, 100, 190, 190)}});
    const auto other = fx.layer(
        "o.geojson", {{R"({"highway":"track"})", line({{0.5, 50.5}, {199.5, 50.5}})},
                      {R"({"highway":"primary"})", line({{100.5, 0.5}, {100.5, 199.5}})},
                      {R"({"building":"yes"})", rect(30, 70, 40, 80)},
                      {R"({"natural":"tree"})", point(150.5, 80.5)},
                      {R"({"natural":"water"})", rect(30, 140, 60, 170)},
                      {R"({"landuse":"forest","access":"no"})", rect(150, 140, 170, 160)}});
    const GeoRaster raster(fx.raster_path);
    MapBuilder b(raster, 1.0);
    Diagnostics d;
    b.add_layer({ground, std::nullopt, std::nullopt}, d);
    const auto report = b.add_layer({other, std::nullopt, std::nullopt}, d);
    // A forest tagged access=no is a restricted area, not ground.
    EXPECT_EQ(report.features[static_cast<std::size_t>(FeatureClass::restricted)], 1);
    EXPECT_EQ(report.features[static_cast<std::size_t>(FeatureClass::ground)], 0);
    EXPECT_EQ(b.user_area_count(), 1u);
    b.build();
    const auto& m = b.map();
    EXPECT_EQ(m.at(50, 50), CellClass::trail);   // forest under a trail is trail
    EXPECT_EQ(m.at(100, 30), CellClass::road);   // and under a road, road
    EXPECT_EQ(m.at(100, 50), CellClass::trail);  // trail over road, as before
    EXPECT_EQ(m.at(100, 150), CellClass::road);  // road over wetland
    EXPECT_EQ(m.at(35, 75), CellClass::obstacle);
    EXPECT_EQ(m.at(150, 80), CellClass::tree);
    EXPECT_EQ(m.at(45, 155), CellClass::water);
    EXPECT_EQ(m.at(160, 150), CellClass::restricted);
    EXPECT_EQ(m.at(50, 30), CellClass::forest);
    EXPECT_EQ(m.at(50, 130), CellClass::wetland);
    EXPECT_EQ(m.at(5, 5), CellClass::free);
}

TEST(GroundCover, ForcedGroundLayerTakesTheCoverFromTheTags) {
    Fixture fx;
    const auto g = fx.layer("g.geojson", {{R"({"natural":"sand"})", rect(10, 10, 50, 50)},
                                          {R"({})", rect(60, 10, 100, 50)},
                                          {R"({"building":"yes"})", rect(110, 10, 150, 50)}});
    const auto base = fx.layer("f.geojson", {{R"({"landuse":"forest"})", rect(0, 0, 200, 200)}});
    const GeoRaster raster(fx.raster_path);
    MapBuilder b(raster, 1.0);
    Diagnostics d;
    b.add_layer({base, std::nullopt, std::nullopt}, d);
    const auto report = b.add_layer({g, FeatureClass::ground, std::nullopt}, d);
    EXPECT_EQ(report.features[static_cast<std::size_t>(FeatureClass::ground)], 3);
    EXPECT_EQ(report.ground[static_cast<std::size_t>(GroundClass::open)], 2);
    b.build();
    EXPECT_EQ(b.map().at(30, 30), CellClass::loose);  // loose over forest
    // Open ground is the lowest priority: forest keeps the untagged polygon's cells.
    EXPECT_EQ(b.map().at(80, 30), CellClass::forest);
    EXPECT_EQ(b.map().at(130, 30), CellClass::forest);  // forced ground: a building tag is open
}

// --- land cover ----------------------------------------------------------------------------

TEST(GroundCover, LandCoverIsPaintedUnderTheVectors) {
    RasterSpec spec;
    spec.alpha_zero_columns = 20;
    Fixture fx(spec);
    const auto layer =
        fx.layer("v.geojson",
                 {{R"({"landuse":"meadow"})", rect(10, 150, 40, 190)},
                  {R"({"highway":"track"})", line({{0.5, 60.5}, {199.5, 60.5}})},
                  {R"({"highway":"track","bridge":"yes"})", line({{120.5, 80.5}, {130.5, 80.5}})},
                  {R"({"natural":"wetland"})", rect(160, 150, 190, 190)}});
    const auto passable = fx.layer("p.geojson", {{R"({})", rect(110, 100, 140, 120)}});
    const GeoRaster raster(fx.raster_path);
    MapBuilder b(raster, 1.0);
    Diagnostics d;
    b.add_layer({layer, std::nullopt, std::nullopt}, d);
    b.add_layer({passable, FeatureClass::passable, std::nullopt}, d);
    b.set_landcover(striped_landcover());
    b.build();
    const auto& m = b.map();
    EXPECT_EQ(m.at(5, 5), CellClass::outside);   // outside the raster's data stays outside
    EXPECT_EQ(m.at(30, 5), CellClass::forest);   // code 10
    EXPECT_EQ(m.at(75, 5), CellClass::grass);    // code 30
    EXPECT_EQ(m.at(125, 5), CellClass::water);   // code 80 blocks
    EXPECT_EQ(m.at(175, 5), CellClass::free);    // code 99 is not mapped
    EXPECT_EQ(m.at(30, 170), CellClass::grass);  // a ground feature beats the land cover
    EXPECT_EQ(m.at(175, 170), CellClass::wetland);
    EXPECT_EQ(m.at(30, 60), CellClass::trail);   // the trail over land-cover forest
    EXPECT_EQ(m.at(125, 60), CellClass::water);  // but not over its water (no bridge)
    EXPECT_EQ(m.at(125, 80), CellClass::trail);  // a bridge crosses it
    EXPECT_EQ(m.at(125, 110), CellClass::free);  // a passable area clears it
    EXPECT_FALSE(m.traversable(125, 5));
    EXPECT_TRUE(m.traversable(30, 5));
    // Removing the land cover rebuilds without it.
    const auto revision = b.revision();
    b.set_landcover(nullptr);
    EXPECT_GT(b.revision(), revision);
    EXPECT_EQ(b.map().at(30, 5), CellClass::free);
    EXPECT_EQ(b.map().at(125, 60), CellClass::trail);
    EXPECT_EQ(count(b.map(), CellClass::water), 0u);
}

// --- steep ---------------------------------------------------------------------------------

TEST(GroundCover, SlopeSamplerEqualsSlopeDegAtEveryCellCentre) {
    const auto dem = ramp_dem(30.0, true);
    // A grid larger than the DEM (cells beyond it are unknown) at an odd cell size.
    offroad::geo::GridSpec grid;
    grid.width = 400;
    grid.height = 380;
    grid.cell_size_m = 0.7;
    grid.origin_x = X0 - 30.0;
    grid.origin_y = Y0 + 25.0;
    offroad::terrain::SlopeSampler sampler(*dem, grid);
    std::size_t known = 0;
    std::size_t unknown = 0;
    std::size_t steep = 0;
    for (int r = 0; r < grid.height; ++r) {
        sampler.set_row(r);
        for (int c = 0; c < grid.width; ++c) {
            const auto want = dem->slope_deg(grid.grid_to_planning(c + 0.5, r + 0.5));
            const double got = sampler.at(c);
            ASSERT_EQ(want.has_value(), !std::isnan(got)) << c << "," << r;
            if (!want) {
                ++unknown;
                continue;
            }
            ++known;
            steep += *want > 20.0 ? 1 : 0;
            ASSERT_EQ(got, *want) << c << "," << r;  // the same arithmetic
        }
    }
    // Both kinds and a real band were met.
    EXPECT_GT(known, 50000u);
    EXPECT_GT(unknown, 5000u);
    EXPECT_GT(steep, 5000u);
}

TEST(GroundCover, SlopeSamplerCellsOverAreTheCellsOverTheLimit) {
    // The ramp (whole stretches over or under) and a rough DEM (stretches crossing the limit),
    // on a grid reaching past the DEM's edges (its extrapolated half pixels).
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> noise(0.0F, 8.0F);
    std::vector<float> rough(60 * 50);
    for (auto& z : rough) z = noise(rng);
    rough[5 * 60 + 30] = std::nanf("");
    const auto rough_dem = std::make_shared<const Terrain>(
        Terrain::from_elevation(std::move(rough), 60, 50, X0 - 10.0, Y0 + 5.0, 3.3));
    offroad::geo::GridSpec grid;
    grid.width = 330;
    grid.height = 260;
    grid.cell_size_m = 0.7;
    grid.origin_x = X0 - 30.0;
    grid.origin_y = Y0 + 25.0;
    for (const auto& dem : {ramp_dem(30.0, true), rough_dem}) {
        offroad::terrain::SlopeSampler sampler(*dem, grid);
        for (const double limit : {0.0, 5.0, 20.0, 23.0, 29.99, 30.0, 45.0, 90.0}) {
            SCOPED_TRACE(limit);
            std::size_t n = 0;
            for (int r = 0; r < grid.height; ++r) {
                sampler.set_row(r);
                std::vector<int> want;
                for (int c = 0; c < grid.width; ++c)
                    if (sampler.at(c) > limit) want.push_back(c);
                std::vector<int> got;
                sampler.cells_over(0, grid.width, limit, [&](int c) { got.push_back(c); });
                ASSERT_EQ(got, want) << "row " << r;
                std::vector<int> part;  // a window of the row gives its part
                sampler.cells_over(101, 230, limit, [&](int c) { part.push_back(c); });
                std::vector<int> want_part;
                for (const int c : want)
                    if (c >= 101 && c < 230) want_part.push_back(c);
                ASSERT_EQ(part, want_part) << "row " << r;
                n += got.size();
            }
            if (limit < 29.0) {
                EXPECT_GT(n, 1000u);
            }
        }
    }
}

TEST(GroundCover, SteepCellsAreTheTraversableCellsOverTheLimit) {
    Fixture fx;
    const auto layer =
        fx.layer("v.geojson", {{R"({"highway":"track"})", line({{0.5, 50.5}, {199.5, 50.5}})},
                               {R"({"highway":"primary"})", line({{0.5, 120.5}, {199.5, 120.5}})},
                               {R"({"building":"yes"})", rect(95, 70, 105, 80)},
                               {R"({"natural":"scrub"})", rect(60, 130, 140, 160)}});
    const GeoRaster raster(fx.raster_path);
    Diagnostics d;
    for (const double cell : {1.0, 0.7}) {
        SCOPED_TRACE(cell);
        MapBuilder flat(raster, cell);
        flat.add_layer({layer, std::nullopt, std::nullopt}, d);
        flat.build();
        MapBuilder hilly(raster, cell);
        hilly.add_layer({layer, std::nullopt, std::nullopt}, d);
        const auto dem = ramp_dem(30.0, true);
        hilly.set_terrain(dem, 20.0);
        hilly.build();
        const auto& a = flat.map();
        const auto& m = hilly.map();
        const auto& g = m.grid();
        std::array<std::size_t, offroad::map::kCellClassCount> became{};
        // Within a way's band (half its width + the 1 m shoulder, one cell either side for the
        // cells it may touch) the way's grade along it decides, not the slope (issue 26): below.
        const auto in_band = [&](int r) {
            const double v = (r + 0.5) * cell;
            return std::abs(v - 50.5) <= 1.5 + 1.0 + cell ||
                   std::abs(v - 120.5) <= 3.0 + 1.0 + cell;
        };
        for (int r = 0; r < m.height(); ++r) {
            if (in_band(r)) continue;
            for (int c = 0; c < m.width(); ++c) {
                const auto s = dem->slope_deg(g.grid_to_planning(c + 0.5, r + 0.5));
                const bool over = s && *s > 20.0 && a.traversable(c, r);
                ASSERT_EQ(m.at(c, r), over ? CellClass::steep : a.at(c, r)) << c << "," << r;
                if (over) ++became[static_cast<std::size_t>(a.at(c, r))];
            }
        }
        // The band covers scrub and open ground; the building stays.
        for (const CellClass c : {CellClass::scrub, CellClass::free})
            EXPECT_GT(became[static_cast<std::size_t>(c)], 0u) << to_string(c);
        // The track and the road climb the ramp (30 degrees along them): steep on it, and where
        // the 20 m grade window reaches onto it; flat before and after.
        for (const double v : {50.5, 120.5}) {
            for (double u = 0.5; u < 200.0; u += 1.0) {
                const XY q = g.planning_to_grid(X0 + u, Y0 - v);
                const CellClass k = m.at(static_cast<int>(q.x), static_cast<int>(q.y));
                if (u > 82.0 && u < 118.0) {
                    EXPECT_EQ(k, CellClass::steep) << u << "," << v;
                } else if (u < 65.0 || u > 135.0) {
                    EXPECT_EQ(k, v < 100.0 ? CellClass::trail : CellClass::road) << u << "," << v;
                }
            }
        }
        const XY steep_trail = g.planning_to_grid(X0 + 100.5, Y0 - 50.5);
        EXPECT_EQ(m.at(static_cast<int>(steep_trail.x), static_cast<int>(steep_trail.y)),
                  CellClass::steep);
        EXPECT_FALSE(
            m.traversable(static_cast<int>(steep_trail.x), static_cast<int>(steep_trail.y)));
        const XY building = g.planning_to_grid(X0 + 100.0, Y0 - 75.0);
        EXPECT_EQ(m.at(static_cast<int>(building.x), static_cast<int>(building.y)),
                  CellClass::obstacle);
        // Under the DEM's no-data the slope is unknown: the band is not marked there.
        const XY hole = g.planning_to_grid(X0 + 100.0, Y0 - 190.0);
        EXPECT_EQ(m.at(static_cast<int>(hole.x), static_cast<int>(hole.y)), CellClass::free);
        const XY beside = g.planning_to_grid(X0 + 85.5, Y0 - 190.0);
        EXPECT_EQ(m.at(static_cast<int>(beside.x), static_cast<int>(beside.y)), CellClass::steep);
    }
}

TEST(GroundCover, PassableClearsSteepAndRestrictedWins) {
    Fixture fx;
    const auto trail =
        fx.layer("t.geojson", {{R"({"highway":"track"})", line({{0.5, 50.5}, {199.5, 50.5}})}});
    const auto passable = fx.layer("p.geojson", {{R"({})", rect(90, 40, 110, 60)}});
    const auto restricted = fx.layer("r.geojson", {{R"({})", rect(100, 45, 120, 55)}});
    const GeoRaster raster(fx.raster_path);
    MapBuilder b(raster, 1.0);
    Diagnostics d;
    b.add_layer({trail, std::nullopt, std::nullopt}, d);
    b.add_layer({passable, FeatureClass::passable, std::nullopt}, d);
    b.add_layer({restricted, FeatureClass::restricted, std::nullopt}, d);
    b.set_terrain(ramp_dem(), 20.0);
    b.build();
    const auto& m = b.map();
    EXPECT_EQ(m.at(88, 50), CellClass::steep);  // steep over the trail
    EXPECT_EQ(m.at(95, 50), CellClass::free);   // the passable area cleared it
    EXPECT_EQ(m.at(95, 42), CellClass::free);
    EXPECT_EQ(m.at(105, 50), CellClass::restricted);  // restricted wins over both
    EXPECT_EQ(m.at(115, 50), CellClass::restricted);
    EXPECT_EQ(m.at(88, 42), CellClass::steep);
    EXPECT_EQ(m.at(50, 50), CellClass::trail);  // flat trail stays trail
    EXPECT_TRUE(m.trail_line(88, 50));          // the centreline bit is kept
}

TEST(GroundCover, ChangedMaxSlopeReMarksTheCells) {
    Fixture fx;
    const GeoRaster raster(fx.raster_path);
    MapBuilder b(raster, 1.0);
    b.set_terrain(ramp_dem(), 20.0);
    EXPECT_DOUBLE_EQ(b.max_slope_deg(), 20.0);
    b.build();
    const auto at20 = bytes(b.map());
    const std::size_t steep20 = count(b.map(), CellClass::steep);
    // The 30 degree band is about 36 m wide (Horn needs both neighbours on the ramp).
    EXPECT_GT(steep20, 36u * 200u);
    EXPECT_LT(steep20, 44u * 200u);

    auto revision = b.revision();
    b.set_max_slope(35.0);
    EXPECT_GT(b.revision(), revision);
    EXPECT_EQ(count(b.map(), CellClass::steep), 0u);
    EXPECT_TRUE(b.last_update_window().empty());

    b.set_max_slope(28.0);  // only the cells nearer the 30 degree part of the ramp
    const std::size_t steep28 = count(b.map(), CellClass::steep);
    EXPECT_GT(steep28, 0u);
    EXPECT_LT(steep28, steep20);

    b.set_max_slope(20.0);
    EXPECT_EQ(bytes(b.map()), at20);

    revision = b.revision();
    b.set_max_slope(20.0);  // unchanged: nothing to do
    EXPECT_EQ(b.revision(), revision);

    b.set_terrain(nullptr, 20.0);
    EXPECT_GT(b.revision(), revision);
    EXPECT_EQ(count(b.map(), CellClass::steep), 0u);
    EXPECT_EQ(count(b.map(), CellClass::free), 200u * 200u);
}

TEST(GroundCover, TerrainSetBeforeOrAfterTheBuildGivesTheSameMap) {
    Fixture fx;
    const GeoRaster raster(fx.raster_path);
    MapBuilder before(raster, 1.0);
    before.set_terrain(ramp_dem(), 20.0);
    before.set_landcover(striped_landcover());
    before.build();
    MapBuilder after(raster, 1.0);
    after.build();
    const auto revision = after.revision();
    after.set_terrain(ramp_dem(), 20.0);
    after.set_landcover(striped_landcover());
    EXPECT_GT(after.revision(), revision);
    EXPECT_EQ(bytes(before.map()), bytes(after.map()));
    EXPECT_GT(count(after.map(), CellClass::steep), 0u);
    EXPECT_GT(count(after.map(), CellClass::forest), 0u);
}

TEST(GroundCover, MaxSlopeOutsideZeroToNinetyIsAnInputError) {
    Fixture fx;
    const GeoRaster raster(fx.raster_path);
    MapBuilder b(raster, 1.0);
    for (const double bad : {-1.0, 90.5, std::nan("")}) {
        EXPECT_THROW(b.set_terrain(ramp_dem(), bad), offroad::common::InputError) << bad;
        EXPECT_THROW(b.set_max_slope(bad), offroad::common::InputError) << bad;
    }
    EXPECT_DOUBLE_EQ(b.max_slope_deg(), 20.0);  // unchanged by the refused calls
    EXPECT_EQ(b.terrain(), nullptr);
    try {
        b.set_max_slope(-1.0);
    } catch (const offroad::common::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("max slope -1"), std::string::npos) << e.what();
    }
    EXPECT_NO_THROW(b.set_max_slope(0.0));
    EXPECT_NO_THROW(b.set_max_slope(90.0));
}

// --- written grid --------------------------------------------------------------------------

TEST(GroundCover, WrittenGridRoundTripsGroundClassesAndSteep) {
    Fixture fx;
    const auto layer =
        fx.layer("v.geojson", {{R"({"landuse":"forest"})", rect(0, 0, 40, 40)},
                               {R"({"natural":"scrub"})", rect(40, 0, 80, 40)},
                               {R"({"landuse":"farmland"})", rect(0, 40, 40, 80)},
                               {R"({"natural":"wetland"})", rect(40, 40, 80, 80)},
                               {R"({"natural":"beach"})", rect(0, 160, 40, 200)},
                               {R"({"natural":"rock"})", rect(40, 160, 80, 200)},
                               {R"({"landuse":"commercial"})", rect(150, 160, 200, 200)},
                               {R"({"highway":"track"})", line({{0.5, 120.5}, {199.5, 120.5}})}});
    const GeoRaster raster(fx.raster_path);
    MapBuilder b(raster, 1.0);
    Diagnostics d;
    b.add_layer({layer, std::nullopt, std::nullopt}, d);
    b.set_terrain(ramp_dem(), 20.0);
    b.build();
    const auto& m = b.map();
    for (const CellClass c :
         {CellClass::forest, CellClass::scrub, CellClass::grass, CellClass::wetland,
          CellClass::loose, CellClass::rock, CellClass::built, CellClass::steep, CellClass::trail})
        ASSERT_GT(count(m, c), 0u) << to_string(c);
    const std::string path = fx.dir.file("grid.tif");
    offroad::map::write_grid_geotiff(m, b.frame(), path);

    EXPECT_TRUE(std::filesystem::exists(path + ".aux.xml"));  // the class names' side-car
    offroad::geo::ensure_gdal();
    // ensure_gdal turns side-car files off; a GIS reads them, and so does this test.
    CPLSetThreadLocalConfigOption("GDAL_PAM_ENABLED", "YES");
    struct Closer {
        void operator()(GDALDataset* ds) const { GDALClose(ds); }
    };
    const std::unique_ptr<GDALDataset, Closer> ds(
        GDALDataset::Open(path.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY));
    ASSERT_TRUE(ds);
    ASSERT_EQ(ds->GetRasterXSize(), m.width());
    ASSERT_EQ(ds->GetRasterYSize(), m.height());
    GDALRasterBand* band = ds->GetRasterBand(1);
    std::vector<std::uint8_t> read(m.cells().size());
    ASSERT_EQ(band->RasterIO(GF_Read, 0, 0, m.width(), m.height(), read.data(), m.width(),
                             m.height(), GDT_Byte, 0, 0, nullptr),
              CE_None);
    EXPECT_EQ(read, bytes(m));
    EXPECT_FALSE(std::filesystem::exists(path + ".tmp-" + std::to_string(::getpid()) + ".aux.xml"));
    // The category names live in <path>.aux.xml; GDAL 3.6's GTiff reads that side-car lazily,
    // on the first metadata request, which GetCategoryNames alone does not make.
    ds->GetMetadata();
    char** names = band->GetCategoryNames();
    ASSERT_NE(names, nullptr);
    ASSERT_EQ(CSLCount(names), offroad::map::kCellClassCount);
    const GDALColorTable* table = band->GetColorTable();
    ASSERT_NE(table, nullptr);
    for (int i = 0; i < offroad::map::kCellClassCount; ++i) {
        const auto c = static_cast<CellClass>(i);
        EXPECT_EQ(std::string(names[i]), std::string(to_string(c)));
        const GDALColorEntry* e = table->GetColorEntry(i);
        ASSERT_NE(e, nullptr);
        const auto want = offroad::map::cell_colour(c);
        EXPECT_EQ(e->c1, want.r) << i;
        EXPECT_EQ(e->c2, want.g) << i;
        EXPECT_EQ(e->c3, want.b) << i;
        // (a TIFF colour map has no alpha: c4 reads back as 255)
    }
    CPLSetThreadLocalConfigOption("GDAL_PAM_ENABLED", nullptr);
}
