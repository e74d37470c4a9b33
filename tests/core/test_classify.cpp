// Tests for feature classification from OSM-style tags (offroad/map/classify.hpp).

#include <gtest/gtest.h>

#include <optional>
#include <string>

#include "offroad/map/classify.hpp"

namespace {

using offroad::geo::Tags;
using offroad::map::Classification;
using offroad::map::ClassWidths;
using offroad::map::classify_by_tags;
using offroad::map::classify_forced;
using offroad::map::FeatureClass;
using offroad::map::parse_width_m;

constexpr double kTol = 1e-9;

// Widths that all differ from each other (and from the defaults), so a test can tell which
// default a rule picked.
ClassWidths distinct_widths() {
    ClassWidths w;
    w.trail_m = 2.1;
    w.road_m = 7.2;
    w.river_m = 12.3;
    w.stream_m = 4.4;
    w.water_line_m = 5.5;
    w.tree_crown_m = 8.6;
    w.barrier_m = 0.7;
    w.obstacle_line_m = 1.8;
    w.restricted_line_m = 1.9;
    w.passable_line_m = 2.9;
    return w;
}

void expect_class(const Tags& tags, FeatureClass cls, double width, bool bridge = false,
                  const ClassWidths& widths = {}) {
    const auto c = classify_by_tags(tags, widths);
    ASSERT_TRUE(c.has_value());
    EXPECT_EQ(c->cls, cls);
    EXPECT_NEAR(c->width_m, width, kTol);
    EXPECT_EQ(c->bridge, bridge);
}

}  // namespace

// --- default widths -------------------------------------------------------------------------

TEST(Classify, DefaultWidthsAreTheDocumentedOnes) {
    const ClassWidths w;
    EXPECT_DOUBLE_EQ(w.trail_m, 3.0);
    EXPECT_DOUBLE_EQ(w.road_m, 6.0);
    EXPECT_DOUBLE_EQ(w.river_m, 10.0);
    EXPECT_DOUBLE_EQ(w.stream_m, 3.0);
    EXPECT_DOUBLE_EQ(w.water_line_m, 3.0);
    EXPECT_DOUBLE_EQ(w.tree_crown_m, 6.0);
    EXPECT_DOUBLE_EQ(w.barrier_m, 0.5);
    EXPECT_DOUBLE_EQ(w.obstacle_line_m, 1.0);
}

TEST(Classify, DefaultForEachClass) {
    const ClassWidths w = distinct_widths();
    EXPECT_DOUBLE_EQ(w.default_for(FeatureClass::trail), w.trail_m);
    EXPECT_DOUBLE_EQ(w.default_for(FeatureClass::road), w.road_m);
    EXPECT_DOUBLE_EQ(w.default_for(FeatureClass::obstacle), w.obstacle_line_m);
    EXPECT_DOUBLE_EQ(w.default_for(FeatureClass::water), w.water_line_m);
    EXPECT_DOUBLE_EQ(w.default_for(FeatureClass::tree), w.tree_crown_m);
    EXPECT_DOUBLE_EQ(w.default_for(FeatureClass::restricted), w.restricted_line_m);
    EXPECT_DOUBLE_EQ(w.default_for(FeatureClass::passable), w.passable_line_m);
}

// --- highway ---------------------------------------------------------------------------------

TEST(Classify, HighwayTrailValues) {
    for (const char* v : {"track", "path", "footway", "bridleway", "cycleway"}) {
        SCOPED_TRACE(v);
        expect_class({{"highway", v}}, FeatureClass::trail, 3.0);
    }
}

TEST(Classify, OtherHighwayValuesAreRoads) {
    for (const char* v : {"residential", "trunk", "service", "primary", "unclassified",
                          "tertiary", "steps", "Track", "track "}) {
        SCOPED_TRACE(v);
        expect_class({{"highway", v}}, FeatureClass::road, 6.0);
    }
    // Limited-access roads are barriers to crossing (issue 26), not roads.
    expect_class({{"highway", "motorway"}}, FeatureClass::rail_motorway, 10.0);
    expect_class({{"highway", "motorway_link"}}, FeatureClass::rail_motorway, 5.0);
    expect_class({{"highway", "trunk"}, {"motorroad", "yes"}}, FeatureClass::rail_motorway, 8.0);
    expect_class({{"railway", "rail"}}, FeatureClass::rail_motorway, 3.0);
    expect_class({{"railway", "rail"}, {"bridge", "yes"}}, FeatureClass::rail_motorway, 3.0, true);
    EXPECT_TRUE(classify_by_tags({{"railway", "subway"}, {"tunnel", "yes"}})->tunnel);
}

