#pragma once
// Memory budget: refuses a planning grid whose estimated footprint exceeds what the user allows
// (--max-memory), before anything of that size is allocated.

#include <cstdint>

namespace offroad::common {

/// Estimated bytes per grid cell of a planning session: the class byte, the occupancy bits and
/// their transposed copy, the clearance, comfort and ground-rule grids, the cost field and the
/// search tables. Measured peak RSS / cells: 2.9 (Swellendam 0.5 m with DEM), 3.9 (with land
/// cover), 3.8 (Andorra window); rounded up.
inline constexpr double kPlanningBytesPerCell = 4.5;
/// What a session needs besides its grid (libraries, GDAL's cache, vectors): MB.
inline constexpr double kBaseMemoryMb = 150.0;

/// Half the machine's physical memory in MB (the default budget); 4096 when it cannot be read.
double default_memory_budget_mb();

/// Estimated peak memory in MB of planning on a width x height grid.
double planning_memory_mb(std::int64_t width, std::int64_t height);

/// Throws common::InputError, one line naming the grid size, the cell size, the estimate and the
/// budget, when planning_memory_mb(width, height) exceeds budget_mb.
void check_memory_budget(std::int64_t width, std::int64_t height, double cell_m, double budget_mb);

}  // namespace offroad::common
