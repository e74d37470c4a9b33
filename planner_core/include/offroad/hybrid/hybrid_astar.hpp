#pragma once
// Hybrid A* (Dolgov et al. 2008) on a LocalGrid slice: a curvature-bounded path between two poses
// (paper §3.6), ending exactly at the goal through a Dubins / Reeds–Shepp analytic expansion.

#include <atomic>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "offroad/kinematics/curves.hpp"
#include "offroad/kinematics/vehicle.hpp"
#include "offroad/local/local_grid.hpp"

namespace offroad::hybrid {

/// Search parameters. Defaults in brackets, useful ranges after them.
struct HybridParams {
    /// [72] heading bins of the closed set (5 deg). 36..144: fewer = faster but coarser, more =
    /// finds tighter manoeuvres, more expansions.
    int heading_bins = 72;
    /// [0 = auto] side of the closed set's position cells, metres. Auto: max(grid cell, 0.5 m):
    /// on fine grids (0.2 m) a closed set per grid cell holds millions of (cell, heading) states
    /// that differ by centimetres. 0.2..1 m: larger = faster, may miss very narrow passages.
    double xy_resolution_m = 0.0;
    /// [0 = auto] arc length of a motion primitive, metres. Auto: max(1.5 closed-set cells,
    /// rho_min * 2 pi / heading_bins), so a primitive always leaves its cell and a full-lock
    /// primitive changes the heading by at least one bin. 1..3 cells; longer = faster, may miss
    /// narrow passages.
    double step_m = 0.0;
    /// [5] curvatures sampled evenly in [-kappa_max, kappa_max], odd so straight is one of them.
    /// 3..9: more = smoother, slower (primitives per expansion = steer_levels x directions).
    int steer_levels = 5;
    /// [2.0] cost factor for driving backwards (1 = as forwards). 1..5.
    double reverse_penalty = 2.0;
    /// [10.0] metres added at every change between forward and reverse. 0..50.
    double direction_switch_penalty = 10.0;
    /// [0.05] relative extra cost of turning: step * steer_penalty * |kappa| / kappa_max. 0..0.5.
    double steer_penalty = 0.05;
    /// [0.1] relative extra cost of changing the curvature: step * steer_change_penalty *
    /// |kappa - kappa_parent| / kappa_max. 0..1; higher = fewer wiggles.
    double steer_change_penalty = 0.1;
    /// [0 = off] preferred obstacle distance, metres: a primitive ending closer than this to an
    /// obstacle costs step * proximity_weight * (proximity_m - d) / (proximity_m - clearance)
    /// extra, so paths keep off obstacles where there is room (through a narrow bridge: its
    /// middle). Typically the planner's comfort clearance (2 m). The heuristic stays admissible.
    double proximity_m = 0.0;
    double proximity_weight = 1.0;  ///< [1.0] 0..5: higher = wider berth, longer paths
    /// [0 = auto] try the analytic Dubins / Reeds–Shepp shot to the goal every N expansions; it is
    /// tried more often near the goal: every max(1, min(N, floor(h / (2 rho_min)))) expansions, h
    /// the heuristic. Auto: N = 10. 1..50: lower = more shots (each costs ~10-50 us).
    double analytic_every = 0.0;
    /// [200000] expansions before giving up with HybridStatus::limit. 1e3..1e7.
    std::size_t max_expansions = 200000;
    /// [1.0] wall-clock limit in seconds (checked every 64 expansions) -> HybridStatus::limit.
    double time_limit_s = 1.0;
    /// [nullptr] the search stops with HybridStatus::cancelled soon after *cancel becomes true.
    const std::atomic<bool>* cancel = nullptr;
};

/// One query. Poses are in the grid's local frame (metres, heading counter-clockwise from the
/// local +x axis).
struct HybridRequest {
    const local::LocalGrid* grid = nullptr;
    kinematics::Pose2 start;
    kinematics::Pose2 goal;
    kinematics::Vehicle vehicle;  ///< rho_min and whether it may reverse
    /// Required clearance, metres: the vehicle is a disc of this radius around its reference
    /// point; a point is free when grid.distance_at(x, y) > clearance_m (centre-to-centre cell
    /// distance of the point's cell, so accurate to about half a cell). < 0: vehicle.clearance_m().
    double clearance_m = -1.0;
};

enum class HybridStatus { found, start_blocked, goal_blocked, no_path, limit, cancelled };
std::string_view to_string(HybridStatus s);

struct HybridResult {
    HybridStatus status = HybridStatus::no_path;
    /// Unless found, empty. Dense: consecutive points at most one grid cell apart in arc length,
    /// from the start exactly to the goal exactly (position and heading, headings wrapped to
    /// (-pi, pi]); every cusp is a point; curvature / reverse of the piece ending at each point.
    std::vector<kinematics::PathPoint> path;
    double length_m = 0.0;       ///< arc length of the path (reverse pieces counted positive)
    std::size_t expansions = 0;  ///< states taken off the open list
    std::size_t analytic_shots = 0;
    double seconds = 0.0;
    std::string message;  ///< why it failed (empty when found)
};

/// Hybrid A* from request.start to request.goal on *request.grid.
/// - States are continuous (x, y, theta); the closed set is per (xy_resolution cell, heading bin).
/// - Primitives: arcs of arc length step_m at steer_levels curvatures, forwards, and backwards
///   when vehicle.reverse; every point along a primitive or the analytic curve is checked at most
///   every half cell against the clearance.
/// - Heuristic: max(Dubins (forward only) or Reeds–Shepp length without obstacles, 8-connected
///   2-D Dijkstra distance from the goal over cells with distance_m > clearance, computed once per
///   call, O(cells) memory).
/// - The search ends only with an analytic Dubins / Reeds–Shepp curve that is collision free (or a
///   state equal to the goal), so the path ends exactly at the goal pose.
/// Status: start_blocked / goal_blocked when that pose is outside the grid or not clear; no_path
/// when the vehicle cannot turn (rho_min <= 0, message says so: turn-on-the-spot vehicles are the
/// caller's business), when start and goal are not connected in the clearance map, or when the
/// reachable states are exhausted; limit / cancelled per HybridParams. Deterministic: the same
/// input gives the same path. Throws std::invalid_argument on a null grid or bad parameters
/// (heading_bins < 8, steer_levels even or < 3, negative step_m).
HybridResult hybrid_astar(const HybridRequest& request, const HybridParams& params = {});

}  // namespace offroad::hybrid
