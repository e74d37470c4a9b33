// Mapped ways, their vehicles and their levels (issue 26 points 2, 3, 4, 6), on the hand-written
// OSM files of tests/data/osm/ (make_osm.py): which highway types and access tags a profile drives
// (map/access.hpp), and the slope under a mapped way (map/way_grade.hpp): a road across a
// hillside steeper than the limit is driven, a path the car may not take is not, a track
// straight up the hillside is closed, a bridge over a gorge keeps its end nodes' grade.

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <cpl_conv.h>
#include <gdal_priv.h>
#include <gtest/gtest.h>

#include "offroad/common/diagnostics.hpp"
#include "offroad/common/error.hpp"
#include "offroad/geo/raster.hpp"
#include "offroad/map/access.hpp"
#include "offroad/map/classify.hpp"
#include "offroad/map/crossings.hpp"
#include "offroad/map/grid_writer.hpp"
#include "offroad/map/map_builder.hpp"
#include "offroad/map/way_grade.hpp"
#include "offroad/planner/planner.hpp"
#include "offroad/search/occupancy.hpp"
#include "offroad/terrain/profile.hpp"
#include "offroad/terrain/route_report.hpp"
#include "offroad/terrain/terrain.hpp"
#include "offroad/terrain/travel_cost.hpp"
#include "offroad/trails/network.hpp"
#include "test_support.hpp"

