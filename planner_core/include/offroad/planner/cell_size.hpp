#pragma once
// The planning grid's cell size: the default chosen from the vehicle's clearance and the raster,
// and the warning for a user-given size too coarse for the clearance.

#include <optional>
#include <string>

namespace offroad::geo {
class GeoRaster;
}

namespace offroad::planner {

/// What cell size a map is built with, and why.
struct CellSizeChoice {
    double cell_m = 0.0;      ///< the grid's cell side, metres
    double raster_m = 0.0;    ///< the raster's ground resolution (smaller pixel side), metres
    double coarsest_m = 0.0;  ///< the coarsest cell that suits the clearance (clearance / 2)
    bool user_given = false;  ///< cell_m is the user's --cell-size
    std::string reason;       ///< one line: how cell_m was chosen
    std::string warning;      ///< one line when a user-given cell is coarser than coarsest_m
};

/// Coarsest default cell for a clearance: clearance / 2, floored to whole centimetres.
double coarsest_cell_m(double clearance_m);
/// Finest default cell for a clearance: clearance / 8, floored to whole centimetres (at least 1
/// cm).
double finest_default_cell_m(double clearance_m);

/// The cell size for a map of a raster with ground resolution raster_m and a vehicle clearance:
/// the user's value when given (with a warning when it is coarser than clearance / 2: the ground
/// rule then costs up to a cell of extra berth and closes passages narrower than about 2 x
/// clearance + 3 cells); otherwise the raster's own resolution clamped to
/// [clearance / 8, clearance / 2] — no coarser than the clearance needs, no finer than it needs
/// (a 2.31 m orthophoto is planned at 0.6 m for a 1.2 m clearance, a 0.05 m drone image at
/// 0.15 m). clearance_m <= 0: the raster's resolution.
CellSizeChoice choose_cell_size(double raster_m, std::optional<double> user_cell_m,
                                double clearance_m);

/// The same for an opened raster (its ground resolution at the map centre in the planning CRS).
CellSizeChoice choose_cell_size(const geo::GeoRaster& raster, std::optional<double> user_cell_m,
                                double clearance_m);

/// Refuses (common::InputError "RASTER: ...") a planning grid of cell_m cells over the raster
/// that is over the grid-size limit or needs more than budget_mb (common::check_memory_budget),
/// before anything of its size is allocated. The CLI and the desktop app call it.
void check_grid_budget(const geo::GeoRaster& raster, double cell_m, double budget_mb);

}  // namespace offroad::planner
