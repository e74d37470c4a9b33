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
std::vector<SampledPair> sample_pairs(const search::OccupancyGrid& grid, const geo::GridSpec& spec,
                                      std::size_t count, double min_distance_m, std::uint64_t seed);

}  // namespace offroad::planner
