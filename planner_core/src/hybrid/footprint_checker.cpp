#include "offroad/hybrid/footprint_checker.hpp"

#include <algorithm>
#include <cmath>

#include "offroad/collision/ground_rule.hpp"

namespace offroad::hybrid {

using kinematics::Pose2;

bool FootprintChecker::primitive_free(const Pose2& from, double kappa, double s_m,
                                      Pose2& end) const {
    end = kinematics::advance(from, kappa, s_m);
    const double check_step = collision::sample_step_m(grid().cell_m);
    const int n = std::max(1, static_cast<int>(std::ceil(std::abs(s_m) / check_step - 1e-9)));
    for (int i = 1; i < n; ++i) {
        const Pose2 q = kinematics::advance(from, kappa, s_m * i / n);
        if (!point_free(q.x_m, q.y_m)) return false;
    }
    return point_free(end.x_m, end.y_m);
}

bool FootprintChecker::curve_free(const kinematics::Curve& c, double berth_m) const {
    return c.valid &&
           c.visit(collision::sample_step_m(grid().cell_m), [&](const kinematics::PathPoint& p) {
               if (!point_free(p.x_m, p.y_m)) return false;
               return !(berth_m > 0.0) || distance_m(p.x_m, p.y_m) >= berth_m;
           });
}

}  // namespace offroad::hybrid
