// Negative (and matching positive) tests of the independent route checker
// (tests/core/route_checker.{hpp,cpp}) and its command offroad-route-check, on a small world
// written to a temporary directory in UTM 34S: a 200 m x 200 m map raster, a building, a river
// crossed by a 3 m bridge (no width tag: the track's class width) and a 6 m bridge (width tag).
// Hand-made routes through the building, across the river beside a bridge, with a kink, off the
// goal and off the map must each be rejected with the right reason; the matching good routes
// pass; bad inputs (missing files, 0 m buffers, features that cannot be reprojected, bridges
// without a width) are errors that name the file and the feature.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <cpl_error.h>
#include <gdal_priv.h>
#include <ogr_geometry.h>
#include <ogr_spatialref.h>
#include <ogrsf_frmts.h>

#include "offroad/geo/gdal_env.hpp"
#include "route_checker.hpp"
#include "test_support.hpp"

namespace {

using offroad::test::coords;
using offroad::test::feature_collection;
using offroad::test::ObstacleSource;
using offroad::test::RouteProblem;
using offroad::test::RouteVerdict;
using offroad::test::TempDir;
using offroad::test::VectorRouteChecker;
using offroad::test::write_text;
using P = std::array<double, 2>;

// The map: E 455000..455200, N 6233800..6234000 (write_geotiff's default raster, 1 m pixels).
constexpr double kE = 455000.0;
constexpr double kN = 6233800.0;
constexpr double kClearance = 1.2;
constexpr double kTolerance = 0.1;        // so routes must keep 1.1 m
constexpr double kMaxCurvature = 0.2656;  // 1.15 / 4.33, as the benchmarks
constexpr double kRiverN = kN + 70.0;     // river centreline (5 m half-width)
constexpr double kBridge3E = kE + 50.0;   // highway=track bridge, no width tag: 3 m deck
constexpr double kBridge6E = kE + 170.0;  // highway=track bridge, width=6

P at(double de, double dn) {
    return {kE + de, kN + dn};
}

std::string line_geometry(const std::vector<P>& pts) {
    return "{\"type\":\"LineString\",\"coordinates\":" + coords(pts) + "}";
}

/// Writes a route file (role=route, and one forward segment) in UTM 34S; returns its path.
std::string write_route(const std::string& path, const std::vector<P>& pts) {
    write_text(path,
               feature_collection({{"{\"role\":\"route\"}", line_geometry(pts)},
                                   {"{\"role\":\"segment\",\"index\":0,\"direction\":\"forward\"}",
                                    line_geometry(pts)}}));
    return path;
}

/// UTM 34S to lon/lat.
P lonlat(const P& utm) {
    return offroad::test::utm34s_to_lonlat(utm);
}

/// Silences GDAL's error printing for the scope (the errors are what the tests provoke).
struct QuietGdal {
    QuietGdal() { CPLPushErrorHandler(CPLQuietErrorHandler); }
    ~QuietGdal() { CPLPopErrorHandler(); }
    QuietGdal(const QuietGdal&) = delete;
    QuietGdal& operator=(const QuietGdal&) = delete;
};

/// The world's files and a checker over them, with helpers to write routes and check them.
class RouteCheckWorld : public ::testing::Test {
  protected:
    void SetUp() override {
        offroad::geo::ensure_gdal();
        offroad::test::write_geotiff(dir_.file("map.tif"), {});
        const std::vector<P> building{at(90, 140), at(110, 140), at(110, 160), at(90, 160),
                                      at(90, 140)};
        write_text(buildings(), feature_collection({{"{\"building\":\"yes\"}",
                                                     "{\"type\":\"Polygon\",\"coordinates\":[" +
                                                         coords(building) + "]}"}}));
        write_text(rivers(), feature_collection(
                                 {{"{\"waterway\":\"river\"}",
                                   line_geometry({{kE - 50, kRiverN}, {kE + 250, kRiverN}})}}));
        write_text(trails(),
                   feature_collection(
                       {{"{\"highway\":\"track\",\"bridge\":\"yes\"}",
                         line_geometry({{kBridge3E, kRiverN - 20}, {kBridge3E, kRiverN + 20}})},
                        {"{\"highway\":\"track\",\"bridge\":\"yes\",\"width\":\"6\"}",
                         line_geometry({{kBridge6E, kRiverN - 20}, {kBridge6E, kRiverN + 20}})},
                        {"{\"highway\":\"track\",\"bridge\":\"no\"}",
                         line_geometry({{kE + 110, kRiverN - 20}, {kE + 110, kRiverN + 20}})},
                        {"{\"highway\":\"track\"}", line_geometry({at(0, 100), at(200, 100)})}}));
        checker_ = std::make_unique<VectorRouteChecker>(
            std::vector<ObstacleSource>{{buildings(), 0.0, false}, {rivers(), 1.5, true}},
            std::vector<std::string>{trails()}, 32734, dir_.file("map.tif"));
    }

