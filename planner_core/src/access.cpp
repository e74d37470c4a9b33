#include "offroad/map/access.hpp"

#include <algorithm>

namespace offroad::map {

namespace {

const std::string* tag(const geo::Tags& tags, const char* key) {
    const auto it = tags.find(key);
    return it == tags.end() ? nullptr : &it->second;
}

bool grants(const std::string* v) {
    return v != nullptr && (*v == "yes" || *v == "designated" || *v == "permissive");
}

bool contains(const std::vector<std::string>& list, std::string_view v) {
    return std::find(list.begin(), list.end(), v) != list.end();
}

}  // namespace

WayAccess way_access_of(const geo::Tags& tags) {
    WayAccess w;
    if (const auto* h = tag(tags, "highway")) w.highway = *h;
    // Most specific first.
    for (const char* key : {"motorcar", "motor_vehicle", "vehicle", "access"}) {
        if (const auto* v = tag(tags, key)) {
            w.motor_access = *v;
            w.motor_explicit =
                std::string_view(key) == "motorcar" || std::string_view(key) == "motor_vehicle";
            break;
        }
    }
    w.agricultural = grants(tag(tags, "agricultural"));
    w.forestry = grants(tag(tags, "forestry"));
    return w;
}

bool open_for(const WayAccess& way, const VehicleAccess& vehicle) {
    const bool tagged_for_work =
        (way.agricultural && contains(vehicle.access_values, "agricultural")) ||
        (way.forestry && contains(vehicle.access_values, "forestry"));
    if (contains(vehicle.closed_highways, way.highway)) {
        // Only an explicit word for motor vehicles opens a path or a footway.
        return way.motor_explicit && way.motor_access != "agricultural" &&
               way.motor_access != "forestry" && contains(vehicle.access_values, way.motor_access);
    }
    if (way.motor_access.empty()) return true;
    return contains(vehicle.access_values, way.motor_access) || tagged_for_work;
}

bool closes(const BarrierNode& barrier, const VehicleAccess& vehicle) {
    static const std::vector<std::string> kClosing = {
        "bollard", "cycle_barrier",      "block",
        "chain",   "jersey_barrier",     "kissing_gate",
        "stile",   "turnstile",          "full-height_turnstile",
        "log",     "motorcycle_barrier", "bar"};
    const WayAccess& a = barrier.access;
    if (contains(kClosing, barrier.kind))
        return !(a.motor_explicit && contains(vehicle.access_values, a.motor_access));
    if (barrier.locked) return true;
    return !a.motor_access.empty() && !contains(vehicle.access_values, a.motor_access);
}

bool operator==(const VehicleAccess& a, const VehicleAccess& b) {
    return a.closed_highways == b.closed_highways && a.access_values == b.access_values &&
           a.ford_kmh == b.ford_kmh && a.limited_access_roads == b.limited_access_roads;
}

}  // namespace offroad::map
