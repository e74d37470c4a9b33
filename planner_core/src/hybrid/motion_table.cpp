#include "offroad/hybrid/motion_table.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace offroad::hybrid {

Resolution resolve(const HybridParams& params, double cell_m, double rho_m) {
    Resolution r;
    r.bin_rad = 2.0 * std::numbers::pi / params.heading_bins;
    r.xy_m = params.xy_resolution_m > 0.0 ? params.xy_resolution_m
                                          : std::max(cell_m, params.auto_xy_resolution_floor_m);
    r.step_m = params.step_m > 0.0 ? params.step_m
                                   : std::max(params.auto_step_cells * r.xy_m, rho_m * r.bin_rad);
    return r;
}

MotionTable::MotionTable(const HybridParams& params, double rho_m, double step_m, bool reverse,
                         double clearance_m)
    : params_(params), step_m_(step_m), clearance_m_(clearance_m) {
    if (!(rho_m > 0.0) || !std::isfinite(rho_m))
        throw std::invalid_argument("MotionTable: the turning radius must be > 0 and finite");
    if (!(step_m > 0.0) || !std::isfinite(step_m))
        throw std::invalid_argument("MotionTable: the step must be > 0 and finite");
    if (params.steer_levels < 3 || params.steer_levels % 2 == 0)
        throw std::invalid_argument("MotionTable: steer_levels must be odd and >= 3");
    kappa_max_ = 1.0 / rho_m;
    // Curvatures: evenly spaced, straight in the middle; directions: forwards, then backwards.
    std::vector<double> kappas;
    const int levels = params.steer_levels;
    for (int i = 0; i < levels; ++i) kappas.push_back(kappa_max_ * (2.0 * i / (levels - 1) - 1.0));
    kappas[static_cast<std::size_t>(levels / 2)] = 0.0;
    for (const int dir : {1, -1}) {
        if (dir < 0 && !reverse) break;
        for (const double kappa : kappas) primitives_.push_back({kappa, dir});
    }
}

double MotionTable::cost(const Primitive& p, double parent_kappa, int parent_dir,
                         double end_distance_m) const {
    double cost = step_m_ * (p.dir < 0 ? params_.reverse_penalty : 1.0);
    double factor = 1.0 + params_.steer_penalty * std::abs(p.kappa) / kappa_max_;
    if (parent_dir != 0)
        factor += params_.steer_change_penalty * std::abs(p.kappa - parent_kappa) / kappa_max_;
    cost *= factor;
    if (uses_proximity()) {
        const double d = end_distance_m;
        if (d < params_.proximity_m)
            cost += step_m_ * params_.proximity_weight * (params_.proximity_m - d) /
                    (params_.proximity_m - clearance_m_);
    }
    if (parent_dir != 0 && parent_dir != p.dir) cost += params_.direction_switch_penalty;
    return cost;
}

}  // namespace offroad::hybrid