namespace {

using offroad::geo::XY;
using offroad::map::CellClass;
using offroad::map::MapBuilder;
using offroad::map::open_for;
using offroad::map::VehicleAccess;
using offroad::map::way_access_of;
using offroad::terrain::Terrain;

constexpr double X0 = 455000.0;  // the rasters' north-west corner (make_osm.py)
constexpr double Y0 = 6234000.0;
constexpr double kCell = 0.6;  // the default cell at the default 1.2 m clearance

std::string osm(const std::string& name) {
    return std::string(OFFROAD_TEST_DATA_DIR) + "/osm/" + name;
}

/// A 400 x 400 m raster of 1 m pixels at (X0, Y0): the frame of the OSM files.
struct Base {
    offroad::test::TempDir dir{"mapped_ways"};
    std::string path = dir.file("base.tif");
    std::unique_ptr<offroad::geo::GeoRaster> raster;
    Base() {
        offroad::test::RasterSpec spec;
        spec.width = 400;
        spec.height = 400;
        offroad::test::write_geotiff(path, spec);
        raster = std::make_unique<offroad::geo::GeoRaster>(path);
    }
};

/// The class of the cell at local metres (u east, v south of the corner).
CellClass at(const MapBuilder& b, double u, double v) {
    return b.map().at(static_cast<int>(u / kCell), static_cast<int>(v / kCell));
}

/// A DEM of 10 m pixels over the 400 m map (and 50 m around it) with elevation z(u, v).
template <typename F>
std::shared_ptr<const Terrain> dem(F z) {
    constexpr double p = 10.0;
    constexpr int n = 50;
    std::vector<float> e(static_cast<std::size_t>(n) * n);
    for (int r = 0; r < n; ++r)
        for (int c = 0; c < n; ++c)
            e[static_cast<std::size_t>(r) * n + c] =
                static_cast<float>(z(-50.0 + (c + 0.5) * p, -50.0 + (r + 0.5) * p));
    return std::make_shared<const Terrain>(
        Terrain::from_elevation(std::move(e), n, n, X0 - 50.0, Y0 + 50.0, p));
}

// --- access rules ----------------------------------------------------------------------------

bool open_car(const offroad::geo::Tags& tags) {
    return open_for(way_access_of(tags), VehicleAccess{});
}

TEST(WayAccess, MotorAccessIsTheMostSpecificTagInOsmsOrder) {
    EXPECT_EQ(way_access_of({{"access", "no"}, {"vehicle", "yes"}}).motor_access, "yes");
    EXPECT_EQ(way_access_of({{"vehicle", "yes"}, {"motor_vehicle", "private"}}).motor_access,
              "private");
    EXPECT_EQ(way_access_of({{"motor_vehicle", "no"}, {"motorcar", "destination"}}).motor_access,
              "destination");
    EXPECT_TRUE(way_access_of({{"motor_vehicle", "no"}}).motor_explicit);
    EXPECT_FALSE(way_access_of({{"access", "no"}}).motor_explicit);
    EXPECT_TRUE(way_access_of({{"agricultural", "designated"}}).agricultural);
    EXPECT_FALSE(way_access_of({{"agricultural", "no"}}).agricultural);
    EXPECT_TRUE(way_access_of({{"forestry", "yes"}}).forestry);
}

TEST(WayAccess, Car4x4DrivesRoadsAndTracksNotPathsUnlessMotorVehiclesAreAllowed) {
    EXPECT_TRUE(open_car({{"highway", "track"}}));
    EXPECT_TRUE(open_car({{"highway", "primary"}}));
    for (const char* h : {"path", "footway", "bridleway", "cycleway", "steps", "pedestrian"}) {
        SCOPED_TRACE(h);
        EXPECT_FALSE(open_car({{"highway", h}}));
        EXPECT_FALSE(open_car({{"highway", h}, {"access", "yes"}}));  // not a word for cars
        EXPECT_TRUE(open_car({{"highway", h}, {"motor_vehicle", "yes"}}));
        EXPECT_TRUE(open_car({{"highway", h}, {"motorcar", "designated"}}));
        EXPECT_FALSE(open_car({{"highway", h}, {"motor_vehicle", "no"}}));
    }
}

TEST(WayAccess, AccessValuesFollowTheProfile) {
    EXPECT_FALSE(open_car({{"highway", "track"}, {"access", "no"}}));
    EXPECT_FALSE(open_car({{"highway", "track"}, {"access", "private"}}));
    EXPECT_FALSE(open_car({{"highway", "service"}, {"vehicle", "no"}}));
    EXPECT_TRUE(open_car({{"highway", "track"}, {"access", "destination"}}));
    EXPECT_TRUE(open_car({{"highway", "track"}, {"access", "agricultural"}}));
    EXPECT_TRUE(open_car({{"highway", "track"}, {"access", "no"}, {"vehicle", "yes"}}));
    // An operator's car on farm and forest tracks (car4x4's choice), not one without it.
    const offroad::geo::Tags farm{{"highway", "track"}, {"access", "no"}, {"agricultural", "yes"}};
    const offroad::geo::Tags forest{
        {"highway", "track"}, {"motor_vehicle", "no"}, {"forestry", "yes"}};
    EXPECT_TRUE(open_car(farm));
    EXPECT_TRUE(open_car(forest));
    VehicleAccess strict;
    strict.access_values = {"yes", "designated", "permissive"};
    EXPECT_FALSE(open_for(way_access_of(farm), strict));
    EXPECT_FALSE(open_for(way_access_of(forest), strict));
    EXPECT_FALSE(
        open_for(way_access_of({{"highway", "track"}, {"access", "destination"}}), strict));
    VehicleAccess with_permit;
    with_permit.access_values.push_back("private");
    EXPECT_TRUE(
        open_for(way_access_of({{"highway", "track"}, {"access", "private"}}), with_permit));
}

TEST(WayAccess, PresetsCloseTheirHighwayTypes) {
    using offroad::terrain::preset;
    const auto closed = [](const char* p, const char* h) {
        return !open_for(way_access_of({{"highway", h}}), preset(p).access);
    };
    EXPECT_TRUE(closed("car4x4", "path"));
    EXPECT_TRUE(closed("car4x4", "bridleway"));
    EXPECT_FALSE(closed("tracked", "path"));
    EXPECT_FALSE(closed("tracked", "bridleway"));
    EXPECT_TRUE(closed("tracked", "cycleway"));
    EXPECT_FALSE(closed("atv", "path"));
    EXPECT_FALSE(closed("atv", "cycleway"));
    for (const char* p : {"car4x4", "tracked", "atv"}) {
        SCOPED_TRACE(p);
        EXPECT_TRUE(closed(p, "footway"));
        EXPECT_TRUE(closed(p, "steps"));
        EXPECT_FALSE(closed(p, "track"));
        EXPECT_FALSE(closed(p, "residential"));
    }
}

TEST(WayAccess, ProfileJsonReadsAndWritesTheLists) {
    using offroad::terrain::parse_profile;
    const auto p = parse_profile(
        R"({"base":"car4x4","closed_highways":["footway"],"access_values":["yes","private"]})",
        "p.json");
    EXPECT_EQ(p.access.closed_highways, std::vector<std::string>{"footway"});
    EXPECT_EQ(p.access.access_values, (std::vector<std::string>{"yes", "private"}));
    EXPECT_EQ(parse_profile(offroad::terrain::to_json(p), "again"), p);
    EXPECT_EQ(parse_profile("{}", "d").access, VehicleAccess{});
    // Bad lists are refused naming the key.
    for (const char* bad : {R"({"closed_highways":"footway"})", R"({"access_values":[1]})",
                            R"({"access_values":["yes","yes"]})", R"({"closed_highways":[""]})"}) {
        SCOPED_TRACE(bad);
        try {
            parse_profile(bad, "bad.json");
            ADD_FAILURE() << "accepted";
        } catch (const offroad::common::InputError& e) {
            const std::string what = e.what();
            EXPECT_EQ(what.rfind("bad.json: ", 0), 0u) << what;
            EXPECT_TRUE(what.find("closed_highways") != std::string::npos ||
                        what.find("access_values") != std::string::npos)
                << what;
        }
    }
}

TEST(WayAccess, ProfileJsonReadsAndWritesLimitedAccessRoads) {
    using offroad::terrain::parse_profile;
    EXPECT_FALSE(parse_profile("{}", "d").access.limited_access_roads);
    for (const char* name : {"car4x4", "tracked", "atv"})
        EXPECT_FALSE(offroad::terrain::preset(name).access.limited_access_roads) << name;
    const auto p = parse_profile(R"({"base":"car4x4","limited_access_roads":true})", "p.json");
    EXPECT_TRUE(p.access.limited_access_roads);
    EXPECT_FALSE(p.access == VehicleAccess{});
    EXPECT_EQ(parse_profile(offroad::terrain::to_json(p), "again"), p);
    try {
        parse_profile(R"({"limited_access_roads":"yes"})", "bad.json");
        ADD_FAILURE() << "accepted";
    } catch (const offroad::common::InputError& e) {
        EXPECT_EQ(std::string(e.what()),
                  "bad.json: limited_access_roads: must be true or false, not string");
    }
}

TEST(WayAccess, OnewayIsReadWithItsImpliedValues) {
    using offroad::map::oneway_of;
    EXPECT_EQ(oneway_of({{"highway", "primary"}}), 0);
    EXPECT_EQ(oneway_of({{"highway", "primary"}, {"oneway", "yes"}}), 1);
    EXPECT_EQ(oneway_of({{"highway", "primary"}, {"oneway", "-1"}}), -1);
    EXPECT_EQ(oneway_of({{"highway", "primary"}, {"oneway", "reversible"}}), 0);
    EXPECT_EQ(oneway_of({{"highway", "motorway"}}), 1);
    EXPECT_EQ(oneway_of({{"highway", "motorway_link"}}), 1);
    EXPECT_EQ(oneway_of({{"highway", "motorway"}, {"oneway", "no"}}), 0);
    EXPECT_EQ(oneway_of({{"highway", "tertiary"}, {"junction", "roundabout"}}), 1);
}

// --- on the map ------------------------------------------------------------------------------

TEST(MappedWays, TheOsmFilesWaysArePaintedForTheVehiclesTheyAreOpenTo) {
    const Base base;
    const auto build = [&](const offroad::terrain::VehicleProfile& profile) {
        auto b = std::make_unique<MapBuilder>(*base.raster, kCell);
        b->set_vehicle_access(profile.access);
        offroad::common::Diagnostics d;
        const auto rep = b->add_layer({osm("ways_access.osm"), std::nullopt, std::nullopt}, d);
        EXPECT_EQ(rep.closed_ways, b->closed_way_count());
        b->build();
        return b;
    };
    // Rows (make_osm.py): track, footway, track access=no agricultural=yes, track access=no,
    // path motor_vehicle=yes, track access=private, cycleway, service vehicle=no.
    const auto car = build(offroad::terrain::preset("car4x4"));
    const CellClass want_car[] = {CellClass::trail, CellClass::free,  CellClass::trail,
                                  CellClass::free,  CellClass::trail, CellClass::free,
                                  CellClass::free,  CellClass::free};
    for (int i = 0; i < 8; ++i) {
        SCOPED_TRACE(i);
        EXPECT_EQ(at(*car, 200.0, 40.0 * (i + 1)), want_car[i]);
        // A way closed to the car is no wall: the ground across it is open (access=no was a
        // restricted line before issue 26).
        EXPECT_EQ(at(*car, 120.0, 40.0 * (i + 1) + 2.0), CellClass::free);
    }
    EXPECT_EQ(car->closed_way_count(), 5);
    EXPECT_FALSE(
        car->map().trail_line(static_cast<int>(200 / kCell), static_cast<int>(80 / kCell)));

    const auto atv = build(offroad::terrain::preset("atv"));
    EXPECT_EQ(at(*atv, 200.0, 80.0), CellClass::free);    // footway: closed for the ATV too
    EXPECT_EQ(at(*atv, 200.0, 280.0), CellClass::trail);  // cycleway: open for it
    EXPECT_EQ(atv->closed_way_count(), 4);

    // Without "agricultural" among its access values the farm track closes; set on a built map
    // it repaints.
    VehicleAccess strict;
    strict.access_values = {"yes", "designated", "permissive"};
    car->set_vehicle_access(strict);
    EXPECT_EQ(at(*car, 200.0, 120.0), CellClass::free);
    EXPECT_EQ(at(*car, 200.0, 40.0), CellClass::trail);
    car->set_vehicle_access(VehicleAccess{});
    EXPECT_EQ(at(*car, 200.0, 120.0), CellClass::trail);
}

TEST(WayGrade, SustainedGradeIsTheRiseOverTheWindowNotTheCrossSlope) {
    // z = tan(30 deg) v: along u the grade is 0, along v tan(30 deg).
    const auto hill = dem([](double, double v) { return std::tan(M_PI / 6.0) * v; });
    const offroad::geo::GridSpec g{400, 400, kCell, X0, Y0};
    const auto grid = [](double u, double v) { return XY{u / kCell, v / kCell}; };
    const auto along = offroad::map::sustained_grades({grid(40, 100), grid(360, 100)}, g, *hill);
    ASSERT_FALSE(along.empty());
    for (const auto& s : along) EXPECT_NEAR(s.grade, 0.0, 1e-3);
    const auto up = offroad::map::sustained_grades({grid(320, 40), grid(320, 360)}, g, *hill);
    ASSERT_FALSE(up.empty());
    for (const auto& s : up) EXPECT_NEAR(s.grade, std::tan(M_PI / 6.0), 0.02);
    EXPECT_TRUE(
        offroad::map::steep_pieces({grid(40, 100), grid(360, 100)}, g, *hill, 20.0).empty());
    const auto pieces = offroad::map::steep_pieces({grid(320, 40), grid(320, 360)}, g, *hill, 20.0);
    ASSERT_EQ(pieces.size(), 1u);
    EXPECT_NEAR(pieces[0].front().y * kCell, 40.0, 1.0);
    EXPECT_NEAR(pieces[0].back().y * kCell, 360.0, 1.0);
    EXPECT_TRUE(
        offroad::map::steep_pieces({grid(320, 40), grid(320, 360)}, g, *hill, 31.0).empty());
}

/// The largest |v - v0| of a route's points (local metres) with u in [u0, u1].
double off_line(const offroad::planner::PlanResult& r, double v0, double u0 = -1e9,
                double u1 = 1e9) {
    double worst = 0.0;
    for (const auto& p : r.route.polyline_m())
        if (p.x - X0 >= u0 && p.x - X0 <= u1) worst = std::max(worst, std::abs((Y0 - p.y) - v0));
    return worst;
}

TEST(MappedWays, ARoadAcrossAHillsideSteeperThanTheLimitIsDrivenAPathIsNot) {
    const Base base;
    const auto hill = dem([](double, double v) { return std::tan(M_PI / 6.0) * v; });
    const auto build = [&](const offroad::terrain::VehicleProfile& profile) {
        auto b = std::make_unique<MapBuilder>(*base.raster, kCell);
        b->set_vehicle_access(profile.access);
        b->set_terrain(hill, profile.max_slope_deg);
        offroad::common::Diagnostics d;
        const auto rep = b->add_layer({osm("hillside.osm"), std::nullopt, std::nullopt}, d);
        EXPECT_EQ(rep.steep_pieces, 1);  // the track straight up the hillside
        b->build();
        return b;
    };
    const auto car_profile = offroad::terrain::preset("car4x4");
    const auto car = build(car_profile);
    EXPECT_EQ(at(*car, 200.0, 100.0), CellClass::road);   // the road: engineered
    EXPECT_EQ(at(*car, 200.0, 103.5), CellClass::free);   // its shoulder: half its 6 m + 1 m
    EXPECT_EQ(at(*car, 200.0, 106.0), CellClass::steep);  // the hillside beside it
    EXPECT_EQ(at(*car, 200.0, 200.0), CellClass::steep);  // the path: not the car's
    EXPECT_EQ(at(*car, 320.0, 300.0), CellClass::steep);  // the track up the slope: too steep
    EXPECT_EQ(car->steep_piece_count(), 1);
    // The steep track does not close the road it crosses, nor does the 15 m connector (too
    // short to sustain a grade) make the ground up the slope steep.
    EXPECT_EQ(at(*car, 320.0, 100.0), CellClass::trail);  // the track's surface on the road
    EXPECT_EQ(at(*car, 322.5, 100.0), CellClass::road);
    EXPECT_EQ(at(*car, 320.0, 110.0), CellClass::steep);  // the track's piece beside the road
    EXPECT_EQ(at(*car, 100.0, 110.0), CellClass::road);

    const auto plan = [&](const MapBuilder& b, const offroad::terrain::VehicleProfile& profile,
                          double v) {
        offroad::planner::Planner planner(b);
        offroad::planner::PlannerParams p;
        p.profile = profile;
        const XY s{X0 + 40.0, Y0 - v};
        const XY g{X0 + 300.0, Y0 - v};
        return planner.plan({s, 90.0}, {g, 90.0}, p);  // heading east
    };
    const auto road = plan(*car, car_profile, 100.0);
    ASSERT_TRUE(road.ok()) << road.error;
    EXPECT_LT(off_line(road, 100.0), 2.0);  // on the road all the way
    {                                       // ...and across the steep track at u = 320
        offroad::planner::Planner planner(*car);
        offroad::planner::PlannerParams p;
        p.profile = car_profile;
        const auto across =
            planner.plan({{X0 + 40.0, Y0 - 100.0}, 90.0}, {{X0 + 350.0, Y0 - 100.0}, 90.0}, p);
        ASSERT_TRUE(across.ok()) << across.error;
        EXPECT_LT(off_line(across, 100.0), 2.0);
    }
    const auto path = plan(*car, car_profile, 200.0);
    EXPECT_FALSE(path.ok());

    // The ATV may take the path (and its 25 degree limit is under the hillside's 30).
    const auto atv_profile = offroad::terrain::preset("atv");
    const auto atv = build(atv_profile);
    EXPECT_EQ(at(*atv, 200.0, 200.0), CellClass::trail);
    const auto atv_path = plan(*atv, atv_profile, 200.0);
    ASSERT_TRUE(atv_path.ok()) << atv_path.error;
    EXPECT_LT(off_line(atv_path, 200.0), 1.5);
}

TEST(MappedWays, ABridgeOverAGorgeTakesItsEndNodesGradeATrackThroughTheGorgeIsClosed) {
    const Base base;
    // 40 m deep at u = 200, its sides 50 m wide (38.7 degrees).
    const auto gorge = dem(
        [](double u, double) { return -40.0 * std::max(0.0, 1.0 - std::abs(u - 200.0) / 50.0); });
    MapBuilder b(*base.raster, kCell);
    b.set_terrain(gorge, 20.0);
    offroad::common::Diagnostics d;
    const auto rep = b.add_layer({osm("gorge.osm"), std::nullopt, std::nullopt}, d);
    EXPECT_EQ(rep.steep_pieces, 1);  // the track through the gorge, not the bridge
    b.build();
    EXPECT_EQ(at(b, 180.0, 200.0), CellClass::trail);  // on the bridge
    EXPECT_EQ(at(b, 180.0, 206.0), CellClass::steep);  // beside it
    EXPECT_EQ(at(b, 180.0, 100.0), CellClass::steep);  // the other track's descent
    EXPECT_EQ(at(b, 100.0, 100.0), CellClass::trail);  // level before it

    offroad::planner::Planner planner(b);
    const XY s{X0 + 30.0, Y0 - 200.0};
    const XY g{X0 + 370.0, Y0 - 200.0};
    const auto r = planner.plan({s, 90.0}, {g, 90.0}, offroad::planner::PlannerParams{});
    ASSERT_TRUE(r.ok()) << r.error;
    EXPECT_LT(off_line(r, 200.0, 150.0, 250.0), 1.5);  // over the bridge
    const auto through =
        planner.plan({{X0 + 30.0, Y0 - 100.0}, 90.0}, {{X0 + 370.0, Y0 - 100.0}, 90.0}, {});
    if (through.ok()) {
        EXPECT_GT(off_line(through, 100.0, 150.0, 250.0), 50.0);  // only by way of the bridge
    }
}

}  // namespace

