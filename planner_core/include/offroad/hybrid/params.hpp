#pragma once
// HybridParams: every tuning knob and per-search cap of Hybrid A* (motion table, analytic
// expansion, closed set, limits), each with its default and useful range.

#include <atomic>
#include <cstddef>

namespace offroad::hybrid {

/// Search parameters. Defaults in brackets, useful ranges after them. hybrid_astar() rejects
/// values outside the stated domains with std::invalid_argument.
struct HybridParams {
    // --- closed set and motion table ---
    /// [72] heading bins of the closed set (5 deg). 36..144: fewer = faster but coarser, more =
    /// finds tighter manoeuvres, more expansions. >= 8.
    int heading_bins = 72;
    /// [0 = auto] side of the closed set's position cells, metres. Auto: max(grid cell,
    /// auto_xy_resolution_floor_m): on fine grids (0.2 m) a closed set per grid cell holds
    /// millions of (cell, heading) states that differ by centimetres. 0.2..1 m: larger = faster,
    /// may miss very narrow passages. >= 0.
    double xy_resolution_m = 0.0;
    /// [0.5 m] the smallest closed-set cell side that xy_resolution_m = 0 picks. 0.2..1 m. >= 0.
    double auto_xy_resolution_floor_m = 0.5;
    /// [0 = auto] arc length of a motion primitive, metres. Auto: max(auto_step_cells closed-set
    /// cells, rho_min * 2 pi / heading_bins), so a primitive always leaves its cell and a
    /// full-lock primitive changes the heading by at least one bin. 1..3 cells; longer = faster,
    /// may miss narrow passages. >= 0.
    double step_m = 0.0;
    /// [1.5] the automatic primitive length in closed-set cells (see step_m). 1..3. > 0.
    double auto_step_cells = 1.5;
    /// [5] curvatures sampled evenly in [-kappa_max, kappa_max], odd so straight is one of them.
    /// 3..9: more = smoother, slower (primitives per expansion = steer_levels x directions).
    int steer_levels = 5;

    // --- costs of the primitives ---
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
    /// middle). Typically the planner's comfort clearance (2 m). It only adds to the cost of
    /// primitives (never below their length), so the heuristic is unaffected.
    double proximity_m = 0.0;
    double proximity_weight = 1.0;  ///< [1.0] 0..5: higher = wider berth, longer paths

    // --- analytic expansion ---
    /// [10] try the analytic Dubins / Reeds–Shepp shot to the goal at most every N expansions
    /// (it is always tried from the start first). 1..50: lower = more shots (each costs
    /// ~10-50 us). >= 1.
    double analytic_every = 10.0;
    /// [2.0] near the goal the shot is tried more often: every max(1, min(analytic_every,
    /// floor(h / (analytic_expansion_ratio * rho_min)))) expansions, h the heuristic of the
    /// expanded state (Nav2's analytic_expansion_ratio, here in turning radii). 1..10: lower =
    /// more shots far from the goal. > 0.
    double analytic_expansion_ratio = 2.0;

    // --- travel cost (HybridRequest::travel_cost, non-uniform only) ---
    /// [0.05] a complete path is returned once no open state could beat it by more than this
    /// fraction (bounded sub-optimality). 0..0.5: lower = cheaper paths, more expansions. >= 0.
    double cost_tolerance = 0.05;
    /// [20000] after the first complete path (the start's shot counts), at most this many more
    /// expansions look for a cheaper one (max_expansions still applies). 0..1e5: lower = faster
    /// searches that may keep a dearer path (e.g. straight through a slow band).
    std::size_t cost_extra_expansions = 20000;

    // --- caps ---
    /// [200000] expansions before giving up with HybridStatus::limit. 1e3..1e7.
    std::size_t max_expansions = 200000;
    /// [1.0] wall-clock limit in seconds (checked every limit_check_every expansions) ->
    /// HybridStatus::limit. 0.05..10 s.
    double time_limit_s = 1.0;
    /// [64] expansions between two looks at the clock and at *cancel. 1..1024: lower = quicker
    /// reaction, more clock reads. >= 1.
    std::size_t limit_check_every = 64;
    /// [nullptr] the search stops with HybridStatus::cancelled soon after *cancel becomes true.
    const std::atomic<bool>* cancel = nullptr;

    // --- output ---
    /// [0.25 m] the found path has a point at most min(grid cell, path_spacing_m) of arc length
    /// after the previous one: the chords of a full-lock arc then stay within 2 degrees of its
    /// tangent. 0.05..1 m. > 0.
    double path_spacing_m = 0.25;
};

}  // namespace offroad::hybrid
