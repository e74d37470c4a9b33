// Narrow passages end to end (issue 25): the planner routes over a 3 m track bridge of a 10 m
// river and through gaps in a wall at the default cell size, at 0.5 m and at 1 m, with and
// without trails, smoothing on and off, every route checked against the original vectors by the
// independent checker (tests/core/route_checker.hpp); too-narrow bridges and gaps are refused.

#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

// Boost.Geometry's overlay code trips GCC 12's -Wmaybe-uninitialized (false positives).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <boost/geometry.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>
#pragma GCC diagnostic pop
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "offroad/common/diagnostics.hpp"
#include "offroad/geo/raster.hpp"
#include "offroad/map/map_builder.hpp"
#include "offroad/planner/cell_size.hpp"
#include "offroad/planner/planner.hpp"
#include "offroad/route/export.hpp"
#include "route_checker.hpp"
#include "test_support.hpp"

namespace {

using offroad::geo::XY;

// The synthetic raster: 200 x 200 px of 1 m in UTM 34S; world (x, y) = (X0 + u, Y0 - v).
constexpr double X0 = 455000.0;
constexpr double Y0 = 6234000.0;
constexpr double kKmax = 0.2656;  // 1.15 / rho_min of the default vehicle (4.33 m)

std::string world_ring_uv(const std::vector<XY>& uv) {
    std::vector<std::array<double, 2>> pts;
    for (const auto& p : uv) pts.push_back({X0 + p.x, Y0 - p.y});
    pts.push_back(pts.front());
    return R"({"type":"Polygon","coordinates":[)" + offroad::test::coords(pts) + "]}";
}

std::string world_line(const std::vector<XY>& uv) {
    std::vector<std::array<double, 2>> pts;
    for (const auto& p : uv) pts.push_back({X0 + p.x, Y0 - p.y});
    return R"({"type":"LineString","coordinates":)" + offroad::test::coords(pts) + "}";
}

/// A map of the 200 m raster with its features: the obstacles (one file, checked as such) and
/// the tracks (another, their bridges cut out of the waterways by the checker).
struct Scene {
    offroad::test::TempDir dir{"narrow"};
    std::string raster_path;
    std::string features;  ///< obstacles
    std::string tracks;    ///< empty when none
    std::string extra;     ///< another layer (not an obstacle), when set
    Scene(const std::vector<std::pair<std::string, std::string>>& obstacles,
          const std::vector<std::pair<std::string, std::string>>& ways = {}) {
        raster_path = dir.file("base.tif");
        offroad::test::write_geotiff(raster_path, {});
        features = dir.file("obstacles.geojson");
        offroad::test::write_text(features, offroad::test::feature_collection(obstacles));
        if (!ways.empty()) {
            tracks = dir.file("tracks.geojson");
            offroad::test::write_text(tracks, offroad::test::feature_collection(ways));
        }
    }
    void add_layers(offroad::map::MapBuilder& builder) const {
        offroad::common::Diagnostics d;
        builder.add_layer({features, std::nullopt, std::nullopt}, d);
        if (!tracks.empty()) builder.add_layer({tracks, std::nullopt, std::nullopt}, d);
        if (!extra.empty()) builder.add_layer({extra, std::nullopt, std::nullopt}, d);
    }
};

struct Leg {
    XY start_uv;
    XY goal_uv;
    double start_bearing;
    double goal_bearing;
};

/// Plans a <-> b on the scene at cell_m with and without trails, smoothing on and off; every
/// route must be found and pass the checker (clearance 1.2 m within 0.1 m, the vehicle's
/// curvature, ends within 1 m). Returns how many plans ran.
int plan_and_check(const Scene& sc, double cell_m, const Leg& leg,
                   const offroad::test::VectorRouteChecker& checker, const std::string& what) {
    const offroad::geo::GeoRaster raster(sc.raster_path);
    offroad::map::MapBuilder builder(raster, cell_m);
    sc.add_layers(builder);
    builder.build();
    offroad::planner::Planner planner(builder);
    const auto& frame = builder.frame();
    const auto at = [&](const XY& uv) {
        return frame.grid().grid_to_planning(uv.x / cell_m, uv.y / cell_m);
    };
    const XY sm = at(leg.start_uv);
    const XY gm = at(leg.goal_uv);
    const auto s = frame.planning_to_wgs84(sm.x, sm.y);
    const auto g = frame.planning_to_wgs84(gm.x, gm.y);
    EXPECT_TRUE(s && g);
    if (!s || !g) return 0;
    int runs = 0;
    for (const bool trails : {true, false}) {
        for (const bool smooth : {false, true}) {
            offroad::planner::PlannerParams p;
            p.use_trails = trails;
            p.drivable_params.smooth = smooth;
            const std::string label = what + " cell " + std::to_string(cell_m) +
                                      (trails ? " trails" : " no-trails") +
                                      (smooth ? " smooth" : "");
            const auto r = planner.plan({sm, leg.start_bearing}, {gm, leg.goal_bearing}, p);
            ++runs;
            EXPECT_TRUE(r.ok()) << label << ": " << r.error;
            if (!r.ok()) continue;
            offroad::route::RouteInfo info;
            info.start = {s->x, s->y, leg.start_bearing};
            info.goal = {g->x, g->y, leg.goal_bearing};
            const std::string path = sc.dir.file("route.geojson");
            offroad::route::write_geojson(r.route, frame, info, path);
            EXPECT_EQ(checker.check(path, 1.2, 0.1, s->x, s->y, g->x, g->y, 1.0, kKmax), "")
                << label;
            EXPECT_LT(r.route.length_m(), 1.5 * std::hypot(leg.goal_uv.x - leg.start_uv.x,
                                                           leg.goal_uv.y - leg.start_uv.y) +
                                              30.0)
                << label << ": a detour";
        }
    }
    return runs;
}

/// A river (waterway=river: 10 m) along v = 100 across the whole map, crossed at u = 100 by a
/// track bridge of width W, 24 m long, with the track on both banks.
Scene river_scene(double bridge_width_m, double angle_deg = 0.0) {
    const double a = angle_deg * M_PI / 180.0;
    const XY b0{100.0 - 12.0 * std::sin(a), 100.0 - 12.0 * std::cos(a)};
    const XY b1{100.0 + 12.0 * std::sin(a), 100.0 + 12.0 * std::cos(a)};
    char w[32];
    std::snprintf(w, sizeof w, "%g", bridge_width_m);
    return Scene({{R"({"waterway":"river"})", world_line({{-150, 100}, {350, 100}})}},
                 {{std::string(R"({"highway":"track","bridge":"yes","width":")") + w + R"("})",
                   world_line({b0, b1})},
                  {R"({"highway":"track"})", world_line({{100, 20}, b0})},
                  {R"({"highway":"track"})", world_line({b1, {100, 180}})}});
}

offroad::test::VectorRouteChecker river_checker(const Scene& sc) {
    return offroad::test::VectorRouteChecker({{sc.features, 0.0, true}}, {sc.tracks}, 32734,
                                             sc.raster_path);
}

TEST(NarrowPassages, A3mTrackBridgeIsCrossedAtTheDefaultCellSizeAt05mAnd1m) {
    const Scene sc = river_scene(3.0);
    const auto checker = river_checker(sc);
    const double default_cell =
        offroad::planner::choose_cell_size(1.0, std::nullopt, 1.2).cell_m;  // 1 m raster: 0.6 m
    EXPECT_DOUBLE_EQ(default_cell, 0.6);
    for (const double cell : {default_cell, 0.5, 1.0}) {
        // Off the track on both banks, bearings along it and across it.
        plan_and_check(sc, cell, {{80.0, 40.0}, {120.0, 160.0}, 180.0, 180.0}, checker, "bridge");
        plan_and_check(sc, cell, {{60.0, 60.0}, {150.0, 150.0}, 90.0, 90.0}, checker, "bridge");
    }
}

TEST(NarrowPassages, ABridgeIsCrossedWhenGroundClassesMakeTheSearchCostAware) {
    // Forest (slower than open ground) over the west half: off-road legs are priced per class
    // (the guided cost search on the passages' search grid, its block field built from it).
    Scene sc = river_scene(3.0);
    offroad::test::write_text(sc.dir.file("forest.geojson"),
                              offroad::test::feature_collection(
                                  {{R"({"landuse":"forest"})",
                                    world_ring_uv({{0, 0}, {100, 0}, {100, 200}, {0, 200}})}}));
    sc.extra = sc.dir.file("forest.geojson");
    const auto checker = river_checker(sc);
    plan_and_check(sc, 0.6, {{60.0, 60.0}, {150.0, 150.0}, 90.0, 90.0}, checker, "forest");
}

TEST(NarrowPassages, AnObliqueBridgeIsCrossedToo) {
    for (const double angle : {25.0, 40.0}) {
        const Scene sc = river_scene(3.0, angle);
        const auto checker = river_checker(sc);
        plan_and_check(sc, 0.6, {{80.0, 40.0}, {120.0, 160.0}, 180.0, 180.0}, checker,
                       "angle " + std::to_string(angle));
    }
}

TEST(NarrowPassages, A2point3mBridgeIsRefusedWithItsWidthAndTheNeed) {
    const Scene sc = river_scene(2.3);
    const offroad::geo::GeoRaster raster(sc.raster_path);
    offroad::map::MapBuilder builder(raster, 0.6);
    sc.add_layers(builder);
    builder.build();
    offroad::planner::Planner planner(builder);
    const auto& g = builder.frame().grid();
    for (const bool trails : {true, false}) {
        offroad::planner::PlannerParams p;
        p.use_trails = trails;
        const auto r = planner.plan({g.grid_to_planning(80.0 / 0.6, 40.0 / 0.6), 180.0},
                                    {g.grid_to_planning(120.0 / 0.6, 160.0 / 0.6), 180.0}, p);
        ASSERT_FALSE(r.ok());
        EXPECT_EQ(r.status, offroad::planner::PlanStatus::unreachable) << r.error;
        EXPECT_NE(r.error.find("the only connections cross the bridge at ("), std::string::npos)
            << r.error;
        EXPECT_NE(r.error.find("2.3 m wide; the vehicle needs 2.4 m"), std::string::npos)
            << r.error;
        ASSERT_TRUE(r.narrowest_passage.has_value());
        EXPECT_NEAR(r.narrowest_passage->width_m, 2.3, 0.06);
        EXPECT_NEAR(r.narrowest_passage->need_m, 2.4, 1e-9);
    }
}

TEST(NarrowPassages, ABridgeWiderThanItsClassByItsWidthTagIsCarvedAsWide) {
    // A track (class default 3 m) tagged width=5: its deck is carved 5 m wide (a cell whose
    // centre is 1.9 m off the line, over the river, is trail; for a 3 m deck it is water), and
    // the car crosses it, checked against the vectors with the 5 m deck.
    const Scene sc = river_scene(5.0);
    const offroad::geo::GeoRaster raster(sc.raster_path);
    for (const auto& [scene, expect] : {std::pair{&sc, offroad::map::CellClass::trail},
                                        {nullptr, offroad::map::CellClass::water}}) {
        const Scene narrow = river_scene(3.0);
        const Scene& use = scene != nullptr ? *scene : narrow;
        offroad::map::MapBuilder builder(raster, 0.6);
        use.add_layers(builder);
        builder.build();
        const XY g = builder.frame().grid().planning_to_grid(X0 + 101.9, Y0 - 100.0);
        EXPECT_EQ(builder.map().at(static_cast<int>(g.x), static_cast<int>(g.y)), expect);
    }
    const auto checker = river_checker(sc);
    plan_and_check(sc, 0.6, {{80.0, 40.0}, {120.0, 160.0}, 180.0, 180.0}, checker, "5 m deck");
}

/// The river, a track bridge across it at u = 100 tagged `tags` (JSON members after highway and
/// bridge), and (when outline_m > 0) a man_made=bridge polygon of that width round it.
Scene bridge_with(const std::string& tags, double outline_m) {
    std::vector<std::pair<std::string, std::string>> ways{
        {R"({"highway":"track","bridge":"yes")" + tags + "}", world_line({{100, 88}, {100, 112}})},
        {R"({"highway":"track"})", world_line({{100, 20}, {100, 88}})},
        {R"({"highway":"track"})", world_line({{100, 112}, {100, 180}})}};
    if (outline_m > 0.0) {
        const double h = outline_m / 2.0;
        ways.push_back(
            {R"({"man_made":"bridge"})",
             world_ring_uv({{100 - h, 89}, {100 + h, 89}, {100 + h, 111}, {100 - h, 111}})});
    }
    return Scene({{R"({"waterway":"river"})", world_line({{-150, 100}, {350, 100}})}}, ways);
}

/// The deck width the map builder gave the scene's bridge.
double deck_width(const Scene& sc) {
    const offroad::geo::GeoRaster raster(sc.raster_path);
    offroad::map::MapBuilder builder(raster, 0.6);
    sc.add_layers(builder);
    for (const auto& f : builder.features())
        if (f.bridge) return f.width_m;
    return -1.0;
}

TEST(NarrowPassages, ADeckIsItsWidthTagElseEstWidthElseItsOutlineElseTheClassDefault) {
    EXPECT_NEAR(deck_width(bridge_with("", 0.0)), 3.0, 1e-9);  // highway=track: 3 m
    EXPECT_NEAR(deck_width(bridge_with(R"(,"est_width":"4")", 0.0)), 4.0, 1e-9);
    EXPECT_NEAR(deck_width(bridge_with("", 4.4)), 4.4, 1e-6);  // the outline's chord
    EXPECT_NEAR(deck_width(bridge_with(R"(,"est_width":"3.5")", 4.4)), 3.5, 1e-9);
    EXPECT_NEAR(deck_width(bridge_with(R"(,"width":"5","est_width":"3.5")", 4.4)), 5.0, 1e-9);
    // The checker reads the same rule in its own code: 1.9 m off the line, over the river, is on
    // a 4.4 m deck (0.3 m from the water left) but in the water of a 3 m one.
    const XY off_axis{101.9, 100.0};
    const auto ll = offroad::test::utm34s_to_lonlat({X0 + off_axis.x, Y0 - off_axis.y});
    for (const double outline : {4.4, 0.0}) {
        const Scene sc = bridge_with("", outline);
        const auto checker = river_checker(sc);
        const double d = checker.distance_to_obstacles(ll[0], ll[1]);
        if (outline > 0.0) {
            EXPECT_NEAR(d, 0.3, 0.05) << "outline " << outline;
        } else {
            EXPECT_EQ(d, 0.0) << "no outline";
        }
    }
    // And the planner crosses the outline's deck, checked with it.
    const Scene sc = bridge_with("", 4.4);
    plan_and_check(sc, 0.6, {{80.0, 40.0}, {120.0, 160.0}, 180.0, 180.0}, river_checker(sc),
                   "4.4 m outline");
}

TEST(NarrowPassages, TheCliNamesTheTooNarrowBridgeInItsLineAndItsJson) {
    const Scene sc = river_scene(2.3);
    const auto s = offroad::test::utm34s_to_lonlat({X0 + 80.0, Y0 - 40.0});
    const auto g = offroad::test::utm34s_to_lonlat({X0 + 120.0, Y0 - 160.0});
    char poses[160];
    std::snprintf(poses, sizeof poses, " --start %.7f,%.7f,180 --goal %.7f,%.7f,180", s[0], s[1],
                  g[0], g[1]);
    const std::string base = std::string(OFFROAD_PLAN_EXE) + " plan --raster " + sc.raster_path +
                             " --features " + sc.features + " " + sc.tracks + poses;
    const auto text = offroad::test::run_command(base, sc.dir.file("err.txt"));
    EXPECT_EQ(text.exit_code, 3) << text.out << text.err;
    EXPECT_NE(text.err.find("the only connections cross the bridge at ("), std::string::npos)
        << text.err;
    EXPECT_NE(text.err.find("2.3 m wide; the vehicle needs 2.4 m"), std::string::npos) << text.err;
    const auto json = offroad::test::run_command(base + " --json", sc.dir.file("err2.txt"));
    EXPECT_EQ(json.exit_code, 3);
    const auto j = nlohmann::json::parse(json.out, nullptr, false);
    ASSERT_FALSE(j.is_discarded()) << json.out;
    ASSERT_TRUE(j["narrowest_passage"].is_object()) << json.out;
    const auto& np = j["narrowest_passage"];
    EXPECT_EQ(np["kind"], "bridge");
    EXPECT_NEAR(np["width_m"].get<double>(), 2.3, 0.06);
    EXPECT_NEAR(np["need_m"].get<double>(), 2.4, 1e-9);
    // Its place: on the bridge, within a few metres of the river's middle at u = 100.
    const auto mid = offroad::test::utm34s_to_lonlat({X0 + 100.0, Y0 - 100.0});
    EXPECT_NEAR(np["lon"].get<double>(), mid[0], 8e-5);
    EXPECT_NEAR(np["lat"].get<double>(), mid[1], 8e-5);
    // A route that is found has none.
    const Scene ok = river_scene(3.0);
    const auto found = offroad::test::run_command(
        std::string(OFFROAD_PLAN_EXE) + " plan --raster " + ok.raster_path + " --features " +
            ok.features + " " + ok.tracks + poses + " --json",
        ok.dir.file("err3.txt"));
    EXPECT_EQ(found.exit_code, 0) << found.err;
    const auto jf = nlohmann::json::parse(found.out, nullptr, false);
    EXPECT_TRUE(jf["narrowest_passage"].is_null()) << found.out;
}

/// A wall (barrier=wall, 0.5 m) along v = 100 across the map with a gap of free width G centred
/// on u = 100, the wall turned by A degrees about (100, 100).
Scene wall_scene(double gap_m, double angle_deg) {
    const double a = angle_deg * M_PI / 180.0;
    const auto at = [&](double s) { return XY{100.0 + s * std::cos(a), 100.0 + s * std::sin(a)}; };
    const double half_end = gap_m / 2.0 + 0.25;
    return Scene({{R"({"barrier":"wall"})", world_line({at(-300.0), at(-half_end)})},
                  {R"({"barrier":"wall"})", world_line({at(half_end), at(300.0)})}});
}

TEST(NarrowPassages, GapsInAWallOf25And3And4mAreDrivenThroughAtSeveralAngles) {
    for (const double gap : {2.5, 3.0, 4.0}) {
        for (const double angle : {0.0, 30.0, 60.0}) {
            const Scene sc = wall_scene(gap, angle);
            const offroad::test::VectorRouteChecker checker({{sc.features, 0.25, false}}, {}, 32734,
                                                            sc.raster_path);
            const double a = angle * M_PI / 180.0;
            // 40 m to either side of the wall through the gap, bearing across the wall.
            const XY n{-std::sin(a), std::cos(a)};
            const XY from{100.0 - 40.0 * n.x, 100.0 - 40.0 * n.y};
            const XY to{100.0 + 40.0 * n.x, 100.0 + 40.0 * n.y};
            // Compass bearing of +n in the raster's frame (v grows southwards).
            const double bearing = std::fmod(std::atan2(n.x, -n.y) * 180.0 / M_PI + 360.0, 360.0);
            plan_and_check(sc, 0.6, {from, to, bearing, bearing}, checker,
                           "gap " + std::to_string(gap) + " angle " + std::to_string(angle));
        }
    }
}

// A wall of buildings (u 90..110, the map's whole height) with a drawn passable area through it:
// a 3 m strip (the vehicle needs 2.4 m) along the u axis, turned by A degrees: the planner drives
// through it at the default cell size, checked against the buildings less the strip; a 2.3 m
// strip is named as the too-narrow passable area.
TEST(NarrowPassages, ADrawnPassableStripThroughABuildingIsDrivenThrough) {
    for (const double width : {3.0, 2.3}) {
        for (const double angle : {0.0, 20.0}) {
            const Scene sc({{R"({"building":"yes"})",
                             world_ring_uv({{90, -20}, {110, -20}, {110, 220}, {90, 220}})}});
            const double a = angle * M_PI / 180.0;
            const XY axis{std::cos(a), std::sin(a)};
            const XY normal{-axis.y, axis.x};
            std::vector<XY> strip;
            const double h = width / 2.0;
            for (const auto& [s, t] : {std::pair{-14.0, -h}, {14.0, -h}, {14.0, h}, {-14.0, h}})
                strip.push_back(
                    {100.0 + s * axis.x + t * normal.x, 100.0 + s * axis.y + t * normal.y});
            const offroad::geo::GeoRaster raster(sc.raster_path);
            offroad::map::MapBuilder builder(raster, 0.6);
            sc.add_layers(builder);
            builder.build();
            offroad::geo::Ring ring_m;
            for (const XY& p : strip) ring_m.push_back({X0 + p.x, Y0 - p.y});
            builder.add_user_area(offroad::map::FeatureClass::passable, {ring_m});
            offroad::planner::Planner planner(builder);
            const auto& g = builder.frame().grid();
            const XY sm =
                g.grid_to_planning((100.0 - 40.0 * axis.x) / 0.6, (100.0 - 40.0 * axis.y) / 0.6);
            const XY gm =
                g.grid_to_planning((100.0 + 40.0 * axis.x) / 0.6, (100.0 + 40.0 * axis.y) / 0.6);
            const double bearing = std::fmod(90.0 + angle + 360.0, 360.0);  // along +axis (u east)
            for (const bool smooth : {false, true}) {
                offroad::planner::PlannerParams p;
                p.use_trails = false;
                p.drivable_params.smooth = smooth;
                const auto r = planner.plan({sm, bearing}, {gm, bearing}, p);
                if (width < 2.32) {  // too narrow for the car: named, not driven
                    EXPECT_FALSE(r.ok());
                    EXPECT_NE(r.error.find("the only connections cross the passable area at ("),
                              std::string::npos)
                        << r.error;
                    continue;
                }
                ASSERT_TRUE(r.ok()) << "angle " << angle << ": " << r.error;
                // Every point 5 cm apart keeps >= 1.1 m from the buildings less the strip, measured
                // here with Boost.Geometry on the true polygons.
                namespace bgx = boost::geometry;
                using P = bgx::model::d2::point_xy<double>;
                using Poly = bgx::model::polygon<P>;
                Poly wall;
                for (const XY& q :
                     std::vector<XY>{{90, -20}, {110, -20}, {110, 220}, {90, 220}, {90, -20}})
                    bgx::append(wall.outer(), P(X0 + q.x, Y0 - q.y));
                Poly hole;
                for (const XY& q : strip) bgx::append(hole.outer(), P(X0 + q.x, Y0 - q.y));
                bgx::append(hole.outer(), P(X0 + strip.front().x, Y0 - strip.front().y));
                bgx::correct(wall);
                bgx::correct(hole);
                bgx::model::multi_polygon<Poly> rest;
                bgx::difference(wall, hole, rest);
                double least = 1e9;
                const auto pts = r.route.polyline_m();
                for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
                    const double len = std::hypot(pts[i + 1].x - pts[i].x, pts[i + 1].y - pts[i].y);
                    const int n = std::max(1, static_cast<int>(std::ceil(len / 0.05)));
                    for (int k = 0; k <= n; ++k) {
                        const P q(pts[i].x + (pts[i + 1].x - pts[i].x) * k / n,
                                  pts[i].y + (pts[i + 1].y - pts[i].y) * k / n);
                        least = std::min(least, static_cast<double>(bgx::distance(q, rest)));
                    }
                }
                EXPECT_GE(least, 1.1) << "angle " << angle << (smooth ? " smooth" : "");
                EXPECT_LT(r.route.length_m(), 95.0) << "angle " << angle;
            }
        }
    }
}

TEST(NarrowPassages, AGapOf2point3mIsRefusedWithItsWidth) {
    const Scene sc = wall_scene(2.3, 0.0);
    const offroad::geo::GeoRaster raster(sc.raster_path);
    offroad::map::MapBuilder builder(raster, 0.6);
    sc.add_layers(builder);
    builder.build();
    offroad::planner::Planner planner(builder);
    const auto& g = builder.frame().grid();
    offroad::planner::PlannerParams p;
    p.use_trails = false;
    const auto r = planner.plan({g.grid_to_planning(100.0 / 0.6, 60.0 / 0.6), 180.0},
                                {g.grid_to_planning(100.0 / 0.6, 140.0 / 0.6), 180.0}, p);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error.find("the only connections cross the gap at ("), std::string::npos)
        << r.error;
    EXPECT_NE(r.error.find("2.3 m wide; the vehicle needs 2.4 m"), std::string::npos) << r.error;
}

}  // namespace
