#pragma once
// The ground clearance rule of the planner: what "keeps the clearance" means in metres on the
// ground, whatever the cell size, and how each stage keeps it.
//
// 1. The map over-approximates the obstacles: a blocking feature takes every cell its geometry
//    may touch (polygon interiors and outlines, and buffered lines and points grown by half a
//    cell diagonal), so the true obstacle geometry lies inside the union of blocked cells.
// 2. A cell is clear at clearance r only when *every point of it* is farther than r from *every
//    point of every* blocked cell: the square-to-square distance. For cells of side s whose centres
//    differ by (dx, dy) cells it is s * hypot(max(|dx| - 1, 0), max(|dy| - 1, 0)), which equals the
//    centre-to-centre distance to the blocked set dilated by one cell in the 8 directions; that is
//    how OccupancyGrid::from_map and the local grids compute it (one extra 3 x 3 dilation before
//    the exact distance transform).
// 3. Paths are checked either cell by cell (every cell a segment touches: line_of_sight, the
//    smoother's traversal), which is exact, or by points sampled along them at most
//    sample_step_m(cell) apart (curves: Hybrid A* arcs and analytic shots, assembled routes); a
//    point between two clear samples is within half a step of one, so it keeps r - half a step.
//
// 4. The planner (planner::Planner) first plans on grids that measure clearance centre to
//    centre (roomy, as fast as before), and keeps that route only when collision::check_path
//    finds every sampled point at least clearance - kCheckTolerance_m from the true geometry of
//    the blocking features (exact distances to polygons, buffered lines and points, restricted
//    areas; near a bridge or passable area to the blocker's true area minus the carver's true
//    area, by Boost.Geometry; to the cells outside the map; to the centres of steep cells, the
//    points where the slope was sampled); else it plans again with rules 2-3 in every stage.
//
// Guarantee: every route point keeps at least clearance - 0.09 m (kCheckTolerance_m +
// kSampleTolerance_m; the bound is 0.1 m) from the true geometry of every blocking feature,
// at any cell size. Features that carve passable cells out of blocking ones (bridges, drawn
// passable areas) carve only cells wholly inside them (map::MapBuilder), so rules 2-3 keep the
// clearance from their true edges too. Exception: steep ground has no edge (it is a slope sampled
// at cell centres), so its clearance is kept from those samples.
//
// Cost: a route that the first try cannot place is planned by rules 2-3, which keep up to one
// cell (plus the cell the feature's edge falls in) of extra berth, so a gap of true width W is
// passable there only when W >= 2 r + about 3 cells. A query that fails this way says so ("the
// only connections pass gaps the grid cannot prove wide enough") rather than squeezing through.

#include <algorithm>

namespace offroad::collision {

/// Largest amount by which a sampled check may miss the clearance between two samples (metres).
inline constexpr double kSampleTolerance_m = 0.05;
/// How much less than the clearance collision::check_path accepts at a measured point (metres):
/// with the sampling, a checked route keeps clearance - 0.09 m (a margin for the 0.04 % by
/// which UTM grid distances read short).
inline constexpr double kCheckTolerance_m = 0.04;

/// Spacing of sampled collision checks along a path for cells of side cell_m: a tenth of a cell,
/// and never more than twice kSampleTolerance_m (0.1 m).
inline double sample_step_m(double cell_m) {
    return std::min(0.1 * cell_m, 2.0 * kSampleTolerance_m);
}

}  // namespace offroad::collision
