// Intermediate map construction: buffer widths, paint order, bridges, user areas, incremental
// updates, raster footprint and validity mask.

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <random>
#include <sstream>

#include <gtest/gtest.h>

#include "offroad/common/diagnostics.hpp"
#include "offroad/geo/raster.hpp"
#include "offroad/map/map_builder.hpp"
#include "offroad/terrain/landcover.hpp"
#include "offroad/terrain/terrain.hpp"
#include "test_support.hpp"

namespace {

using offroad::common::Diagnostics;
using offroad::geo::GeoRaster;
using offroad::geo::XY;
using offroad::map::CellClass;
using offroad::map::FeatureClass;
using offroad::map::LayerInput;
using offroad::map::MapBuilder;
using offroad::test::coords;
using offroad::test::feature_collection;
using offroad::test::RasterSpec;
using offroad::test::TempDir;

// Synthetic raster: 200 x 200 px of 1 m in UTM 34S; world (x, y) = (X0 + u, Y0 - v).
constexpr double X0 = 455000.0;
constexpr double Y0 = 6234000.0;

std::array<double, 2> W(double u, double v) { return {X0 + u, Y0 - v}; }

std::string line(const std::vector<std::array<double, 2>>& grid_points) {
    std::vector<std::array<double, 2>> pts;
    for (const auto& p : grid_points) pts.push_back(W(p[0], p[1]));
    return "{\"type\":\"LineString\",\"coordinates\":" + coords(pts) + "}";
}

std::string polygon(const std::vector<std::vector<std::array<double, 2>>>& rings) {
    std::string s = "{\"type\":\"Polygon\",\"coordinates\":[";
    for (std::size_t i = 0; i < rings.size(); ++i) {
        std::vector<std::array<double, 2>> pts;
        for (const auto& p : rings[i]) pts.push_back(W(p[0], p[1]));
        pts.push_back(pts.front());
        if (i > 0) s += ",";
        s += coords(pts);
    }
    return s + "]}";
}

std::string point(double u, double v) {
    const auto p = W(u, v);
    std::ostringstream s;
    s.precision(12);
    s << "{\"type\":\"Point\",\"coordinates\":[" << p[0] << "," << p[1] << "]}";
    return s.str();
}

struct Fixture {
    TempDir dir{"builder"};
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

/// A DEM of 2 m pixels over grid metres [-20, 220]^2 with a 30 degree ramp rising east from
/// u = 80 to u = 120 (flat elsewhere), and no data at v > 170 for u in [90, 110].
std::shared_ptr<const offroad::terrain::Terrain> ramp_dem() {
    constexpr int n = 120;
    std::vector<float> z(static_cast<std::size_t>(n) * n);
    for (int r = 0; r < n; ++r)
        for (int c = 0; c < n; ++c) {
            const double u = -19.0 + 2.0 * c;
            const double v = -19.0 + 2.0 * r;
            const bool hole = v > 170.0 && u >= 90.0 && u <= 110.0;
            z[static_cast<std::size_t>(r) * n + c] = hole ? std::nanf("") :
                static_cast<float>(std::tan(M_PI / 6.0) * std::clamp(u - 80.0, 0.0, 40.0));
        }
    return std::make_shared<const offroad::terrain::Terrain>(
        offroad::terrain::Terrain::from_elevation(std::move(z), n, n, X0 - 20.0, Y0 + 20.0, 2.0));
}

/// Land cover of 7 m pixels from (X0 - 3, Y0 + 3): forest, grass, water, unmapped by column.
std::shared_ptr<const offroad::terrain::LandCover> striped_landcover() {
    constexpr int n = 30;
    std::vector<int> codes(static_cast<std::size_t>(n) * n);
    for (std::size_t i = 0; i < codes.size(); ++i) codes[i] = std::array{10, 30, 80, 99}[(i % n) / 3 % 4];
    offroad::terrain::LandcoverMapping mapping;
    mapping.codes = {{10, CellClass::forest}, {30, CellClass::grass}, {80, CellClass::water}};
    return std::make_shared<const offroad::terrain::LandCover>(offroad::terrain::LandCover::from_codes(
        std::move(codes), n, n, X0 - 3.0, Y0 + 3.0, 7.0, mapping));
}

int count_in_column(const offroad::map::IntermediateMap& m, int c, CellClass cls) {
    int n = 0;
    for (int r = 0; r < m.height(); ++r) n += m.at(c, r) == cls ? 1 : 0;
    return n;
}

TEST(MapBuilder, EmptyMapIsAllFreeInsideTheRaster) {
    Fixture fx;
    const GeoRaster raster(fx.raster_path);
    MapBuilder b(raster, std::nullopt);
    b.build();
    const auto counts = b.map().count_classes();
    EXPECT_EQ(counts[static_cast<int>(CellClass::free)], 200u * 200u);
    EXPECT_EQ(b.map().memory_bytes(), 200u * 200u + (200u * 200u + 63) / 64 * 8);
}

TEST(MapBuilder, RiverCoversItsTenMetresAndStreamItsThree) {
    Fixture fx;
    const auto water = fx.layer(
        "water.geojson",
        {{R"({"waterway":"river"})", line({{-50, 100.3}, {250, 100.3}})},
         {R"({"waterway":"stream"})", line({{-50, 50.3}, {250, 50.3}})},
         {R"({"waterway":"stream","width":"6"})", line({{-50, 150.3}, {250, 150.3}})}});
    const GeoRaster raster(fx.raster_path);
    for (const double cell : {1.0, 0.5}) {
        MapBuilder b(raster, cell);
        Diagnostics d;
        const auto report = b.add_layer({water, std::nullopt, std::nullopt}, d);
        EXPECT_EQ(report.features[static_cast<int>(FeatureClass::water)], 3);
        b.build();
        const int col = b.map().width() / 2;
        // A blocking buffer takes every cell its band may touch: rows whose centres are within the
        // half-width plus half a cell diagonal of the line (the ground rule), so the bands of 10,
        // 3 and 6 m cover 10 + 3 + 6 m plus at most 2 x 0.71 cells each.
        const struct {
            double v_m, half_m;
        } bands[] = {{100.3, 5.0}, {50.3, 1.5}, {150.3, 3.0}};
        int expected = 0;
        for (int r = 0; r < b.map().height(); ++r) {
            const double v_m = (r + 0.5) * cell;
            bool in = false;
            for (const auto& band : bands)
                in = in || std::abs(v_m - band.v_m) <= band.half_m + cell * M_SQRT1_2 + 1e-9;
            expected += in ? 1 : 0;
            EXPECT_EQ(b.map().at(col, r) == CellClass::water, in) << "cell " << cell << " row " << r;
            // Every row the true band reaches is water.
            for (const auto& band : bands)
                if (v_m + cell / 2 > band.v_m - band.half_m && v_m - cell / 2 < band.v_m + band.half_m) {
                    EXPECT_EQ(b.map().at(col, r), CellClass::water) << r;
                }
        }
        EXPECT_EQ(count_in_column(b.map(), col, CellClass::water), expected) << "cell " << cell;
        EXPECT_LE(expected * cell, 19.0 + 3 * (2 * cell * M_SQRT1_2 + cell)) << "cell " << cell;
    }
}

TEST(MapBuilder, WallAndFenceCoverHalfAMetreAndLeaveNoGap) {
    Fixture fx;
    const auto walls = fx.layer(
        "walls.geojson",
        {{R"({"barrier":"wall"})", line({{-10, 30.3}, {210, 30.3}})},
         {R"({"barrier":"fence"})", line({{10.2, 60.1}, {190.7, 170.9}})}});
    const GeoRaster raster(fx.raster_path);
    MapBuilder b(raster, 0.25);
    Diagnostics d;
    b.add_layer({walls, std::nullopt, std::nullopt}, d);
    b.build();
    const auto& m = b.map();
    // Horizontal wall at v = 30.3 m, 0.5 m thick (v 30.05 .. 30.55): the rows of 0.25 m cells
    // whose centres are within 0.25 m + half a cell diagonal (0.177 m) of the line, rows 119..122;
    // rows 120..122 are those the true wall touches.
    int wall_rows = 0;
    for (int r = 100; r < 140; ++r) wall_rows += m.at(400, r) == CellClass::obstacle ? 1 : 0;
    EXPECT_EQ(wall_rows, 4);
    for (int r = 119; r <= 122; ++r) EXPECT_EQ(m.at(400, r), CellClass::obstacle) << r;
    // The diagonal fence is a barrier even for 8-connected moves without corner cutting: every
    // row it spans has a run of obstacle cells that overlaps or touches the run of the next row.
    int prev_lo = -1;
    int prev_hi = -1;
    for (int r = static_cast<int>(60.1 * 4) + 1; r < static_cast<int>(170.9 * 4); ++r) {
        int lo = -1;
        int hi = -1;
        for (int c = 0; c < m.width(); ++c) {
            if (m.at(c, r) == CellClass::obstacle) {
                if (lo < 0) lo = c;
                hi = c;
            }
        }
        ASSERT_GE(lo, 0) << "row " << r;
        if (prev_lo >= 0) {
            EXPECT_TRUE(lo <= prev_hi && hi >= prev_lo) << "gap at row " << r;
        }
        prev_lo = lo;
        prev_hi = hi;
    }
}

TEST(MapBuilder, TreeCrownCoversADiskOfThreeMetres) {
    Fixture fx;
    const auto trees = fx.layer("trees.geojson", {{R"({"natural":"tree"})", point(60.2, 60.7)},
                                                  {R"({"natural":"tree","diameter_crown":"10"})",
                                                   point(140.6, 120.1)}});
    const GeoRaster raster(fx.raster_path);
    MapBuilder b(raster, 0.5);
    Diagnostics d;
    b.add_layer({trees, std::nullopt, std::nullopt}, d);
    b.build();
    const auto& m = b.map();
    auto expected = [&](double u, double v, double radius_m) {
        int n = 0;
        for (int r = 0; r < m.height(); ++r)
            for (int c = 0; c < m.width(); ++c)
                if (std::hypot((c + 0.5) * 0.5 - u, (r + 0.5) * 0.5 - v) <= radius_m) ++n;
        return n;
    };
    // Blocking: every cell the crown may touch, centres within the radius + half a cell diagonal.
    const double grow = 0.5 * M_SQRT1_2;
    const auto counts = m.count_classes();
    EXPECT_EQ(counts[static_cast<int>(CellClass::tree)],
              static_cast<std::size_t>(expected(60.2, 60.7, 3.0 + grow) + expected(140.6, 120.1, 5.0 + grow)));
    EXPECT_NEAR(static_cast<double>(expected(60.2, 60.7, 3.0 + grow)) * 0.25, M_PI * (3.0 + grow) * (3.0 + grow),
                1.5);
    // Every cell the true crown reaches is a tree cell.
    for (int r = 100; r < 143; ++r)
        for (int c = 100; c < 143; ++c) {
            const double nx = std::clamp(60.2, c * 0.5, (c + 1) * 0.5);
            const double ny = std::clamp(60.7, r * 0.5, (r + 1) * 0.5);
            if (std::hypot(nx - 60.2, ny - 60.7) < 3.0) {
                EXPECT_EQ(m.at(c, r), CellClass::tree) << c << "," << r;
            }
        }
}

TEST(MapBuilder, BuildingCellsCoverThePolygonWithinOneCell) {
    Fixture fx;
    const std::vector<std::array<double, 2>> outline = {
        {40.3, 40.2}, {52.9, 41.1}, {52.1, 47.6}, {46.2, 47.2}, {45.8, 52.7}, {39.6, 52.4}};
    const auto bld = fx.layer("b.geojson", {{R"({"building":"house"})", polygon({outline})},
                                            {R"({"building":"shed"})",
                                             polygon({{{100.2, 100.2}, {100.6, 100.3}, {100.5, 100.7}}})}});
    const GeoRaster raster(fx.raster_path);
    MapBuilder b(raster, 1.0);
    Diagnostics d;
    b.add_layer({bld, std::nullopt, std::nullopt}, d);
    b.build();
    const auto& m = b.map();
    std::vector<XY> ring;
    for (const auto& p : outline) ring.push_back({p[0], p[1]});
    for (int r = 30; r < 60; ++r) {
        for (int c = 30; c < 60; ++c) {
            const XY centre{c + 0.5, r + 0.5};
            if (offroad::map::winding_number(ring, centre) != 0) {
                EXPECT_EQ(m.at(c, r), CellClass::obstacle) << c << "," << r;
            }
            if (m.at(c, r) == CellClass::obstacle) {
                // Within one cell: the centre lies inside the polygon grown by one cell diagonal.
                double best = 1e9;
                bool inside = offroad::map::winding_number(ring, centre) != 0;
                for (std::size_t i = 0; i < ring.size(); ++i) {
                    const XY& a = ring[i];
                    const XY& q = ring[(i + 1) % ring.size()];
                    const double dx = q.x - a.x, dy = q.y - a.y;
                    const double t = std::clamp(((centre.x - a.x) * dx + (centre.y - a.y) * dy) /
                                                    (dx * dx + dy * dy), 0.0, 1.0);
                    best = std::min(best, std::hypot(a.x + t * dx - centre.x, a.y + t * dy - centre.y));
                }
                EXPECT_TRUE(inside || best <= std::sqrt(0.5) + 1e-9) << c << "," << r;
            }
        }
    }
    // A shed smaller than a cell still blocks its cell.
    EXPECT_EQ(m.at(100, 100), CellClass::obstacle);
}

TEST(MapBuilder, BridgeKeepsTrailPassableOverWater) {
    Fixture fx;
    const auto river = fx.layer("river.geojson",
                                {{R"({"waterway":"river"})", line({{-5, 100.3}, {205, 100.3}})}});
    const auto trails = fx.layer(
        "trails.geojson",
        {{R"({"highway":"track"})", line({{50.2, 10}, {50.2, 90}})},
         {R"({"highway":"track","bridge":"yes"})", line({{50.2, 90}, {50.2, 110}})},
         {R"({"highway":"track"})", line({{50.2, 110}, {50.2, 190}})},
         {R"({"highway":"track"})", line({{150.2, 10}, {150.2, 190}})}});
    const GeoRaster raster(fx.raster_path);
    MapBuilder b(raster, 1.0);
    Diagnostics d;
    b.add_layer({river, std::nullopt, std::nullopt}, d);
    b.add_layer({trails, std::nullopt, std::nullopt}, d);
    b.build();
    const auto& m = b.map();
    for (int r = 10; r < 190; ++r) EXPECT_EQ(m.at(50, r), CellClass::trail) << r;
    // Without a bridge the river wins.
    EXPECT_EQ(m.at(150, 100), CellClass::water);
    EXPECT_EQ(m.at(150, 50), CellClass::trail);
    // Trail centrelines form their own layer.
    EXPECT_TRUE(m.trail_line(50, 100));
    EXPECT_TRUE(m.trail_line(150, 100));
    EXPECT_FALSE(m.trail_line(100, 100));
    EXPECT_NEAR(static_cast<double>(m.trail_lines().count()), 180.0 + 180.0, 4.0);
}

TEST(MapBuilder, PassableClearsAndRestrictedWins) {
    Fixture fx;
    const auto bld = fx.layer("b.geojson", {{R"({"building":"yes"})",
                                             polygon({{{20, 20}, {80, 20}, {80, 80}, {20, 80}}})}});
    const auto trails = fx.layer("t.geojson",
                                 {{R"({"highway":"track"})", line({{0.5, 150.5}, {199.5, 150.5}})}});
    const auto passable = fx.layer("p.geojson", {{R"({})", polygon({{{30.5, 30.5}, {60.5, 30.5},
                                                                      {60.5, 60.5}, {30.5, 60.5}}})}});
    const auto restricted = fx.layer(
        "r.geojson", {{R"({})", polygon({{{50.5, 50.5}, {70.5, 50.5}, {70.5, 170.5}, {50.5, 170.5}}})}});
    const GeoRaster raster(fx.raster_path);
    MapBuilder b(raster, 1.0);
    Diagnostics d;
    b.add_layer({bld, std::nullopt, std::nullopt}, d);
    b.add_layer({trails, std::nullopt, std::nullopt}, d);
    b.add_layer({passable, FeatureClass::passable, std::nullopt}, d);
    b.add_layer({restricted, FeatureClass::restricted, std::nullopt}, d);
    EXPECT_EQ(b.user_area_count(), 2u);
    b.build();
    const auto& m = b.map();
    EXPECT_EQ(m.at(25, 25), CellClass::obstacle);     // building only
    EXPECT_EQ(m.at(40, 40), CellClass::free);         // passable cleared the building
    EXPECT_EQ(m.at(55, 55), CellClass::restricted);   // restricted beats passable
    EXPECT_EQ(m.at(60, 150), CellClass::restricted);  // and the trail
    EXPECT_EQ(m.at(100, 150), CellClass::trail);
    EXPECT_EQ(m.at(65, 100), CellClass::restricted);
    EXPECT_EQ(m.at(100, 100), CellClass::free);
    const auto counts = b.feature_counts();
    EXPECT_EQ(counts[static_cast<int>(FeatureClass::passable)], 1);
    EXPECT_EQ(counts[static_cast<int>(FeatureClass::restricted)], 1);
}

// Random concave polygon (star) with an optional hole, in grid metres.
std::vector<offroad::geo::Ring> random_area(std::mt19937& rng, double cx, double cy) {
    std::uniform_real_distribution<double> rad(8.0, 40.0);
    std::uniform_int_distribution<int> nv(5, 12);
    const int n = nv(rng);
    offroad::geo::Ring outer;
    for (int i = 0; i < n; ++i) {
        const double a = 2 * M_PI * i / n;
        const double r = rad(rng);
        outer.push_back({X0 + cx + r * std::cos(a), Y0 - (cy + r * std::sin(a))});
    }
    std::vector<offroad::geo::Ring> rings{outer};
    if (rng() % 2 == 0) {
        offroad::geo::Ring hole;
        for (int i = 0; i < 4; ++i) {
            const double a = 2 * M_PI * i / 4 + 0.3;
            hole.push_back({X0 + cx + 4.0 * std::cos(a), Y0 - (cy + 4.0 * std::sin(a))});
        }
        rings.push_back(hole);
    }
    return rings;
}

TEST(MapBuilder, IncrementalUserAreaUpdateEqualsFullRebuild) {
    Fixture fx;
    const auto water = fx.layer(
        "w.geojson", {{R"({"waterway":"river"})", line({{-5, 80.3}, {90, 120.7}, {205, 100.1}})},
                      {R"({"natural":"water"})", polygon({{{120.3, 20.2}, {170.1, 25.7}, {160.4, 60.9}}})}});
    const auto other = fx.layer(
        "o.geojson", {{R"({"building":"yes"})", polygon({{{30.3, 30.2}, {40.1, 30.7}, {39.4, 44.9}, {31.2, 40.2}}})},
                      {R"({"highway":"track"})", line({{0.3, 10.2}, {100.7, 190.4}, {199.1, 5.5}})},
                      {R"({"highway":"track","bridge":"yes"})", line({{60.2, 90.1}, {62.3, 115.8}})},
                      {R"({"natural":"tree"})", point(150.3, 150.9)}});
    const auto ground = fx.layer(
        "g.geojson", {{R"({"landuse":"forest"})", polygon({{{10.3, 100.2}, {130.1, 95.7}, {120.4, 190.9}}})},
                      {R"({"natural":"wetland"})", polygon({{{70.3, 120.2}, {190.1, 135.7}, {160.4, 180.9}}})},
                      {R"({"natural":"cliff"})", line({{20.2, 60.3}, {70.9, 75.1}})},
                      {R"({"barrier":"hedge"})", line({{140.2, 70.3}, {190.9, 85.1}})}});
    const GeoRaster raster(fx.raster_path);
    const auto dem = ramp_dem();
    const auto landcover = striped_landcover();
    std::mt19937 rng(42);
    for (const double cell : {1.0, 0.7}) {
        MapBuilder incremental(raster, cell);
        Diagnostics d;
        incremental.add_layer({water, std::nullopt, std::nullopt}, d);
        incremental.add_layer({other, std::nullopt, std::nullopt}, d);
        incremental.add_layer({ground, std::nullopt, std::nullopt}, d);
        incremental.set_terrain(dem, 20.0);
        incremental.set_landcover(landcover);
        incremental.build();
        // The terrain, the land cover and the ground layer all show in the map.
        const auto classes = incremental.map().count_classes();
        for (const CellClass c : {CellClass::steep, CellClass::forest, CellClass::wetland,
                                  CellClass::grass, CellClass::water, CellClass::obstacle})
            EXPECT_GT(classes[static_cast<std::size_t>(c)], 0u) << to_string(c);
        const auto before = std::vector<std::uint8_t>(incremental.map().cells().begin(),
                                                      incremental.map().cells().end());
        std::uniform_real_distribution<double> pos(10.0, 190.0);
        std::vector<std::pair<FeatureClass, std::vector<offroad::geo::Ring>>> areas;
        std::vector<offroad::map::UserAreaId> ids;
        for (int i = 0; i < 6; ++i) {
            const FeatureClass kind = i % 2 == 0 ? FeatureClass::restricted : FeatureClass::passable;
            areas.emplace_back(kind, random_area(rng, pos(rng), pos(rng)));
            ids.push_back(incremental.add_user_area(kind, areas.back().second));
            // Only the polygon's bounding box changed.
            const auto w = incremental.last_update_window();
            EXPECT_FALSE(w.empty());
            EXPECT_LT(static_cast<double>((w.c1 - w.c0)) * (w.r1 - w.r0),
                      0.6 * incremental.map().grid().cell_count());
        }
        // Remove two of them again.
        EXPECT_TRUE(incremental.remove_user_area(ids[1]));
        EXPECT_TRUE(incremental.remove_user_area(ids[4]));
        EXPECT_FALSE(incremental.remove_user_area(ids[4]));

        MapBuilder full(raster, cell);
        full.add_layer({water, std::nullopt, std::nullopt}, d);
        full.add_layer({other, std::nullopt, std::nullopt}, d);
        full.add_layer({ground, std::nullopt, std::nullopt}, d);
        full.set_landcover(landcover);
        full.set_terrain(dem, 20.0);
        for (int i = 0; i < 6; ++i)
            if (i != 1 && i != 4) full.add_user_area(areas[i].first, areas[i].second);
        full.build();
        ASSERT_EQ(incremental.map().cells().size(), full.map().cells().size());
        EXPECT_TRUE(std::equal(incremental.map().cells().begin(), incremental.map().cells().end(),
                               full.map().cells().begin()))
            << "cell " << cell;
        EXPECT_TRUE(incremental.map().trail_lines() == full.map().trail_lines());
        // Removing all of them restores the feature-only map exactly.
        for (std::size_t i = 0; i < ids.size(); ++i)
            if (i != 1 && i != 4) {
                EXPECT_TRUE(incremental.remove_user_area(ids[i]));
            }
        EXPECT_TRUE(std::equal(before.begin(), before.end(), incremental.map().cells().begin()));
        // And the user areas did change something while they were there.
        EXPECT_FALSE(std::equal(before.begin(), before.end(), full.map().cells().begin()));
        // A changed slope limit re-marks the map as a fresh build at that limit does.
        incremental.set_max_slope(28.0);
        MapBuilder at28(raster, cell);
        at28.add_layer({water, std::nullopt, std::nullopt}, d);
        at28.add_layer({other, std::nullopt, std::nullopt}, d);
        at28.add_layer({ground, std::nullopt, std::nullopt}, d);
        at28.set_terrain(dem, 28.0);
        at28.set_landcover(landcover);
        at28.build();
        EXPECT_TRUE(std::equal(at28.map().cells().begin(), at28.map().cells().end(),
                               incremental.map().cells().begin()));
        EXPECT_FALSE(std::equal(before.begin(), before.end(), incremental.map().cells().begin()));
    }
}

TEST(MapBuilder, GeographicRasterMarksCellsOutsideItsFootprint) {
    RasterSpec spec;
    spec.width = 150;
    spec.height = 200;
    spec.epsg = 4326;
    // 3 x 4 degrees: in the local transverse Mercator the meridians at the edges converge by
    // almost a degree and the parallels curve, so the footprint is far from a rectangle.
    spec.geotransform = std::array<double, 6>{18.50, 0.02, 0.0, -32.00, 0.0, -0.02};
    Fixture fx(spec);
    const GeoRaster raster(fx.raster_path);
    MapBuilder b(raster, std::nullopt);
    b.build();
    const auto& m = b.map();
    const auto& frame = b.frame();
    std::size_t outside = 0;
    for (int r = 0; r < m.height(); ++r) {
        for (int c = 0; c < m.width(); ++c) {
            const auto px = frame.planning_to_pixel(
                frame.grid().grid_to_planning(c + 0.5, r + 0.5).x,
                frame.grid().grid_to_planning(c + 0.5, r + 0.5).y);
            ASSERT_TRUE(px);
            const bool in = px->x >= 0 && px->y >= 0 && px->x < spec.width && px->y < spec.height;
            // Exact except for cells whose centre is within a hair of the raster edge.
            const double margin = std::min({std::abs(px->x), std::abs(px->y),
                                            std::abs(px->x - spec.width), std::abs(px->y - spec.height)});
            if (margin > 1e-3) {
                EXPECT_EQ(m.at(c, r) == CellClass::outside, !in) << c << "," << r;
            }
            outside += in ? 0 : 1;
        }
    }
    EXPECT_GT(outside, 100u);
}

TEST(MapBuilder, AlphaMaskMarksNoDataOutside) {
    RasterSpec spec;
    spec.alpha_zero_columns = 50;
    Fixture fx(spec);
    const GeoRaster raster(fx.raster_path);
    MapBuilder b(raster, 1.0);
    b.build();
    const auto& m = b.map();
    EXPECT_EQ(m.at(10, 10), CellClass::outside);
    EXPECT_EQ(m.at(49, 199), CellClass::outside);
    EXPECT_EQ(m.at(50, 0), CellClass::free);
    EXPECT_EQ(m.count_classes()[static_cast<int>(CellClass::outside)], 50u * 200u);
}

}  // namespace
