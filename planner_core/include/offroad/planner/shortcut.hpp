#pragma once
// Line-of-sight shortcutting of grid paths ("string pulling"): any-angle polylines that keep every
// touched cell free in the clearance grid.

#include <vector>

#include "offroad/geo/frame.hpp"
#include "offroad/search/occupancy.hpp"

namespace offroad::planner {

/// Whether every cell the closed segment a-b touches (supercover) is free. Grid coordinates.
bool line_of_sight(const search::OccupancyGrid& grid, const geo::XY& a, const geo::XY& b);

/// Greedy string pulling: from each kept point, jump to the farthest later point still in line of
/// sight (probing at most `max_lookahead` points ahead). Keeps the first and last points exactly.
/// The result never touches a cell that is blocked in `grid`. Grid coordinates.
std::vector<geo::XY> shortcut_path(const std::vector<geo::XY>& points, const search::OccupancyGrid& grid,
                                   std::size_t max_lookahead = 4096);

}  // namespace offroad::planner
