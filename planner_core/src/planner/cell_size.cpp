#include "offroad/planner/cell_size.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "offroad/common/error.hpp"
#include "offroad/common/memory_budget.hpp"
#include "offroad/geo/frame.hpp"
#include "offroad/geo/raster.hpp"

namespace offroad::planner {

namespace {

double floor_cm(double m) {
    return std::floor(m * 100.0 + 1e-6) / 100.0;
}

std::string metres(double m) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g m", m);
    return buf;
}

}  // namespace

double coarsest_cell_m(double clearance_m) {
    return std::max(0.01, floor_cm(clearance_m / 2.0));
}

double finest_default_cell_m(double clearance_m) {
    return std::max(0.01, floor_cm(clearance_m / 8.0));
}

CellSizeChoice choose_cell_size(double raster_m, std::optional<double> user_cell_m,
                                double clearance_m) {
    CellSizeChoice c;
    c.raster_m = raster_m;
    c.coarsest_m = clearance_m > 0.0 ? coarsest_cell_m(clearance_m) : raster_m;
    if (user_cell_m) {
        c.cell_m = *user_cell_m;
        c.user_given = true;
        c.reason = "cell size " + metres(c.cell_m) + " (--cell-size)";
        if (clearance_m > 0.0 && c.cell_m > c.coarsest_m + 1e-9)
            c.warning =
                "cell size " + metres(c.cell_m) + " is coarser than " + metres(c.coarsest_m) +
                " (clearance " + metres(clearance_m) +
                " / 2): routes keep up to a cell more than the clearance from obstacles, and "
                "gaps narrower than about 2 x clearance + 3 cells count as closed";
        return c;
    }
    if (!(clearance_m > 0.0)) {
        c.cell_m = raster_m;
        c.reason = "cell size " + metres(c.cell_m) + " (the raster's resolution)";
        return c;
    }
    const double lo = finest_default_cell_m(clearance_m);
    if (raster_m > c.coarsest_m) {
        c.cell_m = c.coarsest_m;
        c.reason = "cell size " + metres(c.cell_m) + " (clearance " + metres(clearance_m) +
                   " / 2; the raster's " + metres(raster_m) + " is coarser)";
    } else if (raster_m < lo) {
        c.cell_m = lo;
        c.reason = "cell size " + metres(c.cell_m) + " (clearance " + metres(clearance_m) +
                   " / 8; the raster's " + metres(raster_m) + " is finer than needed)";
    } else {
        c.cell_m = raster_m;
        c.reason = "cell size " + metres(c.cell_m) + " (the raster's resolution)";
    }
    return c;
}

CellSizeChoice choose_cell_size(const geo::GeoRaster& raster, std::optional<double> user_cell_m,
                                double clearance_m) {
    const auto frame = geo::PlanningFrame::for_raster(raster, std::nullopt);
    return choose_cell_size(frame.grid().cell_size_m, user_cell_m, clearance_m);
}

void check_grid_budget(const geo::GeoRaster& raster, double cell_m, double budget_mb) {
    try {
        const auto g = geo::PlanningFrame::for_raster(raster, cell_m).grid();
        common::check_memory_budget(g.width, g.height, g.cell_size_m, budget_mb);
    } catch (const common::InputError& e) {
        throw common::InputError(raster.path() + ": " + e.what());
    }
}

}  // namespace offroad::planner