// --- levels, railways, motorways (issue 26 points 2 and 3) -----------------------------------

namespace {

using offroad::geo::XY;

/// The builder of an OSM file over the 400 m raster, default vehicle, no DEM.
std::unique_ptr<MapBuilder> build_osm(const Base& base, const std::string& file,
                                      offroad::map::LayerReport* report = nullptr) {
    auto b = std::make_unique<MapBuilder>(*base.raster, kCell);
    offroad::common::Diagnostics d;
    const auto rep = b->add_layer({osm(file), std::nullopt, std::nullopt}, d);
    if (report != nullptr) *report = rep;
    b->build();
    return b;
}

/// Plans from (u, v0) to (u1, v1), both heading south (bearing 180).
offroad::planner::PlanResult plan_south(const MapBuilder& b, double u0, double v0, double u1,
                                        double v1) {
    offroad::planner::Planner planner(b);
    return planner.plan({{X0 + u0, Y0 - v0}, 180.0}, {{X0 + u1, Y0 - v1}, 180.0}, {});
}

/// The route's points as local (u, v) metres.
std::vector<XY> local_points(const offroad::planner::PlanResult& r) {
    std::vector<XY> out;
    for (const auto& p : r.route.polyline_m()) out.push_back({p.x - X0, Y0 - p.y});
    return out;
}

int rule_count(const offroad::map::LayerReport& rep, std::string_view starts) {
    const auto rules = offroad::map::tag_rules();
    for (std::size_t i = 0; i < rules.size(); ++i)
        if (rules[i].tags.substr(0, starts.size()) == starts) return rep.rules[i];
    ADD_FAILURE() << "no rule " << starts;
    return -1;
}

TEST(OsmLevels, RailsAreCrossedAtTheLevelCrossingNotWhereATrackMeetsThemWithoutOne) {
    const Base base;
    offroad::map::LayerReport rep;
    const auto b = build_osm(base, "rail_crossings.osm", &rep);
    EXPECT_EQ(rule_count(rep, "`railway=rail"), 1);
    EXPECT_EQ(rep.level_crossing_nodes, 1);
    EXPECT_EQ(rep.level_crossings, 1);
    EXPECT_EQ(at(*b, 100.0, 200.0), CellClass::trail);    // the level crossing's deck
    EXPECT_EQ(at(*b, 300.0, 200.0), CellClass::barrier);  // the rails, track or not
    EXPECT_EQ(at(*b, 200.0, 200.0), CellClass::barrier);
    EXPECT_EQ(at(*b, 200.0, 202.5), CellClass::free);  // 3 m of rails and ballast
    const auto r = plan_south(*b, 300.0, 60.0, 300.0, 340.0);
    ASSERT_TRUE(r.ok()) << r.error;
    // Judged on the true geometry: the route keeps 1.1 m + 1.5 m from the rails' line except
    // within 10 m of the level crossing, and it does cross them there.
    bool crossed = false;
    for (const auto& p : local_points(r)) {
        if (std::abs(p.x - 100.0) <= 10.0) {
            crossed = crossed || std::abs(p.y - 200.0) < 0.5;
            continue;
        }
        EXPECT_GE(std::abs(p.y - 200.0), 2.6) << p.x << "," << p.y;
    }
    EXPECT_TRUE(crossed);
    // The route's crossings: the level crossing, once.
    const auto used = offroad::map::route_crossings(*b, r.route.polyline_m());
    ASSERT_EQ(used.size(), 1u);
    EXPECT_EQ(used[0].kind, "level_crossing");
    EXPECT_NEAR(used[0].position_m.x - X0, 100.0, 0.1);
    EXPECT_NEAR(Y0 - used[0].position_m.y, 200.0, 0.1);
    // By way of the crossing 200 m west: at least 2 x hypot(200, 140) m (straight: 280 m).
    EXPECT_GT(r.route.length_m(), 2.0 * std::hypot(200.0, 140.0));
}

TEST(OsmLevels, AMotorwayIsCrossedUnderItsBridgeNotAtGrade) {
    const Base base;
    offroad::map::LayerReport rep;
    const auto b = build_osm(base, "motorway_underpass.osm", &rep);
    EXPECT_EQ(rule_count(rep, "`highway=motorway`"), 6);
    EXPECT_EQ(rep.off_ground, 2);  // the two bridge pieces
    EXPECT_EQ(at(*b, 50.0, 195.0), CellClass::barrier);
    EXPECT_EQ(at(*b, 50.0, 205.0), CellClass::barrier);
    EXPECT_EQ(at(*b, 200.0, 200.0), CellClass::barrier);  // 10 m carriageways 10 m apart
    EXPECT_EQ(at(*b, 200.0, 211.5), CellClass::free);
    EXPECT_EQ(at(*b, 350.0, 195.0), CellClass::trail);  // the underpass
    const auto r = plan_south(*b, 50.0, 60.0, 50.0, 340.0);
    ASSERT_TRUE(r.ok()) << r.error;
    // Off the bridge, 1.1 m + 5 m (half a carriageway) from each carriageway's line.
    bool under = false;
    for (const auto& p : local_points(r)) {
        if (p.x > 340.0 && p.x < 360.0) {
            under = under || std::abs(p.y - 200.0) < 0.5;
            continue;
        }
        EXPECT_GE(std::min(std::abs(p.y - 195.0), std::abs(p.y - 205.0)), 6.1) << p.x << "," << p.y;
    }
    EXPECT_TRUE(under);
}

TEST(OsmLevels, ACulvertDoesNotBlockABuildingPassageIsDrivenABridgeIsNoJunction) {
    const Base base;
    offroad::map::LayerReport rep;
    const auto b = build_osm(base, "culvert_passage_levels.osm", &rep);
    EXPECT_EQ(rep.off_ground, 1);   // the culvert
    EXPECT_EQ(rep.way_decks, 2);    // the passage and the track bridge
    EXPECT_EQ(rep.way_tunnels, 1);  // the passage
    EXPECT_EQ(at(*b, 100.0, 100.0), CellClass::water);
    EXPECT_EQ(at(*b, 200.0, 100.0), CellClass::trail);  // over the culvert
    EXPECT_EQ(at(*b, 190.0, 100.0), CellClass::free);   // the culvert is underground
    EXPECT_EQ(at(*b, 200.0, 275.0), CellClass::road);   // the passage through the building
    EXPECT_EQ(at(*b, 170.0, 275.0), CellClass::obstacle);
    const auto over = plan_south(*b, 200.0, 40.0, 200.0, 170.0);
    ASSERT_TRUE(over.ok()) << over.error;
    EXPECT_LT(over.route.length_m(), 135.0);  // straight over the culvert
    const auto through = plan_south(*b, 200.0, 232.0, 200.0, 328.0);
    ASSERT_TRUE(through.ok()) << through.error;
    const auto passage = offroad::map::route_crossings(*b, through.route.polyline_m());
    ASSERT_EQ(passage.size(), 1u);
    EXPECT_EQ(passage[0].kind, "tunnel");  // the building passage
    EXPECT_TRUE(offroad::map::route_crossings(*b, over.route.polyline_m()).empty());
    for (const auto& p : local_points(through))
        if (p.y > 245.0 && p.y < 305.0) {
            EXPECT_LT(std::abs(p.x - 200.0), 0.6) << p.y;
        }

    // The trail network: the track at u = 100 crosses the road at grade (a junction); the track
    // on the bridge at u = 300 passes over it (none).
    const auto grid = offroad::search::OccupancyGrid::from_map(b->map(), 1.2);
    offroad::trails::NetworkParams np;
    np.include_roads = true;
    const offroad::trails::TrailNetwork net(*b, grid, np);
    const auto junctions_near = [&](double u, double v) {
        int n = 0;
        for (std::uint32_t i = 0; i < net.node_count(); ++i) {
            const XY q = net.node(i);
            if (std::hypot(q.x * kCell - u, q.y * kCell - v) < 3.0 && net.neighbours(i).size() >= 3)
                ++n;
        }
        return n;
    };
    EXPECT_GE(junctions_near(100.0, 200.0), 1);
    EXPECT_EQ(junctions_near(300.0, 200.0), 0);
}

/// Plans from (u0, v0) to (u1, v1) with both bearings given (degrees clockwise from north).
offroad::planner::PlanResult plan_bearing(const MapBuilder& b, double u0, double v0, double u1,
                                          double v1, double bearing_deg) {
    offroad::planner::Planner planner(b);
    return planner.plan({{X0 + u0, Y0 - v0}, bearing_deg}, {{X0 + u1, Y0 - v1}, bearing_deg}, {});
}

TEST(OsmLevels, ARoadTunnelIsDrivenEndToEndAndJoinsTheSurfaceOnlyAtItsPortals) {
    const Base base;
    offroad::map::LayerReport rep;
    const auto b = build_osm(base, "road_tunnel.osm", &rep);
    EXPECT_EQ(rep.underground_ways, 1);
    EXPECT_EQ(rep.closed_ways, 0);  // underground is not closed to the vehicle
    // The surface does not know the tunnel: the building and the field above it stay.
    EXPECT_EQ(at(*b, 175.0, 200.0), CellClass::obstacle);
    EXPECT_EQ(at(*b, 250.0, 200.0), CellClass::free);
    EXPECT_EQ(at(*b, 50.0, 200.0), CellClass::road);
    EXPECT_EQ(at(*b, 340.0, 200.0), CellClass::road);

    // End to end: straight through under the building.
    const auto through = plan_bearing(*b, 40.0, 200.0, 360.0, 200.0, 90.0);
    ASSERT_TRUE(through.ok()) << through.error;
    bool under_building = false;
    for (const auto& p : local_points(through))
        under_building =
            under_building || (p.x > 155.0 && p.x < 195.0 && std::abs(p.y - 200.0) < 1.0);
    EXPECT_TRUE(under_building);
    const auto used = offroad::map::route_crossings(*b, through.route.polyline_m());
    ASSERT_EQ(used.size(), 1u);
    EXPECT_EQ(used[0].kind, "tunnel");

    // From the field right above the tunnel, westwards: the tunnel is entered at its east portal
    // or not at all (never from the field above it, never under the building from the side).
    const auto above = plan_bearing(*b, 250.0, 200.0, 40.0, 200.0, 270.0);
    ASSERT_TRUE(above.ok()) << above.error;
    const auto pts = local_points(above);
    std::size_t at_portal = pts.size();
    std::size_t in_building = pts.size();
    for (std::size_t i = 0; i < pts.size(); ++i) {
        if (at_portal == pts.size() && pts[i].x > 298.0 && std::abs(pts[i].y - 200.0) < 2.0)
            at_portal = i;
        if (in_building == pts.size() && pts[i].x > 150.0 && pts[i].x < 200.0 && pts[i].y > 150.0 &&
            pts[i].y < 250.0)
            in_building = i;
    }
    if (in_building < pts.size()) {
        EXPECT_LT(at_portal, in_building)
            << "entered the tunnel from above at point " << in_building;
    }

    // The planner's network: the tunnel's inner nodes are no snap target.
    const auto grid = offroad::search::OccupancyGrid::from_map(b->map(), 1.2);
    const offroad::trails::TrailNetwork net(*b, grid);
    const std::uint32_t near_field =
        net.nearest_usable({250.0 / kCell, 200.0 / kCell}, 30.0 / kCell);
    EXPECT_EQ(near_field, UINT32_MAX);  // nothing on the surface within 30 m of the field
    EXPECT_TRUE(net.on_sealed_step({250.0 / kCell, 200.0 / kCell}, 0.1));
    EXPECT_FALSE(net.on_sealed_step({250.0 / kCell, 203.0 / kCell}, 0.1));
}

TEST(OsmLevels, ARoadTunnelTakesItsEndNodesGradeNotTheHillsAbove) {
    const Base base;
    // A hill 60 m high over the tunnel's middle (u = 200), the ground rising 0.05 m per metre
    // eastwards: the portals are 10 m apart in height over the tunnel's 200 m.
    const auto hill = dem([](double u, double) {
        return 0.05 * u + 60.0 * std::max(0.0, 1.0 - std::abs(u - 200.0) / 80.0);
    });
    MapBuilder b(*base.raster, kCell);
    b.set_terrain(hill, 20.0);
    offroad::common::Diagnostics d;
    b.add_layer({osm("road_tunnel.osm"), std::nullopt, std::nullopt}, d);
    b.build();
    const auto grid = offroad::search::OccupancyGrid::from_map(b.map(), 1.2);
    const offroad::trails::TrailNetwork net(b, grid);
    int sealed = 0;
    for (std::uint32_t i = 0; i < net.node_count(); ++i)
        for (const auto& e : net.neighbours(i)) {
            if (!e.sealed) continue;
            ++sealed;
            const double dir = net.node(e.to).x > net.node(i).x ? 1.0 : -1.0;
            EXPECT_NEAR(e.grade, 0.05 * dir, 1e-3);  // the portals', not the hill's
        }
    EXPECT_GT(sealed, 100);  // 200 m at 2 m steps, both ways
    const auto through = plan_bearing(b, 40.0, 200.0, 360.0, 200.0, 90.0);
    ASSERT_TRUE(through.ok()) << through.error;
    EXPECT_LT(through.route.length_m(), 340.0);  // through the hill, not round it

    // A tunnel whose portals differ by more than the slope limit allows is closed.
    const auto cliff = dem([](double u, double) { return u < 200.0 ? 0.0 : 150.0; });
    MapBuilder steep(*base.raster, kCell);
    steep.set_terrain(cliff, 20.0);
    steep.add_layer({osm("road_tunnel.osm"), std::nullopt, std::nullopt}, d);
    steep.build();
    const offroad::trails::TrailNetwork closed(
        steep, offroad::search::OccupancyGrid::from_map(steep.map(), 1.2));
    for (std::uint32_t i = 0; i < closed.node_count(); ++i)
        for (const auto& e : closed.neighbours(i)) EXPECT_FALSE(e.sealed);
}

TEST(OsmLevels, AMotorwayIsDrivenOnlyByAProfileThatDrivesThemEnteredAtItsLinksOneWay) {
    const Base base;
    const auto b = build_osm(base, "motorway_links.osm");
    EXPECT_EQ(at(*b, 120.0, 187.0), CellClass::barrier);  // the on-ramp
    EXPECT_EQ(at(*b, 100.0, 150.0), CellClass::road);     // the road's deck at the junction
    EXPECT_EQ(at(*b, 100.0, 145.0), CellClass::road);
    // The default car4x4 does not drive along motorways: the fence cuts the land in two.
    const auto off_road = plan_south(*b, 100.0, 40.0, 300.0, 40.0);
    EXPECT_FALSE(off_road.ok());
    EXPECT_EQ(off_road.status, offroad::planner::PlanStatus::unreachable) << off_road.error;
    // Known without a search: the ends lie in different parts of the grid and no sealed way
    // joins them (search::GridComponents).
    EXPECT_EQ(off_road.expanded, 0u);

    VehicleAccess driver;
    driver.limited_access_roads = true;
    b->set_vehicle_access(driver);
    EXPECT_EQ(at(*b, 120.0, 187.0), CellClass::barrier);  // still no crossing at grade
    const auto r = plan_south(*b, 100.0, 40.0, 300.0, 40.0);
    ASSERT_TRUE(r.ok()) << r.error;
    bool on_carriageway = false;
    for (const auto& p : local_points(r)) {
        EXPECT_LT(p.y, 197.0) << p.x;  // never onto the westbound carriageway
        if (p.x > 150.0 && p.x < 250.0) {
            EXPECT_LT(std::abs(p.y - 195.0), 0.5) << p.x;  // along it, not beside it
            on_carriageway = true;
        }
    }
    EXPECT_TRUE(on_carriageway);
    // One way: back west there is no ramp onto the westbound carriageway.
    const auto back = plan_south(*b, 300.0, 40.0, 100.0, 40.0);
    EXPECT_FALSE(back.ok());
    EXPECT_EQ(back.status, offroad::planner::PlanStatus::unreachable) << back.error;
    EXPECT_GT(back.expanded, 0u);  // the ramps join the parts: the searches had to find out

    // The network: a node of the eastbound carriageway has one step out, eastwards.
    const auto grid = offroad::search::OccupancyGrid::from_map(b->map(), 1.2);
    const offroad::trails::TrailNetwork net(*b, grid);
    bool checked = false;
    for (std::uint32_t i = 0; i < net.node_count(); ++i) {
        const XY q{net.node(i).x * kCell, net.node(i).y * kCell};
        if (std::abs(q.y - 195.0) > 0.01 || q.x < 190.0 || q.x > 210.0) continue;
        EXPECT_TRUE(net.sealed(i));
        ASSERT_EQ(net.neighbours(i).size(), 1u);
        EXPECT_GT(net.node(net.neighbours(i)[0].to).x, net.node(i).x);
        EXPECT_TRUE(net.neighbours(i)[0].sealed);
        checked = true;
    }
    EXPECT_TRUE(checked);
}

TEST(OsmStructures, TheGridsStructureBandShowsBridgesTunnelsCrossingsFordsAndBarrierNodes) {
    using offroad::map::StructureKind;
    const Base base;
    // One builder per scene; the code at local (u, v) metres of each.
    const auto codes_of = [&](const std::string& file) {
        const auto b = build_osm(base, file);
        const auto s = offroad::map::map_structures(*b);
        const auto& g = b->map().grid();
        std::vector<std::uint8_t> codes(static_cast<std::size_t>(g.width) * g.height);
        offroad::map::paint_structures(s, {0, 0, g.width, g.height}, kCell, codes);
        return std::make_pair(std::move(codes), g.width);
    };
    const auto code_at = [](const std::pair<std::vector<std::uint8_t>, int>& c, double u,
                            double v) {
        const int col = static_cast<int>(u / kCell);
        const int row = static_cast<int>(v / kCell);
        return static_cast<StructureKind>(c.first[static_cast<std::size_t>(row) * c.second + col]);
    };
    const auto levels = codes_of("culvert_passage_levels.osm");
    EXPECT_EQ(code_at(levels, 300.0, 200.0), StructureKind::bridge);
    EXPECT_EQ(code_at(levels, 200.0, 275.0), StructureKind::tunnel);  // the building passage
    EXPECT_EQ(code_at(levels, 100.0, 200.0), StructureKind::none);    // at grade
    EXPECT_EQ(code_at(levels, 200.0, 100.0), StructureKind::none);    // over a culvert: a track
    const auto barriers = codes_of("barriers.osm");
    EXPECT_EQ(code_at(barriers, 200.0, 100.0), StructureKind::barrier);  // bollard
    EXPECT_EQ(code_at(barriers, 200.0, 200.0), StructureKind::barrier);  // locked gate
    EXPECT_EQ(code_at(barriers, 200.0, 300.0), StructureKind::gate);
    EXPECT_EQ(code_at(barriers, 200.0, 380.0), StructureKind::gate);  // bollard, motor_vehicle=yes
    EXPECT_EQ(code_at(barriers, 100.0, 300.0), StructureKind::none);
    EXPECT_EQ(code_at(codes_of("rail_crossings.osm"), 100.0, 200.0), StructureKind::level_crossing);
    EXPECT_EQ(code_at(codes_of("ford.osm"), 100.0, 200.0), StructureKind::ford);
    const auto tunnel = codes_of("road_tunnel.osm");
    EXPECT_EQ(code_at(tunnel, 250.0, 200.0), StructureKind::tunnel);  // underground, drawn
    EXPECT_EQ(code_at(tunnel, 50.0, 200.0), StructureKind::none);

    // --write-grid: band 2 holds the codes, named; band 1 is unchanged.
    const auto b = build_osm(base, "barriers.osm");
    const std::string path = base.dir.file("grid.tif");
    const auto s = offroad::map::map_structures(*b);
    offroad::map::write_grid_geotiff(b->map(), b->frame(), path, &s);
    // ensure_gdal turns side-car files off; the names live in one (.aux.xml), read lazily by
    // GDAL 3.6 on a metadata request.
    CPLSetThreadLocalConfigOption("GDAL_PAM_ENABLED", "YES");
    struct Closer {
        void operator()(GDALDataset* ds) const { GDALClose(ds); }
    };
    const std::unique_ptr<GDALDataset, Closer> ds(
        GDALDataset::Open(path.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY));
    ASSERT_TRUE(ds);
    ASSERT_EQ(ds->GetRasterCount(), 2);
    ds->GetMetadata();
    EXPECT_STREQ(ds->GetRasterBand(2)->GetDescription(), "structure");
    char** names = ds->GetRasterBand(2)->GetCategoryNames();
    ASSERT_NE(names, nullptr);
    EXPECT_STREQ(names[5], "gate");
    const auto read = [&](int band, double u, double v) {
        std::uint8_t value = 0;
        EXPECT_EQ(ds->GetRasterBand(band)->RasterIO(GF_Read, static_cast<int>(u / kCell),
                                                    static_cast<int>(v / kCell), 1, 1, &value, 1, 1,
                                                    GDT_Byte, 0, 0, nullptr),
                  CE_None);
        return value;
    };
    EXPECT_EQ(read(2, 200.0, 300.0), static_cast<std::uint8_t>(StructureKind::gate));
    EXPECT_EQ(read(2, 200.0, 100.0), static_cast<std::uint8_t>(StructureKind::barrier));
    EXPECT_EQ(read(2, 100.0, 300.0), 0);
    EXPECT_EQ(read(1, 100.0, 300.0), static_cast<std::uint8_t>(CellClass::trail));
    CPLSetThreadLocalConfigOption("GDAL_PAM_ENABLED", nullptr);
}

}  // namespace

