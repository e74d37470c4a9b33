#pragma once
// FootprintChecker: how Hybrid A* asks the collision module (collision::LocalChecker) whether its
// vehicle disc keeps the clearance at a pose, along a motion primitive and along an analytic curve.

#include "offroad/collision/checker.hpp"
#include "offroad/kinematics/curves.hpp"
#include "offroad/local/local_grid.hpp"

namespace offroad::hybrid {

/// The vehicle is a disc of radius clearance_m around its reference point; a point is free when
/// its local-grid cell clears the clearance by the one threshold rule (collision::clears:
/// distance > clearance + 1e-4 m; outside the grid is blocked). Curves are checked at points
/// collision::sample_step_m(cell) = min(0.1 cell, 0.1 m) apart in arc length (the ground rule,
/// collision/ground_rule.hpp: between two clear samples the curve keeps the clearance within
/// collision::kSampleTolerance_m). Samples that the distance of a checked one proves free (the
/// local grid's distances are exact, so they change by at most the distance moved plus a cell
/// diagonal) are skipped, which gives the same answers.
class FootprintChecker {
  public:
    FootprintChecker(const local::LocalGrid& grid, double clearance_m)
        : checker_(grid, clearance_m) {}

    /// Whether the disc at (x, y) (local metres) keeps the clearance.
    bool point_free(double x_m, double y_m) const { return checker_.point_free(x_m, y_m); }
    /// The stored obstacle distance at (x, y), metres (0 outside the grid).
    double distance_m(double x_m, double y_m) const { return checker_.distance_m(x_m, y_m); }
    /// The arc of curvature kappa (1/m) and signed length s_m (negative = backwards) from `from`:
    /// `end` receives its end pose; true when its sampled points after `from` (the end included)
    /// are free. `from` itself is not checked (it is a state the search already holds).
    bool primitive_free(const kinematics::Pose2& from, double kappa, double s_m,
                        kinematics::Pose2& end) const;
    /// Whether the curve is valid and every sampled point of it (both ends included) is free and,
    /// when berth_m > 0, has a stored distance >= berth_m.
    bool curve_free(const kinematics::Curve& c, double berth_m) const;

    const local::LocalGrid& grid() const { return checker_.grid(); }
    double clearance_m() const { return checker_.clearance_m(); }

  private:
    /// Metres of path after the point (x, y), whose stored distance is d_m, along which every
    /// point is inside the grid with a stored distance certainly above threshold_m (0 when
    /// none): the samples in it are skipped, so the sampled checks give the answer of checking
    /// every sample, faster.
    double free_run_m(double x_m, double y_m, double d_m, double threshold_m) const;

    collision::LocalChecker checker_;
};

}  // namespace offroad::hybrid
