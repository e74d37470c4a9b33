// offroad-plan end to end with terrain options, on a 200 m x 200 m synthetic map (UTM 34S) and
// small synthetic GeoTIFF DEMs written by the test: info reports the DEM and the share of
// too-steep cells for the slope limit given (or the profile's), --write-grid writes the steep
// class; plan's --json and text carry the route report (ETA, climb on a known plane), the GeoJSON
// has elevations; a goal on steep ground exits 3 naming the slope; bad terrain inputs exit 2
// with one line; the help texts name units and defaults.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gdal_priv.h>
#include <ogr_spatialref.h>
#include <nlohmann/json.hpp>

#include "offroad/geo/gdal_env.hpp"
#include "test_route_checker_rasters.hpp"
#include "test_support.hpp"

namespace {

using offroad::test::CommandResult;
using offroad::test::TempDir;

constexpr double kE = 455000.0;  // the map raster: E 455000..455200, N 6233800..6234000, 1 m
constexpr double kN = 6233800.0;

/// z = 0.1 x: a plane rising east at 5.71 deg (10 % grade).
float plane(double x, double) {
    return static_cast<float>(0.1 * (x - kE));
}
/// Level, with an escarpment of 0.5 rise / run (26.6 deg) at E+120..E+160.
float escarpment(double x, double) {
    const double u = x - kE;
    return static_cast<float>(u < 120.0 ? 0.0 : (u < 160.0 ? 0.5 * (u - 120.0) : 20.0));
}

int lines(const std::string& s) {
    return static_cast<int>(std::count(s.begin(), s.end(), '\n'));
}

/// lon,lat of a UTM 34S point, as the CLI takes it.
std::string lonlat(double e, double n) {
    const auto ll = offroad::test::utm34s_to_lonlat({e, n});
    char text[64];
    std::snprintf(text, sizeof text, "%.8f,%.8f", ll[0], ll[1]);
    return text;
}

class CliTerrain : public ::testing::Test {
  protected:
    void SetUp() override {
        offroad::geo::ensure_gdal();
        offroad::test::write_geotiff(raster(), offroad::test::RasterSpec{});
        // DEMs of 5 m pixels covering the map plus 50 m.
        const offroad::test::GridPlacement around{kE - 50.0, kN + 250.0, 5.0, 60, 60, 32734};
        offroad::test::write_dem(dir_.file("plane.tif"), around, plane);
        offroad::test::write_dem(dir_.file("escarpment.tif"), around, escarpment);
        offroad::test::write_dem(dir_.file("far.tif"), {kE + 5000.0, kN + 250.0, 5.0, 60, 60},
                                 plane);
        offroad::test::write_dem(dir_.file("half.tif"), {kE - 50.0, kN + 250.0, 5.0, 30, 60},
                                 plane);
    }
    std::string raster() const { return dir_.file("map.tif"); }
    CommandResult cli(const std::string& args) const {
        return offroad::test::run_command(std::string(OFFROAD_PLAN_EXE) + " " + args,
                                          dir_.file("stderr.txt"));
    }
    nlohmann::json json_of(const std::string& args) const {
        const CommandResult r = cli(args);
        EXPECT_EQ(r.exit_code, 0) << args << "\n" << r.out << r.err;
        return nlohmann::json::parse(r.out, nullptr, false);
    }
    std::string plan(const std::string& dem, double from_e, double to_e,
                     const std::string& more = "") const {
        const std::string bearing = to_e > from_e ? ",90" : ",270";  // along the line
        return "plan --raster " + raster() + " --dem " + dir_.file(dem) + " --start " +
               lonlat(from_e, kN + 100.0) + bearing + " --goal " + lonlat(to_e, kN + 100.0) +
               bearing + " " + more;
    }
    TempDir dir_{"cli-terrain"};
};

TEST_F(CliTerrain, InfoReportsTheDemAndTheSteepShare) {
    const auto j = json_of("info --raster " + raster() + " --dem " + dir_.file("escarpment.tif") +
                           " --max-slope 12 --json");
    ASSERT_FALSE(j.is_discarded());
    EXPECT_EQ(j["dem"]["path"], dir_.file("escarpment.tif"));
    EXPECT_NEAR(j["dem"]["coverage"].get<double>(), 1.0, 1e-9);
    EXPECT_NEAR(j["dem"]["pixel_m"].get<double>(), 5.0, 0.5);
    EXPECT_NEAR(j["dem"]["elevation_min_m"].get<double>(), 0.0, 0.01);
    EXPECT_NEAR(j["dem"]["elevation_max_m"].get<double>(), 20.0, 0.01);
    EXPECT_EQ(j["max_slope_deg"], 12.0);
    EXPECT_EQ(j["profile"], "car4x4");
    // The escarpment is 40 m of the map's 200 m (20 %), give or take the DEM's 5 m pixels.
    EXPECT_NEAR(j["steep_share"].get<double>(), 0.20, 0.04);
    EXPECT_NEAR(j["ground_share"]["open"].get<double>() + j["steep_share"].get<double>(), 1.0,
                0.01);
    EXPECT_GT(j["class_cells"]["steep"].get<double>(), 0.0);
    // A limit above the escarpment's slope: nothing is too steep.
    const auto gentle = json_of("info --raster " + raster() + " --dem " +
                                dir_.file("escarpment.tif") + " --max-slope 30 --json");
    EXPECT_EQ(gentle["steep_share"], 0.0);
    // Without --max-slope the profile's limit: car4x4 20 deg, tracked 30 deg.
    const auto car =
        json_of("info --raster " + raster() + " --dem " + dir_.file("escarpment.tif") + " --json");
    EXPECT_EQ(car["max_slope_deg"], 20.0);
    EXPECT_GT(car["steep_share"].get<double>(), 0.1);
    const auto tracked = json_of("info --raster " + raster() + " --dem " +
                                 dir_.file("escarpment.tif") + " --profile tracked --json");
    EXPECT_EQ(tracked["steep_share"], 0.0);
    const CommandResult text = cli("info --raster " + raster() + " --dem " +
                                   dir_.file("escarpment.tif") + " --max-slope 12");
    EXPECT_NE(text.out.find("steep (> 12\u00b0): 2"), std::string::npos) << text.out;
    EXPECT_NE(text.out.find("elevation 0.0 .. 20.0 m"), std::string::npos) << text.out;
    const CommandResult none = cli("info --raster " + raster());
    EXPECT_NE(none.out.find("dem       none"), std::string::npos) << none.out;
    EXPECT_EQ(json_of("info --raster " + raster() + " --json")["dem"], nullptr);
}

TEST_F(CliTerrain, WriteGridWritesTheSteepClass) {
    const std::string grid = dir_.file("grid.tif");
    json_of("info --raster " + raster() + " --dem " + dir_.file("escarpment.tif") +
            " --max-slope 12 --json --write-grid " + grid);
    std::unique_ptr<GDALDataset> ds(
        GDALDataset::Open(grid.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY));
    ASSERT_TRUE(ds);
    const int w = ds->GetRasterXSize();
    const int h = ds->GetRasterYSize();
    std::vector<unsigned char> cells(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
    ASSERT_EQ(ds->GetRasterBand(1)->RasterIO(GF_Read, 0, 0, w, h, cells.data(), w, h, GDT_Byte, 0,
                                             0, nullptr),
              CE_None);
    // Row through the middle: free west of the escarpment, steep (15) on it, free east of it.
    const auto at = [&](double e) {
        const int c = static_cast<int>((e - kE) / 200.0 * w);
        return static_cast<int>(cells[static_cast<std::size_t>(h / 2) * w + c]);
    };
    EXPECT_EQ(at(kE + 60.0), 0);
    EXPECT_EQ(at(kE + 140.0), 15);
    EXPECT_EQ(at(kE + 190.0), 0);
}

TEST_F(CliTerrain, PlanReportsEtaAndClimbOnThePlane) {
    const std::string out = dir_.file("route.geojson");
    const auto j = json_of(plan("plane.tif", kE + 20.0, kE + 180.0, "--json --out " + out));
    ASSERT_FALSE(j.is_discarded());
    ASSERT_TRUE(j["ok"].get<bool>()) << j.dump();
    const double length = j["length_m"].get<double>();
    EXPECT_NEAR(j["climb_m"].get<double>(), 16.0, 1.0);  // 160 m east at 10 %
    EXPECT_NEAR(j["descent_m"].get<double>(), 0.0, 1.0);
    EXPECT_NEAR(j["max_slope_deg"].get<double>(), std::atan(0.1) * 180.0 / M_PI, 0.2);
    EXPECT_GE(j["max_grade_pct"].get<double>(), 9.5);
    EXPECT_TRUE(j["has_elevation"].get<bool>());
    // Open ground at 20 km/h, slowed by the climb: more than the level time.
    EXPECT_GT(j["eta_s"].get<double>(), length / (20.0 / 3.6));
    EXPECT_LT(j["eta_s"].get<double>(), 1.3 * length / (20.0 / 3.6));
    ASSERT_TRUE(j["length_by_ground_m"].is_object());
    EXPECT_NEAR(j["length_by_ground_m"]["free"].get<double>(), length, 1.0);
    const auto geo = nlohmann::json::parse(offroad::test::read_file(out));
    const auto& route = geo["features"][0];
    EXPECT_EQ(route["geometry"]["coordinates"][0].size(), 3u);  // lon, lat, elevation
    EXPECT_NEAR(route["properties"]["eta_s"].get<double>(), j["eta_s"].get<double>(), 1e-6);
    EXPECT_TRUE(route["properties"]["length_by_ground_m"].is_object());
    EXPECT_EQ(route["properties"]["parameters"]["objective"], "time");
    const CommandResult text = cli(plan("plane.tif", kE + 20.0, kE + 180.0));
    EXPECT_EQ(text.exit_code, 0) << text.out << text.err;
    EXPECT_NE(text.out.find("\nETA "), std::string::npos) << text.out;
    EXPECT_NE(text.out.find(", climb 16 m, descent 0 m, max grade 1"), std::string::npos)
        << text.out;
    // The other way round: the same climb becomes the descent, and the drive is quicker.
    const auto back = json_of(plan("plane.tif", kE + 180.0, kE + 20.0, "--json"));
    EXPECT_NEAR(back["descent_m"].get<double>(), 16.0, 1.0);
    EXPECT_LT(back["eta_s"].get<double>() / back["length_m"].get<double>(),
              j["eta_s"].get<double>() / length);
}

TEST_F(CliTerrain, LengthObjectiveAndNoDemAreAccepted) {
    const auto j = json_of(plan("plane.tif", kE + 20.0, kE + 180.0, "--json --objective length"));
    EXPECT_TRUE(j["ok"].get<bool>()) << j.dump();
    EXPECT_GT(j["eta_s"].get<double>(), 0.0);
    const auto flat =
        json_of("plan --raster " + raster() + " --start " + lonlat(kE + 20.0, kN + 100.0) +
                " --goal " + lonlat(kE + 180.0, kN + 100.0) + " --json");
    EXPECT_FALSE(flat["has_elevation"].get<bool>());
    EXPECT_EQ(flat["climb_m"], 0.0);
}

TEST_F(CliTerrain, GoalOnSteepGroundExits3NamingTheSlope) {
    const CommandResult r = cli(plan("escarpment.tif", kE + 20.0, kE + 140.0, "--max-slope 12"));
    EXPECT_EQ(r.exit_code, 3) << r.out << r.err;
    EXPECT_NE(r.err.find("offroad-plan: no route: "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("steeper than 12"), std::string::npos) << r.err;
    // With a limit over the escarpment's slope the same query is planned.
    EXPECT_EQ(cli(plan("escarpment.tif", kE + 20.0, kE + 140.0, "--max-slope 30")).exit_code, 0);
}

TEST_F(CliTerrain, BadTerrainInputsExit2WithOneLine) {
    offroad::test::write_text(dir_.file("bad.json"), "{\"speed_kmh\": {\"forest\": -3}}");
    offroad::test::write_text(dir_.file("broken.json"), "{ nope");
    const std::string info = "info --raster " + raster() + " ";
    const std::vector<std::pair<std::string, std::string>> cases{
        {info + "--dem " + dir_.file("missing.tif"), "missing.tif"},
        {info + "--dem " + dir_.file("far.tif"), "does not cover"},
        {info + "--dem " + dir_.file("half.tif"), "half.tif"},
        {info + "--profile " + dir_.file("bad.json"), "bad.json"},
        {info + "--profile " + dir_.file("broken.json"), "broken.json"},
        {info + "--profile jeep", "jeep"},
        {info + "--landcover-map 10=lava", "lava"},
        {info + "--landcover " + dir_.file("missing_lc.tif"), "missing_lc.tif"},
        {info + "--dem " + dir_.file("plane.tif") + " --max-slope 95", "--max-slope 95"},
        {info + "--allow-partial-dem", "--allow-partial-dem needs --dem"},
        {plan("plane.tif", kE + 20.0, kE + 180.0, "--objective fast"), "--objective fast"},
    };
    for (const auto& [args, needle] : cases) {
        const CommandResult r = cli(args);
        EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.out << r.err;
        EXPECT_EQ(lines(r.err), 1) << args << "\n" << r.err;
        EXPECT_EQ(r.err.rfind("offroad-plan: error: ", 0), 0u) << r.err;
        EXPECT_NE(r.err.find(needle), std::string::npos) << args << "\n" << r.err;
    }
}

TEST_F(CliTerrain, PartialDemIsAWarningWhenAllowed) {
    const CommandResult r = cli("info --raster " + raster() + " --dem " + dir_.file("half.tif") +
                                " --allow-partial-dem --json");
    EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
    EXPECT_NE(r.err.find("offroad-plan: warning: "), std::string::npos) << r.err;
    const auto j = nlohmann::json::parse(r.out, nullptr, false);
    ASSERT_FALSE(j.is_discarded());
    EXPECT_GT(j["dem"]["coverage"].get<double>(), 0.3);
    EXPECT_LT(j["dem"]["coverage"].get<double>(), 0.7);
}

TEST_F(CliTerrain, HelpNamesUnitsAndDefaults) {
    const CommandResult r = cli("plan --help");
    EXPECT_EQ(r.exit_code, 0);
    for (const char* needle :
         {"--dem", "--allow-partial-dem", "--landcover ", "--landcover-map",
          "(default esa-worldcover)", "degrees",
          "(default: the profile's max_slope_deg, car4x4: 20)",
          "car4x4, tracked, atv (default car4x4)", "--objective", "(default time)"})
        EXPECT_NE(r.out.find(needle), std::string::npos) << needle << "\n" << r.out;
    const CommandResult info = cli("info --help");
    EXPECT_NE(info.out.find("--max-slope"), std::string::npos) << info.out;
    EXPECT_NE(info.out.find("15 steep"), std::string::npos) << info.out;
    EXPECT_EQ(info.out.find("--objective"), std::string::npos) << info.out;
}

}  // namespace
