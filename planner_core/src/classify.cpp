#include "offroad/map/classify.hpp"

#include "offroad/map/tag_rules.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>

namespace offroad::map {

namespace {

const std::string* tag(const geo::Tags& tags, const char* key) {
    const auto it = tags.find(key);
    return it == tags.end() ? nullptr : &it->second;
}

/// The first ground rule of the table the tags match (whatever other rule they match too).
std::optional<GroundClass> ground_by_tags(const geo::Tags& tags) {
    for (const auto& r : tag_rules())
        if (r.cls == FeatureClass::ground && r.match(tags)) return r.ground;
    return std::nullopt;
}

bool is_bridge(const geo::Tags& tags) {
    const std::string* v = tag(tags, "bridge");
    return v != nullptr && *v != "no";
}

bool is_tunnel(const geo::Tags& tags) {
    const std::string* v = tag(tags, "tunnel");
    return v != nullptr && *v != "no";
}

/// tunnel=building_passage: a way through a building at ground level (a deck that carves it).
bool is_building_passage(const geo::Tags& tags) {
    const std::string* v = tag(tags, "tunnel");
    return v != nullptr && *v == "building_passage";
}

}  // namespace

int oneway_of(const geo::Tags& tags) {
    if (const std::string* v = tag(tags, "oneway")) {
        if (*v == "yes" || *v == "true" || *v == "1") return 1;
        if (*v == "-1" || *v == "reverse") return -1;
        return 0;  // no, false, 0, reversible, alternating: both directions
    }
    const std::string* h = tag(tags, "highway");
    if (h != nullptr && (*h == "motorway" || *h == "motorway_link" || *h == "trunk_link")) return 1;
    const std::string* j = tag(tags, "junction");
    return j != nullptr && (*j == "roundabout" || *j == "circular") ? 1 : 0;
}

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
        case FeatureClass::rail_motorway:
            return railway_m;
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
    const TagRule* rule = match_tag_rule(tags);
    if (rule == nullptr) return std::nullopt;
    Classification out;
    out.rule = static_cast<int>(rule - tag_rules().data());
    out.cls = rule->cls;
    out.width_m = rule->width != nullptr ? widths.*(rule->width) : widths.default_for(rule->cls);
    if (rule->levels) {
        out.bridge = is_bridge(tags);
        out.tunnel = is_tunnel(tags);
    }
    if (rule->cls == FeatureClass::trail || rule->cls == FeatureClass::road) {
        out.way = way_access_of(tags);
        out.ford = tag(tags, "ford") != nullptr && *tag(tags, "ford") == "yes";
        out.bridge = out.bridge || out.tunnel || out.ford;  // decks like a bridge's
        out.underground = out.tunnel && !is_building_passage(tags);
        out.oneway = oneway_of(tags);
    } else if (rule->cls == FeatureClass::rail_motorway && tag(tags, "highway") != nullptr) {
        out.limited_access = true;
        out.way = way_access_of(tags);
        out.oneway = oneway_of(tags);
    }
    out.ground = rule->ground;
    if (rule->cls == FeatureClass::tree)
        if (const auto* d = tag(tags, "diameter_crown"))
            if (auto dm = parse_width_m(*d)) out.width_m = *dm;
    std::optional<double> own_width;
    if (const auto* w = tag(tags, "width")) own_width = parse_width_m(*w);
    if (!own_width)
        if (const auto* w = tag(tags, "est_width")) own_width = parse_width_m(*w);
    if (own_width) {
        out.width_m = *own_width;
        out.width_tagged = true;
    }
    return out;
}

Classification classify_forced(const geo::Tags& tags, FeatureClass cls,
                               std::optional<double> layer_width_m, const ClassWidths& widths) {
    Classification out;
    out.cls = cls;
    out.width_m = widths.default_for(cls);
    // A forced layer still knows its rivers from its streams when it carries OSM tags.
    if (const auto by_tags = classify_by_tags(tags, widths); by_tags && by_tags->cls == cls)
        out = *by_tags;
    else if (const auto* w = tag(tags, "width"))
        if (auto wm = parse_width_m(*w)) {
            out.width_m = *wm;
            out.width_tagged = true;
        }
    if (cls == FeatureClass::ground) out.ground = ground_by_tags(tags).value_or(GroundClass::open);
    if (cls == FeatureClass::trail || cls == FeatureClass::road) {
        if (is_bridge(tags)) out.bridge = true;
        if (is_tunnel(tags)) out.tunnel = out.bridge = true;
        out.underground = out.tunnel && !is_building_passage(tags);
        out.oneway = oneway_of(tags);
        // The layer says these are trails (or roads): the vehicle's closed highway types do
        // not apply to them, their access tags do.
        out.way = way_access_of(tags);
        out.way.highway.clear();
    }
    if (layer_width_m) {
        out.width_m = *layer_width_m;
        out.width_tagged = true;
    }
    return out;
}

}  // namespace offroad::map