TEST(Classify, HighwayUsesConfiguredWidths) {
    const ClassWidths w = distinct_widths();
    expect_class({{"highway", "path"}}, FeatureClass::trail, w.trail_m, false, w);
    expect_class({{"highway", "secondary"}}, FeatureClass::road, w.road_m, false, w);
}

// --- water -----------------------------------------------------------------------------------

TEST(Classify, WaterwayRiver) {
    expect_class({{"waterway", "river"}}, FeatureClass::water, 10.0);
    const ClassWidths w = distinct_widths();
    expect_class({{"waterway", "river"}}, FeatureClass::water, w.river_m, false, w);
}

TEST(Classify, WaterwayStreamLike) {
    const ClassWidths w = distinct_widths();
    for (const char* v : {"stream", "canal", "ditch", "drain"}) {
        SCOPED_TRACE(v);
        expect_class({{"waterway", v}}, FeatureClass::water, 3.0);
        expect_class({{"waterway", v}}, FeatureClass::water, w.stream_m, false, w);
    }
}

TEST(Classify, WaterwayRiverbankAndDock) {
    const ClassWidths w = distinct_widths();
    for (const char* v : {"riverbank", "dock"}) {
        SCOPED_TRACE(v);
        expect_class({{"waterway", v}}, FeatureClass::water, w.water_line_m, false, w);
    }
}

TEST(Classify, UnknownWaterwayIsIgnored) {
    EXPECT_FALSE(classify_by_tags({{"waterway", "weir"}}).has_value());
    EXPECT_FALSE(classify_by_tags({{"waterway", "dam"}}).has_value());
    EXPECT_FALSE(classify_by_tags({{"waterway", "River"}}).has_value());
}

TEST(Classify, WaterAreas) {
    const ClassWidths w = distinct_widths();
    expect_class({{"natural", "water"}}, FeatureClass::water, w.water_line_m, false, w);
    expect_class({{"landuse", "reservoir"}}, FeatureClass::water, w.water_line_m, false, w);
    expect_class({{"landuse", "basin"}}, FeatureClass::water, w.water_line_m, false, w);
    expect_class({{"water", "lake"}}, FeatureClass::water, w.water_line_m, false, w);
    expect_class({{"water", "pond"}}, FeatureClass::water, w.water_line_m, false, w);
    expect_class({{"water", "anything"}}, FeatureClass::water, w.water_line_m, false, w);
}

TEST(Classify, OtherNaturalAndLanduseValuesAreIgnored) {
    EXPECT_FALSE(classify_by_tags({{"natural", "peak"}}).has_value());
    EXPECT_FALSE(classify_by_tags({{"natural", "spring"}}).has_value());
    EXPECT_FALSE(classify_by_tags({{"natural", "tree_row"}}).has_value());
    EXPECT_FALSE(classify_by_tags({{"landuse", "conservation"}}).has_value());
    EXPECT_FALSE(classify_by_tags({{"landuse", "cemetery"}}).has_value());
    EXPECT_FALSE(classify_by_tags({{"landuse", "Forest"}}).has_value());  // values are exact
}

// --- buildings -------------------------------------------------------------------------------

TEST(Classify, AnyBuildingIsObstacle) {
    const ClassWidths w = distinct_widths();
    for (const char* v : {"yes", "house", "garage", "shed", "industrial", "ruins"}) {
        SCOPED_TRACE(v);
        expect_class({{"building", v}}, FeatureClass::obstacle, 1.0);
        expect_class({{"building", v}}, FeatureClass::obstacle, w.obstacle_line_m, false, w);
    }
}