// --- barrier nodes (issue 26 point 6) ---------------------------------------------------------

namespace {

TEST(OsmBarriers, ABollardClosesATrackAGateDoesNot) {
    using offroad::map::BarrierNode;
    using offroad::map::closes;
    const VehicleAccess car;
    const auto node = [](const char* kind, offroad::geo::Tags tags = {}) {
        BarrierNode b;
        b.kind = kind;
        b.access = way_access_of(tags);
        const auto l = tags.find("locked");
        b.locked = l != tags.end() && l->second == "yes";
        return b;
    };
    for (const char* k :
         {"bollard", "cycle_barrier", "block", "chain", "jersey_barrier", "kissing_gate", "stile"})
        EXPECT_TRUE(closes(node(k), car)) << k;
    for (const char* k : {"gate", "lift_gate", "swing_gate", "cattle_grid", "entrance"})
        EXPECT_FALSE(closes(node(k), car)) << k;
    EXPECT_TRUE(closes(node("gate", {{"locked", "yes"}}), car));
    EXPECT_TRUE(closes(node("lift_gate", {{"access", "private"}}), car));
    EXPECT_TRUE(closes(node("gate", {{"motor_vehicle", "no"}}), car));
    EXPECT_FALSE(closes(node("gate", {{"access", "agricultural"}}), car));
    EXPECT_FALSE(closes(node("bollard", {{"motor_vehicle", "yes"}}), car));
    EXPECT_TRUE(closes(node("bollard", {{"access", "yes"}}), car));  // not a word for cars

    const Base base;
    offroad::map::LayerReport rep;
    const auto b = build_osm(base, "barriers.osm", &rep);
    EXPECT_EQ(rep.barrier_nodes, 4);
    EXPECT_EQ(rep.barriers_closed, 2);
    EXPECT_EQ(b->barrier_counts(), std::make_pair(4, 2));
    EXPECT_EQ(at(*b, 200.0, 100.0), CellClass::obstacle);  // the bollard
    EXPECT_EQ(at(*b, 200.0, 200.0), CellClass::obstacle);  // the locked gate
    EXPECT_EQ(at(*b, 200.0, 300.0), CellClass::trail);     // the open gate
    EXPECT_EQ(at(*b, 200.0, 380.0), CellClass::trail);     // a bollard cars may pass
    EXPECT_EQ(at(*b, 190.0, 100.0), CellClass::trail);

    offroad::planner::Planner planner(*b);
    const auto along = [&](double v, double bearing) {
        return planner.plan({{X0 + 30.0, Y0 - v}, bearing}, {{X0 + 370.0, Y0 - v}, bearing}, {});
    };
    const auto gate = along(300.0, 90.0);
    ASSERT_TRUE(gate.ok()) << gate.error;
    EXPECT_LT(gate.route.length_m(), 345.0);  // straight through the open gate
    const auto passed = offroad::map::route_crossings(*b, gate.route.polyline_m());
    ASSERT_EQ(passed.size(), 1u);
    EXPECT_EQ(passed[0].kind, "gate");
    EXPECT_NEAR(passed[0].along_m, 170.0, 3.0);
    // Heading west at both ends: out of the lane's west end, round its fences, in at its east end
    // (the lane is too narrow to turn in).
    const auto bollard = along(100.0, 270.0);
    ASSERT_TRUE(bollard.ok()) << bollard.error;
    EXPECT_GT(bollard.route.length_m(), 380.0);  // out of the lane and round its fences
    for (const auto& p : local_points(bollard))
        EXPECT_GT(std::hypot(p.x - 200.0, p.y - 100.0), 3.0) << p.x << "," << p.y;
}

}  // namespace

