#include "offroad/kinematics/vehicle.hpp"

#include <cmath>
#include <limits>

namespace offroad::kinematics {

std::string_view to_string(VehicleModel m) {
    switch (m) {
        case VehicleModel::bicycle: return "bicycle";
        case VehicleModel::differential: return "diff";
        case VehicleModel::skid: return "skid";
    }
    return "?";
}

double Vehicle::min_turning_radius_m() const {
    if (model == VehicleModel::bicycle) return wheelbase_m / std::tan(max_steer_rad);
    return std::max(0.0, min_radius_m);
}

double Vehicle::max_curvature() const {
    const double r = min_turning_radius_m();
    return r > 0.0 ? 1.0 / r : std::numeric_limits<double>::infinity();
}

}  // namespace offroad::kinematics
