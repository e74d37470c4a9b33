// Mapped ways and their vehicles (issue 26 points 4 and 6), on the hand-written OSM files of
// tests/data/osm/ (make_osm.py): which highway types and access tags a profile drives
// (map/access.hpp), and the slope under a mapped way (map/way_grade.hpp): a road across a
// hillside steeper than the limit is driven, a path the car may not take is not, a track
// straight up the hillside is closed, a bridge over a gorge keeps its end nodes' grade.

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "offroad/common/diagnostics.hpp"
#include "offroad/common/error.hpp"
#include "offroad/geo/raster.hpp"
#include "offroad/map/access.hpp"
#include "offroad/map/map_builder.hpp"
#include "offroad/map/way_grade.hpp"
#include "offroad/planner/planner.hpp"
#include "offroad/terrain/profile.hpp"
#include "offroad/terrain/terrain.hpp"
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