// --- fords (issue 26 point 5) ---------------------------------------------------------------

namespace {

TEST(OsmFords, AFordIsCrossedWhereTheProfileFordsAndRefusedAtZero) {
    const Base base;
    const auto build = [&](double ford_kmh) {
        auto b = std::make_unique<MapBuilder>(*base.raster, kCell);
        VehicleAccess access;
        access.ford_kmh = ford_kmh;
        b->set_vehicle_access(access);
        offroad::common::Diagnostics d;
        const auto rep = b->add_layer({osm("ford.osm"), std::nullopt, std::nullopt}, d);
        EXPECT_EQ(rep.fords, 1);
        b->build();
        return b;
    };
    const auto fords = build(5.0);
    EXPECT_EQ(at(*fords, 100.0, 200.0), CellClass::ford);   // the ford's deck through the river
    EXPECT_EQ(at(*fords, 100.0, 190.0), CellClass::trail);  // the track beside it
    EXPECT_EQ(at(*fords, 300.0, 200.0), CellClass::water);  // no ford there
    const auto r = plan_south(*fords, 300.0, 60.0, 300.0, 340.0);
    ASSERT_TRUE(r.ok()) << r.error;
    for (const auto& p : local_points(r))
        if (std::abs(p.x - 100.0) > 10.0) {
            EXPECT_GE(std::abs(p.y - 200.0), 5.0 + 1.1) << p.x << "," << p.y;
        }
    const auto used = offroad::map::route_crossings(*fords, r.route.polyline_m());
    ASSERT_EQ(used.size(), 1u);
    EXPECT_EQ(used[0].kind, "ford");
    // At the ford's speed: the route has about the river's 10 m on ford cells, and those
    // metres take 3.6 / ford_kmh s each (the report's ETA at 5 and at 50 km/h differs by that).
    auto slow = offroad::terrain::default_profile();
    auto fast = slow;
    fast.access.ford_kmh = 50.0;
    const auto rs = offroad::terrain::report_route(r.route, fords->map(), nullptr, slow);
    const auto rf = offroad::terrain::report_route(r.route, fords->map(), nullptr, fast);
    double ford_m = 0.0;
    for (const auto& [name, m] : rs.length_by_ground_m)
        if (name == "ford") ford_m = m;
    EXPECT_GT(ford_m, 8.0);
    EXPECT_LT(ford_m, 14.0);
    EXPECT_NEAR(rs.eta_s - rf.eta_s, ford_m * (3.6 / 5.0 - 3.6 / 50.0), 0.05 * ford_m);
    // The searches price a ford cell the same way (the time objective's seconds per metre; the
    // length objective counts it as a way's metre, like a trail's).
    using offroad::terrain::Objective;
    using offroad::terrain::TravelCost;
    EXPECT_DOUBLE_EQ(TravelCost(slow, Objective::time, nullptr).per_m(CellClass::ford), 3.6 / 5.0);
    EXPECT_DOUBLE_EQ(TravelCost(fast, Objective::time, nullptr).per_m(CellClass::ford), 3.6 / 50.0);
    EXPECT_DOUBLE_EQ(TravelCost(slow, Objective::length, nullptr, 3.0).per_m(CellClass::ford), 1.0);
    // A ford the profile gives a speed for does not make open ground non-uniform.
    EXPECT_TRUE(TravelCost(slow, Objective::length, nullptr, 3.0).uniform_offroad());
    const auto dry = build(0.0);
    EXPECT_EQ(at(*dry, 100.0, 200.0), CellClass::water);
    EXPECT_FALSE(plan_south(*dry, 300.0, 60.0, 300.0, 340.0).ok());
    auto no_ford = slow;
    no_ford.access.ford_kmh = 0.0;
    EXPECT_FALSE(
        std::isfinite(TravelCost(no_ford, Objective::time, nullptr).per_m(CellClass::ford)));
    // Set on a built map it repaints.
    VehicleAccess wet;
    dry->set_vehicle_access(wet);
    EXPECT_EQ(at(*dry, 100.0, 200.0), CellClass::ford);
}

}  // namespace