    std::string buildings() const { return dir_.file("buildings.geojson"); }
    std::string rivers() const { return dir_.file("rivers.geojson"); }
    std::string trails() const { return dir_.file("trails.geojson"); }

    std::string route_file(const std::string& name, const std::vector<P>& pts) const {
        return write_route(dir_.file(name + ".geojson"), pts);
    }

    /// The verdict on the route through pts, from its first to its last point (or to `goal`).
    RouteVerdict verdict(const std::string& name, const std::vector<P>& pts,
                         double max_curvature = kMaxCurvature) const {
        return verdict_to(name, pts, pts.back(), max_curvature);
    }
    RouteVerdict verdict_to(const std::string& name, const std::vector<P>& pts, const P& goal,
                            double max_curvature = kMaxCurvature) const {
        const P s = lonlat(pts.front());
        const P g = lonlat(goal);
        return checker_->verdict(route_file(name, pts), kClearance, kTolerance, s[0], s[1], g[0],
                                 g[1], 1.0, max_curvature);
    }

    TempDir dir_{"route-check"};
    std::unique_ptr<VectorRouteChecker> checker_;
};

#define EXPECT_PROBLEM(v, expected, text)                                               \
    do {                                                                                \
        const RouteVerdict v_ = (v);                                                    \
        EXPECT_EQ(v_.problem, expected) << to_string(v_.problem) << ": " << v_.message; \
        EXPECT_NE(v_.message.find(text), std::string::npos) << v_.message;              \
    } while (0)

TEST_F(RouteCheckWorld, ObstaclesAreTheBuildingAndTheRiverLessTheTwoDecks) {
    EXPECT_EQ(checker_->obstacle_count(), 2u);
    const P on_deck = lonlat({kBridge3E, kRiverN});
    EXPECT_NEAR(checker_->distance_to_obstacles(on_deck[0], on_deck[1]), 1.5, 0.01);
    const P on_wide_deck = lonlat({kBridge6E, kRiverN});
    EXPECT_NEAR(checker_->distance_to_obstacles(on_wide_deck[0], on_wide_deck[1]), 3.0, 0.01);
    // bridge=no carves nothing: the river is there.
    const P no_bridge = lonlat({kE + 110, kRiverN});
    EXPECT_EQ(checker_->distance_to_obstacles(no_bridge[0], no_bridge[1]), 0.0);
}

TEST_F(RouteCheckWorld, ClearRoutePasses) {
    const RouteVerdict v = verdict("clear", {at(20, 120), at(180, 120)});
    EXPECT_TRUE(v.ok()) << v.message;
    EXPECT_EQ(v.message, "");
}

TEST_F(RouteCheckWorld, RouteThroughTheBuildingIsRejected) {
    EXPECT_PROBLEM(verdict("through", {at(20, 150), at(180, 150)}), RouteProblem::obstacle,
                   "obstacle buildings.geojson feature 0");
    // 1 m from its wall (needs 1.1 m), and 1.2 m from it (passes).
    EXPECT_PROBLEM(verdict("near", {at(20, 139), at(180, 139)}), RouteProblem::obstacle,
                   "passes 1 m from obstacle buildings.geojson");
    EXPECT_TRUE(verdict("by", {at(20, 138.8), at(180, 138.8)}).ok());
}

TEST_F(RouteCheckWorld, RouteOverTheBridgePassesAndBesideItIsRejected) {
    EXPECT_TRUE(verdict("deck", {{kBridge3E, kRiverN + 25}, {kBridge3E, kRiverN - 25}}).ok());
    // 0.3 m off the centreline keeps 1.2 m from the deck's edge.
    EXPECT_TRUE(
        verdict("deck_off", {{kBridge3E + 0.3, kRiverN + 25}, {kBridge3E + 0.3, kRiverN - 25}})
            .ok());
    // 3 m beside the 3 m deck's centreline: in the river (the old checker cut 4 m around every
    // bridge line and let this pass).
    EXPECT_PROBLEM(
        verdict("beside", {{kBridge3E + 3.0, kRiverN + 25}, {kBridge3E + 3.0, kRiverN - 25}}),
        RouteProblem::obstacle, "obstacle rivers.geojson feature 0");
    // 1 m off the centreline of the 3 m deck: 0.5 m from the water (needs 1.1 m).
    EXPECT_PROBLEM(
        verdict("edge", {{kBridge3E + 1.0, kRiverN + 25}, {kBridge3E + 1.0, kRiverN - 25}}),
        RouteProblem::obstacle, "passes 0.5 m from obstacle rivers.geojson");
    // The same 1 m off the centreline of the 6 m deck (width tag) is 2 m from the water.
    EXPECT_TRUE(
        verdict("wide", {{kBridge6E + 1.0, kRiverN + 25}, {kBridge6E + 1.0, kRiverN - 25}}).ok());
    // Where the bridge tag says "no", the river is crossed.
    EXPECT_PROBLEM(verdict("ford", {{kE + 110, kRiverN + 25}, {kE + 110, kRiverN - 25}}),
                   RouteProblem::obstacle, "rivers.geojson");
}

TEST_F(RouteCheckWorld, KinkedRouteIsRejectedAndTheSmoothOnePasses) {
    // A right angle in the middle.
    EXPECT_PROBLEM(verdict("kink", {at(20, 120), at(60, 120), at(60, 190)}),
                   RouteProblem::curvature, "exceeds 0.2656");
    // The same turn on a 10 m radius arc (curvature 0.1 1/m).
    std::vector<P> arc{at(20, 120)};
    for (int i = 0; i <= 90; ++i) {
        const double a = i * M_PI / 180.0;
        arc.push_back(at(50 + 10 * std::sin(a), 130 - 10 * std::cos(a)));
    }
    arc.push_back(at(60, 190));
    const RouteVerdict smooth = verdict("arc", arc);
    EXPECT_TRUE(smooth.ok()) << smooth.message;
    // Without a curvature limit the kink is not checked.
    EXPECT_TRUE(verdict("kink_free", {at(20, 120), at(60, 120), at(60, 190)}, 0.0).ok());
}

TEST_F(RouteCheckWorld, KinkInTheLastPartialMetreIsRejected) {
    // 10.2 m east, then 0.3 m north: samples every metre from the start stop at 10 m, before
    // the kink; the final window (8.5, 9.5, 10.5 m) sees it.
    EXPECT_PROBLEM(verdict("tail", {at(20, 120), at(30.2, 120), at(30.2, 120.3)}),
                   RouteProblem::curvature, "curvature");
    EXPECT_TRUE(verdict("tail_straight", {at(20, 120), at(30.5, 120)}).ok());
}

TEST_F(RouteCheckWorld, RouteOffItsEndsIsRejected) {
    EXPECT_PROBLEM(verdict_to("off_goal", {at(20, 120), at(180, 120)}, at(185, 120)),
                   RouteProblem::off_goal, "ends 5 m from the goal");
    EXPECT_TRUE(verdict_to("near_goal", {at(20, 120), at(180, 120)}, at(180.5, 120)).ok());
    const P s = lonlat(at(20, 125));
    const P g = lonlat(at(180, 120));
    EXPECT_PROBLEM(checker_->verdict(route_file("off_start", {at(20, 120), at(180, 120)}),
                                     kClearance, kTolerance, s[0], s[1], g[0], g[1]),
                   RouteProblem::off_start, "starts 5 m from the start");
}

TEST_F(RouteCheckWorld, RouteOffTheMapIsRejected) {
    EXPECT_PROBLEM(verdict("outside", {at(20, 120), at(230, 120)}), RouteProblem::outside_map,
                   "leaves the map " + dir_.file("map.tif"));
    // Inside, but 0.5 m from the edge (needs 1.1 m: the outside is blocked).
    EXPECT_PROBLEM(verdict("edge", {at(20, 199.5), at(180, 199.5)}), RouteProblem::outside_map,
                   "from the edge of the map");
    EXPECT_TRUE(verdict("inside", {at(20, 198.8), at(180, 198.8)}).ok());
}

TEST_F(RouteCheckWorld, UnreadableRouteFilesAreReported) {
    EXPECT_PROBLEM(checker_->verdict(dir_.file("absent.geojson"), 1.2, 0.1, 0, 0, 0, 0),
                   RouteProblem::unreadable, "absent.geojson");
    const std::string no_route = dir_.file("no_route.geojson");
    write_text(no_route,
               feature_collection({{"{\"role\":\"start\"}",
                                    "{\"type\":\"Point\",\"coordinates\":[455020,6233920]}"}}));
    EXPECT_PROBLEM(checker_->verdict(no_route, 1.2, 0.1, 0, 0, 0, 0), RouteProblem::no_route,
                   "no route LineString");
}

TEST(RouteCheckCurvature, FinalPartialStepAndShortLinesAreSampled) {
    OGRLineString tail;  // 10.2 m east, then 0.3 m north
    tail.addPoint(0, 0);
    tail.addPoint(10.2, 0);
    tail.addPoint(10.2, 0.3);
    EXPECT_GT(VectorRouteChecker::max_curvature_of(tail, 1.0), 0.4);
    OGRLineString straight;
    straight.addPoint(0, 0);
    straight.addPoint(10.5, 0);
    EXPECT_EQ(VectorRouteChecker::max_curvature_of(straight, 1.0), 0.0);
    OGRLineString short_corner;  // 1.5 m with a right angle in the middle
    short_corner.addPoint(0, 0);
    short_corner.addPoint(0.75, 0);
    short_corner.addPoint(0.75, 0.75);
    EXPECT_NEAR(VectorRouteChecker::max_curvature_of(short_corner, 1.0), (M_PI / 2) / 0.75, 1e-6);
}

TEST(RouteCheckInputs, MissingFilesAreErrorsNamingThem) {
    offroad::geo::ensure_gdal();
    const QuietGdal quiet;
    TempDir dir("route-check-missing");
    const std::string absent = dir.file("absent.geojson");
    const auto message = [](const std::function<void()>& make) {
        try {
            make();
        } catch (const std::runtime_error& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(message([&] {
                  VectorRouteChecker({{absent, 0.0, false}}, {}, 32734);
              }).find(absent + ": cannot be opened"),
              std::string::npos);
    EXPECT_NE(message([&] { VectorRouteChecker({}, {absent}, 32734); }).find(absent),
              std::string::npos);
    const std::string raster = dir.file("absent.tif");
    EXPECT_NE(message([&] { VectorRouteChecker({}, {}, 32734, raster); }).find(raster),
              std::string::npos);
}

TEST(RouteCheckInputs, BadFeaturesAreErrorsNamingTheFeature) {
    offroad::geo::ensure_gdal();
    const QuietGdal quiet;
    TempDir dir("route-check-features");
    const auto error_of = [](const std::vector<ObstacleSource>& sources,
                             const std::vector<std::string>& bridges) {
        try {
            VectorRouteChecker checker(sources, bridges, 32734);
        } catch (const std::runtime_error& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    const std::string lines = dir.file("walls.geojson");
    write_text(lines, feature_collection({{"{}", line_geometry({at(0, 0), at(10, 0)})},
                                          {"{}", line_geometry({at(0, 5), at(10, 5)})}}));
    // Lines with a 0 m buffer do not vanish: they are an error; with a buffer they are obstacles.
    EXPECT_NE(error_of({{lines, 0.0, false}}, {})
                  .find(lines + " feature 0: a line or point with a 0 m buffer"),
              std::string::npos);
    EXPECT_EQ(VectorRouteChecker({{lines, 0.25, false}}, {}, 32734).obstacle_count(), 2u);
    const std::string points = dir.file("posts.geojson");
    write_text(points, feature_collection(
                           {{"{}", "{\"type\":\"Point\",\"coordinates\":[455010,6233810]}"}}));
    EXPECT_NE(error_of({{points, 0.0, false}}, {}).find(points + " feature 0"), std::string::npos);
    // A point that cannot be reprojected (latitude 95) is an error, not skipped.
    const std::string far = dir.file("far.geojson");
    write_text(
        far, feature_collection(
                 {{"{}", "{\"type\":\"Polygon\",\"coordinates\":[[[0,95],[1,95],[1,96],[0,95]]]}"}},
                 4326));
    EXPECT_NE(error_of({{far, 0.0, false}}, {}).find(far + " feature 0: cannot be reprojected"),
              std::string::npos);
    const std::string empty = dir.file("empty.geojson");
    write_text(empty, feature_collection({{"{\"building\":\"yes\"}", "null"}}));
    EXPECT_NE(error_of({{empty, 0.0, false}}, {}).find(empty + " feature 0: has no geometry"),
              std::string::npos);
    // A bridge without a width tag or a highway to take its width from.
    const std::string bridge = dir.file("bridge.geojson");
    write_text(bridge, feature_collection(
                           {{"{\"bridge\":\"yes\"}", line_geometry({at(0, 0), at(0, 10)})}}));
    EXPECT_NE(error_of({}, {bridge}).find(bridge + " feature 0: bridge without a width"),
              std::string::npos);
    write_text(bridge, feature_collection({{"{\"bridge\":\"yes\",\"width\":\"wide\"}",
                                            line_geometry({at(0, 0), at(0, 10)})}}));
    EXPECT_NE(error_of({}, {bridge}).find("bridge width 'wide'"), std::string::npos);
}

TEST(RouteCheckInputs, EveryLayerIsRead) {
    offroad::geo::ensure_gdal();
    TempDir dir("route-check-layers");
    const std::string path = dir.file("two_layers.gpkg");
    {
        GDALDriver* drv = GetGDALDriverManager()->GetDriverByName("GPKG");
        ASSERT_NE(drv, nullptr);
        std::unique_ptr<GDALDataset> ds(drv->Create(path.c_str(), 0, 0, 0, GDT_Unknown, nullptr));
        ASSERT_NE(ds, nullptr);
        OGRSpatialReference utm;
        utm.importFromEPSG(32734);
        for (const char* name : {"first", "second"}) {
            OGRLayer* layer = ds->CreateLayer(name, &utm, wkbPolygon, nullptr);
            ASSERT_NE(layer, nullptr);
            const double e = std::string(name) == "first" ? 20.0 : 120.0;
            OGRLinearRing ring;
            for (const P& p : {at(e, 40), at(e + 10, 40), at(e + 10, 50), at(e, 50), at(e, 40)})
                ring.addPoint(p[0], p[1]);
            OGRPolygon poly;
            poly.addRing(&ring);
            OGRFeature f(layer->GetLayerDefn());
            f.SetGeometry(&poly);
            ASSERT_EQ(layer->CreateFeature(&f), OGRERR_NONE);
        }
    }
    const VectorRouteChecker checker({{path, 0.0, false}}, {}, 32734);
    EXPECT_EQ(checker.obstacle_count(), 2u);
    const P inside_second = lonlat(at(125, 45));
    EXPECT_EQ(checker.distance_to_obstacles(inside_second[0], inside_second[1]), 0.0);
    // A route through the second layer's polygon is rejected, naming the layer and feature.
    const std::vector<P> pts{at(100, 45), at(150, 45)};
    const P s = lonlat(pts.front());
    const P g = lonlat(pts.back());
    EXPECT_PROBLEM(
        checker.verdict(write_route(dir.file("r.geojson"), pts), 1.2, 0.1, s[0], s[1], g[0], g[1]),
        RouteProblem::obstacle, "two_layers.gpkg layer second feature 1");
}

}  // namespace
