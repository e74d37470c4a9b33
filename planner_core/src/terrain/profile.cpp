#include "offroad/terrain/profile.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "offroad/common/error.hpp"

namespace offroad::terrain {

namespace {

using map::CellClass;

struct PresetSpeeds {
    double open, forest, scrub, grass, wetland, loose, rock, built, trail, road;
};

VehicleProfile make_preset(std::string name, const PresetSpeeds& s, double max_slope_deg) {
    VehicleProfile p;
    p.name = std::move(name);
    p.speed_kmh.fill(0.0);
    auto set = [&p](CellClass c, double v) { p.speed_kmh[static_cast<std::size_t>(c)] = v; };
    set(CellClass::free, s.open);
    set(CellClass::forest, s.forest);
    set(CellClass::scrub, s.scrub);
    set(CellClass::grass, s.grass);
    set(CellClass::wetland, s.wetland);
    set(CellClass::loose, s.loose);
    set(CellClass::rock, s.rock);
    set(CellClass::built, s.built);
    set(CellClass::trail, s.trail);
    set(CellClass::road, s.road);
    p.max_slope_deg = max_slope_deg;
    return p;
}

}  // namespace

double VehicleProfile::critical_grade() const {
    if (grade.critical_grade_pct > 0.0) return grade.critical_grade_pct / 100.0;
    return std::tan(max_slope_deg * std::numbers::pi / 180.0);
}

double VehicleProfile::grade_factor(double g, double gc) const {
    if (!(gc > 0.0) || !std::isfinite(g)) return 1.0;
    const double r = std::abs(g) / gc;
    const double weight = g >= 0.0 ? 1.0 : grade.downhill_weight;
    return std::max(grade.min_factor, 1.0 - weight * r * r);
}

double VehicleProfile::max_speed_kmh() const {
    double best = 0.0;
    for (int i = 0; i < map::kCellClassCount; ++i)
        if (map::is_traversable(static_cast<CellClass>(i)))
            best = std::max(best, speed_kmh_of(static_cast<CellClass>(i)));
    return best;
}

std::vector<std::string_view> preset_names() {
    return {"car4x4", "tracked", "atv"};
}

VehicleProfile preset(std::string_view name) {
    // km/h; reasoning and sources of the numbers in docs/PROFILE.md ("Presets").
    //                                  open forest scrub grass wetland loose rock built trail road
    // Mapped ways (map::VehicleAccess): car4x4 keeps the defaults (no path, footway, bridleway,
    // cycleway, steps, pedestrian); a tracked vehicle and an ATV may take paths and bridleways.
    if (name == "car4x4") return make_preset("car4x4", {20, 6, 10, 20, 4, 12, 8, 15, 30, 50}, 20.0);
    if (name == "tracked") {
        auto p = make_preset("tracked", {20, 8, 12, 20, 8, 15, 10, 12, 25, 40}, 30.0);
        p.access.closed_highways = {"footway", "cycleway", "steps", "pedestrian"};
        return p;
    }
    if (name == "atv") {
        auto p = make_preset("atv", {25, 10, 12, 25, 6, 15, 10, 15, 35, 45}, 25.0);
        p.access.closed_highways = {"footway", "steps", "pedestrian"};
        return p;
    }
    throw common::InputError("profile \"" + std::string(name) +
                             "\": unknown preset (car4x4, tracked, atv)");
}

const VehicleProfile& default_profile() {
    static const VehicleProfile p = preset("car4x4");
    return p;
}

bool operator==(const GradeSpeed& a, const GradeSpeed& b) {
    return a.critical_grade_pct == b.critical_grade_pct && a.downhill_weight == b.downhill_weight &&
           a.min_factor == b.min_factor;
}
bool operator==(const VehicleProfile& a, const VehicleProfile& b) {
    return a.name == b.name && a.speed_kmh == b.speed_kmh && a.max_slope_deg == b.max_slope_deg &&
           a.grade == b.grade && a.access == b.access;
}

}  // namespace offroad::terrain
