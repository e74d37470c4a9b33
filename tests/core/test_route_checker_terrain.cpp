// Terrain checks of the independent route checker (tests/core/route_checker.{hpp,cpp}) and of
// offroad-route-check: its own slope raster (gdalwarp + gdaldem slope through the GDAL utilities)
// against the slopes of a synthetic escarpment; routes across the escarpment rejected, along the
// contour below it accepted, with the limit + tolerance boundary; the ETA recomputed from a
// written class grid, the profile speeds and the grade (from the DEM or the route's Z) and a wrong
// eta_s rejected; the connectivity check at the clearance (gaps one cell narrower than needed are
// closed, the clearance's 1e-4 m rule, classes a profile cannot drive); bad inputs exit 2.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <cpl_error.h>
#include <ogr_spatialref.h>

#include "offroad/geo/gdal_env.hpp"
#include "route_checker.hpp"
#include "test_route_checker_rasters.hpp"
#include "test_support.hpp"

namespace {

using offroad::test::CheckerDem;
using offroad::test::coords;
using offroad::test::EtaProfile;
using offroad::test::feature_collection;
using offroad::test::GridConnectivity;
using offroad::test::GridPlacement;
using offroad::test::RouteProblem;
using offroad::test::RouteVerdict;
using offroad::test::TempDir;
using offroad::test::VectorRouteChecker;
using offroad::test::write_text;
using P = std::array<double, 2>;
using P3 = std::array<double, 3>;

constexpr double kE = 455000.0;  // the world: UTM 34S, E 455000.., N 6233800..
constexpr double kN = 6233800.0;
constexpr double kGentle = 0.15;  // rise / run of the gentle slopes (8.53 deg)
constexpr double kSteep = 0.5;    // rise / run of the escarpment E+80..E+120 (26.57 deg)

double deg(double grade) {
    return std::atan(grade) * 180.0 / M_PI;
}

/// Elevation (metres) of the world: gentle east-facing slopes, an escarpment E+80..E+120.
float escarpment(double x, double /*y*/) {
    const double u = x - kE;
    if (u < 80.0) return static_cast<float>(kGentle * u);
    if (u < 120.0) return static_cast<float>(kGentle * 80.0 + kSteep * (u - 80.0));
    return static_cast<float>(kGentle * 80.0 + kSteep * 40.0 + kGentle * (u - 120.0));
}

/// UTM 34S to lon/lat.
P lonlat(const P& utm) {
    return offroad::test::utm34s_to_lonlat(utm);
}

/// A route file in UTM 34S (role=route with the given extra properties, one segment).
std::string write_route(const std::string& path, const std::vector<P>& pts,
                        const std::string& extra_properties = "") {
    const std::string geometry = "{\"type\":\"LineString\",\"coordinates\":" + coords(pts) + "}";
    write_text(path,
               feature_collection(
                   {{"{\"role\":\"route\"" + extra_properties + "}", geometry},
                    {"{\"role\":\"segment\",\"index\":0,\"direction\":\"forward\"}", geometry}}));
    return path;
}

/// The same with Z coordinates.
std::string write_route_3d(const std::string& path, const std::vector<P3>& pts,
                           const std::string& extra_properties) {
    std::ostringstream c;
    c.precision(12);
    c << "[";
    for (std::size_t i = 0; i < pts.size(); ++i)
        c << (i ? "," : "") << "[" << pts[i][0] << "," << pts[i][1] << "," << pts[i][2] << "]";
    c << "]";
    write_text(path,
               feature_collection({{"{\"role\":\"route\"" + extra_properties + "}",
                                    "{\"type\":\"LineString\",\"coordinates\":" + c.str() + "}"}}));
    return path;
}

/// Silences GDAL's error printing for the scope (the errors are what the tests provoke).
struct QuietGdal {
    QuietGdal() { CPLPushErrorHandler(CPLQuietErrorHandler); }
    ~QuietGdal() { CPLPopErrorHandler(); }
    QuietGdal(const QuietGdal&) = delete;
    QuietGdal& operator=(const QuietGdal&) = delete;
};

/// The escarpment DEM (5 m pixels, E-100..E+300, N-100..N+300) and a checker without obstacles.
class TerrainCheck : public ::testing::Test {
  protected:
    void SetUp() override {
        offroad::geo::ensure_gdal();
        offroad::test::write_dem(dem(), {kE - 100.0, kN + 300.0, 5.0, 80, 80, 32734}, escarpment);
        checker_ = std::make_unique<VectorRouteChecker>(
            std::vector<offroad::test::ObstacleSource>{}, std::vector<std::string>{}, 32734);
    }
    std::string dem() const { return dir_.file("dem.tif"); }

