// Global route (issue 3): Algorithm 1 cases, trail routing methods, the planner on the demo map
// end to end through the CLI, with every route checked against the original vectors.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <set>
#include <sstream>

#include <sys/wait.h>

#include <gdal_priv.h>
#include <gtest/gtest.h>
#include <ogrsf_frmts.h>
#include <nlohmann/json.hpp>

#include "offroad/common/error.hpp"
#include "offroad/geo/gdal_env.hpp"
#include "offroad/geo/raster.hpp"
#include "offroad/map/map_builder.hpp"
#include "offroad/planner/pair_sampler.hpp"
#include "offroad/planner/planner.hpp"
#include "offroad/planner/stages.hpp"
#include "offroad/route/metrics.hpp"
#include "offroad/search/occupancy.hpp"
#include "offroad/trails/network.hpp"
#include "offroad/trails/router.hpp"
#include "offroad/trails/snap.hpp"
#include "route_checker.hpp"
#include "test_support.hpp"

namespace {

using offroad::geo::XY;
using offroad::test::TempDir;

using Cli = offroad::test::CommandResult;

Cli run_plan(const std::string& args, const std::string& dir) {
    return offroad::test::run_command(std::string(OFFROAD_PLAN_EXE) + " plan " + args,
                                      dir + "/stderr.txt");
}

const std::filesystem::path kDemo(OFFROAD_DEMO_DIR);

std::string demo_map_args() {
    return offroad::test::demo_map_args(kDemo.string());
}

std::unique_ptr<offroad::test::VectorRouteChecker> demo_checker() {
    const auto p = [](const char* f) { return (kDemo / (std::string(f) + ".geojson")).string(); };
    return std::make_unique<offroad::test::VectorRouteChecker>(
        std::vector<offroad::test::ObstacleSource>{{p("buildings"), 0.0, false},
                                                   {p("water"), 0.0, false},
                                                   {p("rivers"), 1.5, true},
                                                   {p("trees"), 3.0, false},
                                                   {p("restricted"), 0.0, false}},
        std::vector<std::string>{p("trails"), p("roads")}, 32734);
}

struct Pair {
    double slon, slat, glon, glat;
    double sbearing, gbearing;  ///< degrees clockwise from north
};

std::vector<Pair> read_pairs(const std::filesystem::path& csv) {
    std::ifstream in(csv);
    std::string line;
    std::getline(in, line);
    std::vector<Pair> out;
    while (std::getline(in, line)) {
        std::stringstream ss(line);
        std::array<std::string, 6> f;
        for (auto& x : f) std::getline(ss, x, ',');
        out.push_back({std::stod(f[0]), std::stod(f[1]), std::stod(f[3]), std::stod(f[4]),
                       std::stod(f[2]), std::stod(f[5])});
    }
    return out;
}

#define REQUIRE_DEMO()           \
    offroad::geo::ensure_gdal(); \
    if (!std::filesystem::exists(kDemo / "base.tif")) GTEST_SKIP() << "demo map not generated"

/// Plans the demo pairs with `extra` options and checks every route found against the
/// guarantees of a drivable route, independently of the planner: clear of the original obstacles
/// by the clearance (within 0.1 m: the ground rule), |kappa| <= 1.15 / rho_min resampled at 1 m
/// (per run in one direction), ends within 1 m of the poses, bearings within 5 degrees (read back
/// from the exported lon/lat). Every batch line comes in pair order. A pair not found is a failure,
/// unless a wall-clock limit stopped it ("time limit" in its reason): those are counted in
/// timed_out and printed (demo pair 45 runs out of its Hybrid A* time when other builds share the
/// cores, before these changes as after). The query limit is 30 s, not the default 10: these tests
/// check the routes' guarantees, not the speed. Calls more(json, geojson file) for each route.
struct DemoBatch {
    int found = 0;
    int timed_out = 0;
};
DemoBatch check_demo_drivable(
    const std::string& extra, const std::string& name,
    const std::function<void(const nlohmann::json&, const std::string&)>& more) {
    const auto checker = demo_checker();
    const auto pairs = read_pairs(kDemo / "pairs.csv");
    TempDir dir(name);
    const Cli r = run_plan(demo_map_args() + " " + extra + " --time-limit 30 --pairs " +
                               (kDemo / "pairs.csv").string() + " --out-dir " + dir.path().string(),
                           dir.path().string());
    EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 3) << r.err;
    EXPECT_NE(r.out, "") << extra << ": no batch line: " << r.err;
    const double rho = 2.5 / std::tan(M_PI / 6);
    std::stringstream lines(r.out);
    std::string line;
    DemoBatch out;
    int n = 0;
    while (std::getline(lines, line)) {
        const auto j = nlohmann::json::parse(line);
        EXPECT_EQ(j.at("index").get<int>(), n++) << extra;
        if (!j.at("ok").get<bool>()) {
            const std::string error = j.at("error").get<std::string>();
            if (error.find("time limit") == std::string::npos) {
                ADD_FAILURE() << extra << " pair " << j.at("index") << ": " << error;
            } else {
                ++out.timed_out;
                std::printf("%s pair %d timed out: %s\n", extra.c_str(), j.at("index").get<int>(),
                            error.c_str());
            }
            continue;
        }
        ++out.found;
        const int index = j.at("index").get<int>();
        char file_name[32];
        std::snprintf(file_name, sizeof file_name, "route_%03d.geojson", index);
        const std::string file = (dir.path() / file_name).string();
        const auto& p = pairs[static_cast<std::size_t>(index)];
        EXPECT_EQ(checker->check(file, 1.2, 0.1, p.slon, p.slat, p.glon, p.glat, 1.0, 1.15 / rho),
                  "")
            << "pair " << index;
        EXPECT_LE(j.at("max_abs_curvature").get<double>(), 1.15 / rho) << "pair " << index;
        const auto b = offroad::test::VectorRouteChecker::end_bearings_deg(file);
        EXPECT_TRUE(b.has_value()) << "pair " << index;
        if (!b) continue;
        EXPECT_LE(offroad::test::VectorRouteChecker::bearing_difference_deg(b->first, p.sbearing),
                  5.0)
            << "pair " << index << " start bearing " << b->first << " vs " << p.sbearing;
        EXPECT_LE(offroad::test::VectorRouteChecker::bearing_difference_deg(b->second, p.gbearing),
                  5.0)
            << "pair " << index << " goal bearing " << b->second << " vs " << p.gbearing;
        more(j, file);
    }
    EXPECT_EQ(n, 100) << extra;
    return out;
}

