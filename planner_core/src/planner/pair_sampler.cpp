#include "offroad/planner/pair_sampler.hpp"

#include <cmath>
#include <random>

namespace offroad::planner {

std::vector<SampledPair> sample_pairs(const search::OccupancyGrid& grid, const geo::GridSpec& spec,
                                      std::size_t count, double min_distance_m, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    auto uniform = [&](double lo, double hi) {
        return lo + (hi - lo) * (static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0));
    };
    auto free_point = [&](geo::XY& out) {
        const double u = uniform(0.0, spec.width);
        const double v = uniform(0.0, spec.height);
        if (!grid.free(static_cast<int>(u), static_cast<int>(v))) return false;
        out = spec.grid_to_planning(u, v);
        return true;
    };
    std::vector<SampledPair> pairs;
    std::size_t rejected = 0;
    while (pairs.size() < count && rejected < 1000 * count) {
        SampledPair p;
        if (!free_point(p.start_m) || !free_point(p.goal_m) ||
            std::hypot(p.goal_m.x - p.start_m.x, p.goal_m.y - p.start_m.y) < min_distance_m) {
            ++rejected;
            continue;
        }
        p.start_bearing_deg = std::floor(uniform(0.0, 360.0) * 10.0) / 10.0;
        p.goal_bearing_deg = std::floor(uniform(0.0, 360.0) * 10.0) / 10.0;
        pairs.push_back(p);
    }
    return pairs;
}

}  // namespace offroad::planner
