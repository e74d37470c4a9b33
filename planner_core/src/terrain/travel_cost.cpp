#include "offroad/terrain/travel_cost.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace offroad::terrain {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Cost of one level metre of class c: infinity for blocked classes and for classes the profile
/// gives 0 km/h (impassable for this vehicle whatever the objective).
double cost_per_m(map::CellClass c, const VehicleProfile& profile, Objective objective,
                  double offroad_factor) {
    if (!map::is_traversable(c)) return kInf;
    const double v_kmh = profile.speed_kmh_of(c);
    if (!(v_kmh > 0.0)) return kInf;
    if (objective == Objective::length)
        return map::is_network(c) ? 1.0 : std::max(1.0, offroad_factor);
    return 3.6 / v_kmh;  // seconds per metre
}

}  // namespace

std::string_view to_string(Objective o) {
    return o == Objective::time ? "time" : "length";
}

TravelCost::TravelCost(const VehicleProfile& profile, Objective objective, const Terrain* terrain,
                       double offroad_factor)
    : profile_(profile),
      objective_(objective),
      terrain_(terrain),
      critical_grade_(profile.critical_grade()) {
    min_per_m_ = kInf;
    double offroad_cost = -1.0;  // the cost of the first traversable off-road class
    for (int i = 0; i < map::kCellClassCount; ++i) {
        const auto c = static_cast<map::CellClass>(i);
        const double cost = cost_per_m(c, profile, objective, offroad_factor);
        per_m_[static_cast<std::size_t>(i)] = cost;
        min_per_m_ = std::min(min_per_m_, cost);
        if (!map::is_traversable(c) || map::is_network(c)) continue;
        if (!std::isfinite(cost)) {
            uniform_offroad_ = false;  // an off-road class this vehicle cannot enter
        } else if (offroad_cost < 0.0) {
            offroad_cost = cost;
        } else if (cost != offroad_cost) {
            uniform_offroad_ = false;
        }
    }
    if (!std::isfinite(min_per_m_)) min_per_m_ = 1.0;
    // The grade factor is 1 everywhere only when its floor is 1.
    const bool grade_applies = profile.grade.min_factor < 1.0;
    if (objective == Objective::time && terrain != nullptr && grade_applies)
        uniform_offroad_ = false;
}

double TravelCost::step(map::CellClass c, geo::XY a_m, geo::XY b_m) const {
    const double per = per_m(c);
    if (!std::isfinite(per)) return kInf;
    const double len = std::hypot(b_m.x - a_m.x, b_m.y - a_m.y);
    if (!(len > 0.0)) return 0.0;
    if (objective_ != Objective::time || terrain_ == nullptr) return per * len;
    constexpr double kUnknown = std::numeric_limits<double>::quiet_NaN();
    const auto za = terrain_->elevation_m(a_m);
    const auto zb = terrain_->elevation_m(b_m);
    return step_between(per, per, len, za ? *za : kUnknown, zb ? *zb : kUnknown);
}

double TravelCost::step_between(double per_a_per_m, double per_b_per_m, double len_m, double za_m,
                                double zb_m) const {
    // Half the length on each end: with equal ends exactly per x len (scaling by 2 is exact).
    const double base = 0.5 * len_m * (per_a_per_m + per_b_per_m);
    if (objective_ != Objective::time || terrain_ == nullptr || std::isnan(za_m) ||
        std::isnan(zb_m))
        return base;
    return base / profile_.grade_factor((zb_m - za_m) / len_m, critical_grade_);
}

}  // namespace offroad::terrain
