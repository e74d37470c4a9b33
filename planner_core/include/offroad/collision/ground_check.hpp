#pragma once
// Ground check of a finished path: exact distances from its points to the true geometry of the
// blocking features (and to the cells outside the map), so a path planned on the optimistic
// centre-to-centre grid is accepted only when it keeps the clearance on the ground
// (collision/ground_rule.hpp).

#include <functional>
#include <memory>
#include <vector>

#include "offroad/geo/frame.hpp"
#include "offroad/map/classes.hpp"

namespace offroad::map {
class IntermediateMap;
class MapBuilder;
}  // namespace offroad::map
namespace offroad::search {
class OccupancyGrid;
}

namespace offroad::collision {

/// Distance in metres from a point (grid coordinates) to the nearest point of a non-traversable
/// cell — its square; for a steep cell its centre, where the slope was sampled — (only_outside:
/// of a cell no feature geometry explains — outside the map or the raster's data, or steep) or of
/// the area beyond the
/// grid, searched up to limit_m (returns a value >= limit_m when nothing is that close).
/// nearest, when given and something is that close: that cell's class (outside beyond the grid).
double distance_to_blocked_m(const map::IntermediateMap& m, const geo::XY& point_grid,
                             double limit_m, bool only_outside = false,
                             map::CellClass* nearest = nullptr);

/// The true geometry of what blocks near a box of the map (grid coordinates), for exact
/// clearances of many points in it: every blocking feature's area there (polygons, buffered lines
/// and points, restricted areas) less what the carvers that clear its class take of it (a bridge
/// over water, a passable area), as Boost.Geometry polygons made once; the cells outside the map
/// and the centres of steep cells. With land cover (whose blocked cells have no geometry) the
/// blocked cells' squares stand for all of it. Immutable; distance_m may be called concurrently.
class BlockingArea {
  public:
    /// The geometry that may lie within reach_cells of the box [min_g, max_g].
    BlockingArea(const map::MapBuilder& builder, const geo::XY& min_g, const geo::XY& max_g,
                 double reach_cells);
    ~BlockingArea();
    BlockingArea(BlockingArea&&) noexcept;
    BlockingArea& operator=(BlockingArea&&) noexcept;
    BlockingArea(const BlockingArea&) = delete;
    BlockingArea& operator=(const BlockingArea&) = delete;

    /// Exact distance in metres from p (grid coordinates, within reach_cells of the box) to the
    /// blocking geometry, or a value >= limit_m when nothing is that close (limit_m should not
    /// exceed the reach). 0 inside it.
    double distance_m(const geo::XY& p, double limit_m) const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

/// Result of check_path.
struct GroundCheck {
    bool ok = true;
    int measured = 0;  ///< points that needed an exact distance
    geo::XY worst_m;   ///< the first point too close (planning metres), when !ok
};

/// Whether every point of the polyline (planning metres), sampled at most sample_step_m(cell)
/// apart (vertices included), keeps at least clearance_m - kCheckTolerance_m from obstacles:
/// points in cells that `ground_grid` (the ground rule's clearance grid at clearance_m) has free
/// pass at once; the others are measured to the blocked cells' squares (steep cells: to their
/// centres), and when that is too close, to the true geometry of the blocking features (polygons,
/// buffered lines and points, restricted areas; near a carving feature — a bridge over water, a
/// passable area — what the carver's true area leaves of the blocker's), to the squares of the
/// cells outside the map and to the centres of the steep cells; with land cover (whose blocked
/// cells have no geometry) the cells decide.
/// Between samples a checked path keeps clearance_m - kCheckTolerance_m - kSampleTolerance_m.
/// off_surface, when given, says which points (grid coordinates) are not on the surface grid —
/// on a sealed way of the trail network (a road tunnel; a motorway for a vehicle that drives
/// them: trails::TrailNetwork::on_sealed_step): they pass without a measurement.
GroundCheck check_path(const std::vector<geo::XY>& points_m, const map::MapBuilder& builder,
                       const search::OccupancyGrid& ground_grid, double clearance_m,
                       const std::function<bool(const geo::XY&)>& off_surface = {});

}  // namespace offroad::collision
