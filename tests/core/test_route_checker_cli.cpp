// offroad-route-check, the route checker as a command: its exit status and messages on good and
// bad routes, on pairs without a route file, and on missing or malformed inputs (which must fail
// with one line naming the file, never report "0 passed, 0 failed" as a success).

#include <gtest/gtest.h>

#include <array>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <ogr_spatialref.h>

#include "offroad/geo/gdal_env.hpp"
#include "test_support.hpp"

namespace {

using offroad::test::CommandResult;
using offroad::test::coords;
using offroad::test::feature_collection;
using offroad::test::TempDir;
using offroad::test::write_text;
using P = std::array<double, 2>;

std::string line_geometry(const std::vector<P>& pts) {
    return "{\"type\":\"LineString\",\"coordinates\":" + coords(pts) + "}";
}

/// UTM 34S to lon/lat.
P lonlat(const P& utm) {
    return offroad::test::utm34s_to_lonlat(utm);
}

/// A building at E 455090..455110, N 6233940..6233960 (UTM 34S); three pairs, of which pair 0
/// has a clear route, pair 1 a route through the building and pair 2 no route file.
class RouteCheckCli : public ::testing::Test {
  protected:
    void SetUp() override {
        offroad::geo::ensure_gdal();
        const std::vector<P> b{{455090, 6233940},
                               {455110, 6233940},
                               {455110, 6233960},
                               {455090, 6233960},
                               {455090, 6233940}};
        write_text(
            buildings(),
            feature_collection({{"{\"building\":\"yes\"}",
                                 "{\"type\":\"Polygon\",\"coordinates\":[" + coords(b) + "]}"}}));
        std::filesystem::create_directories(routes());
        add_pair({{455020, 6233920}, {455180, 6233920}}, true);
        add_pair({{455020, 6233950}, {455180, 6233950}}, true);
        add_pair({{455020, 6233900}, {455180, 6233900}}, false);
        write_text(pairs(), pairs_csv_.str());
    }

    void add_pair(const std::vector<P>& route, bool routed) {
        const P s = lonlat(route.front());
        const P g = lonlat(route.back());
        pairs_csv_.precision(12);
        pairs_csv_ << s[0] << "," << s[1] << ",90," << g[0] << "," << g[1] << ",90\n";
        if (routed) {
            char name[32];
            std::snprintf(name, sizeof name, "route_%03d.geojson", pair_count_);
            write_text((std::filesystem::path(routes()) / name).string(),
                       feature_collection({{"{\"role\":\"route\"}", line_geometry(route)}}));
        }
        ++pair_count_;
    }

    std::string buildings() const { return dir_.file("buildings.geojson"); }
    std::string routes() const { return dir_.file("routes"); }
    std::string pairs() const { return dir_.file("pairs.csv"); }

    CommandResult run(const std::string& args) const {
        return offroad::test::run_command(std::string(OFFROAD_ROUTE_CHECK_EXE) + " " + args,
                                          dir_.file("stderr.txt"));
    }
    std::string standard_args() const {
        return "--dir " + routes() + " --pairs " + pairs() + " --clearance 1.2 --tolerance 0.1" +
               " --obstacles " + buildings();
    }

    TempDir dir_{"route-check-cli"};
    std::ostringstream pairs_csv_{
        "start_lon,start_lat,start_bearing,goal_lon,goal_lat,goal_bearing\n", std::ios::ate};
    int pair_count_ = 0;
};

TEST_F(RouteCheckCli, ReportsTheBadRouteAndCountsThePairWithoutARoute) {
    const CommandResult r = run(standard_args());
    EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
    EXPECT_NE(r.out.find("pair 1: obstacle: passes 0 m from obstacle buildings.geojson feature 0"),
              std::string::npos)
        << r.out;
    EXPECT_EQ(r.out.find("pair 0"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("1 passed, 1 failed, 1 not routed\n"), std::string::npos) << r.out;
}

TEST_F(RouteCheckCli, PassesWhenEveryRouteIsClear) {
    std::filesystem::remove(std::filesystem::path(routes()) / "route_001.geojson");
    const CommandResult r = run(standard_args());
    EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("1 passed, 0 failed, 2 not routed\n"), std::string::npos) << r.out;
}

TEST_F(RouteCheckCli, NoRouteCheckedIsAFailure) {
    const std::string empty = dir_.file("empty_dir");
    std::filesystem::create_directories(empty);
    const CommandResult r =
        run("--dir " + empty + " --pairs " + pairs() + " --obstacles " + buildings());
    EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
    EXPECT_NE(r.out.find("0 passed, 0 failed, 3 not routed"), std::string::npos) << r.out;
    EXPECT_NE(r.err.find("no route checked"), std::string::npos) << r.err;
}

TEST_F(RouteCheckCli, MissingInputsFailWithOneLineNamingThem) {
    const auto expect_error = [&](const std::string& args, const std::string& named) {
        const CommandResult r = run(args);
        EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.out << r.err;
        EXPECT_NE(r.err.find(named), std::string::npos) << r.err;
        EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
        EXPECT_EQ(r.out.find("passed"), std::string::npos) << r.out;
    };
    const std::string absent = dir_.file("absent.csv");
    expect_error("--dir " + routes() + " --pairs " + absent + " --obstacles " + buildings(),
                 absent + ": pairs file cannot be opened");
    const std::string absent_obstacles = dir_.file("absent.geojson");
    expect_error(standard_args() + " --obstacles " + absent_obstacles, absent_obstacles);
    expect_error(standard_args() + " --bridges " + absent_obstacles, absent_obstacles);
    expect_error(standard_args() + " --map " + dir_.file("absent.tif"), dir_.file("absent.tif"));
    expect_error("--dir " + dir_.file("absent_dir") + " --pairs " + pairs(),
                 dir_.file("absent_dir") + ": no such directory");
    expect_error("--pairs " + pairs(), "--dir DIR is required");
    expect_error("--dir " + routes(), "--pairs FILE.csv is required");
    expect_error(standard_args() + " --clearance", "option --clearance needs a value");
    expect_error(standard_args() + " --clearance wide", "--clearance: 'wide' is not a number");
    expect_error(standard_args() + " --frobnicate 1", "unknown option --frobnicate");
    // A pairs file that is not one, and one with a malformed line.
    write_text(dir_.file("bad.csv"), "a,b\n");
    expect_error("--dir " + routes() + " --pairs " + dir_.file("bad.csv"), "not a pairs file");
    write_text(dir_.file("short.csv"),
               "start_lon,start_lat,start_bearing,goal_lon,goal_lat,goal_bearing\n1,2,3\n");
    expect_error("--dir " + routes() + " --pairs " + dir_.file("short.csv"),
                 "short.csv: line 2: expected 6 fields");
    write_text(dir_.file("none.csv"),
               "start_lon,start_lat,start_bearing,goal_lon,goal_lat,goal_bearing\n");
    expect_error("--dir " + routes() + " --pairs " + dir_.file("none.csv"), "none.csv: no pairs");
}

}  // namespace