    RouteVerdict verdict(const std::string& name, const std::vector<P>& pts,
                         const std::string& extra = "") const {
        const P s = lonlat(pts.front());
        const P g = lonlat(pts.back());
        return checker_->verdict(write_route(dir_.file(name + ".geojson"), pts, extra), 1.2, 0.1,
                                 s[0], s[1], g[0], g[1]);
    }

    TempDir dir_{"route-check-terrain"};
    std::unique_ptr<VectorRouteChecker> checker_;
};

#define EXPECT_PROBLEM(v, expected, text)                                               \
    do {                                                                                \
        const RouteVerdict v_ = (v);                                                    \
        EXPECT_EQ(v_.problem, expected) << to_string(v_.problem) << ": " << v_.message; \
        EXPECT_NE(v_.message.find(text), std::string::npos) << v_.message;              \
    } while (0)

TEST_F(TerrainCheck, OwnSlopeRasterHasTheSlopesOfTheEscarpment) {
    const CheckerDem d(dem(), 32734);
    EXPECT_NEAR(d.pixel_m(), 5.0, 0.5);
    ASSERT_TRUE(d.slope_deg(kE + 40.0, kN + 100.0));
    EXPECT_NEAR(*d.slope_deg(kE + 40.0, kN + 100.0), deg(kGentle), 0.05);
    EXPECT_NEAR(*d.slope_deg(kE + 100.0, kN + 100.0), deg(kSteep), 0.05);
    EXPECT_NEAR(*d.slope_deg(kE + 200.0, kN + 100.0), deg(kGentle), 0.05);
    ASSERT_TRUE(d.elevation_m(kE + 40.0, kN + 100.0));
    EXPECT_NEAR(*d.elevation_m(kE + 40.0, kN + 100.0), kGentle * 40.0, 0.01);
    EXPECT_NEAR(*d.elevation_m(kE + 100.0, kN + 50.0), kGentle * 80.0 + kSteep * 20.0, 0.01);
    EXPECT_FALSE(d.slope_deg(kE + 2000.0, kN + 100.0));
    EXPECT_FALSE(d.elevation_m(kE + 100.0, kN - 500.0));
}

TEST_F(TerrainCheck, RouteAcrossTheEscarpmentIsRejectedAlongTheContourAccepted) {
    checker_->set_slope_limit(dem(), 12.0, 1.0);
    const std::vector<P> across{{kE + 20.0, kN + 100.0}, {kE + 180.0, kN + 100.0}};
    EXPECT_PROBLEM(verdict("across", across), RouteProblem::slope, "exceeds 12 + 1 deg");
    const auto s = checker_->slope_along(dir_.file("across.geojson"));
    ASSERT_TRUE(s);
    EXPECT_NEAR(s->max_slope_deg, deg(kSteep), 0.05);
    EXPECT_GT(s->distance_m, 60.0);  // on the escarpment: 60..100 m from the start
    EXPECT_LT(s->distance_m, 100.0);
    EXPECT_EQ(s->unknown_samples, 0);
    EXPECT_EQ(s->samples, 161);  // every metre, both ends included
    // Along the contour on the gentle slope: 8.5 deg, under the limit.
    EXPECT_TRUE(verdict("contour", {{kE + 40.0, kN + 20.0}, {kE + 40.0, kN + 180.0}}).ok());
    // Along the contour on the escarpment: level along the route, but the ground is 26.6 deg.
    EXPECT_PROBLEM(verdict("contour_steep", {{kE + 100.0, kN + 20.0}, {kE + 100.0, kN + 180.0}}),
                   RouteProblem::slope, "terrain slope 26.5");
}

TEST_F(TerrainCheck, AMappedCarWayOverTheEscarpmentIsLeftOutOfTheSlopeCheckNothingElse) {
    checker_->set_slope_limit(dem(), 12.0, 1.0);
    const std::vector<P> on_scarp{{kE + 100.0, kN + 20.0}, {kE + 100.0, kN + 180.0}};
    const auto way_file = [&](const std::string& name, const std::string& tags,
                              const std::vector<P>& line) {
        const std::string path = dir_.file(name + ".geojson");
        write_text(path,
                   feature_collection(
                       {{tags, "{\"type\":\"LineString\",\"coordinates\":" + coords(line) + "}"}}));
        return path;
    };
    // A track along the route: its corridor (1.5 + 1 m each side) is engineered ground.
    checker_->set_engineered_ways({way_file("track", R"({"highway":"track"})", on_scarp)});
    EXPECT_TRUE(verdict("on_track", on_scarp).ok());
    // 4 m beside the track: outside its corridor, the escarpment's slope counts.
    EXPECT_PROBLEM(verdict("beside", {{kE + 96.0, kN + 20.0}, {kE + 96.0, kN + 180.0}}),
                   RouteProblem::slope, "exceeds 12 + 1 deg");
    // Across the escarpment: only the few metres on the track are left out.
    EXPECT_PROBLEM(verdict("across", {{kE + 20.0, kN + 100.0}, {kE + 180.0, kN + 100.0}}),
                   RouteProblem::slope, "exceeds 12 + 1 deg");
    // A width tag widens the corridor: 10 m wide, 6 m each side.
    checker_->set_engineered_ways(
        {way_file("wide", R"({"highway":"unclassified","width":"10"})", on_scarp)});
    EXPECT_TRUE(verdict("beside_wide", {{kE + 96.0, kN + 20.0}, {kE + 96.0, kN + 180.0}}).ok());
    // A footpath is no car's way: no exemption.
    checker_->set_engineered_ways({way_file("foot", R"({"highway":"footway"})", on_scarp)});
    EXPECT_PROBLEM(verdict("on_footway", on_scarp), RouteProblem::slope, "terrain slope 26.5");
    // Nor is a line without a highway tag.
    checker_->set_engineered_ways({way_file("river", R"({"waterway":"stream"})", on_scarp)});
    EXPECT_PROBLEM(verdict("on_stream", on_scarp), RouteProblem::slope, "terrain slope 26.5");
    EXPECT_THROW(checker_->set_engineered_ways({dir_.file("missing.geojson")}), std::runtime_error);
}

TEST_F(TerrainCheck, LimitPlusToleranceIsTheBoundary) {
    const std::vector<P> contour{{kE + 40.0, kN + 20.0}, {kE + 40.0, kN + 180.0}};  // 8.53 deg
    checker_->set_slope_limit(dem(), 8.0, 1.0);
    EXPECT_TRUE(verdict("c1", contour).ok());
    checker_->set_slope_limit(dem(), 8.0, 0.4);
    EXPECT_PROBLEM(verdict("c2", contour), RouteProblem::slope, "exceeds 8 + 0.4 deg");
    checker_->set_slope_limit(dem(), 7.0, 1.0);
    EXPECT_PROBLEM(verdict("c3", contour), RouteProblem::slope, "terrain slope 8.5");
}

TEST_F(TerrainCheck, RouteOffTheDemIsRejectedNotPassed) {
    checker_->set_slope_limit(dem(), 12.0, 1.0);
    EXPECT_PROBLEM(verdict("off", {{kE + 1000.0, kN + 20.0}, {kE + 1000.0, kN + 180.0}}),
                   RouteProblem::slope, "has no slope under any of the route's 161 samples");
}

/// The class grid: 1 m cells over E..E+200, N..N+200; a 4 m trail along N+100, forest north
/// of N+150, free elsewhere.
class EtaCheck : public TerrainCheck {
  protected:
    void SetUp() override {
        TerrainCheck::SetUp();
        offroad::test::write_class_grid(grid(), {kE, kN + 200.0, 1.0, 200, 200, 32734},
                                        [](double, double y) -> unsigned char {
                                            if (std::abs(y - (kN + 100.0)) < 2.0) return 1;
                                            return y > kN + 150.0 ? 8 : 0;
                                        });
        checker_->set_eta_check(grid(), car_);
    }
    std::string grid() const { return dir_.file("grid.tif"); }
    double recompute(const std::string& path) const {
        const auto eta = checker_->recompute_eta_s(path);
        EXPECT_TRUE(eta);
        return eta.value_or(-1.0);
    }

