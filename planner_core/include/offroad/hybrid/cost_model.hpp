#pragma once
// CostModel: Hybrid A*'s view of the planner's objective (terrain::TravelCost) on one LocalGrid —
// whether it is uniform there (then the search is today's length search), the cost of arcs,
// curves and paths by TravelCost::step, and the per-cell costs of the holonomic heuristic.

#include <array>
#include <cstddef>
#include <vector>

#include "offroad/kinematics/curves.hpp"
#include "offroad/local/local_grid.hpp"
#include "offroad/search/cost_search.hpp"
#include "offroad/terrain/travel_cost.hpp"

namespace offroad::hybrid {

/// How a CostModel prices trail and road cells.
enum class NetworkPricing {
    at_speed,  ///< at their own speed (the true cost: the smoother's refusals, reports)
    /// as open ground (search::leg_class, as the off-road legs price them): the corner search,
    /// which shapes corners while following the network is the trail stage's work; a slice of
    /// open ground crossed by a trail stays uniform (today's length search, as fast as before)
    as_open,
};

/// Travel cost on a local grid. Costs are in TravelCost's unit (seconds for the time objective,
/// metres for the length objective).
/// - Uniform (uniform()): no grade applies (length objective, or no terrain) and every
///   traversable class present in the grid (LocalGrid::cls; open ground when it is empty) costs
///   the same per metre. Then the cheapest path is the shortest one and Hybrid A* runs exactly its
///   length search (TravelCost::uniform_offroad() is map-wide; this looks only at the slice, so a
///   slice of open ground on a map with forests elsewhere is still searched by length).
/// - A stretch of arc is costed in chords at most half a cell long: each chord costs
///   TravelCost::step(class of the cell at its midpoint, its ends in planning metres) x (arc
///   length / chord length), so on level ground of one class an arc costs per_m x its length
///   exactly, and the grade (time objective with terrain) is that of each chord.
class CostModel {
  public:
    /// `cost` is not owned and must outlive the model; so must `grid`.
    CostModel(const local::LocalGrid& grid, const terrain::TravelCost& cost,
              NetworkPricing network = NetworkPricing::at_speed);

    bool uniform() const { return uniform_; }
    const terrain::TravelCost& travel_cost() const { return cost_; }
    /// The least per-metre cost of the traversable classes present in the grid (never below
    /// TravelCost::min_per_m(), grade factors are <= 1): the heuristic's factor on curve lengths.
    double min_per_m() const { return min_per_m_; }
    /// Per-metre cost of cell k's class on level ground (+infinity for blocked classes).
    double per_m(std::size_t cell) const {
        return per_m_[static_cast<std::size_t>(grid_.class_of(cell))];
    }
    /// The same as a float table by class code (the holonomic Dijkstra's weights).
    const std::array<float, map::kCellClassCount>& per_m_table() const { return per_m_f_; }

    /// Cost of the arc of curvature kappa and signed length s_m from `from` (local frame), by
    /// chords (see the class comment); +infinity when a chord's midpoint is on a blocked class.
    double arc_cost(const kinematics::Pose2& from, double kappa, double s_m) const;
    /// Cost of a dense path (consecutive points joined by chords, each costed by step at its
    /// midpoint's class; arcs between the points are not re-sampled).
    double path_cost(const std::vector<kinematics::PathPoint>& path) const;
    /// Cost of a polyline (local metres), each segment cut into chords at most half a cell long;
    /// +infinity when a chord's midpoint is on a blocked class or outside the grid.
    double polyline_cost(const std::vector<geo::XY>& points_m) const;
    /// Cost of a curve sampled every half cell (chords as path_cost); +infinity when a chord's
    /// midpoint is on a blocked class or outside the grid.
    double curve_cost(const kinematics::Curve& c) const;
    /// Cost of a curve sampled every half cell, obstacles ignored: chords whose midpoint is on a
    /// blocked class (or outside the grid) cost the mean per-metre cost of the other chords (the
    /// grid's min_per_m() when every chord is blocked). For comparisons with the curve as if it
    /// were drivable (the drivable stage's detour refusal).
    double curve_cost_ignoring_obstacles(const kinematics::Curve& c) const;

  private:
    map::CellClass priced_class(map::CellClass c) const {
        return network_as_open_ ? search::leg_class(c) : c;
    }
    double chord_cost(double ax, double ay, double bx, double by) const;
    /// Sum of the finite chord costs of c, their arc length and the arc length of the others.
    struct CurveSums {
        double cost = 0.0;
        double costed_m = 0.0;
        double blocked_m = 0.0;
    };
    CurveSums curve_sums(const kinematics::Curve& c) const;

    const local::LocalGrid& grid_;
    const terrain::TravelCost& cost_;
    std::array<double, map::kCellClassCount> per_m_{};
    std::array<float, map::kCellClassCount> per_m_f_{};
    double min_per_m_ = 1.0;
    bool uniform_ = true;
    bool network_as_open_ = false;
};

/// Whether a search on `grid` with `cost` (may be null) must use the cost model: cost is set and
/// not uniform on the grid as the search prices it (NetworkPricing::as_open).
bool cost_applies(const local::LocalGrid& grid, const terrain::TravelCost* cost);

}  // namespace offroad::hybrid
