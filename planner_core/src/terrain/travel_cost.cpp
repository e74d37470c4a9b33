#include "offroad/terrain/travel_cost.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace offroad::terrain {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}

std::string_view to_string(Objective o) { return o == Objective::time ? "time" : "length"; }

TravelCost::TravelCost(const VehicleProfile& profile, Objective objective, const Terrain* terrain,
                       double offroad_factor)
    : profile_(profile), objective_(objective), terrain_(terrain) {
    min_per_m_ = kInf;
    double offroad_cost = -1.0;
    for (int i = 0; i < map::kCellClassCount; ++i) {
        const auto c = static_cast<map::CellClass>(i);
        double cost = kInf;
        if (map::is_traversable(c)) {
            const bool network = c == map::CellClass::trail || c == map::CellClass::road;
            if (objective == Objective::length) {
                cost = network ? 1.0 : std::max(1.0, offroad_factor);
            } else {
                const double v = profile.speed_kmh_of(c);
                cost = v > 0.0 ? 3.6 / v : kInf;
            }
            if (!network && std::isfinite(cost)) {
                if (offroad_cost < 0.0) offroad_cost = cost;
                else if (cost != offroad_cost) uniform_offroad_ = false;
            }
            if (!network && !std::isfinite(cost)) uniform_offroad_ = false;
        }
        per_m_[static_cast<std::size_t>(i)] = cost;
        min_per_m_ = std::min(min_per_m_, cost);
    }
    if (!std::isfinite(min_per_m_)) min_per_m_ = 1.0;
    if (objective == Objective::time && terrain != nullptr) uniform_offroad_ = false;
}

double TravelCost::step(map::CellClass c, geo::XY a_m, geo::XY b_m) const {
    const double per = per_m(c);
    const double len = std::hypot(b_m.x - a_m.x, b_m.y - a_m.y);
    if (!std::isfinite(per) || len <= 0.0) return per * len;
    if (objective_ != Objective::time || terrain_ == nullptr) return per * len;
    const auto za = terrain_->elevation_m(a_m);
    const auto zb = terrain_->elevation_m(b_m);
    if (!za || !zb) return per * len;
    const double grade = (*zb - *za) / len;
    return per * len / profile_.grade_factor(grade);
}

}  // namespace offroad::terrain
