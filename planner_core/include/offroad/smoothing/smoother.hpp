#pragma once
// Path smoother of paper §3.7: L-BFGS descent on J = λo·Jo (Voronoi field) + λk·Jk (curvature
// penalty) + λs·Js (smoothness) with fixed endpoints/headings and a hard clearance guard.

#include <limits>
#include <vector>

#include "offroad/geo/frame.hpp"
#include "offroad/local/local_grid.hpp"
#include "offroad/smoothing/voronoi_field.hpp"

namespace offroad::smoothing {

/// Smoother tuning. Costs are in SI units: Jo is dimensionless (V_f in [0, 1] per point), Jk in
/// 1/m^2 per point, Js in m^2 per point.
struct SmootherParams {
    double w_obstacle = 0.3;   ///< λo (paper 0.3; 0–10)
    double w_curvature = 0.4;  ///< λk (paper 0.4; 0–100)
    double w_smooth = 0.3;  ///< λs (paper 0.3; 0–10). At 0.5 m spacing Js terms are ~1e-2 m^2.
    double alpha = 1.0;    ///< Voronoi field fall-off α, metres (0.2–5); used to build the field
    double d_max_m = 5.0;  ///< Voronoi field range d_o^max, metres (1–20); used to build the field
    double spacing_m = 0.5;  ///< densify: each input segment split into round(len / spacing) equal
                             ///< pieces (0.2–2 m)
    int max_iterations = 300;  ///< L-BFGS iterations (50–2000)
    double step = 0.05;  ///< first step scale, m per unit gradient (L-BFGS rescales after; 1e-3–1)
    double max_move_m =
        0.25;              ///< largest displacement of one point per iteration, metres (0.05–0.5)
    int lbfgs_memory = 5;  ///< L-BFGS correction pairs (1: scaled steepest descent; 3–20)
    /// Stop after `patience` consecutive iterations whose decrease of J is below tolerance · J
    /// (relative, 1e-7–1e-3) or below abs_tolerance_per_point · (number of points) (1e-9–1e-5).
    double tolerance = 1e-5;
    double abs_tolerance_per_point = 1e-7;
    int patience = 5;  ///< (1–20)
    /// The curvature penalty aims at κ_max·(1 − kappa_margin) so that the soft penalty lands
    /// inside the hard limit checked afterwards (0–0.3).
    double kappa_margin = 0.05;
};

struct SmoothInput {
    std::vector<geo::XY>
        points_m;  ///< local metres (LocalGrid frame); first and last are kept exactly
    bool fix_start_heading = true;  ///< keep the first densified segment (points 0 and 1) fixed
    bool fix_end_heading = true;    ///< keep the last densified segment fixed
    double kappa_max = std::numeric_limits<double>::infinity();  ///< 1/ρ_min, 1/m (+inf: no limit)
    double clearance_m = 0.0;  ///< required obstacle distance (see smooth_path for the check)
};

struct SmoothResult {
    std::vector<geo::XY> points_m;   ///< densified and smoothed (local metres)
    double cost_before = 0.0;        ///< J of the densified input
    double cost_after = 0.0;         ///< J of the result
    bool feasible = false;           ///< clearance and curvature verified (see smooth_path)
    double max_abs_curvature = 0.0;  ///< max |κ_i| over interior points, 1/m
    double min_clearance_m = 0.0;    ///< min distance_m over the cells the result passes through
    int iterations = 0;
};

/// Discrete curvature at interior point i (1 <= i <= n-2): signed turning angle between segments
/// (p[i-1], p[i]) and (p[i], p[i+1]) divided by the mean of their lengths, 1/m (0 for a degenerate
/// segment). For a circle of radius R sampled at chord s this is 2 asin(s / 2R) / s ≈ 1/R.
double discrete_curvature(const std::vector<geo::XY>& points_m, std::size_t i);

/// J = λo Σ V_f(p_i) + λk Σ_{|κ_i| > κ_max} (|κ_i| − κ_max)^2 + λs Σ |p_{i+1} − 2 p_i + p_{i−1}|^2
/// (the paper's eqs. 4, 6, 7, 8; the curvature term is skipped when kappa_max is +inf).
double smoothing_cost(const VoronoiField& field, const std::vector<geo::XY>& points_m,
                      double kappa_max, const SmootherParams& params);

/// smoothing_cost and its analytic gradient (exact for Js and Jk; the gradient of the bilinear
/// V_f interpolant for Jo, which jumps across cell-centre lines). `grad` receives one entry per
/// point.
double smoothing_cost_and_gradient(const VoronoiField& field, const std::vector<geo::XY>& points_m,
                                   double kappa_max, const SmootherParams& params,
                                   std::vector<geo::XY>& grad);

/// The smoother's verification, a thin wrapper over collision::LocalChecker::polyline_free (the
/// planner's one collision checker): true when every cell that the polyline passes through
/// (exact grid traversal of every segment, so every point of the polyline lies in a checked
/// cell) is inside the grid and clears the clearance by the one threshold rule
/// (collision::clears: distance_m > clearance_m + 1e-4 m); a single point is checked by its cell,
/// an empty path is not clear. On a grid with the ground rule (CellDistance::cell_squares) every
/// point of the path is then farther than clearance_m from every point of every blocked cell
/// (collision/ground_rule.hpp, rule 2); with CellDistance::centres only from their centres, to
/// within half a cell diagonal. `min_distance_m` (optional) receives the smallest distance_m
/// seen (0 when the path leaves the grid; +infinity for an empty path).
bool path_clear(const local::LocalGrid& grid, const std::vector<geo::XY>& points_m,
                double clearance_m, double* min_distance_m = nullptr);

/// Densifies `in.points_m` (each segment split into max(1, round(len / spacing_m)) equal pieces;
/// original vertices kept, zero-length segments dropped), then minimises J by L-BFGS (quasi-Newton
/// directions from the last lbfgs_memory step/gradient pairs) with a backtracking line search
/// (analytic gradients: exact for Js and Jk, bilinear V_f gradient for Jo). Fixed: the
/// endpoints, plus points 1 and n-2 when the end headings are fixed. Every step is guarded by
/// the same test as the verification: a moved point whose adjacent segments would leave the grid
/// or pass through a cell that does not clear the clearance (collision::clears: distance_m <=
/// clearance_m + 1e-4 m) is put back, so a clear input stays clear (an input that is not clear
/// is accepted, but points next to its blocked segments cannot move). The curvature penalty aims at
/// kappa_max · (1 − kappa_margin); cost_before/cost_after use kappa_max itself. Stops after
/// max_iterations, when no step decreases J, or when J stops decreasing (tolerance/patience).
/// Afterwards `feasible` = path_clear(result) && every |κ_i| <= kappa_max + 1e-6. A caller keeps
/// its unsmoothed piece when feasible is false. `field` must be built on `grid`.
SmoothResult smooth_path(const VoronoiField& field, const local::LocalGrid& grid,
                         const SmoothInput& in, const SmootherParams& params = {});

}  // namespace offroad::smoothing
