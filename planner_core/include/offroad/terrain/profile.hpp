#pragma once
// VehicleProfile: how fast a vehicle drives on each kind of ground and trail, how steep it may
// climb, and how grade slows it — read from a JSON file or taken from a built-in preset.

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "offroad/map/access.hpp"
#include "offroad/map/classes.hpp"

namespace offroad::terrain {

/// Speed factor along the direction of travel as a function of the grade g = rise / run
/// (signed: > 0 uphill). A wheeled-vehicle function with a critical grade g_c (default
/// tan(max_slope_deg)): uphill f(g) = max(min_factor, 1 - (g / g_c)^2); downhill
/// f(g) = max(min_factor, 1 - downhill_weight (|g| / g_c)^2). So uphill is slower than
/// downhill at the same |g| whenever downhill_weight < 1.
struct GradeSpeed {
    double critical_grade_pct = 0.0;  ///< [0 = tan(max_slope_deg) x 100] g_c in percent (> 0)
    double downhill_weight = 0.5;  ///< [0.5] 0..1: how much a descent slows compared with a climb
    double min_factor = 0.2;       ///< [0.2] 0.05..1: floor of the factor near g_c
};

/// Speeds in km/h per cell class (0 = impassable; blocked classes are always 0): the ground
/// classes (free = open ground, forest, ...) and the two network kinds, trail (highway=track,
/// path, footway, bridleway, cycleway) and road (other highway=*). The ford class's speed is
/// access.ford_kmh (speed_kmh_of reads it; speed_kmh's ford entry is unused and kept 0).
struct VehicleProfile {
    std::string name = "car4x4";
    std::array<double, map::kCellClassCount> speed_kmh{};
    double max_slope_deg = 20.0;  ///< [20] ground steeper than this is blocked
    GradeSpeed grade;
    /// Which mapped ways it may drive: highway types closed to it, access values it may use
    /// (map/access.hpp; defaults car4x4's).
    map::VehicleAccess access;

    double speed_kmh_of(map::CellClass c) const {
        return c == map::CellClass::ford ? access.ford_kmh : speed_kmh[static_cast<std::size_t>(c)];
    }
    /// The grade function above at grade g (rise / run, signed).
    double grade_factor(double grade) const { return grade_factor(grade, critical_grade()); }
    /// The same with g_c given (critical_grade(), computed once by a caller that asks often).
    double grade_factor(double grade, double critical) const;
    /// g_c as a ratio (critical_grade_pct / 100, or tan(max_slope_deg) when that is 0).
    double critical_grade() const;
    /// The largest speed of any traversable class (km/h): the heuristics' bound.
    double max_speed_kmh() const;
};

/// Built-in presets: "car4x4" (the default), "tracked", "atv".
std::vector<std::string_view> preset_names();
/// A preset by name; throws common::InputError listing the names for anything else.
VehicleProfile preset(std::string_view name);
/// The default profile: preset("car4x4").
const VehicleProfile& default_profile();

/// Reads a profile JSON file (schema in docs/PROFILE.md): {"name", "base" (a preset the rest
/// modifies, default car4x4), "speed_kmh": {CLASS: km/h, ...}, "max_slope_deg",
/// "grade": {"critical_grade_pct", "downhill_weight", "min_factor"}, "closed_highways": [highway
/// values], "access_values": [access values]}. Throws common::InputError
/// "FILE: KEY: problem" naming the file and the key for a missing file, bad JSON, an unknown key,
/// a wrong type or a value out of range.
VehicleProfile load_profile(const std::string& path);
/// The same from JSON text; `what` names the source in errors.
VehicleProfile parse_profile(std::string_view json_text, std::string_view what);
/// The profile as JSON text that parse_profile reads back to an equal profile.
std::string to_json(const VehicleProfile& profile);

bool operator==(const GradeSpeed& a, const GradeSpeed& b);
bool operator==(const VehicleProfile& a, const VehicleProfile& b);

}  // namespace offroad::terrain
