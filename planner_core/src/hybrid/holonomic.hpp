#pragma once
// Private to hybrid A*: the holonomic-with-obstacles heuristic (2-D Dijkstra on a LocalGrid).

#include <vector>

#include "offroad/local/local_grid.hpp"

namespace offroad::hybrid::detail {

/// Shortest 8-connected path length in metres from every cell to `goal_cell` (index j * width + i)
/// over the cells with distance_m > clearance_m (diagonal steps allowed between any two free
/// cells, so it never exceeds a drivable path's length by more than the octile excess);
/// +infinity for cells not free or not connected.
std::vector<float> holonomic_distances(const local::LocalGrid& grid, double clearance_m, int goal_cell);

}  // namespace offroad::hybrid::detail