    const EtaProfile car_ = EtaProfile::from_spec("car4x4");
};

TEST_F(EtaCheck, ProfileSpeedsAreTheCar) {
    EXPECT_EQ(car_.speed_kmh[1], 30.0);  // trail
    EXPECT_EQ(car_.speed_kmh[0], 20.0);  // open ground
    EXPECT_EQ(car_.speed_kmh[8], 6.0);   // forest
    EXPECT_EQ(car_.speed_kmh[3], 0.0);   // obstacle
}

TEST_F(EtaCheck, RightEtaPassesAndAWrongOneIsRejected) {
    const std::vector<P> trail{{kE + 50.0, kN + 100.0}, {kE + 150.0, kN + 100.0}};
    EXPECT_NEAR(recompute(write_route(dir_.file("t.geojson"), trail)), 100.0 / (30.0 / 3.6), 1e-6);
    EXPECT_TRUE(verdict("right", trail, ",\"eta_s\":12.1").ok());  // 0.8 % off
    EXPECT_PROBLEM(verdict("wrong", trail, ",\"eta_s\":12.5"), RouteProblem::eta,
                   "eta_s 12.5 s differs from the recomputed 12 s by 4.2 % (allowed 2 %");
    EXPECT_PROBLEM(verdict("none", trail), RouteProblem::eta, "has no eta_s property");
}

TEST_F(EtaCheck, EachStepTakesTheClassUnderItsMidpoint) {
    // 30 m of open ground (20 km/h), then 30 m of forest (6 km/h) north of N+150.
    const std::string path =
        write_route(dir_.file("m.geojson"), {{kE + 30.0, kN + 120.0}, {kE + 30.0, kN + 180.0}});
    EXPECT_NEAR(recompute(path), 30.0 / (20.0 / 3.6) + 30.0 / (6.0 / 3.6), 1e-6);
    // A route over an obstacle counts at 1 km/h there, not as free or as infinite.
    offroad::test::write_class_grid(
        grid(), {kE, kN + 200.0, 1.0, 200, 200, 32734},
        [](double x, double) -> unsigned char { return x > kE + 100.0 && x < kE + 110.0 ? 3 : 0; });
    checker_->set_eta_check(grid(), car_);
    const std::string over =
        write_route(dir_.file("o.geojson"), {{kE + 90.0, kN + 50.0}, {kE + 120.0, kN + 50.0}});
    EXPECT_NEAR(recompute(over), 20.0 / (20.0 / 3.6) + 10.0 / (1.0 / 3.6), 1e-6);
}

TEST_F(EtaCheck, GradeComesFromTheRouteZOrTheDem) {
    // 60 m along the trail up the gentle slope: grade 0.15 against g_c = tan(20 deg).
    const double r = kGentle / std::tan(20.0 * M_PI / 180.0);
    const double up = 60.0 / (30.0 / 3.6) / (1.0 - r * r);
    const double down = 60.0 / (30.0 / 3.6) / (1.0 - 0.5 * r * r);
    const std::string up3d = write_route_3d(
        dir_.file("up.geojson"), {{kE, kN + 100.0, 0.0}, {kE + 60.0, kN + 100.0, 9.0}}, "");
    const std::string down3d = write_route_3d(
        dir_.file("down.geojson"), {{kE + 60.0, kN + 100.0, 9.0}, {kE, kN + 100.0, 0.0}}, "");
    EXPECT_NEAR(recompute(up3d), up, 1e-6);
    EXPECT_NEAR(recompute(down3d), down, 1e-6);
    EXPECT_GT(recompute(up3d), recompute(down3d));  // uphill is slower
    const std::string flat2d =
        write_route(dir_.file("flat.geojson"), {{kE, kN + 100.0}, {kE + 60.0, kN + 100.0}});
    EXPECT_NEAR(recompute(flat2d), 60.0 / (30.0 / 3.6), 1e-6);  // 2-D and no DEM: level
    checker_->set_dem(dem());
    EXPECT_NEAR(recompute(flat2d), up, 0.01);  // the DEM gives the grade of the same route
    // The route's own Z wins over the DEM (the ETA is recomputed from the exported route): a
    // level Z gives the level time although the DEM under it climbs.
    const std::string level_z = write_route_3d(
        dir_.file("wz.geojson"), {{kE, kN + 100.0, 0.0}, {kE + 60.0, kN + 100.0, 0.0}}, "");
    EXPECT_NEAR(recompute(level_z), 60.0 / (30.0 / 3.6), 1e-6);
    EXPECT_NEAR(recompute(up3d), up, 1e-6);  // and a climbing Z its climb, DEM or not
}

TEST(RouteCheckTerrainInputs, BadFilesAreErrorsNamingThem) {
    const QuietGdal quiet;
    offroad::geo::ensure_gdal();
    TempDir dir("route-check-terrain-bad");
    EXPECT_THROW(
        {
            try {
                CheckerDem d(dir.file("missing.tif"), 32734);
            } catch (const std::runtime_error& e) {
                EXPECT_NE(std::string(e.what()).find("missing.tif: cannot be opened"),
                          std::string::npos)
                    << e.what();
                throw;
            }
        },
        std::runtime_error);
    offroad::test::RasterSpec no_crs;
    no_crs.epsg = std::nullopt;
    offroad::test::write_geotiff(dir.file("nocrs.tif"), no_crs);
    EXPECT_THROW(CheckerDem(dir.file("nocrs.tif"), 32734), std::runtime_error);
    offroad::test::write_dem(dir.file("dem.tif"), {kE, kN, 5.0, 10, 10, 32734}, escarpment);
    VectorRouteChecker checker({}, {}, 32734);
    try {
        checker.set_eta_check(dir.file("dem.tif"), EtaProfile::from_spec("car4x4"));
        FAIL() << "a float DEM accepted as a class grid";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("dem.tif: is not a class grid"), std::string::npos)
            << e.what();
    }
    EXPECT_THROW(EtaProfile::from_spec("no-such-preset"), std::runtime_error);
    EXPECT_THROW(checker.set_slope_limit(dir.file("dem.tif"), 95.0), std::runtime_error);
}