// Every demo pair, five modes (each drivable, the CLI's default): every pair found but at most one
// stopped by a wall-clock limit (check_demo_drivable), and every route meets the drivable
// guarantees — clear of the original obstacles by the clearance (within 0.1 m: the ground rule),
// |kappa| <= 1.15 / rho_min, the ends and bearings at the given poses.
TEST(PlannerDemo, EveryPairRoutedAndCheckedAgainstTheVectors) {
    REQUIRE_DEMO();
    ASSERT_GT(demo_checker()->obstacle_count(), 300u);
    ASSERT_EQ(read_pairs(kDemo / "pairs.csv").size(), 100u);
    for (const std::string mode :
         {"", "--no-trails", "--trail-method wavefront", "--search astar", "--smooth"}) {
        int with_trails = 0;
        const DemoBatch batch = check_demo_drivable(
            mode, "plan-demo", [&](const nlohmann::json& j, const std::string&) {
                for (const char* key :
                     {"length_m", "length_by_kind_m", "times_s", "expanded", "peak_rss_mb",
                      "crossings"})
                    EXPECT_TRUE(j.contains(key)) << key;
                with_trails += j.at("used_trails").get<bool>() ? 1 : 0;
            });
        // Measured: every pair but 45, which times out under load (10 s and 30 s limits alike).
        EXPECT_EQ(batch.found + batch.timed_out, 100) << mode;
        EXPECT_LE(batch.timed_out, 1) << mode;
        if (mode == "--no-trails") {
            EXPECT_EQ(with_trails, 0);
        } else {
            // Since issue 26 car4x4 does not drive the demo's 19 paths (highway=path, 1.5 m) of
            // its 59 trails: the wavefront method, which follows the network only where its
            // coarse (8x) grid sees it, then uses trails on 17 pairs (was > 20); the others > 20.
            EXPECT_GT(with_trails, mode == "--trail-method wavefront" ? 15 : 20)
                << mode << ": trails should help on many demo pairs";
        }
    }
}

// Drivable stage (issue 4, the CLI's default), default vehicle (forward only).
TEST(PlannerDemo, DrivableRoutesMeetTheGuarantees) {
    REQUIRE_DEMO();
    int hybrid = 0;
    const DemoBatch batch =
        check_demo_drivable("", "plan-drivable", [&](const nlohmann::json& j, const std::string&) {
            hybrid += j.at("hybrid_astar").at("solved").get<int>();
        });
    EXPECT_EQ(batch.found + batch.timed_out, 100);  // every other pair found
    EXPECT_LE(batch.timed_out, 1);
    EXPECT_GT(hybrid, 50);
}

// A vehicle that may reverse (--reverse, Reeds-Shepp): the route says where it is driven
// backwards (segment direction) and counts every cusp; the guarantees hold per run in one
// direction, and the bearings are the vehicle's heading (against the line where it reverses).
TEST(PlannerDemo, ReversingRoutesMarkTheirCuspsAndMeetTheGuarantees) {
    REQUIRE_DEMO();
    int with_cusps = 0;
    const DemoBatch batch = check_demo_drivable(
        "--reverse", "plan-reverse", [&](const nlohmann::json& j, const std::string& file) {
            const auto runs = offroad::test::VectorRouteChecker::direction_runs(file);
            ASSERT_FALSE(runs.empty()) << "pair " << j.at("index");
            EXPECT_EQ(j.at("cusps").get<int>(), static_cast<int>(runs.size()) - 1)
                << "pair " << j.at("index");
            with_cusps += runs.size() > 1 ? 1 : 0;
        });
    EXPECT_EQ(batch.found + batch.timed_out, 100);  // measured: 100 found
    EXPECT_LE(batch.timed_out, 1);
    EXPECT_GT(with_cusps, 0);  // the demo's bearings make some routes back up
}

// --global-only skips the drivable stage: the same pair (with bearings) then has no Hybrid A*
// piece, and the GeoJSON says which stage made it.
TEST(PlannerDemo, GlobalOnlySkipsTheDrivableStage) {
    REQUIRE_DEMO();
    const auto pairs = read_pairs(kDemo / "pairs.csv");
    const auto& p = pairs.front();
    char s[96];
    char g[96];
    std::snprintf(s, sizeof s, "%.7f,%.7f,%.1f", p.slon, p.slat, p.sbearing);
    std::snprintf(g, sizeof g, "%.7f,%.7f,%.1f", p.glon, p.glat, p.gbearing);
    const double rho = 2.5 / std::tan(M_PI / 6);
    TempDir dir("plan-global-only");
    for (const bool global : {false, true}) {
        const std::string out =
            (dir.path() / (global ? "global.geojson" : "drivable.geojson")).string();
        const Cli r = run_plan(demo_map_args() + " --start " + s + " --goal " + g +
                                   " --json --out " + out + (global ? " --global-only" : ""),
                               dir.path().string());
        ASSERT_EQ(r.exit_code, 0) << r.err;
        const auto j = nlohmann::json::parse(r.out);
        const auto text = offroad::test::read_file(out);
        if (global) {
            EXPECT_EQ(j.at("hybrid_astar").at("pieces").get<int>(), 0);
            EXPECT_FALSE(j.at("length_by_kind_m").contains("hybrid_astar"));
            EXPECT_NE(text.find("\"drivable\": \"false\""), std::string::npos);
        } else {
            EXPECT_GT(j.at("hybrid_astar").at("solved").get<int>(), 0);
            EXPECT_TRUE(j.at("length_by_kind_m").contains("hybrid_astar"));
            EXPECT_LE(j.at("max_abs_curvature").get<double>(), 1.15 / rho);
            EXPECT_NE(text.find("\"drivable\": \"true\""), std::string::npos);
        }
    }
}