TEST(Classify, BuildingNoIsNotABuilding) {
    EXPECT_FALSE(classify_by_tags({{"building", "no"}}).has_value());
    // ...and the other rules still apply.
    expect_class({{"building", "no"}, {"highway", "track"}}, FeatureClass::trail, 3.0);
    expect_class({{"building", "no"}, {"natural", "water"}}, FeatureClass::water, 3.0);
}

// --- trees -----------------------------------------------------------------------------------

TEST(Classify, TreeCrownDiameter) {
    expect_class({{"natural", "tree"}}, FeatureClass::tree, 6.0);
    const ClassWidths w = distinct_widths();
    expect_class({{"natural", "tree"}}, FeatureClass::tree, w.tree_crown_m, false, w);
}

TEST(Classify, TreeDiameterCrownTagOverrides) {
    expect_class({{"natural", "tree"}, {"diameter_crown", "9"}}, FeatureClass::tree, 9.0);
    expect_class({{"natural", "tree"}, {"diameter_crown", "4.5 m"}}, FeatureClass::tree, 4.5);
    // A garbage crown diameter is ignored.
    expect_class({{"natural", "tree"}, {"diameter_crown", "big"}}, FeatureClass::tree, 6.0);
    expect_class({{"natural", "tree"}, {"diameter_crown", "-2"}}, FeatureClass::tree, 6.0);
    // diameter_crown alone (no natural=tree) classifies nothing.
    EXPECT_FALSE(classify_by_tags({{"diameter_crown", "9"}}).has_value());
}

TEST(Classify, TreeWidthTagBeatsDiameterCrown) {
    expect_class({{"natural", "tree"}, {"diameter_crown", "9"}, {"width", "2"}},
                 FeatureClass::tree, 2.0);
}

// --- barriers --------------------------------------------------------------------------------

TEST(Classify, WallAndFence) {
    expect_class({{"barrier", "wall"}}, FeatureClass::obstacle, 0.5);
    expect_class({{"barrier", "fence"}}, FeatureClass::obstacle, 0.5);
    const ClassWidths w = distinct_widths();
    expect_class({{"barrier", "fence"}}, FeatureClass::obstacle, w.barrier_m, false, w);
}

TEST(Classify, OtherBarriersAreIgnored) {
    for (const char* v : {"gate", "bollard", "lift_gate", "kerb", "Wall"}) {
        SCOPED_TRACE(v);
        EXPECT_FALSE(classify_by_tags({{"barrier", v}}).has_value());
    }
    // A gate on a track is still the track.
    expect_class({{"barrier", "gate"}, {"highway", "track"}}, FeatureClass::trail, 3.0);
}

// --- restricted ------------------------------------------------------------------------------

TEST(Classify, ProtectedAreaAndAccessNo) {
    const ClassWidths w = distinct_widths();
    expect_class({{"boundary", "protected_area"}}, FeatureClass::restricted, 1.0);
    expect_class({{"access", "no"}}, FeatureClass::restricted, 1.0);
    expect_class({{"boundary", "protected_area"}}, FeatureClass::restricted,
                 w.restricted_line_m, false, w);
    expect_class({{"access", "no"}}, FeatureClass::restricted, w.restricted_line_m, false, w);
}

TEST(Classify, OtherBoundaryAndAccessAreIgnored) {
    EXPECT_FALSE(classify_by_tags({{"boundary", "administrative"}}).has_value());
    EXPECT_FALSE(classify_by_tags({{"boundary", "national_park"}}).has_value());
    EXPECT_FALSE(classify_by_tags({{"access", "private"}}).has_value());
    EXPECT_FALSE(classify_by_tags({{"access", "yes"}}).has_value());
    // access=private on a track does not restrict it.
    expect_class({{"access", "private"}, {"highway", "track"}}, FeatureClass::trail, 3.0);
}

// --- precedence ------------------------------------------------------------------------------

