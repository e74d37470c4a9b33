#include "offroad/hybrid/footprint_checker.hpp"

#include <algorithm>
#include <cmath>

#include "offroad/collision/ground_rule.hpp"

namespace offroad::hybrid {

using kinematics::Pose2;

double FootprintChecker::free_run_m(double x_m, double y_m, double d_m, double threshold_m) const {
    // The local grid's distances are exact distances between cell centres (local_grid.cpp), so
    // they change by at most the move plus a cell diagonal between the cells of two points; the
    // run also stays inside the grid (outside counts as blocked).
    const local::LocalGrid& g = grid();
    const double to_edge = std::min(std::min(x_m, g.width * g.cell_m - x_m),
                                    std::min(y_m, g.height * g.cell_m - y_m)) -
                           1e-6;
    const double run = std::min(to_edge, d_m - threshold_m - std::sqrt(2.0) * g.cell_m - 1e-5);
    return run > 0.0 ? run : 0.0;
}

bool FootprintChecker::primitive_free(const Pose2& from, double kappa, double s_m,
                                      Pose2& end) const {
    end = kinematics::advance(from, kappa, s_m);
    const double check_step = collision::sample_step_m(grid().cell_m);
    const int n = std::max(1, static_cast<int>(std::ceil(std::abs(s_m) / check_step - 1e-9)));
    const double spacing_m = std::abs(s_m) / n;
    const double threshold_m = clearance_m() + collision::kDistanceEpsilon_m;
    // The samples i = 1 .. n-1 a free run from a checked one covers are free: skipped.
    for (int i = 1; i < n;) {
        const Pose2 q = kinematics::advance(from, kappa, s_m * i / n);
        const double d = distance_m(q.x_m, q.y_m);
        if (!collision::clears(d, clearance_m())) return false;
        const double skip =
            std::min(static_cast<double>(n), free_run_m(q.x_m, q.y_m, d, threshold_m) / spacing_m);
        i += 1 + static_cast<int>(skip);
    }
    return point_free(end.x_m, end.y_m);
}

bool FootprintChecker::curve_free(const kinematics::Curve& c, double berth_m) const {
    const bool with_berth = berth_m > 0.0;
    const double threshold_m =
        std::max(clearance_m() + collision::kDistanceEpsilon_m, with_berth ? berth_m : 0.0);
    return c.valid && c.visit_skipping(collision::sample_step_m(grid().cell_m),
                                       [&](const kinematics::PathPoint& p) {
                                           const double d = distance_m(p.x_m, p.y_m);
                                           if (!collision::clears(d, clearance_m())) return -1.0;
                                           if (with_berth && d < berth_m) return -1.0;
                                           return free_run_m(p.x_m, p.y_m, d, threshold_m);
                                       });
}

}  // namespace offroad::hybrid
