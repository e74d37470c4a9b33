#pragma once
// Hybrid A* (Dolgov et al. 2008) on a LocalGrid slice: a curvature-bounded path between two poses
// (paper §3.6), ending exactly at the goal through a Dubins / Reeds–Shepp analytic expansion.
// The pieces (Nav2 Smac's layout): params.hpp (HybridParams), motion_table.hpp (primitives and
// their costs), footprint_checker.hpp (collision checks through collision::LocalChecker),
// heuristic.hpp + holonomic.hpp (cost-to-go), analytic_expansion.hpp (the shot to the goal);
// hybrid_astar.cpp holds the search loop.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "offroad/hybrid/params.hpp"
#include "offroad/kinematics/curves.hpp"
#include "offroad/kinematics/vehicle.hpp"
#include "offroad/local/local_grid.hpp"
#include "offroad/terrain/travel_cost.hpp"

namespace offroad::hybrid {

/// One query. Poses are in the grid's local frame (metres, heading counter-clockwise from the
/// local +x axis).
struct HybridRequest {
    const local::LocalGrid* grid = nullptr;
    kinematics::Pose2 start;
    kinematics::Pose2 goal;
    kinematics::Vehicle vehicle;  ///< rho_min and whether it may reverse
    /// Required clearance, metres: the vehicle is a disc of this radius around its reference
    /// point; a point is free when its cell clears it by the one threshold rule
    /// (collision::clears: grid.distance_at(x, y) > clearance_m + 1e-4 m; the distance is the
    /// grid's, see LocalGrid::distance_m). < 0: vehicle.clearance_m().
    double clearance_m = -1.0;
    /// [0 = none] the analytic curve that ends the search must keep at least this distance from
    /// obstacles (distance_at), e.g. what the path being replaced kept. Only used together with
    /// HybridParams::proximity_m; values <= the clearance mean none.
    double berth_m = 0.0;
    /// [nullptr = length] the objective (not owned). Used only where it is not uniform on the
    /// grid (CostModel::uniform(): a grade applies or the slice's traversable classes differ in
    /// cost per metre); otherwise the search is the length search, bit for bit.
    const terrain::TravelCost* travel_cost = nullptr;
};

enum class HybridStatus { found, start_blocked, goal_blocked, no_path, limit, cancelled };
std::string_view to_string(HybridStatus s);

struct HybridResult {
    HybridStatus status = HybridStatus::no_path;
    /// Unless found, empty. Dense: consecutive points at most min(one grid cell,
    /// HybridParams::path_spacing_m) apart in arc length,
    /// from the start exactly to the goal exactly (position and heading, headings wrapped to
    /// (-pi, pi]); every cusp is a point; curvature / reverse of the piece ending at each point.
    std::vector<kinematics::PathPoint> path;
    double length_m = 0.0;  ///< arc length of the path (reverse pieces counted positive)
    /// Whether the search minimised the travel cost (request.travel_cost set and not uniform on
    /// the grid); false = the length search.
    bool cost_aware = false;
    /// With cost_aware: the path's travel cost (CostModel::path_cost, no penalties), else 0.
    double travel_cost = 0.0;
    std::size_t expansions = 0;  ///< states taken off the open list
    std::size_t analytic_shots = 0;
    double seconds = 0.0;
    std::string message;  ///< why it failed (empty when found)
};

/// Hybrid A* from request.start to request.goal on *request.grid.
/// - States are continuous (x, y, theta); the closed set is per (xy_resolution cell, heading bin).
/// - Primitives (MotionTable): arcs of arc length step_m at steer_levels curvatures, forwards,
///   and backwards when vehicle.reverse; points along a primitive or the analytic curve are
///   checked collision::sample_step_m(cell) = min(0.1 cell, 0.1 m) apart against the clearance
///   (FootprintChecker).
/// - Heuristic: max(Dubins (forward only) or Reeds–Shepp length without obstacles, 8-connected
///   2-D Dijkstra distance from the goal over the cells that clear the clearance, settled lazily,
///   O(cells) memory); built only when the first shot from the start fails.
/// - The search ends only with an analytic Dubins / Reeds–Shepp curve that is collision free (or a
///   state equal to the goal), so the path ends exactly at the goal pose.
/// - Travel cost (request.travel_cost not uniform on the grid, see CostModel): a primitive costs
///   its length cost above (penalties included) x its travel cost / its length, i.e. the
///   penalties keep their weight relative to driving on the ground they are on; the heuristic is
///   CostModel's (curve length x min_per_m, holonomic Dijkstra by per-cell costs). A clear shot
///   from a state is a complete path of cost g + shot cost (its penalty cost x its travel cost /
///   its length); it ends the search when within (1 + cost_tolerance) of that state's f, else
///   it is kept and the search goes on until no open state's f x (1 + cost_tolerance) is below
///   the best complete path, the open list empties, cost_extra_expansions expansions have passed
///   since the first complete path, or a limit is hit: then the best complete path is returned
///   (found).
/// Status: start_blocked / goal_blocked when that pose is outside the grid or not clear; no_path
/// when the vehicle cannot turn (rho_min <= 0, message says so: turn-on-the-spot vehicles are the
/// caller's business), when start and goal are not connected in the clearance map, or when the
/// reachable states are exhausted; limit / cancelled per HybridParams. Deterministic: the same
/// input gives the same path. Throws std::invalid_argument on a null grid or bad parameters
/// (heading_bins < 8, steer_levels even or < 3, negative or non-finite step_m / xy_resolution_m /
/// auto_xy_resolution_floor_m, auto_step_cells / analytic_every / analytic_expansion_ratio /
/// path_spacing_m not > 0, limit_check_every 0).
HybridResult hybrid_astar(const HybridRequest& request, const HybridParams& params = {});

}  // namespace offroad::hybrid