TEST(Classify, FirstRuleWins) {
    // building beats everything below it.
    expect_class({{"building", "yes"}, {"highway", "residential"}}, FeatureClass::obstacle, 1.0);
    expect_class({{"building", "yes"}, {"barrier", "wall"}}, FeatureClass::obstacle, 1.0);
    expect_class({{"building", "yes"}, {"access", "no"}}, FeatureClass::obstacle, 1.0);
    expect_class({{"building", "yes"}, {"natural", "water"}}, FeatureClass::obstacle, 1.0);
    // barrier beats restricted and highway.
    expect_class({{"barrier", "fence"}, {"access", "no"}}, FeatureClass::obstacle, 0.5);
    expect_class({{"barrier", "wall"}, {"highway", "track"}}, FeatureClass::obstacle, 0.5);
    // restricted beats highway and water; access=no on a highway is the way's access (issue 26:
    // it closes the way for the vehicles it names, it is no wall).
    expect_class({{"access", "no"}, {"highway", "track"}}, FeatureClass::trail, 3.0);
    EXPECT_EQ(classify_by_tags({{"access", "no"}, {"highway", "track"}})->way.motor_access, "no");
    expect_class({{"boundary", "protected_area"}, {"highway", "primary"}},
                 FeatureClass::restricted, 1.0);
    expect_class({{"access", "no"}, {"waterway", "river"}}, FeatureClass::restricted, 1.0);
    // highway beats water and trees.
    expect_class({{"highway", "track"}, {"waterway", "river"}}, FeatureClass::trail, 3.0);
    expect_class({{"highway", "service"}, {"natural", "tree"}}, FeatureClass::road, 6.0);
    // river beats stream-like and water areas; water beats tree.
    expect_class({{"waterway", "river"}, {"natural", "water"}}, FeatureClass::water, 10.0);
    expect_class({{"natural", "tree"}, {"water", "pond"}}, FeatureClass::water, 3.0);
    expect_class({{"landuse", "basin"}, {"natural", "tree"}}, FeatureClass::water, 3.0);
}

// --- width tag -------------------------------------------------------------------------------

TEST(Classify, WidthTagOverridesDefault) {
    expect_class({{"highway", "track"}, {"width", "3"}}, FeatureClass::trail, 3.0);
    expect_class({{"highway", "track"}, {"width", "3.5 m"}}, FeatureClass::trail, 3.5);
    expect_class({{"highway", "track"}, {"width", "2,5"}}, FeatureClass::trail, 2.5);
    expect_class({{"highway", "residential"}, {"width", "4m"}}, FeatureClass::road, 4.0);
    expect_class({{"waterway", "river"}, {"width", "25"}}, FeatureClass::water, 25.0);
    expect_class({{"waterway", "stream"}, {"width", "1.2"}}, FeatureClass::water, 1.2);
    expect_class({{"barrier", "wall"}, {"width", "0.3"}}, FeatureClass::obstacle, 0.3);
    expect_class({{"building", "yes"}, {"width", "12"}}, FeatureClass::obstacle, 12.0);
    expect_class({{"access", "no"}, {"width", "7"}}, FeatureClass::restricted, 7.0);
    expect_class({{"natural", "water"}, {"width", "8"}}, FeatureClass::water, 8.0);
}

TEST(Classify, GarbageWidthTagIsIgnored) {
    for (const char* v : {"wide", "", "m", "-3", "0", "3 metres", "narrow 2", "nan"}) {
        SCOPED_TRACE(v);
        expect_class({{"highway", "track"}, {"width", v}}, FeatureClass::trail, 3.0);
        expect_class({{"waterway", "river"}, {"width", v}}, FeatureClass::water, 10.0);
    }
}

TEST(Classify, WidthTagAloneClassifiesNothing) {
    EXPECT_FALSE(classify_by_tags({{"width", "3"}}).has_value());
}

// --- bridges ---------------------------------------------------------------------------------

TEST(Classify, BridgeOnTrailAndRoad) {
    expect_class({{"highway", "track"}, {"bridge", "yes"}}, FeatureClass::trail, 3.0, true);
    expect_class({{"highway", "primary"}, {"bridge", "yes"}}, FeatureClass::road, 6.0, true);
    expect_class({{"highway", "footway"}, {"bridge", "viaduct"}}, FeatureClass::trail, 3.0,
                 true);
    expect_class({{"highway", "track"}, {"bridge", "no"}}, FeatureClass::trail, 3.0, false);
    expect_class({{"highway", "primary"}, {"bridge", "no"}}, FeatureClass::road, 6.0, false);
    expect_class({{"highway", "track"}}, FeatureClass::trail, 3.0, false);
}