/// A 100 x 60 m class grid (1 m cells, E..E+100, N..N+60) cut by a north-south wall of
/// `wall` cells at E+48..E+52 with a gap of `gap` cells at rows 20.. (from the north).
class Connectivity : public ::testing::Test {
  protected:
    void write(int gap, unsigned char wall = 3, unsigned char ground = 0) {
        offroad::geo::ensure_gdal();
        offroad::test::write_class_grid(
            grid(), {kE, kN + 60.0, 1.0, 100, 60, 32734}, [=](double x, double y) -> unsigned char {
                const double row = kN + 60.0 - y;  // 0.5 at the top row's centre
                const bool in_wall = x > kE + 48.0 && x < kE + 52.0;
                const bool in_gap = row > 20.0 && row < 20.0 + gap;
                return in_wall && !in_gap ? wall : ground;
            });
    }
    GridConnectivity::Answer ask(double clearance_m, const P& a = {kE + 20.5, kN + 30.5},
                                 const P& b = {kE + 80.5, kN + 30.5},
                                 const EtaProfile* profile = nullptr) const {
        const GridConnectivity g(grid(), clearance_m, profile);
        const P s = lonlat(a);
        const P e = lonlat(b);
        return g.connected(s[0], s[1], e[0], e[1]);
    }
    std::string grid() const { return dir_.file("grid.tif"); }
    TempDir dir_{"route-check-connected"};
};

