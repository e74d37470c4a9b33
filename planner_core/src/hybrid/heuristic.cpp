#include "offroad/hybrid/heuristic.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "offroad/hybrid/cost_model.hpp"

namespace offroad::hybrid {

using kinematics::Pose2;

Heuristic::Heuristic(const local::LocalGrid& grid, double clearance_m, const Pose2& goal,
                     double rho_m, bool reverse, const CostModel* cost)
    : grid_(grid), goal_(goal), rho_m_(rho_m), reverse_(reverse) {
    if (cost != nullptr) {
        costed_ = true;
        curve_factor_ = cost->min_per_m();
    }
    holo_ = HolonomicField(grid, clearance_m, cell_of(goal.x_m, goal.y_m), cost);
}

int Heuristic::cell_of(double x_m, double y_m) const {
    if (!grid_.contains(x_m, y_m)) return -1;
    const int i = std::min(grid_.width - 1, static_cast<int>(x_m / grid_.cell_m));
    const int j = std::min(grid_.height - 1, static_cast<int>(y_m / grid_.cell_m));
    return j * grid_.width + i;
}

double Heuristic::operator()(const Pose2& p) {
    const int c = cell_of(p.x_m, p.y_m);
    if (c < 0) return std::numeric_limits<double>::infinity();
    const double holo = static_cast<double>(holo_.at(c));
    if (!std::isfinite(holo)) return holo;
    const double nonholo = reverse_ ? kinematics::reeds_shepp_length(p, goal_, rho_m_)
                                    : kinematics::dubins_length(p, goal_, rho_m_);
    return std::max(holo, costed_ ? nonholo * curve_factor_ : nonholo);
}

}  // namespace offroad::hybrid