TEST(Classify, BridgeOnlyForTrailsAndRoads) {
    // Water reads levels (an aqueduct is above the ground, a culvert below: map::on_ground), but
    // is no deck.
    expect_class({{"waterway", "river"}, {"bridge", "aqueduct"}}, FeatureClass::water, 10.0,
                 true);
    EXPECT_TRUE(classify_by_tags({{"waterway", "stream"}, {"tunnel", "culvert"}})->tunnel);
    EXPECT_TRUE(classify_by_tags({{"highway", "service"}, {"tunnel", "building_passage"}})->bridge);
    expect_class({{"building", "yes"}, {"bridge", "yes"}}, FeatureClass::obstacle, 1.0, false);
    expect_class({{"access", "no"}, {"highway", "track"}, {"bridge", "yes"}}, FeatureClass::trail,
                 3.0, true);
    EXPECT_FALSE(classify_by_tags({{"bridge", "yes"}}).has_value());
}

// --- unmatched -------------------------------------------------------------------------------

TEST(Classify, UnmatchedTagsGiveNullopt) {
    EXPECT_FALSE(classify_by_tags({}).has_value());
    EXPECT_FALSE(classify_by_tags({{"name", "Somewhere"}}).has_value());
    EXPECT_FALSE(classify_by_tags({{"amenity", "bench"}, {"surface", "gravel"}}).has_value());
    EXPECT_FALSE(classify_by_tags({{"Highway", "track"}}).has_value());  // keys are exact
    EXPECT_FALSE(classify_by_tags({{"natural", "Tree"}}).has_value());
}

// --- classify_forced -------------------------------------------------------------------------

TEST(Classify, ForcedClassIgnoresTagClass) {
    const Classification c = classify_forced({{"highway", "track"}}, FeatureClass::obstacle,
                                             std::nullopt);
    EXPECT_EQ(c.cls, FeatureClass::obstacle);
    EXPECT_NEAR(c.width_m, 1.0, kTol);
    EXPECT_FALSE(c.bridge);

    const Classification d = classify_forced({{"building", "yes"}}, FeatureClass::trail,
                                             std::nullopt);
    EXPECT_EQ(d.cls, FeatureClass::trail);
    EXPECT_NEAR(d.width_m, 3.0, kTol);
}

TEST(Classify, ForcedClassDefaultWidths) {
    const ClassWidths w = distinct_widths();
    for (FeatureClass cls : {FeatureClass::trail, FeatureClass::road, FeatureClass::obstacle,
                             FeatureClass::water, FeatureClass::tree, FeatureClass::restricted,
                             FeatureClass::passable}) {
        SCOPED_TRACE(static_cast<int>(cls));
        const Classification c = classify_forced({}, cls, std::nullopt, w);
        EXPECT_EQ(c.cls, cls);
        EXPECT_NEAR(c.width_m, w.default_for(cls), kTol);
        EXPECT_FALSE(c.bridge);
    }
}

TEST(Classify, ForcedWidthPrecedence) {
    const Tags tags{{"width", "4.5"}, {"name", "x"}};
    // class default < width tag < layer width.
    EXPECT_NEAR(classify_forced({{"name", "x"}}, FeatureClass::obstacle, std::nullopt).width_m,
                1.0, kTol);
    EXPECT_NEAR(classify_forced(tags, FeatureClass::obstacle, std::nullopt).width_m, 4.5, kTol);
    EXPECT_NEAR(classify_forced(tags, FeatureClass::obstacle, 2.25).width_m, 2.25, kTol);
    EXPECT_NEAR(classify_forced({}, FeatureClass::obstacle, 2.25).width_m, 2.25, kTol);
    // The width tag also wins when the tags classify as another class.
    EXPECT_NEAR(classify_forced({{"highway", "track"}, {"width", "4.5"}}, FeatureClass::water,
                                std::nullopt)
                    .width_m,
                4.5, kTol);
    // ...and when they classify as the same class.
    EXPECT_NEAR(classify_forced({{"waterway", "river"}, {"width", "4.5"}}, FeatureClass::water,
                                std::nullopt)
                    .width_m,
                4.5, kTol);
    // Layer width beats a matching tag classification too.
    EXPECT_NEAR(classify_forced({{"waterway", "river"}, {"width", "4.5"}}, FeatureClass::water,
                                20.0)
                    .width_m,
                20.0, kTol);
    // A garbage width tag falls back to the class default.
    EXPECT_NEAR(classify_forced({{"width", "wide"}}, FeatureClass::road, std::nullopt).width_m,
                6.0, kTol);
}

