#pragma once
// The planner's one collision checker (Nav2's GridCollisionChecker is the model): every stage
// that asks "does this keep the clearance?" asks it here — string pulling and tightening, fillets,
// Hybrid A* primitives and analytic shots, the smoother's step guard and its verification, and
// the drivable stage's final checks.
//
// One threshold rule, for both kinds of grid:
// - the planner's occupancy grid stores the decision per cell (OccupancyGrid::from_map: free iff
//   the exact lattice distance to the blocked set exceeds the clearance), so a cell is clear iff
//   it is free;
// - a local grid stores distances as float; a distance d clears the clearance r iff
//   d > r + kDistanceEpsilon_m (clears()), so a cell at exactly the clearance, give or take float
//   rounding, is too close in both grids.
// Paths are checked cell by cell (every cell a segment touches: segment_free, polyline_free) or by
// points sampled sample_step_m(cell) apart (samples_free: curves, assembled routes); see
// collision/ground_rule.hpp for what each guarantees on the ground.

#include <cmath>
#include <cstdlib>
#include <limits>
#include <span>
#include <vector>

#include "offroad/geo/frame.hpp"
#include "offroad/local/local_grid.hpp"
#include "offroad/search/occupancy.hpp"

namespace offroad::collision {

class PassageSet;

/// Float rounding allowance of the threshold rule (metres): see clears().
inline constexpr double kDistanceEpsilon_m = 1e-4;

/// Whether a stored obstacle distance (metres) keeps the clearance: d > clearance + 1e-4 m.
inline bool clears(double distance_m, double clearance_m) {
    return distance_m > clearance_m + kDistanceEpsilon_m;
}

/// Exact traversal of the cells met by segment a-b (cell coordinates = metres / cell_m): calls
/// visit(i, j) for every cell, in order, and stops (returning false) when visit returns false.
template <class Visit>
bool traverse_cells(double cell_m, const geo::XY& a, const geo::XY& b, Visit&& visit);

/// Whether every cell the closed segment a-b touches (supercover) is free in `grid` (whose free
/// cells keep its clearance); cells outside the grid are blocked. Grid coordinates (cells).
bool segment_free_cells(const search::OccupancyGrid& grid, const geo::XY& a_cells,
                        const geo::XY& b_cells);

/// Clearance checks on the planner's occupancy grid (whose free cells keep its clearance), with
/// points in planning metres unless the name says cells. With the grid's narrow passages
/// (collision/passages.hpp), a point in a blocked cell also passes when it lies in a passage's
/// tube (where it keeps the clearance on the true geometry), and a segment whose cells are not
/// all free passes when every point sampled along it sample_step_m(cell) apart does.
class GridChecker {
  public:
    GridChecker(const search::OccupancyGrid& grid, const geo::GridSpec& spec,
                const PassageSet* passages = nullptr)
        : grid_(grid), spec_(spec), passages_(passages) {}

    /// Whether the cell containing the point (planning metres) is free (or the point is in a
    /// passage's tube).
    bool point_free(const geo::XY& p_m) const;
    /// Whether every cell the closed segment a-b touches (supercover) is free, or else (with
    /// passages) every point sampled along it passes point_free. Grid coordinates.
    bool segment_free_cells(const geo::XY& a_cells, const geo::XY& b_cells) const;
    /// Every segment passes segment_free_cells.
    bool polyline_free(std::span<const geo::XY> pts_m) const;
    /// Every point sampled along the polyline sample_step_m(cell) apart (both ends of each
    /// segment included) passes point_free.
    bool samples_free(std::span<const geo::XY> pts_m) const;

    const search::OccupancyGrid& grid() const { return grid_; }
    const geo::GridSpec& spec() const { return spec_; }
    const PassageSet* passages() const { return passages_; }

  private:
    const search::OccupancyGrid& grid_;
    const geo::GridSpec& spec_;
    const PassageSet* passages_;
};

/// Clearance checks on a local grid (slice or smoothing region) at a given clearance, points in
/// the grid's local metres; outside the grid counts as blocked (distance 0).
class LocalChecker {
  public:
    LocalChecker(const local::LocalGrid& grid, double clearance_m)
        : grid_(grid), clearance_m_(clearance_m) {}

    /// The stored distance of the point's cell (0 outside the grid).
    double distance_m(double x_m, double y_m) const {
        return static_cast<double>(grid_.distance_at(x_m, y_m));
    }
    /// Whether the point's cell clears the clearance.
    bool point_free(double x_m, double y_m) const {
        return clears(distance_m(x_m, y_m), clearance_m_);
    }
    /// Whether every cell the segment passes through (exact traversal) clears the clearance.
    bool segment_free(const geo::XY& a_m, const geo::XY& b_m) const;
    /// Every cell every segment passes through is inside the grid and clears the clearance; a
    /// single point is checked by its cell; an empty path is not clear. `min_distance_m`
    /// (optional) receives the smallest stored distance met (0 when the path leaves the grid).
    bool polyline_free(std::span<const geo::XY> pts_m, double* min_distance_m = nullptr) const;

    const local::LocalGrid& grid() const { return grid_; }
    double clearance_m() const { return clearance_m_; }

  private:
    const local::LocalGrid& grid_;
    double clearance_m_;
};

// ---------------------------------------------------------------------------------------------

template <class Visit>
bool traverse_cells(double cell_m, const geo::XY& a, const geo::XY& b, Visit&& visit) {
    constexpr double kInf = std::numeric_limits<double>::infinity();
    const double ux = a.x / cell_m, uy = a.y / cell_m;
    const double vx = b.x / cell_m, vy = b.y / cell_m;
    int i = static_cast<int>(std::floor(ux));
    int j = static_cast<int>(std::floor(uy));
    const int ie = static_cast<int>(std::floor(vx));
    const int je = static_cast<int>(std::floor(vy));
    if (!visit(i, j)) return false;
    const double dx = vx - ux, dy = vy - uy;
    const int sx = dx > 0 ? 1 : -1;
    const int sy = dy > 0 ? 1 : -1;
    double tmx = dx != 0 ? (sx > 0 ? (i + 1 - ux) : (ux - i)) / std::fabs(dx) : kInf;
    double tmy = dy != 0 ? (sy > 0 ? (j + 1 - uy) : (uy - j)) / std::fabs(dy) : kInf;
    const double tdx = dx != 0 ? 1.0 / std::fabs(dx) : kInf;
    const double tdy = dy != 0 ? 1.0 / std::fabs(dy) : kInf;
    const int steps = std::abs(ie - i) + std::abs(je - j);
    for (int s = 0; s < steps; ++s) {
        // Step along the axis whose next cell boundary comes first; never overshoot the end cell.
        const bool step_x = (j == je) || (i != ie && tmx < tmy);
        if (step_x) {
            i += sx;
            tmx += tdx;
        } else {
            j += sy;
            tmy += tdy;
        }
        if (!visit(i, j)) return false;
    }
    return true;
}

}  // namespace offroad::collision
