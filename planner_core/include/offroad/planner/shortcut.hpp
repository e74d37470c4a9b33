#pragma once
// Line-of-sight shortcutting of grid paths ("string pulling"): any-angle polylines that keep every
// touched cell free in the clearance grid.

#include <functional>
#include <vector>

#include "offroad/geo/frame.hpp"
#include "offroad/search/occupancy.hpp"

namespace offroad::planner {

/// Whether every cell the closed segment a-b touches (supercover) is free. Grid coordinates.
/// A thin wrapper over collision::segment_free_cells (the planner's one collision checker),
/// kept for its callers (string pulling, tightening, the drivable stage).
bool line_of_sight(const search::OccupancyGrid& grid, const geo::XY& a, const geo::XY& b);

/// Cost of the straight segment from a to b (grid coordinates), e.g. search::segment_cost under a
/// non-uniform TravelCost. Empty: every clear shortcut is taken (length never grows).
using SegmentCost = std::function<double(const geo::XY& a, const geo::XY& b)>;

/// Greedy string pulling: from each kept point, jump to the farthest later point still in line of
/// sight (probing at most `max_lookahead` points ahead). Keeps the first and last points exactly.
/// The result never touches a cell that is blocked in `grid`. Grid coordinates.
std::vector<geo::XY> shortcut_path(const std::vector<geo::XY>& points,
                                   const search::OccupancyGrid& grid,
                                   std::size_t max_lookahead = 4096);
/// The same, taking a shortcut only when it is clear and, by `cost`, not costlier than the
/// stretch of the path it replaces: the result never costs more than the input. The shortcut from
/// each kept point is found by galloping (1, 2, 4, ... points ahead while taken) and bisection, so
/// it is a far one that is taken, not always the farthest (O(n log n) segment walks, not O(n^2)).
std::vector<geo::XY> shortcut_path(const std::vector<geo::XY>& points,
                                   const search::OccupancyGrid& grid, const SegmentCost& cost,
                                   std::size_t max_lookahead = 4096);

/// Pulls a clear polyline tighter (towards the taut string in its homotopy class): each pass drops
/// every vertex whose neighbours see each other and cuts every other corner b (between a and c)
/// by the segment p-q, p = b + t (a - b), q = b + t (c - b), with the largest t <= 1/2 (to 1/1024)
/// that keeps p-q clear; cuts shorter than min_cut_cells along the shorter leg are not made.
/// Never lengthens the path and keeps it clear in `grid`; the ends stay exact. Grid coordinates.
std::vector<geo::XY> tighten_path(std::vector<geo::XY> points, const search::OccupancyGrid& grid,
                                  int passes = 4, double min_cut_cells = 1.0);
/// The same, dropping a vertex or cutting a corner only when, by `cost`, the new segment is not
/// costlier than the two it replaces (an empty cost: as above). Never raises the path's cost.
std::vector<geo::XY> tighten_path(std::vector<geo::XY> points, const search::OccupancyGrid& grid,
                                  const SegmentCost& cost, int passes = 4,
                                  double min_cut_cells = 1.0);

}  // namespace offroad::planner
