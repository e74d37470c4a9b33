#include "offroad/map/tag_rules.hpp"

#include <array>
#include <cstdio>
#include <initializer_list>

#include "offroad/map/classify.hpp"

namespace offroad::map {

namespace {

const std::string* tag(const geo::Tags& tags, const char* key) {
    const auto it = tags.find(key);
    return it == tags.end() ? nullptr : &it->second;
}

bool tag_is(const geo::Tags& tags, const char* key, std::initializer_list<const char*> values) {
    const std::string* v = tag(tags, key);
    if (v == nullptr) return false;
    for (const char* candidate : values)
        if (*v == candidate) return true;
    return false;
}

constexpr std::array<ClassEffect, kFeatureClassCount> kEffects{{
    {FeatureClass::trail, false, false, 2,
     "trail cells (not blocking), the trail network; on a bridge, at a level crossing or in a "
     "`tunnel=building_passage` a deck that carves water, rails and motorways (a passage's also "
     "buildings); in any other tunnel underground: not painted, a sealed line of the network "
     "that joins the surface only at its end nodes"},
    {FeatureClass::road, false, false, 1,
     "road cells (not blocking), the network; a deck like a trail's on a bridge, at a level "
     "crossing, in a building passage or where it meets a limited-access road at a shared node; "
     "underground in a tunnel like a trail"},
    {FeatureClass::obstacle, true, false, 5, "blocks"},
    {FeatureClass::water, true, false, 4,
     "blocks (a bridge's deck carves it); not painted in a culvert or tunnel"},
    {FeatureClass::tree, true, false, 3, "blocks"},
    {FeatureClass::restricted, true, false, 9, "blocks, painted last (wins over everything)"},
    {FeatureClass::passable, false, true, 8,
     "clears obstacle, water, tree and steep cells wholly inside it"},
    {FeatureClass::ground, false, false, 0, "ground of its cover (the profile's speed)"},
    {FeatureClass::rail_motorway, true, false, 6,
     "blocks as barrier cells, crossed only over it on a bridge, under it in a tunnel or at a "
     "`railway=level_crossing` node it shares with a highway (or a junction deck where a way "
     "shares a node with it); not painted on a bridge or in a "
     "tunnel. A road of them is driven along by a profile with `limited_access_roads` (none of "
     "the presets): a sealed line of the network, one way as `oneway` says (implied on "
     "motorways and links), entered only at nodes shared with ways it drives"},
}};

// The rules, in the order they are tried.
bool building(const geo::Tags& t) {
    return tag(t, "building") != nullptr && !tag_is(t, "building", {"no"});
}
bool wall_or_fence(const geo::Tags& t) {
    return tag_is(t, "barrier", {"wall", "fence"});
}
bool keep_out(const geo::Tags& t) {
    return tag_is(t, "boundary", {"protected_area"}) ||
           (tag_is(t, "access", {"no"}) && tag(t, "highway") == nullptr);
}
bool railway(const geo::Tags& t) {
    return tag_is(t, "railway", {"rail", "light_rail", "narrow_gauge", "subway"});
}
bool motorway(const geo::Tags& t) {
    return tag_is(t, "highway", {"motorway"});
}
bool motorway_link(const geo::Tags& t) {
    return tag_is(t, "highway", {"motorway_link"}) ||
           (tag_is(t, "highway", {"trunk_link"}) && tag_is(t, "motorroad", {"yes"}));
}
bool motorroad(const geo::Tags& t) {
    return tag_is(t, "highway", {"trunk"}) && tag_is(t, "motorroad", {"yes"});
}
bool trail_way(const geo::Tags& t) {
    return tag_is(t, "highway", {"track", "path", "footway", "bridleway", "cycleway"});
}
bool road_way(const geo::Tags& t) {
    return tag(t, "highway") != nullptr;
}
bool river(const geo::Tags& t) {
    return tag_is(t, "waterway", {"river"});
}
bool stream(const geo::Tags& t) {
    return tag_is(t, "waterway", {"stream", "canal", "ditch", "drain"});
}
bool water_area(const geo::Tags& t) {
    return tag_is(t, "waterway", {"riverbank", "dock"}) || tag_is(t, "natural", {"water"}) ||
           tag_is(t, "landuse", {"reservoir", "basin"}) || tag(t, "water") != nullptr;
}
bool tree(const geo::Tags& t) {
    return tag_is(t, "natural", {"tree"});
}
bool cliff(const geo::Tags& t) {
    return tag_is(t, "natural", {"cliff"});
}
bool hedge(const geo::Tags& t) {
    return tag_is(t, "barrier", {"hedge"});
}
// Ground: wetland first (a wetland=* qualifier marks wet ground whatever grows on it, and it is
// the slowest and riskiest cover).
bool wetland(const geo::Tags& t) {
    return tag_is(t, "natural", {"wetland"}) || tag(t, "wetland") != nullptr;
}
bool forest(const geo::Tags& t) {
    return tag_is(t, "landuse", {"forest"}) || tag_is(t, "natural", {"wood"});
}
bool scrub(const geo::Tags& t) {
    return tag_is(t, "natural", {"scrub", "heath"});
}
bool grass(const geo::Tags& t) {
    return tag_is(t, "landuse", {"meadow", "grass", "farmland", "farmyard"}) ||
           tag_is(t, "natural", {"grassland"});
}
bool loose(const geo::Tags& t) {
    return tag_is(t, "natural", {"sand", "beach", "scree", "shingle"});
}
bool rock(const geo::Tags& t) {
    return tag_is(t, "natural", {"bare_rock", "rock"});
}
bool built(const geo::Tags& t) {
    return tag_is(t, "landuse", {"residential", "industrial", "commercial"});
}

constexpr std::string_view kPolygons = "— (polygons only)";

const std::array<TagRule, 22> kRules{{
    {"`building=*` (not `no`)", building, FeatureClass::obstacle, &ClassWidths::obstacle_line_m,
     "lines, points"},
    {"`barrier=wall\\|fence`", wall_or_fence, FeatureClass::obstacle, &ClassWidths::barrier_m, ""},
    {"`railway=rail\\|light_rail\\|narrow_gauge\\|subway`", railway, FeatureClass::rail_motorway,
     &ClassWidths::railway_m, "", GroundClass::open, true},
    {"`highway=motorway`", motorway, FeatureClass::rail_motorway, &ClassWidths::motorway_m,
     "carriageway", GroundClass::open, true},
    {"`highway=motorway_link`, `highway=trunk_link` + `motorroad=yes`", motorway_link,
     FeatureClass::rail_motorway, &ClassWidths::motorway_link_m, "", GroundClass::open, true},
    {"`highway=trunk` + `motorroad=yes`", motorroad, FeatureClass::rail_motorway,
     &ClassWidths::motorroad_m, "carriageway", GroundClass::open, true},
    {"`boundary=protected_area`, `access=no` (not on a `highway`)", keep_out,
     FeatureClass::restricted, &ClassWidths::restricted_line_m, ""},
    {"`highway=track\\|path\\|footway\\|bridleway\\|cycleway`", trail_way, FeatureClass::trail,
     &ClassWidths::trail_m, "surface", GroundClass::open, true},
    {"other `highway=*`", road_way, FeatureClass::road, &ClassWidths::road_m, "surface",
     GroundClass::open, true},
    {"`waterway=river`", river, FeatureClass::water, &ClassWidths::river_m, "", GroundClass::open,
     true},
    {"`waterway=stream\\|canal\\|ditch\\|drain`", stream, FeatureClass::water,
     &ClassWidths::stream_m, "", GroundClass::open, true},
    {"`waterway=riverbank\\|dock`, `natural=water`, `landuse=reservoir\\|basin`, `water=*`",
     water_area, FeatureClass::water, &ClassWidths::water_line_m, "lines, points",
     GroundClass::open, true},
    {"`natural=tree`", tree, FeatureClass::tree, &ClassWidths::tree_crown_m,
     "crown (`diameter_crown` wins)"},
    {"`natural=cliff`", cliff, FeatureClass::obstacle, &ClassWidths::cliff_m, ""},
    {"`barrier=hedge`", hedge, FeatureClass::obstacle, &ClassWidths::hedge_m, ""},
    {"`natural=wetland`, `wetland=*`", wetland, FeatureClass::ground, nullptr, kPolygons,
     GroundClass::wetland},
    {"`landuse=forest`, `natural=wood`", forest, FeatureClass::ground, nullptr, kPolygons,
     GroundClass::forest},
    {"`natural=scrub\\|heath`", scrub, FeatureClass::ground, nullptr, kPolygons,
     GroundClass::scrub},
    {"`landuse=meadow\\|grass\\|farmland\\|farmyard`, `natural=grassland`", grass,
     FeatureClass::ground, nullptr, kPolygons, GroundClass::grass},
    {"`natural=sand\\|beach\\|scree\\|shingle`", loose, FeatureClass::ground, nullptr, kPolygons,
     GroundClass::loose},
    {"`natural=bare_rock\\|rock`", rock, FeatureClass::ground, nullptr, kPolygons,
     GroundClass::rock},
    {"`landuse=residential\\|industrial\\|commercial`", built, FeatureClass::ground, nullptr,
     kPolygons, GroundClass::built},
}};

}  // namespace

std::span<const ClassEffect> class_effects() {
    return kEffects;
}

const ClassEffect& effect_of(FeatureClass c) {
    return kEffects[static_cast<std::size_t>(c)];
}

CellClass painted_cell(FeatureClass c, GroundClass ground) {
    switch (c) {
        case FeatureClass::trail:
            return CellClass::trail;
        case FeatureClass::road:
            return CellClass::road;
        case FeatureClass::obstacle:
            return CellClass::obstacle;
        case FeatureClass::water:
            return CellClass::water;
        case FeatureClass::tree:
            return CellClass::tree;
        case FeatureClass::restricted:
            return CellClass::restricted;
        case FeatureClass::passable:
            return CellClass::free;
        case FeatureClass::ground:
            return ground_cell(ground);
        case FeatureClass::rail_motorway:
            return CellClass::obstacle;
    }
    return CellClass::obstacle;
}

bool carves(FeatureClass carver_cls, bool carver_is_bridge, bool carver_is_tunnel,
            FeatureClass blocker) {
    if ((carver_is_bridge || carver_is_tunnel) &&
        (carver_cls == FeatureClass::trail || carver_cls == FeatureClass::road))
        return blocker == FeatureClass::water || blocker == FeatureClass::rail_motorway ||
               (carver_is_tunnel && blocker == FeatureClass::obstacle);
    if (!effect_of(carver_cls).carves) return false;
    return blocker == FeatureClass::obstacle || blocker == FeatureClass::water ||
           blocker == FeatureClass::tree;
}

bool on_ground(FeatureClass cls, bool bridge, bool tunnel) {
    const bool above_or_below = bridge || tunnel;
    return !(above_or_below && (cls == FeatureClass::water || cls == FeatureClass::rail_motorway));
}

std::span<const TagRule> tag_rules() {
    return kRules;
}

const TagRule* match_tag_rule(const geo::Tags& tags) {
    for (const auto& r : kRules)
        if (r.match(tags)) return &r;
    return nullptr;
}

std::string tag_rules_markdown() {
    const ClassWidths defaults;
    std::string out =
        "| tags (first match wins) | class | default line/point width | on the map |\n"
        "|---|---|---|---|\n";
    for (const auto& r : kRules) {
        out.append("| ").append(r.tags).append(" | ").append(to_string(r.cls));
        if (r.cls == FeatureClass::ground) out.append(" ").append(to_string(r.ground));
        out.append(" | ");
        if (r.width != nullptr) {
            char buf[32];
            std::snprintf(buf, sizeof buf, "%g m", defaults.*r.width);
            out.append(buf);
            if (!r.width_text.empty()) out.append(" ");
        }
        out.append(r.width_text).append(" | ").append(effect_of(r.cls).summary).append(" |\n");
    }
    return out;
}

}  // namespace offroad::map
