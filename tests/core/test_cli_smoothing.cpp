// offroad-plan plan's smoothing options on the demo map: --presmooth / --smooth and the weights
// --w-obstacle --w-curvature --w-smooth reach the planner (the route and its metrics change, the
// exported parameters name them); bad weights exit 2 with one line naming the option.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "test_support.hpp"

namespace {

using offroad::test::CommandResult;
using offroad::test::TempDir;

const std::filesystem::path kDemo(OFFROAD_DEMO_DIR);

std::string demo_args() {
    return offroad::test::demo_map_args(kDemo.string());
}

/// --start/--goal of the demo's first pair (lon,lat,bearing each).
std::string first_pair() {
    std::ifstream in(kDemo / "pairs.csv");
    std::string line;
    std::getline(in, line);
    std::getline(in, line);
    std::size_t cut = 0;
    for (int commas = 0; cut < line.size() && commas < 3; ++cut)
        if (line[cut] == ',') ++commas;
    return "--start " + line.substr(0, cut - 1) + " --goal " + line.substr(cut);
}

class CliSmoothing : public ::testing::Test {
  protected:
    void SetUp() override {
        if (!std::filesystem::exists(kDemo / "pairs.csv")) GTEST_SKIP() << "demo map not generated";
    }
    CommandResult plan(const std::string& extra) const {
        return offroad::test::run_command(std::string(OFFROAD_PLAN_EXE) + " plan " + demo_args() +
                                              " " + first_pair() + " " + extra,
                                          dir_.file("stderr.txt"));
    }
    /// Plans with `extra`, writes the GeoJSON, returns the route feature's properties and
    /// coordinates as {"properties": ..., "coordinates": ...}.
    nlohmann::json route(const std::string& extra, const std::string& name) const {
        const auto r = plan(extra + " --out " + dir_.file(name));
        EXPECT_EQ(r.exit_code, 0) << r.err;
        std::ifstream in(dir_.file(name));
        const auto j = nlohmann::json::parse(in);
        const auto& f = j.at("features").at(0);
        return {{"properties", f.at("properties")},
                {"coordinates", f.at("geometry").at("coordinates")}};
    }
    TempDir dir_{"cli_smoothing"};
};

TEST_F(CliSmoothing, PresmoothChangesTheRouteAndIsReported) {
    const auto plain = route("", "plain.geojson");
    const auto smoothed = route("--presmooth --smooth", "smoothed.geojson");
    const auto& pp = plain["properties"];
    const auto& sp = smoothed["properties"];
    EXPECT_EQ(pp["parameters"]["presmooth"], "false");
    EXPECT_EQ(pp["parameters"]["smooth"], "false");
    EXPECT_EQ(sp["parameters"]["presmooth"], "true");
    EXPECT_EQ(sp["parameters"]["smooth"], "true");
    EXPECT_EQ(sp["parameters"]["w_obstacle"], "0.3");
    EXPECT_EQ(sp["parameters"]["w_curvature"], "0.4");
    EXPECT_EQ(sp["parameters"]["w_smooth"], "0.3");
    // The smoother's stretches are in the route (a kind of their own) and move its vertices.
    EXPECT_FALSE(pp["length_by_kind_m"].contains("smoothed"));
    ASSERT_TRUE(sp["length_by_kind_m"].contains("smoothed"));
    EXPECT_GT(sp["length_by_kind_m"]["smoothed"].get<double>(), 10.0);
    EXPECT_NE(plain["coordinates"], smoothed["coordinates"]);
    EXPECT_NE(pp["csd"].get<double>(), sp["csd"].get<double>());
}

TEST_F(CliSmoothing, WeightsReachTheSmoother) {
    const auto a = route("--presmooth --w-obstacle 0", "a.geojson");
    const auto b = route("--presmooth --w-obstacle 3 --w-curvature 2 --w-smooth 0.5", "b.geojson");
    EXPECT_EQ(a["properties"]["parameters"]["w_obstacle"], "0");
    EXPECT_EQ(b["properties"]["parameters"]["w_obstacle"], "3");
    EXPECT_EQ(b["properties"]["parameters"]["w_curvature"], "2");
    EXPECT_EQ(b["properties"]["parameters"]["w_smooth"], "0.5");
    // Without the obstacle term the smoother pulls the path taut; with a heavy one it keeps away
    // from obstacles: different routes.
    EXPECT_NE(a["coordinates"], b["coordinates"]);
}

TEST_F(CliSmoothing, BadWeightsExitTwoWithOneLine) {
    for (const std::string bad :
         {"--w-obstacle -1", "--w-curvature -0.5", "--w-smooth nan", "--w-smooth inf"}) {
        const auto r = plan("--smooth " + bad);
        EXPECT_EQ(r.exit_code, 2) << bad;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
        const std::string option = bad.substr(0, bad.find(' '));
        EXPECT_NE(r.err.find(option), std::string::npos) << r.err;
    }
}

TEST_F(CliSmoothing, HelpNamesTheWeightsAndTheirDefaults) {
    const auto r = offroad::test::run_command(std::string(OFFROAD_PLAN_EXE) + " plan --help");
    for (const char* s :
         {"--w-obstacle", "--w-curvature", "--w-smooth", "(default 0.3)", "(default 0.4)"})
        EXPECT_NE(r.out.find(s), std::string::npos) << s;
}

}  // namespace
