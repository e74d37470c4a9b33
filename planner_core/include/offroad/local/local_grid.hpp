#pragma once
// LocalGrid: a rectangle of the intermediate map resampled into its own right-handed metric
// frame (a "slice", paper §3.5 Fig. 10, or a smoothing region), with its obstacle distance field.
// Hybrid A* and the smoother work in these local frames; whether a distance keeps a clearance is
// decided by collision::clears / collision::LocalChecker (collision/checker.hpp).

#include <cstdint>
#include <vector>

#include "offroad/geo/frame.hpp"
#include "offroad/map/intermediate_map.hpp"
#include "offroad/search/occupancy.hpp"

namespace offroad::local {

/// Local frame: x along `axis_rad` (counter-clockwise from planning +x = east), y 90 deg to its
/// left (right-handed, like the planning CRS). Cell (i, j) covers [i c, (i+1) c) x [j c, (j+1) c)
/// in local metres, index j * width + i. Local (0, 0) is at `origin_m` (planning metres).
struct LocalGrid {
    int width = 0;
    int height = 0;
    double cell_m = 0.5;
    geo::XY origin_m;
    double axis_rad = 0.0;
    std::vector<std::uint8_t> blocked;  ///< 1 = not traversable (or outside the map)
    /// The map's cell class (map::CellClass code, 1 byte) of each cell, for travel costs;
    /// CellClass::outside beyond the map. Empty = every cell is open ground (CellClass::free):
    /// grids built by hand. blocked (not this) says what is traversable: the border ring of
    /// border_is_obstacle keeps its class here.
    std::vector<std::uint8_t> cls;
    /// Distance to the nearest blocked cell, by the grid's rule: with CellDistance::cell_squares
    /// (planning) from the nearest point of the cell to the nearest point of a blocked cell, so a
    /// lower bound for every point of the cell; with CellDistance::centres centre to centre.
    std::vector<float> distance_m;
    search::CellDistance rule = search::CellDistance::cell_squares;

    geo::XY to_planning(const geo::XY& local_m) const;
    geo::XY to_local(const geo::XY& planning_m) const;
    /// Headings: local angle <-> planning angle (radians, counter-clockwise).
    double to_planning_heading(double local_rad) const { return local_rad + axis_rad; }
    double to_local_heading(double planning_rad) const { return planning_rad - axis_rad; }

    bool contains(double x_m, double y_m) const {
        return x_m >= 0.0 && y_m >= 0.0 && x_m < width * cell_m && y_m < height * cell_m;
    }
    /// Distance to the nearest obstacle at a local point (nearest cell; 0 outside the grid).
    float distance_at(double x_m, double y_m) const;
    /// Bilinearly interpolated distance field and its gradient (for the smoother).
    float distance_interpolated(double x_m, double y_m, float* ddx = nullptr,
                                float* ddy = nullptr) const;
    bool blocked_at(double x_m, double y_m) const;
    /// The class of cell k (j * width + i): cls[k], or CellClass::free when cls is empty.
    map::CellClass class_of(std::size_t k) const {
        return cls.empty() ? map::CellClass::free : static_cast<map::CellClass>(cls[k]);
    }
    /// The class of the cell at a local point; CellClass::outside outside the grid.
    map::CellClass class_at(double x_m, double y_m) const;
    std::size_t memory_bytes() const {
        return blocked.size() + cls.size() + distance_m.size() * sizeof(float);
    }
};

/// Cuts an oriented rectangle out of the map: corner `origin_m`, sides length_m along axis_rad
/// and width_m to its left, cells of the map's cell size, nearest-neighbour resampling of the
/// cell classes (kept in LocalGrid::cls; not map::is_traversable = blocked, so obstacles and
/// steep ground block and the ground classes 8..14 do not; outside the map = blocked), then the
/// exact distance field (search::squared_edt) in metres by `rule` (see LocalGrid::distance_m). A
/// rotated grid resamples by cell centre and so does not keep the ground rule; the planner cuts
/// only axis-aligned boxes (cut_local_box), whose cells are the map's own. With border_is_obstacle,
/// the outermost ring of cells counts as blocked too, so distances near the edge never overstate
/// the clearance to obstacles beyond it (searches stay conservative).
LocalGrid cut_local_grid(const map::IntermediateMap& map, const geo::XY& origin_m, double axis_rad,
                         double length_m, double width_m, bool border_is_obstacle = false,
                         search::CellDistance rule = search::CellDistance::cell_squares);

/// Axis-aligned variant for a bounding box in planning metres (grown by pad_m on every side),
/// snapped to the map's cells so that local cells are map cells.
LocalGrid cut_local_box(const map::IntermediateMap& map, double min_x_m, double min_y_m,
                        double max_x_m, double max_y_m, double pad_m,
                        bool border_is_obstacle = false,
                        search::CellDistance rule = search::CellDistance::cell_squares);

}  // namespace offroad::local