TEST(Classify, ForcedWaterKnowsRiversFromStreams) {
    const Classification s = classify_forced({{"waterway", "stream"}}, FeatureClass::water,
                                             std::nullopt);
    EXPECT_EQ(s.cls, FeatureClass::water);
    EXPECT_NEAR(s.width_m, 3.0, kTol);
    const Classification r = classify_forced({{"waterway", "river"}}, FeatureClass::water,
                                             std::nullopt);
    EXPECT_EQ(r.cls, FeatureClass::water);
    EXPECT_NEAR(r.width_m, 10.0, kTol);

    // With distinct widths, the stream width (not the generic water-line width) is used.
    const ClassWidths w = distinct_widths();
    EXPECT_NEAR(classify_forced({{"waterway", "ditch"}}, FeatureClass::water, std::nullopt, w)
                    .width_m,
                w.stream_m, kTol);
    EXPECT_NEAR(classify_forced({{"waterway", "river"}}, FeatureClass::water, std::nullopt, w)
                    .width_m,
                w.river_m, kTol);
    EXPECT_NEAR(classify_forced({{"name", "lake"}}, FeatureClass::water, std::nullopt, w).width_m,
                w.water_line_m, kTol);
    // A forced tree layer keeps the crown diameter of natural=tree features.
    EXPECT_NEAR(classify_forced({{"natural", "tree"}, {"diameter_crown", "11"}},
                                FeatureClass::tree, std::nullopt)
                    .width_m,
                11.0, kTol);
}

TEST(Classify, ForcedBridge) {
    EXPECT_TRUE(classify_forced({{"bridge", "yes"}}, FeatureClass::trail, std::nullopt).bridge);
    EXPECT_TRUE(classify_forced({{"bridge", "yes"}}, FeatureClass::road, std::nullopt).bridge);
    EXPECT_TRUE(classify_forced({{"highway", "track"}, {"bridge", "yes"}}, FeatureClass::trail,
                                std::nullopt)
                    .bridge);
    EXPECT_FALSE(classify_forced({{"bridge", "no"}}, FeatureClass::trail, std::nullopt).bridge);
    EXPECT_FALSE(classify_forced({}, FeatureClass::road, std::nullopt).bridge);
    EXPECT_FALSE(classify_forced({{"bridge", "yes"}}, FeatureClass::water, std::nullopt).bridge);
    EXPECT_FALSE(
        classify_forced({{"bridge", "yes"}}, FeatureClass::obstacle, std::nullopt).bridge);
    EXPECT_FALSE(classify_forced({{"highway", "track"}, {"bridge", "yes"}}, FeatureClass::water,
                                 std::nullopt)
                     .bridge);
}

// --- parse_width_m ---------------------------------------------------------------------------

TEST(Classify, ParseWidthPlainAndMetres) {
    EXPECT_NEAR(parse_width_m("3").value_or(-1), 3.0, kTol);
    EXPECT_NEAR(parse_width_m("3.5").value_or(-1), 3.5, kTol);
    EXPECT_NEAR(parse_width_m("3.5 m").value_or(-1), 3.5, kTol);
    EXPECT_NEAR(parse_width_m("3,5").value_or(-1), 3.5, kTol);
    EXPECT_NEAR(parse_width_m("2,5 m").value_or(-1), 2.5, kTol);
    EXPECT_NEAR(parse_width_m("4m").value_or(-1), 4.0, kTol);
    EXPECT_NEAR(parse_width_m(" 4 m ").value_or(-1), 4.0, kTol);
    EXPECT_NEAR(parse_width_m("0.25").value_or(-1), 0.25, kTol);
    EXPECT_NEAR(parse_width_m(".5").value_or(-1), 0.5, kTol);
}

