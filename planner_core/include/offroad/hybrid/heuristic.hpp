#pragma once
// Heuristic: Hybrid A*'s cost-to-go estimate, the larger of the obstacle-aware holonomic distance
// (HolonomicField) and the obstacle-free non-holonomic curve length (Dubins or Reeds–Shepp).

#include "offroad/hybrid/holonomic.hpp"
#include "offroad/kinematics/curves.hpp"
#include "offroad/local/local_grid.hpp"

namespace offroad::hybrid {

/// h(p) = max(HolonomicField distance from p's cell to the goal's cell, length of the shortest
/// Reeds–Shepp (reverse) or Dubins (forward only) curve from p to the goal at rho_m, obstacles
/// ignored); +infinity when p is outside the grid or its cell is not connected to the goal's
/// through cells that clear the clearance.
/// The curve term never exceeds the length of any drivable path; the holonomic term is an
/// 8-connected cell distance, which can exceed the straight line between the two points by the
/// octile excess (up to about 8 %) plus half a cell diagonal at each end, so h is admissible only
/// up to that excess on open ground (the search does not rely on strict admissibility: it keeps
/// the first path that an analytic shot completes).
/// With a CostModel (a non-uniform travel cost) h is in the model's unit: max(the holonomic
/// field's cheapest cell path by per-cell costs, curve length x CostModel::min_per_m()); the curve
/// term stays a lower bound (no metre costs less than min_per_m), the holonomic term is the same
/// cell-path approximation as for lengths (and ignores the grade, which only raises costs).
/// Cost: the holonomic field is settled lazily (only as far from the goal as asked); O(cells)
/// memory from construction on.
class Heuristic {
  public:
    /// `cost` (may be null: lengths) is not owned and must outlive the heuristic.
    Heuristic(const local::LocalGrid& grid, double clearance_m, const kinematics::Pose2& goal,
              double rho_m, bool reverse, const CostModel* cost = nullptr);

    /// h(p), metres (see the class comment).
    double operator()(const kinematics::Pose2& p);
    /// The cell index (j * width + i) containing a local point; -1 outside the grid.
    int cell_of(double x_m, double y_m) const;
    /// The holonomic term alone (its settled() tells how much of the grid it touched).
    const HolonomicField& holonomic() const { return holo_; }

  private:
    const local::LocalGrid& grid_;
    kinematics::Pose2 goal_;
    double rho_m_;
    bool reverse_;
    double curve_factor_ = 1.0;  ///< CostModel::min_per_m() with a cost model
    bool costed_ = false;
    HolonomicField holo_;
};

}  // namespace offroad::hybrid