TEST(RouteChecker, CurvatureOfACornerAndOfAnArc) {
    OGRLineString corner;
    corner.addPoint(0, 0);
    corner.addPoint(20, 0);
    corner.addPoint(20, 20);
    EXPECT_GT(offroad::test::VectorRouteChecker::max_curvature_of(corner, 1.0), 1.0);
    OGRLineString arc;
    for (int i = 0; i <= 400; ++i)
        arc.addPoint(10 * std::cos(i * M_PI / 400), 10 * std::sin(i * M_PI / 400));
    EXPECT_NEAR(offroad::test::VectorRouteChecker::max_curvature_of(arc, 1.0), 0.1, 0.01);
}

// The checker is not blind: routes planned without clearance do come too close to obstacles.
TEST(PlannerDemo, CheckerCatchesRoutesPlannedWithoutClearance) {
    REQUIRE_DEMO();
    const auto checker = demo_checker();
    const auto pairs = read_pairs(kDemo / "pairs.csv");
    TempDir dir("plan-noclear");
    const Cli r = run_plan(demo_map_args() + " --clearance 0 --pairs " +
                               (kDemo / "pairs.csv").string() + " --out-dir " + dir.path().string(),
                           dir.path().string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    int too_close = 0;
    for (int i = 0; i < 100; ++i) {
        char name[32];
        std::snprintf(name, sizeof name, "route_%03d.geojson", i);
        const auto& p = pairs[static_cast<std::size_t>(i)];
        // Strict: 1.2 m - 0.1 m (routes at clearance 0 still keep clear of the cells next to
        // obstacles, so up to about a cell from them).
        if (!checker->check((dir.path() / name).string(), 1.2, 0.1, p.slon, p.slat, p.glon, p.glat)
                 .empty())
            ++too_close;
    }
    EXPECT_GT(too_close, 5);
}

TEST(PlannerDemo, BlockedAndUnreachablePosesExitThreeWithTheReason) {
    REQUIRE_DEMO();
    TempDir dir("plan-blocked");
    // A building's centre, a lake's centre, and the island in the lake (unreachable).
    std::unique_ptr<GDALDataset> b(
        GDALDataset::Open((kDemo / "buildings.geojson").c_str(), GDAL_OF_VECTOR));
    std::unique_ptr<GDALDataset> w(
        GDALDataset::Open((kDemo / "water.geojson").c_str(), GDAL_OF_VECTOR));
    ASSERT_TRUE(b && w);
    OGRPoint building;
    const std::unique_ptr<OGRFeature> first_building(b->GetLayer(0)->GetFeature(0));
    first_building->GetGeometryRef()->Centroid(&building);
    OGRPoint island;
    OGRPoint lake_water;
    bool have_island = false;
    for (auto& f : *w->GetLayer(0)) {
        const auto* poly = f->GetGeometryRef()->toPolygon();
        if (poly->getNumInteriorRings() == 0) continue;
        OGRPolygon hole;
        OGRLinearRing hole_ring(*poly->getInteriorRing(0));
        hole.addRing(&hole_ring);
        hole.Centroid(&island);
        OGRLinearRing outer(*poly->getExteriorRing());
        // A water point: halfway between the hole's centroid and an outer vertex nearby.
        OGRPoint v;
        outer.getPoint(0, &v);
        lake_water.setX(v.getX() + 0.15 * (island.getX() - v.getX()));
        lake_water.setY(v.getY() + 0.15 * (island.getY() - v.getY()));
        have_island = true;
        break;
    }
    ASSERT_TRUE(have_island);
    const auto pairs = read_pairs(kDemo / "pairs.csv");
    char ok_pose[64];
    std::snprintf(ok_pose, sizeof ok_pose, "%.7f,%.7f", pairs[0].slon, pairs[0].slat);
    char at[64];

    std::snprintf(at, sizeof at, "%.7f,%.7f", building.getX(), building.getY());
    Cli r =
        run_plan(demo_map_args() + " --start " + at + " --goal " + ok_pose, dir.path().string());
    EXPECT_EQ(r.exit_code, 3) << r.err;
    EXPECT_NE(r.err.find("start ("), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("is inside a building"), std::string::npos) << r.err;

    std::snprintf(at, sizeof at, "%.7f,%.7f", island.getX(), island.getY());
    r = run_plan(demo_map_args() + " --start " + ok_pose + " --goal " + at + " --json",
                 dir.path().string());
    EXPECT_EQ(r.exit_code, 3) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_FALSE(j.at("ok").get<bool>());
    EXPECT_EQ(j.at("status"), "unreachable") << j.dump();
    EXPECT_NE(j.at("error").get<std::string>().find("unreachable"), std::string::npos);

    std::snprintf(at, sizeof at, "%.7f,%.7f", lake_water.getX(), lake_water.getY());
    r = run_plan(demo_map_args() + " --start " + ok_pose + " --goal " + at, dir.path().string());
    EXPECT_EQ(r.exit_code, 3) << r.err;
    EXPECT_NE(r.err.find("goal ("), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("water"), std::string::npos) << r.err;

    // Bad pose text is bad input (exit 2), not "no route".
    r = run_plan(demo_map_args() + " --start 20.5 --goal " + std::string(ok_pose),
                 dir.path().string());
    EXPECT_EQ(r.exit_code, 2) << r.err;
}

TEST(PlannerDemo, ExportsReadBackWithOgr) {
    REQUIRE_DEMO();
    TempDir dir("plan-export");
    const auto pairs = read_pairs(kDemo / "pairs.csv");
    char s[64];
    char g[64];
    std::snprintf(s, sizeof s, "%.7f,%.7f,90", pairs[3].slon, pairs[3].slat);
    std::snprintf(g, sizeof g, "%.7f,%.7f", pairs[3].glon, pairs[3].glat);
    const std::string gj = dir.file("r.geojson");
    const std::string gpx = dir.file("r.gpx");
    const Cli r = run_plan(demo_map_args() + " --start " + s + " --goal " + g + " --out " + gj +
                               " --gpx " + gpx + " --json",
                           dir.path().string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    std::unique_ptr<GDALDataset> ds(GDALDataset::Open(gj.c_str(), GDAL_OF_VECTOR));
    ASSERT_TRUE(ds);
    OGRLayer* layer = ds->GetLayer(0);
    std::unique_ptr<OGRFeature> route(layer->GetNextFeature());
    ASSERT_TRUE(route);
    EXPECT_STREQ(route->GetFieldAsString("role"), "route");
    EXPECT_NEAR(route->GetFieldAsDouble("length_m"), j.at("length_m").get<double>(), 1e-6);
    const auto* line = route->GetGeometryRef()->toLineString();
    EXPECT_NEAR(line->getX(0), pairs[3].slon, 1e-6);  // lon first
    EXPECT_NEAR(line->getY(0), pairs[3].slat, 1e-6);
    EXPECT_GE(layer->GetFeatureCount(), 2);
    std::unique_ptr<GDALDataset> gp(GDALDataset::Open(gpx.c_str(), GDAL_OF_VECTOR));
    ASSERT_TRUE(gp);
    ASSERT_NE(gp->GetLayerByName("tracks"), nullptr);
    EXPECT_EQ(gp->GetLayerByName("tracks")->GetFeatureCount(), 1);
    ASSERT_NE(gp->GetLayerByName("routes"), nullptr);
    EXPECT_EQ(gp->GetLayerByName("routes")->GetFeatureCount(), 1);
}

// --- Algorithm 1 and the trail routers on a small synthetic map ------------------------------

struct SyntheticTrails {
    TempDir dir{"trails"};
    std::unique_ptr<offroad::geo::GeoRaster> raster;
    std::unique_ptr<offroad::map::MapBuilder> builder;
    std::unique_ptr<offroad::search::OccupancyGrid> grid;
    std::unique_ptr<offroad::trails::TrailNetwork> network;

    // 400 x 400 m at 1 m cells; lines given in metres from the top-left corner (x east, y south).
    explicit SyntheticTrails(
        const std::vector<std::vector<std::array<double, 2>>>& lines,
        const std::vector<std::vector<std::array<double, 2>>>& buildings = {}) {
        offroad::test::RasterSpec spec;
        spec.width = 400;
        spec.height = 400;
        offroad::test::write_geotiff(dir.file("base.tif"), spec);
        auto w = [](const std::array<double, 2>& p) {
            return std::array<double, 2>{455000.0 + p[0], 6234000.0 - p[1]};
        };
        std::vector<std::pair<std::string, std::string>> feats;
        for (const auto& l : lines) {
            std::vector<std::array<double, 2>> pts;
            for (const auto& p : l) pts.push_back(w(p));
            feats.emplace_back(
                R"({"highway":"track"})",
                "{\"type\":\"LineString\",\"coordinates\":" + offroad::test::coords(pts) + "}");
        }
        for (const auto& b : buildings) {
            std::vector<std::array<double, 2>> pts;
            for (const auto& p : b) pts.push_back(w(p));
            pts.push_back(pts.front());
            feats.emplace_back(R"({"building":"yes"})", "{\"type\":\"Polygon\",\"coordinates\":[" +
                                                            offroad::test::coords(pts) + "]}");
        }
        offroad::test::write_text(dir.file("f.geojson"), offroad::test::feature_collection(feats));
        raster = std::make_unique<offroad::geo::GeoRaster>(dir.file("base.tif"));
        builder = std::make_unique<offroad::map::MapBuilder>(*raster, 1.0);
        offroad::common::Diagnostics d;
        builder->add_layer({dir.file("f.geojson"), std::nullopt, std::nullopt}, d);
        builder->build();
        grid = std::make_unique<offroad::search::OccupancyGrid>(
            offroad::search::OccupancyGrid::from_map(builder->map(), 1.2));
        network = std::make_unique<offroad::trails::TrailNetwork>(*builder, *grid);
    }
};

// Slope messages: a pose on ground steeper than the slope limit says so; a goal that only steep
// ground separates from the start is "unreachable: the only connections climb more than 20°";
// one walled in by buildings keeps the plain message. Steep cells are painted into the map
// directly (before any Planner reads it).
TEST(Planner, SlopeMessagesNameTheSlopeLimit) {
    const auto paint_ring = [](const offroad::map::MapBuilder& b, int cx, int cy, int r0, int r1) {
        auto& m = const_cast<offroad::map::IntermediateMap&>(b.map());
        for (int y = cy - r1; y <= cy + r1; ++y)
            for (int x = cx - r1; x <= cx + r1; ++x) {
                const int d = std::max(std::abs(x - cx), std::abs(y - cy));
                if (d >= r0 && d <= r1)
                    m.mutable_cells()[m.index(x, y)] =
                        static_cast<std::uint8_t>(offroad::map::CellClass::steep);
            }
    };
    SyntheticTrails t({});
    paint_ring(*t.builder, 300, 200, 20, 30);  // a steep ring round (300, 200)
    paint_ring(*t.builder, 100, 100, 0, 5);    // a steep knoll at (100, 100)
    offroad::planner::Planner planner(*t.builder);
    const auto& g = t.builder->frame().grid();
    offroad::planner::PlannerParams p;
    p.drivable = false;
    const offroad::planner::Pose open{g.grid_to_planning(100.5, 300.5), std::nullopt};
    const offroad::planner::Pose knoll{g.grid_to_planning(100.5, 100.5), std::nullopt};
    const offroad::planner::Pose ringed{g.grid_to_planning(300.5, 200.5), std::nullopt};
    const auto on_steep = planner.plan(open, knoll, p);
    EXPECT_EQ(on_steep.status, offroad::planner::PlanStatus::goal_blocked);
    EXPECT_NE(on_steep.error.find("goal ("), std::string::npos) << on_steep.error;
    EXPECT_NE(on_steep.error.find(" is on ground steeper than 20\u00b0"), std::string::npos)
        << on_steep.error;
    const auto start_steep = planner.plan(knoll, open, p);
    EXPECT_EQ(start_steep.status, offroad::planner::PlanStatus::start_blocked);
    EXPECT_NE(start_steep.error.find("start ("), std::string::npos) << start_steep.error;
    EXPECT_NE(start_steep.error.find("is on ground steeper than 20\u00b0"), std::string::npos);
    const auto walled = planner.plan(open, ringed, p);
    EXPECT_EQ(walled.status, offroad::planner::PlanStatus::unreachable);
    EXPECT_NE(walled.error.find("unreachable: the only connections climb more than 20\u00b0"),
              std::string::npos)
        << walled.error;
    // Close to steep ground (within the clearance): named as such.
    const offroad::planner::Pose near{g.grid_to_planning(100.5, 106.8), std::nullopt};
    const auto close = planner.plan(open, near, p);
    EXPECT_EQ(close.status, offroad::planner::PlanStatus::goal_blocked);
    EXPECT_NE(close.error.find("from ground steeper than 20\u00b0"), std::string::npos)
        << close.error;

    // The same ring of buildings: not a slope problem.
    SyntheticTrails b({}, {{{270, 170}, {330, 170}, {330, 175}, {270, 175}},
                           {{270, 225}, {330, 225}, {330, 230}, {270, 230}},
                           {{270, 170}, {275, 170}, {275, 230}, {270, 230}},
                           {{325, 170}, {330, 170}, {330, 230}, {325, 230}}});
    offroad::planner::Planner pb(*b.builder);
    const auto boxed = pb.plan(open, ringed, p);
    EXPECT_EQ(boxed.status, offroad::planner::PlanStatus::unreachable);
    EXPECT_EQ(boxed.error.find("climb"), std::string::npos) << boxed.error;
    EXPECT_NE(boxed.error.find("is unreachable from start"), std::string::npos) << boxed.error;
}

TEST(Algorithm1, PoseNearOneTrailGivesOneCandidateOnIt) {
    SyntheticTrails t({{{20, 200}, {380, 200}}});
    const auto r = offroad::trails::snap_to_network(*t.network, {150.5, 170.5}, {300.5, 170.5});
    EXPECT_EQ(r.source, offroad::trails::SnapSource::covered);
    ASSERT_EQ(r.points.size(), 1u);
    EXPECT_NEAR(r.points[0].y, 200.0, 1e-6);
    // The nearest point of the covered part: just below the pose (within the point spacing).
    EXPECT_NEAR(r.points[0].x, 150.5, 2.1);
    EXPECT_EQ(r.clusters, 1);
}

TEST(Algorithm1, PoseBetweenTwoTrailsGivesTwoClustersAndTwoCandidates) {
    SyntheticTrails t({{{20, 170}, {380, 170}}, {{20, 230}, {380, 230}}});
    // Pose half-way between them, heading along them: the polygon reaches both at once.
    const auto r = offroad::trails::snap_to_network(*t.network, {100.5, 200.5}, {350.5, 200.5});
    EXPECT_EQ(r.source, offroad::trails::SnapSource::covered);
    EXPECT_EQ(r.clusters, 2);
    ASSERT_EQ(r.points.size(), 2u);
    const double y0 = std::min(r.points[0].y, r.points[1].y);
    const double y1 = std::max(r.points[0].y, r.points[1].y);
    EXPECT_NEAR(y0, 170.0, 1e-6);
    EXPECT_NEAR(y1, 230.0, 1e-6);
}

TEST(Algorithm1, NoTrailInRangeGivesThePoseItself) {
    SyntheticTrails t({{{380, 20}, {390, 30}}});
    offroad::trails::SnapParams p;
    p.max_main_m = 100.0;
    p.max_side_m = 100.0;
    const auto r = offroad::trails::snap_to_network(*t.network, {20.5, 380.5}, {60.5, 380.5}, p);
    EXPECT_EQ(r.source, offroad::trails::SnapSource::pose);
    ASSERT_EQ(r.points.size(), 1u);
    EXPECT_DOUBLE_EQ(r.points[0].x, 20.5);
    EXPECT_EQ(r.nodes[0], UINT32_MAX);
}

TEST(Algorithm1, DbscanSeparatesByEps) {
    const std::vector<XY> pts = {{0, 0}, {1, 0}, {2, 0}, {10, 0}, {11, 0}, {30, 30}};
    const auto l = offroad::trails::dbscan(pts, 1.5, 1);
    EXPECT_EQ(l[0], l[1]);
    EXPECT_EQ(l[1], l[2]);
    EXPECT_EQ(l[3], l[4]);
    EXPECT_NE(l[0], l[3]);
    EXPECT_NE(l[5], l[0]);
    EXPECT_NE(l[5], l[3]);
    const auto strict = offroad::trails::dbscan(pts, 1.5, 2);
    EXPECT_EQ(strict[5], -1);  // isolated point is noise when a core needs 2 points
}

TEST(TrailNetwork, NodesLinesAtIntersectionsAndCutsBlockedSteps) {
    // A cross without a shared vertex, and a building on the east arm.
    SyntheticTrails t({{{20, 200}, {380, 200}}, {{200, 20}, {200, 380}}},
                      {{{300, 195}, {310, 195}, {310, 205}, {300, 205}}});
    const auto& n = *t.network;
    // The crossing point is one node with 4 neighbours.
    const auto centre = n.nearest_usable({200.0, 200.0}, 0.01);
    ASSERT_NE(centre, UINT32_MAX);
    EXPECT_EQ(n.neighbours(centre).size(), 4u);
    // Routing from west to north works through the junction; west to east is cut by the building.
    const auto west = n.nearest_usable({20.0, 200.0}, 0.5);
    const auto north = n.nearest_usable({200.0, 20.0}, 0.5);
    const auto east = n.nearest_usable({380.0, 200.0}, 0.5);
    ASSERT_NE(west, UINT32_MAX);
    ASSERT_NE(north, UINT32_MAX);
    ASSERT_NE(east, UINT32_MAX);
    offroad::trails::TrailQuery q{{west}, {0.0}, {north}, {0.0}};
    const auto p = offroad::trails::route_on_graph(n, q);
    ASSERT_TRUE(p.found);
    EXPECT_NEAR(p.length_cells, 180.0 + 180.0, 1e-6);
    offroad::trails::TrailQuery blocked{{west}, {0.0}, {east}, {0.0}};
    EXPECT_FALSE(offroad::trails::route_on_graph(n, blocked).found);
}

TEST(TrailRouting, WavefrontAgreesWithGraphWithinTheDownsamplingError) {
    REQUIRE_DEMO();
    const offroad::geo::GeoRaster raster((kDemo / "base.tif").string());
    offroad::map::MapBuilder b(raster, std::nullopt);
    offroad::common::Diagnostics d;
    for (const char* f : {"trails", "roads", "rivers", "water", "buildings", "trees"})
        b.add_layer({(kDemo / (std::string(f) + ".geojson")).string(), std::nullopt, std::nullopt},
                    d);
    b.build();
    const auto grid = offroad::search::OccupancyGrid::from_map(b.map(), 1.2);
    const offroad::trails::TrailNetwork net(b, grid);
    const offroad::trails::WavefrontRouter wf(net, grid, 8);
    std::vector<std::uint32_t> usable;
    for (std::uint32_t i = 0; i < net.node_count(); ++i)
        if (net.usable(i)) usable.push_back(i);
    ASSERT_GT(usable.size(), 1000u);
    std::mt19937 rng(3);
    int compared = 0;
    for (int k = 0; k < 60; ++k) {
        const auto a = usable[rng() % usable.size()];
        const auto c = usable[rng() % usable.size()];
        const offroad::trails::TrailQuery q{{a}, {0.0}, {c}, {0.0}};
        const auto pg = offroad::trails::route_on_graph(net, q);
        const auto pw = wf.route(q);
        ASSERT_EQ(pg.found, pw.found);
        if (!pg.found || pg.length_cells < 50) continue;
        // The wavefront's full-resolution path runs through cell centres (8-connected, so up to
        // ~8 % longer on oblique trails); the downsampled distance map may pick another branch
        // within d_f cells of the true one.
        EXPECT_GE(pw.length_cells, 0.98 * pg.length_cells - 2.0) << k;
        EXPECT_LE(pw.length_cells, 1.10 * pg.length_cells + 4.0 * 8) << k;
        ++compared;
    }
    EXPECT_GT(compared, 30);
}

TEST(Planner, CancelledBeforeStartReportsCancelled) {
    SyntheticTrails t({{{20, 200}, {380, 200}}});
    offroad::planner::Planner planner(*t.builder);
    const auto& g = t.builder->frame().grid();
    const std::atomic<bool> cancel{true};
    offroad::planner::PlannerParams p;
    p.use_trails = false;
    const auto r = planner.plan({g.grid_to_planning(10.5, 10.5), std::nullopt},
                                {g.grid_to_planning(390.5, 390.5), std::nullopt}, p, &cancel);
    EXPECT_EQ(r.status, offroad::planner::PlanStatus::cancelled) << r.error;
}

}  // namespace

namespace {

// A plan cancelled while the clearance grids are being built leaves the planner usable: the next
// plan builds what is missing and finds the route.
TEST(Planner, CancelDuringPrepareThenPlanAgain) {
    SyntheticTrails t({{{20, 200}, {380, 200}}});
    offroad::planner::Planner planner(*t.builder);
    const auto& g = t.builder->frame().grid();
    offroad::planner::PlannerParams p;
    p.use_trails = false;
    p.drivable = false;  // the global route: this test is about the cancel
    const offroad::planner::Pose a{g.grid_to_planning(10.5, 10.5), std::nullopt};
    const offroad::planner::Pose b{g.grid_to_planning(390.5, 390.5), std::nullopt};
    const std::atomic<bool> cancel{true};
    std::vector<std::string> stages;
    const auto r1 =
        planner.plan(a, b, p, &cancel, [&](std::string_view s) { stages.emplace_back(s); });
    EXPECT_EQ(r1.status, offroad::planner::PlanStatus::cancelled) << r1.error;
    ASSERT_FALSE(stages.empty());
    EXPECT_EQ(stages.front(), "prepare");
    EXPECT_THROW(planner.prepare(p, nullptr, &cancel), offroad::common::Cancelled);
    stages.clear();
    const auto r2 =
        planner.plan(a, b, p, nullptr, [&](std::string_view s) { stages.emplace_back(s); });
    ASSERT_TRUE(r2.ok()) << r2.error;
    EXPECT_GT(r2.route.length_m(), 0.0);
    EXPECT_NE(std::find(stages.begin(), stages.end(), "direct"), stages.end());
}

// The names a plan reports are the planner's own (stages.hpp): every progress stage is a
// PlanStage, prepare first; every times key a TimeKey (the ground rule's one-off builds with
// "ground_"), never "prepare", always "total".
TEST(Planner, ReportsOnlyNamedStagesAndTimeKeys) {
    SyntheticTrails t({{{20, 200}, {380, 200}}});
    offroad::planner::Planner planner(*t.builder);
    const auto& g = t.builder->frame().grid();
    for (const bool drivable : {false, true}) {
        offroad::planner::PlannerParams p;
        p.drivable = drivable;
        std::vector<std::string> stages;
        const auto r = planner.plan({g.grid_to_planning(100.5, 150.5), 90.0},
                                    {g.grid_to_planning(300.5, 250.5), 90.0}, p, nullptr,
                                    [&](std::string_view s) { stages.emplace_back(s); });
        ASSERT_TRUE(r.ok()) << r.error;
        ASSERT_FALSE(stages.empty());
        EXPECT_EQ(stages.front(), to_string(offroad::planner::PlanStage::prepare));
        for (const auto& s : stages)
            EXPECT_TRUE(offroad::planner::parse_plan_stage(s).has_value()) << s;
        const bool drove =
            std::find(stages.begin(), stages.end(),
                      to_string(offroad::planner::PlanStage::drivable)) != stages.end();
        EXPECT_EQ(drove, drivable);
        std::set<std::string> keys;
        for (int i = 0; i < offroad::planner::kTimeKeyCount; ++i) {
            const auto k = static_cast<offroad::planner::TimeKey>(i);
            keys.insert(offroad::planner::time_key(k));
            if (offroad::planner::is_one_off(k)) keys.insert(offroad::planner::time_key(k, true));
        }
        bool total = false;
        for (const auto& [key, s] : r.times.stages()) {
            EXPECT_TRUE(keys.contains(key)) << key;
            EXPECT_NE(key, "prepare");
            EXPECT_GE(s, 0.0) << key;
            total = total || key == "total";
        }
        EXPECT_TRUE(total);
    }
}

}  // namespace

namespace {

// Comfort clearance: around a lone building the route keeps the comfort distance (2 m) when
// that costs little, and hugs the required clearance when comfort is off.
TEST(Planner, ComfortClearanceKeepsRoutesOffObstacles) {
    SyntheticTrails t({}, {{{180, 180}, {220, 180}, {220, 220}, {180, 220}}});
    offroad::planner::Planner planner(*t.builder);
    const auto& g = t.builder->frame().grid();
    const offroad::planner::Pose a{g.grid_to_planning(100.5, 150.5), std::nullopt};
    const offroad::planner::Pose b{g.grid_to_planning(300.5, 250.5), std::nullopt};
    offroad::planner::PlannerParams p;
    p.use_trails = false;
    p.drivable = false;  // the global route's berth and length
    p.comfort_clearance_m = 0.0;
    const auto hug = planner.plan(a, b, p);
    ASSERT_TRUE(hug.ok()) << hug.error;
    p.comfort_clearance_m = 2.0;
    const auto comfy = planner.plan(a, b, p);
    ASSERT_TRUE(comfy.ok()) << comfy.error;
    // (1 m cells: distances are cell-centre distances, 1, 1.41, 2, 2.24, ...)
    EXPECT_GE(comfy.metrics.mod_m, 2.2);
    EXPECT_LT(hug.metrics.mod_m, comfy.metrics.mod_m);
    std::printf(
        "comfort: MOD %.2f m, length %.1f m; without: MOD %.2f m, length %.1f m; grid optimum %.1f "
        "m\n",
        comfy.metrics.mod_m, comfy.route.length_m(), hug.metrics.mod_m, hug.route.length_m(),
        comfy.grid_length_m);
    // Both report the same 8-connected optimum at the required clearance; the comfort route is
    // at most the allowed 10 % longer than it.
    EXPECT_NEAR(hug.grid_length_m, comfy.grid_length_m, 1e-9);
    EXPECT_LE(comfy.route.length_m(), 1.1 * comfy.grid_length_m);
    EXPECT_GT(comfy.route.length_m(), hug.route.length_m());
}

// When the comfort clearance has no path (a gap narrower than 2 x comfort), the route still
// goes through the gap at the required clearance; a gap the vehicle fits through on the ground
// but that the cells cannot prove is reported as such.
TEST(Planner, ComfortClearanceFallsBackInNarrowGaps) {
    // Two buildings leave a 6 m gap on the ground (v 197.95 .. 203.95; blocked rows <= 197 and
    // >= 203 at 1 m cells): its middle is 3.0 m from both.
    SyntheticTrails t({}, {{{195, 0}, {205, 0}, {205, 197.95}, {195, 197.95}},
                           {{195, 203.95}, {205, 203.95}, {205, 400}, {195, 400}}});
    offroad::planner::Planner planner(*t.builder);
    const auto& g = t.builder->frame().grid();
    const offroad::planner::Pose a{g.grid_to_planning(100.5, 200.5), std::nullopt};
    const offroad::planner::Pose b{g.grid_to_planning(300.5, 200.5), std::nullopt};
    offroad::planner::PlannerParams p;
    p.use_trails = false;
    p.drivable = false;           // the global route through the gap
    p.comfort_clearance_m = 3.2;  // more than the gap allows
    const auto r = planner.plan(a, b, p);
    ASSERT_TRUE(r.ok()) << r.error;
    EXPECT_LT(r.route.length_m(), 1.05 * 200.0);  // through the gap, not around a building
    // At the comfort clearance itself there is no route at all, on the grid or on the ground.
    p.clearance_m = 3.2;
    p.comfort_clearance_m = 0.0;
    const auto wide = planner.plan(a, b, p);
    EXPECT_EQ(wide.status, offroad::planner::PlanStatus::unreachable) << wide.error;
    EXPECT_EQ(wide.error.find("cannot prove"), std::string::npos) << wide.error;
    // 2.9 m: measured centre to centre row 200 is 3 cells from both blocked rows, but its points
    // are only 2.05..3.05 m from the lower building: the first try fails the ground check, and
    // the ground rule's grid has no row at all (2 cells between squares on one side). On the
    // ground 2.9 m would fit (3.0 m at the gap's middle): the message says the grid cannot prove
    // it.
    p.clearance_m = 2.9;
    const auto tight = planner.plan(a, b, p);
    EXPECT_EQ(tight.status, offroad::planner::PlanStatus::unreachable) << tight.error;
    EXPECT_NE(tight.error.find("the only connections pass gaps the grid cannot prove wide enough"),
              std::string::npos)
        << tight.error;
    // 2.0 m: the first try's route through the gap keeps it on the ground and is kept as it is.
    p.clearance_m = 2.0;
    const auto fits = planner.plan(a, b, p);
    ASSERT_TRUE(fits.ok()) << fits.error;
    EXPECT_LT(fits.route.length_m(), 1.05 * 200.0);
    EXPECT_FALSE(fits.ground_replanned);
}

}  // namespace

namespace {

// Property test: on random maps of rectangular buildings, every drivable route the planner
// returns keeps the clearance from the buildings' true outlines (within one 1 m cell), has
// |curvature| <= 1.15 / rho_min resampled at 1 m, starts and ends at the poses and meets the
// given bearings within 5 degrees — all checked from the route's points and the rectangles,
// independently of the planner's rasters.
TEST(PlannerProperty, RandomMapsDrivableRoutesMeetTheGuarantees) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    const double rho = 2.5 / std::tan(M_PI / 6);
    const double clearance = 1.2;
    int found = 0;
    int tried = 0;
    for (int map_index = 0; map_index < 6; ++map_index) {
        struct Rect {
            double x0, y0, x1, y1;  // local metres, y south
        };
        std::vector<Rect> rects;
        std::vector<std::vector<std::array<double, 2>>> polys;
        for (int k = 0; k < 25; ++k) {
            const double w = 4.0 + 16.0 * u01(rng);
            const double h = 4.0 + 16.0 * u01(rng);
            const double x = 20.0 + (360.0 - w) * u01(rng);
            const double y = 20.0 + (360.0 - h) * u01(rng);
            rects.push_back({x, y, x + w, y + h});
            polys.push_back({{x, y}, {x + w, y}, {x + w, y + h}, {x, y + h}});
        }
        SyntheticTrails t({{{10, 200}, {390, 190}}, {{200, 10}, {190, 390}}}, polys);
        offroad::planner::Planner planner(*t.builder);
        const auto& spec = t.builder->frame().grid();
        const auto to_local = [](const XY& p) { return XY{p.x - 455000.0, 6234000.0 - p.y}; };
        const auto distance = [&](const XY& p_m) {
            const XY q = to_local(p_m);
            double best = 1e9;
            for (const auto& r : rects) {
                const double dx = std::max({r.x0 - q.x, 0.0, q.x - r.x1});
                const double dy = std::max({r.y0 - q.y, 0.0, q.y - r.y1});
                best = std::min(best, std::hypot(dx, dy));
            }
            return best;
        };
        const auto grid = offroad::search::OccupancyGrid::from_map(t.builder->map(), clearance);
        const auto pairs =
            offroad::planner::sample_pairs(grid, spec, 5, 150.0, 100 + map_index, rho);
        ASSERT_EQ(pairs.size(), 5u);
        for (const auto& pr : pairs) {
            for (const bool trails : {true, false}) {
                offroad::planner::PlannerParams p;
                p.clearance_m = clearance;
                p.use_trails = trails;
                p.drivable = true;
                ++tried;
                const auto r = planner.plan({pr.start_m, pr.start_bearing_deg},
                                            {pr.goal_m, pr.goal_bearing_deg}, p);
                if (!r.ok()) continue;
                ++found;
                const auto pts = r.route.polyline_m();
                ASSERT_GE(pts.size(), 2u);
                EXPECT_LT(std::hypot(pts.front().x - pr.start_m.x, pts.front().y - pr.start_m.y),
                          1e-6);
                EXPECT_LT(std::hypot(pts.back().x - pr.goal_m.x, pts.back().y - pr.goal_m.y), 1e-6);
                const auto dense = offroad::route::resample(pts, 0.25);
                double mod = 1e9;
                for (const auto& q : dense) mod = std::min(mod, distance(q));
                // One cell of tolerance: the grid decides clearance between cell centres.
                EXPECT_GE(mod, clearance - std::sqrt(0.5) * spec.cell_size_m)
                    << "map " << map_index << (trails ? " trails" : " no trails");
                // Curvature resampled at 1 m: turning angle over the step.
                const auto one = offroad::route::resample(pts, 1.0);
                double kmax = 0.0;
                for (std::size_t i = 1; i + 1 < one.size(); ++i) {
                    const double a0 = std::atan2(one[i].y - one[i - 1].y, one[i].x - one[i - 1].x);
                    const double a1 = std::atan2(one[i + 1].y - one[i].y, one[i + 1].x - one[i].x);
                    const double len =
                        0.5 * (std::hypot(one[i].x - one[i - 1].x, one[i].y - one[i - 1].y) +
                               std::hypot(one[i + 1].x - one[i].x, one[i + 1].y - one[i].y));
                    kmax = std::max(kmax, std::abs(std::remainder(a1 - a0, 2 * M_PI)) / len);
                }
                EXPECT_LE(kmax, 1.15 / rho) << "map " << map_index;
                // Bearings (planning frame = UTM here: convergence ignored, < 0.5 degrees).
                const auto [h_start, h_goal] = offroad::test::end_headings_rad(pts);
                const auto bearing = [](double h) {
                    return std::fmod(90.0 - h * 180.0 / M_PI + 720.0, 360.0);
                };
                const auto diff = [](double x, double y) {
                    const double d = std::fmod(std::fabs(x - y), 360.0);
                    return d > 180.0 ? 360.0 - d : d;
                };
                EXPECT_LE(diff(bearing(h_start), pr.start_bearing_deg), 5.5) << "map " << map_index;
                EXPECT_LE(diff(bearing(h_goal), pr.goal_bearing_deg), 5.5) << "map " << map_index;
            }
        }
    }
    std::printf("random maps: %d of %d drivable routes found\n", found, tried);
    EXPECT_EQ(found, tried);  // measured: every one (60 of 60)
}

}  // namespace