TEST(Classify, ParseWidthUnits) {
    EXPECT_NEAR(parse_width_m("1.5 km").value_or(-1), 1500.0, 1e-6);
    EXPECT_NEAR(parse_width_m("2km").value_or(-1), 2000.0, 1e-6);
    EXPECT_NEAR(parse_width_m("10 ft").value_or(-1), 3.048, 1e-9);
    EXPECT_NEAR(parse_width_m("1ft").value_or(-1), 0.3048, 1e-9);
    EXPECT_NEAR(parse_width_m("10'").value_or(-1), 3.048, 1e-9);
}

TEST(Classify, ParseWidthRejectsNonLengths) {
    for (const char* v : {"", " ", "abc", "m", "wide", "-3", "-0.5 m", "0", "0.0", "0 m",
                          "3 metres", "3 mi", "3 cm", "3 m x", "3 m 4", "nan", "inf",
                          "-inf", "3 yd", "km"}) {
        SCOPED_TRACE(v);
        EXPECT_FALSE(parse_width_m(v).has_value());
    }
}

// --- cliffs, hedges and ground cover ----------------------------------------------------------

namespace {

using offroad::map::GroundClass;

void expect_ground(const Tags& tags, GroundClass g) {
    const auto c = classify_by_tags(tags);
    ASSERT_TRUE(c.has_value());
    EXPECT_EQ(c->cls, FeatureClass::ground);
    EXPECT_EQ(c->ground, g);
    EXPECT_FALSE(c->bridge);
}

}  // namespace

TEST(Classify, CliffAndHedgeAreOneMetreObstacles) {
    const ClassWidths defaults;
    EXPECT_DOUBLE_EQ(defaults.cliff_m, 1.0);
    EXPECT_DOUBLE_EQ(defaults.hedge_m, 1.0);
    ClassWidths w = distinct_widths();
    w.cliff_m = 1.3;
    w.hedge_m = 1.7;
    expect_class({{"natural", "cliff"}}, FeatureClass::obstacle, 1.3, false, w);
    expect_class({{"barrier", "hedge"}}, FeatureClass::obstacle, 1.7, false, w);
    expect_class({{"barrier", "hedge"}, {"width", "2.5"}}, FeatureClass::obstacle, 2.5, false, w);
    // Not ground: a hedge is no scrub area.
    EXPECT_EQ(classify_by_tags({{"barrier", "hedge"}})->ground, GroundClass::open);
}

TEST(Classify, EveryGroundRule) {
    expect_ground({{"landuse", "forest"}}, GroundClass::forest);
    expect_ground({{"natural", "wood"}}, GroundClass::forest);
    expect_ground({{"natural", "scrub"}}, GroundClass::scrub);
    expect_ground({{"natural", "heath"}}, GroundClass::scrub);
    for (const char* v : {"meadow", "grass", "farmland", "farmyard"})
        expect_ground({{"landuse", v}}, GroundClass::grass);
    expect_ground({{"natural", "grassland"}}, GroundClass::grass);
    expect_ground({{"natural", "wetland"}}, GroundClass::wetland);
    expect_ground({{"wetland", "marsh"}}, GroundClass::wetland);
    expect_ground({{"wetland", "anything"}}, GroundClass::wetland);
    for (const char* v : {"sand", "beach", "scree", "shingle"})
        expect_ground({{"natural", v}}, GroundClass::loose);
    expect_ground({{"natural", "bare_rock"}}, GroundClass::rock);
    expect_ground({{"natural", "rock"}}, GroundClass::rock);
    for (const char* v : {"residential", "industrial", "commercial"})
        expect_ground({{"landuse", v}}, GroundClass::built);
    // Near misses stay unclassified.
    EXPECT_FALSE(classify_by_tags({{"landuse", "retail"}}).has_value());
    EXPECT_FALSE(classify_by_tags({{"natural", "cliffs"}}).has_value());
    EXPECT_FALSE(classify_by_tags({{"barrier", "hedge_bank"}}).has_value());
}