TEST_F(Connectivity, AGapMustLeaveACellClearOfBothSides) {
    write(3);  // rows 20..22 open: row 21 is 2 cells from both walls, more than 1.2 m
    EXPECT_TRUE(ask(1.2).connected) << ask(1.2).why;
    write(2);  // rows 20, 21: each 1 cell from a wall
    const auto a = ask(1.2);
    EXPECT_FALSE(a.connected);
    EXPECT_EQ(a.why, "no path of usable cells joins start and goal");
    EXPECT_TRUE(ask(0.9).connected);  // 1 m from each side clears 0.9 m
    write(0);
    EXPECT_FALSE(ask(0.0).connected);
}

TEST_F(Connectivity, TheClearanceIsStrictByTheTenthOfAMillimetreRule) {
    write(1);  // one open row: its cells are 1 m (centre to centre) from the wall above and below
    EXPECT_TRUE(ask(0.9998).connected);
    EXPECT_FALSE(ask(0.99995).connected);  // 1 m is not more than 0.99995 + 1e-4
    EXPECT_FALSE(ask(1.0).connected);
}

TEST_F(Connectivity, SteepAndUndrivableClassesBlock) {
    write(0, 15);  // a steep wall
    EXPECT_FALSE(ask(0.0).connected);
    write(0, 11);  // a wetland strip: drivable by the car...
    EXPECT_TRUE(ask(1.2).connected);
    EtaProfile no_wetland = EtaProfile::from_spec("car4x4");
    no_wetland.speed_kmh[11] = 0.0;  // ...but not by a profile without wetland speed
    EXPECT_FALSE(ask(1.2, {kE + 20.5, kN + 30.5}, {kE + 80.5, kN + 30.5}, &no_wetland).connected);
}

