#include "offroad/map/classify.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>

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

/// The ground rules (after every blocking and network rule), first match wins.
/// Wetland comes first: a wetland=* qualifier marks wet ground whatever the vegetation on it
/// (a wet meadow, a swamp forest), and it is the slowest and riskiest cover.
std::optional<GroundClass> ground_by_tags(const geo::Tags& tags) {
    if (tag_is(tags, "natural", {"wetland"}) || tag(tags, "wetland") != nullptr)
        return GroundClass::wetland;
    if (tag_is(tags, "landuse", {"forest"}) || tag_is(tags, "natural", {"wood"}))
        return GroundClass::forest;
    if (tag_is(tags, "natural", {"scrub", "heath"})) return GroundClass::scrub;
    if (tag_is(tags, "landuse", {"meadow", "grass", "farmland", "farmyard"}) ||
        tag_is(tags, "natural", {"grassland"}))
        return GroundClass::grass;
    if (tag_is(tags, "natural", {"sand", "beach", "scree", "shingle"})) return GroundClass::loose;
    if (tag_is(tags, "natural", {"bare_rock", "rock"})) return GroundClass::rock;
    if (tag_is(tags, "landuse", {"residential", "industrial", "commercial"}))
        return GroundClass::built;
    return std::nullopt;
}

bool is_bridge(const geo::Tags& tags) {
    const std::string* v = tag(tags, "bridge");
    return v != nullptr && *v != "no";
}

}  // namespace

double ClassWidths::default_for(FeatureClass c) const {
    switch (c) {
        case FeatureClass::trail:
            return trail_m;
        case FeatureClass::road:
            return road_m;
        case FeatureClass::obstacle:
            return obstacle_line_m;
        case FeatureClass::water:
            return water_line_m;
        case FeatureClass::tree:
            return tree_crown_m;
        case FeatureClass::restricted:
            return restricted_line_m;
        case FeatureClass::passable:
            return passable_line_m;
        case FeatureClass::ground:
            return 1.0;  // unused: only ground polygons are painted
    }
    return 1.0;
}

std::optional<double> parse_width_m(const std::string& value) {
    std::string s;
    for (char ch : value) s.push_back(ch == ',' ? '.' : ch);
    const char* begin = s.c_str();
    char* end = nullptr;
    const double w = std::strtod(begin, &end);
    if (end == begin || !std::isfinite(w) || w <= 0.0) return std::nullopt;
    std::string rest(end);
    std::string unit;
    for (char ch : rest)
        if (!std::isspace(static_cast<unsigned char>(ch))) unit.push_back(ch);
    if (unit.empty() || unit == "m") return w;
    if (unit == "km") return w * 1000.0;
    if (unit == "ft" || unit == "'") return w * 0.3048;
    return std::nullopt;
}

std::optional<Classification> classify_by_tags(const geo::Tags& tags, const ClassWidths& widths) {
    Classification out;
    std::optional<double> own_width;
    if (const auto* w = tag(tags, "width")) own_width = parse_width_m(*w);
    if (!own_width)
        if (const auto* w = tag(tags, "est_width")) own_width = parse_width_m(*w);

    if (tag(tags, "building") != nullptr && !tag_is(tags, "building", {"no"})) {
        out = {FeatureClass::obstacle, widths.obstacle_line_m, false};
    } else if (tag_is(tags, "barrier", {"wall", "fence"})) {
        out = {FeatureClass::obstacle, widths.barrier_m, false};
    } else if (tag_is(tags, "boundary", {"protected_area"}) || tag_is(tags, "access", {"no"})) {
        out = {FeatureClass::restricted, widths.restricted_line_m, false};
    } else if (tag(tags, "highway") != nullptr) {
        const bool trail =
            tag_is(tags, "highway", {"track", "path", "footway", "bridleway", "cycleway"});
        out = trail ? Classification{FeatureClass::trail, widths.trail_m, is_bridge(tags)}
                    : Classification{FeatureClass::road, widths.road_m, is_bridge(tags)};
    } else if (tag_is(tags, "waterway", {"river"})) {
        out = {FeatureClass::water, widths.river_m, false};
    } else if (tag_is(tags, "waterway", {"stream", "canal", "ditch", "drain"})) {
        out = {FeatureClass::water, widths.stream_m, false};
    } else if (tag_is(tags, "waterway", {"riverbank", "dock"}) ||
               tag_is(tags, "natural", {"water"}) ||
               tag_is(tags, "landuse", {"reservoir", "basin"}) || tag(tags, "water") != nullptr) {
        out = {FeatureClass::water, widths.water_line_m, false};
    } else if (tag_is(tags, "natural", {"tree"})) {
        out = {FeatureClass::tree, widths.tree_crown_m, false};
        if (const auto* d = tag(tags, "diameter_crown"))
            if (auto dm = parse_width_m(*d)) out.width_m = *dm;
    } else if (tag_is(tags, "natural", {"cliff"})) {
        out = {FeatureClass::obstacle, widths.cliff_m, false};
    } else if (tag_is(tags, "barrier", {"hedge"})) {
        out = {FeatureClass::obstacle, widths.hedge_m, false};
    } else if (const auto g = ground_by_tags(tags)) {
        out = {FeatureClass::ground, widths.default_for(FeatureClass::ground), false, *g};
    } else {
        return std::nullopt;
    }
    if (own_width) {
        out.width_m = *own_width;
        out.width_tagged = true;
    }
    return out;
}

Classification classify_forced(const geo::Tags& tags, FeatureClass cls,
                               std::optional<double> layer_width_m, const ClassWidths& widths) {
    Classification out{cls, widths.default_for(cls), false};
    // A forced layer still knows its rivers from its streams when it carries OSM tags.
    if (const auto by_tags = classify_by_tags(tags, widths); by_tags && by_tags->cls == cls)
        out = *by_tags;
    else if (const auto* w = tag(tags, "width"))
        if (auto wm = parse_width_m(*w)) {
            out.width_m = *wm;
            out.width_tagged = true;
        }
    if (cls == FeatureClass::ground) out.ground = ground_by_tags(tags).value_or(GroundClass::open);
    if (cls == FeatureClass::trail || cls == FeatureClass::road)
        if (const auto* b = tag(tags, "bridge"); b != nullptr && *b != "no") out.bridge = true;
    if (layer_width_m) {
        out.width_m = *layer_width_m;
        out.width_tagged = true;
    }
    return out;
}

}  // namespace offroad::map