TEST(Classify, GroundRulesComeAfterEveryBlockingAndNetworkRule) {
    // Restricted wins: a forest tagged access=no stays restricted as before.
    EXPECT_EQ(classify_by_tags({{"landuse", "forest"}, {"access", "no"}})->cls,
              FeatureClass::restricted);
    EXPECT_EQ(classify_by_tags({{"natural", "wood"}, {"boundary", "protected_area"}})->cls,
              FeatureClass::restricted);
    // Water first: natural=wetland carrying water=* is water (blocked), wetland=* on water too.
    EXPECT_EQ(classify_by_tags({{"natural", "wetland"}, {"water", "pond"}})->cls,
              FeatureClass::water);
    EXPECT_EQ(classify_by_tags({{"natural", "water"}, {"wetland", "marsh"}})->cls,
              FeatureClass::water);
    EXPECT_EQ(classify_by_tags({{"landuse", "residential"}, {"building", "yes"}})->cls,
              FeatureClass::obstacle);
    EXPECT_EQ(classify_by_tags({{"landuse", "farmland"}, {"highway", "track"}})->cls,
              FeatureClass::trail);
    EXPECT_EQ(classify_by_tags({{"landuse", "forest"}, {"natural", "tree"}})->cls,
              FeatureClass::tree);
    EXPECT_EQ(classify_by_tags({{"landuse", "forest"}, {"waterway", "stream"}})->cls,
              FeatureClass::water);
    // Cliff and hedge come before the ground rules.
    EXPECT_EQ(classify_by_tags({{"natural", "cliff"}, {"landuse", "forest"}})->cls,
              FeatureClass::obstacle);
    EXPECT_EQ(classify_by_tags({{"barrier", "hedge"}, {"landuse", "farmland"}})->cls,
              FeatureClass::obstacle);
    // The wall/fence rule still comes first (its own width).
    expect_class({{"barrier", "fence"}, {"natural", "cliff"}}, FeatureClass::obstacle, 0.5);
}

TEST(Classify, GroundRulesInTheirOwnOrder) {
    // wetland=* marks wet ground whatever grows on it.
    expect_ground({{"landuse", "meadow"}, {"wetland", "wet_meadow"}}, GroundClass::wetland);
    expect_ground({{"natural", "wood"}, {"wetland", "swamp"}}, GroundClass::wetland);
    // Then forest, scrub, grass, loose, rock, built.
    expect_ground({{"landuse", "forest"}, {"natural", "scrub"}}, GroundClass::forest);
    expect_ground({{"landuse", "grass"}, {"natural", "heath"}}, GroundClass::scrub);
    expect_ground({{"landuse", "meadow"}, {"natural", "sand"}}, GroundClass::grass);
    expect_ground({{"landuse", "residential"}, {"natural", "scree"}}, GroundClass::loose);
    expect_ground({{"landuse", "industrial"}, {"natural", "bare_rock"}}, GroundClass::rock);
}

TEST(Classify, ForcedGroundTakesTheCoverFromTheTags) {
    const Classification none = classify_forced({}, FeatureClass::ground, std::nullopt);
    EXPECT_EQ(none.cls, FeatureClass::ground);
    EXPECT_EQ(none.ground, GroundClass::open);
    EXPECT_EQ(classify_forced({{"natural", "wood"}}, FeatureClass::ground, std::nullopt).ground,
              GroundClass::forest);
    // Other rules the tags match do not hide the cover.
    const Classification b = classify_forced({{"building", "yes"}, {"landuse", "industrial"}},
                                             FeatureClass::ground, std::nullopt);
    EXPECT_EQ(b.cls, FeatureClass::ground);
    EXPECT_EQ(b.ground, GroundClass::built);
    EXPECT_EQ(classify_forced({{"highway", "track"}}, FeatureClass::ground, std::nullopt).ground,
              GroundClass::open);
    // A forced non-ground layer keeps open ground even with ground tags.
    const Classification t = classify_forced({{"landuse", "forest"}}, FeatureClass::trail,
                                             std::nullopt);
    EXPECT_EQ(t.cls, FeatureClass::trail);
    EXPECT_EQ(t.ground, GroundClass::open);
}