TEST_F(Connectivity, EndsThatCannotBeUsedSayWhy) {
    write(3);
    EXPECT_EQ(ask(1.2, {kE + 50.5, kN + 30.5}).why, "start cell is not usable (class obstacle)");
    EXPECT_EQ(ask(1.2, {kE + 20.5, kN + 30.5}, {kE + 52.5, kN + 30.5}).why,
              "goal is within the clearance of a blocked cell");
    EXPECT_EQ(ask(1.2, {kE + 0.5, kN + 30.5}).why,  // the grid's edge counts as blocked
              "start is within the clearance of a blocked cell");
    EXPECT_EQ(ask(1.2, {kE - 30.0, kN + 30.5}).why, "start is outside the grid");
    const GridConnectivity g(grid(), 1.2);
    EXPECT_GT(g.usable_cells(), 4000u);
    EXPECT_LT(g.usable_cells(), 6000u - 4u * 60u);
}

/// offroad-route-check with --dem/--max-slope, --grid/--profile and `connected`.
class RouteCheckTerrainCli : public TerrainCheck {
  protected:
    std::string pairs(const std::vector<std::pair<P, P>>& ends) const {
        std::ostringstream csv;
        csv.precision(12);
        csv << "start_lon,start_lat,start_bearing,goal_lon,goal_lat,goal_bearing\n";
        for (const auto& [a, b] : ends) {
            const P s = lonlat(a);
            const P g = lonlat(b);
            csv << s[0] << "," << s[1] << ",," << g[0] << "," << g[1] << ",\n";
        }
        const std::string path = dir_.file("pairs.csv");
        write_text(path, csv.str());
        return path;
    }
    offroad::test::CommandResult run(const std::string& args) const {
        return offroad::test::run_command(std::string(OFFROAD_ROUTE_CHECK_EXE) + " " + args,
                                          dir_.file("stderr.txt"));
    }
};

