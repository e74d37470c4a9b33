#pragma once
// MotionTable: Hybrid A*'s motion primitives (arcs of one length at steer_levels curvatures,
// forwards and, when the vehicle may, backwards), the closed set's resolution, and the cost of
// taking a primitive after another (Nav2 Smac's MotionTable is the model).

#include <vector>

#include "offroad/hybrid/params.hpp"
#include "offroad/kinematics/curves.hpp"

namespace offroad::hybrid {

/// The sizes a search derives from its parameters, the grid cell and the turning radius.
struct Resolution {
    double xy_m = 0.0;     ///< closed-set cell side (HybridParams::xy_resolution_m or auto)
    double bin_rad = 0.0;  ///< heading bin, 2 pi / heading_bins
    double step_m = 0.0;   ///< primitive arc length (HybridParams::step_m or auto)
};

/// Resolution of a search: xy_m = xy_resolution_m, or max(cell_m, auto_xy_resolution_floor_m)
/// when 0; step_m = step_m, or max(auto_step_cells * xy_m, rho_m * bin_rad) when 0.
Resolution resolve(const HybridParams& params, double cell_m, double rho_m);

/// One motion primitive: an arc of the table's step at curvature kappa (1/m, positive = left),
/// driven forwards (dir +1) or backwards (dir -1).
struct Primitive {
    double kappa = 0.0;
    int dir = 1;
};

class MotionTable {
  public:
    /// Primitives for a vehicle of turning radius rho_m (> 0 and finite, else
    /// std::invalid_argument): steer_levels curvatures evenly spaced in [-1/rho, 1/rho] (the
    /// middle one exactly 0), forwards first, then the same backwards when `reverse`; step_m > 0.
    /// clearance_m is the search's clearance (the proximity cost is measured from it).
    MotionTable(const HybridParams& params, double rho_m, double step_m, bool reverse,
                double clearance_m);

    /// In expansion order: every curvature forwards, then (reverse only) every one backwards.
    const std::vector<Primitive>& primitives() const { return primitives_; }
    double step_m() const { return step_m_; }
    double kappa_max() const { return kappa_max_; }
    /// The end pose of primitive p driven from `from` (on the arc: kinematics::advance).
    kinematics::Pose2 end_pose(const kinematics::Pose2& from, const Primitive& p) const {
        return kinematics::advance(from, p.kappa, p.dir * step_m_);
    }
    /// Whether cost() reads the obstacle distance at the end (HybridParams::proximity_m above the
    /// clearance); when false, any end_distance_m may be passed.
    bool uses_proximity() const { return params_.proximity_m > clearance_m_; }
    /// Cost of taking p after a primitive of curvature parent_kappa and direction parent_dir
    /// (0: p leaves the start): step x (reverse_penalty backwards) x (1 + steer_penalty |kappa| /
    /// kappa_max + steer_change_penalty |kappa - parent_kappa| / kappa_max, the last term not
    /// from the start), plus the proximity cost of an end closer than proximity_m to an obstacle
    /// (end_distance_m), plus direction_switch_penalty when the direction changes.
    double cost(const Primitive& p, double parent_kappa, int parent_dir,
                double end_distance_m) const;

  private:
    const HybridParams& params_;
    double kappa_max_ = 0.0;
    double step_m_ = 0.0;
    double clearance_m_ = 0.0;
    std::vector<Primitive> primitives_;
};

}  // namespace offroad::hybrid
