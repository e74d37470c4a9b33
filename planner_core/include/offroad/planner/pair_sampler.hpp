#pragma once
// Seeded random start/goal pairs in free space, for benchmarks and acceptance tests.

#include <cstdint>
#include <vector>

#include "offroad/geo/frame.hpp"
#include "offroad/search/occupancy.hpp"

namespace offroad::planner {

/// A start/goal pair in planning metres with compass bearings in degrees.
struct SampledPair {
    geo::XY start_m;
    geo::XY goal_m;
    double start_bearing_deg = 0.0;
    double goal_bearing_deg = 0.0;
};

/// `count` pairs whose cells are free in `grid` (so clear by its clearance), at least
/// min_distance_m apart, with uniform random bearings. Deterministic for a seed. Gives up (fewer
/// pairs) after 1000 x count rejected draws.
/// drivable_radius_m > 0: only bearings a forward-only vehicle with that turning radius can use
/// are kept — from the start it can drive, and to the goal it can arrive, over 3 radii (a small
/// search over 1 m arcs of curvature 0 and +-1/radius, checked every 0.1 m in `grid`); bearings
/// are redrawn (up to 50 per pose) for a pose that faces a wall or sits in a pocket only
/// reversing leaves, and the pose is dropped when none works. Bearings are
/// taken as planning-frame headings here (grid convergence ignored: < 1 degree on a map).
std::vector<SampledPair> sample_pairs(const search::OccupancyGrid& grid, const geo::GridSpec& spec,
                                      std::size_t count, double min_distance_m, std::uint64_t seed,
                                      double drivable_radius_m = 0.0);

}  // namespace offroad::planner