TEST_F(RouteCheckTerrainCli, SteepRouteFailsTheCommand) {
    const std::string routes = dir_.file("routes");
    std::filesystem::create_directories(routes);
    const std::vector<P> across{{kE + 20.0, kN + 100.0}, {kE + 180.0, kN + 100.0}};
    const std::vector<P> contour{{kE + 40.0, kN + 20.0}, {kE + 40.0, kN + 180.0}};
    write_route(routes + "/route_000.geojson", across);
    write_route(routes + "/route_001.geojson", contour);
    const std::string p =
        pairs({{across.front(), across.back()}, {contour.front(), contour.back()}});
    const auto r = run("--dir " + routes + " --pairs " + p + " --dem " + dem() +
                       " --max-slope 12 --report " + dir_.file("report.csv"));
    EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
    EXPECT_NE(r.out.find("pair 0: slope: terrain slope 26.5"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("pair 1"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("1 passed, 1 failed, 0 not routed"), std::string::npos) << r.out;
    const std::string report = offroad::test::read_file(dir_.file("report.csv"));
    EXPECT_EQ(report.rfind("index,problem,max_slope_deg,eta_s,recomputed_eta_s\n0,slope,26.5", 0),
              0u)
        << report;
    EXPECT_NE(report.find("\n1,none,8.5"), std::string::npos) << report;
    const auto ok =
        run("--dir " + routes + " --pairs " + p + " --dem " + dem() + " --max-slope 30");
    EXPECT_EQ(ok.exit_code, 0) << ok.out << ok.err;
}

TEST_F(RouteCheckTerrainCli, ConnectedWritesOneLinePerPair) {
    offroad::test::write_class_grid(
        dir_.file("grid.tif"), {kE, kN + 60.0, 1.0, 100, 60, 32734},
        [](double x, double) -> unsigned char { return x > kE + 48.0 && x < kE + 52.0 ? 15 : 0; });
    const std::string p = pairs({{{kE + 20.5, kN + 30.5}, {kE + 80.5, kN + 30.5}},
                                 {{kE + 20.5, kN + 30.5}, {kE + 30.5, kN + 10.5}}});
    const auto r = run("connected --grid " + dir_.file("grid.tif") + " --clearance 1.2 --pairs " +
                       p + " --out " + dir_.file("conn.csv"));
    EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
    EXPECT_EQ(offroad::test::read_file(dir_.file("conn.csv")),
              "index,connected,why\n0,0,no path of usable cells joins start and goal\n1,1,\n");
    EXPECT_NE(r.out.find("1 connected, 1 not connected"), std::string::npos) << r.out;
}

TEST_F(RouteCheckTerrainCli, BadInputsExit2WithOneLine) {
    const std::string routes = dir_.file("routes");
    std::filesystem::create_directories(routes);
    const std::string p = pairs({{{kE + 20.5, kN + 30.5}, {kE + 80.5, kN + 30.5}}});
    offroad::test::write_class_grid(dir_.file("grid.tif"), {kE, kN + 60.0, 1.0, 100, 60, 32734},
                                    [](double, double) -> unsigned char { return 0; });
    const std::string base = "--dir " + routes + " --pairs " + p;
    const std::vector<std::pair<std::string, std::string>> cases{
        {base + " --max-slope 12", "--max-slope needs --dem FILE"},
        {base + " --dem " + dir_.file("nope.tif") + " --max-slope 12", "nope.tif: no such file"},
        {base + " --grid " + dir_.file("grid.tif"), "--grid FILE.tif and --profile"},
        {base + " --grid " + dir_.file("grid.tif") + " --profile no-such-preset", "no-such-preset"},
        {base + " --dem " + dem() + " --max-slope steep", "--max-slope: 'steep' is not a number"},
        {"connected --grid " + dir_.file("grid.tif") + " --pairs " + p,
         "connected: --clearance M is required"},
        {"connected --grid " + dem() + " --clearance 1 --pairs " + p, "is not a class grid"},
        {"connected --grid " + dir_.file("grid.tif") + " --clearance 1 --pairs " + p + " --x 1",
         "connected: unknown option --x"},
    };
    for (const auto& [args, needle] : cases) {
        const auto r = run(args);
        EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.out << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << "\n" << r.err;
        EXPECT_NE(r.err.find(needle), std::string::npos) << args << "\n" << r.err;
    }
}

}  // namespace
