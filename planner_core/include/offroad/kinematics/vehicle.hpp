#pragma once
// Vehicle: the kinematic model the route must respect (paper §3.5, eq. 2) and the clearance its
// body needs.

#include <string_view>

namespace offroad::kinematics {

/// How the vehicle steers.
enum class VehicleModel {
    bicycle,       ///< Ackermann / bicycle: rho_min = wheelbase / tan(max steer)
    differential,  ///< differential drive: rho_min = min_radius_m (0: turns on the spot)
    skid,          ///< skid-steer: as differential
};
std::string_view to_string(VehicleModel m);

/// Vehicle parameters. Defaults in brackets (the documented default vehicle).
struct Vehicle {
    VehicleModel model = VehicleModel::bicycle;  ///< [bicycle]
    double wheelbase_m = 2.5;                     ///< [2.5] bicycle only (0.5..10)
    double max_steer_rad = 0.5235987755982988;    ///< [30 deg] bicycle only (5..60 deg)
    double min_radius_m = 0.0;                    ///< [0] differential/skid (0 = turn on the spot)
    double width_m = 1.8;                         ///< [1.8] body width (0.3..5)
    double margin_m = 0.3;                        ///< [0.3] safety margin each side (0..2)
    bool reverse = false;                         ///< [false] may it drive backwards

    /// rho_min in metres: l / tan(phi_max) for a bicycle (4.33 m by default), else min_radius_m.
    double min_turning_radius_m() const;
    /// Required clearance from any obstacle: width/2 + margin (1.2 m by default).
    double clearance_m() const { return width_m / 2.0 + margin_m; }
    /// Maximum curvature 1/rho_min (infinity when it turns on the spot).
    double max_curvature() const;
    /// True when it may turn on the spot (rho_min == 0).
    bool turns_on_spot() const { return min_turning_radius_m() <= 0.0; }
};

}  // namespace offroad::kinematics
