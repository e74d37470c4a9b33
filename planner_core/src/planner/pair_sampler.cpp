#include "offroad/planner/pair_sampler.hpp"

#include <cmath>
#include <random>

#include "offroad/kinematics/curves.hpp"

namespace offroad::planner {

std::vector<SampledPair> sample_pairs(const search::OccupancyGrid& grid, const geo::GridSpec& spec,
                                      std::size_t count, double min_distance_m, std::uint64_t seed,
                                      double drivable_radius_m) {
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
        // Whether a vehicle at `at` heading along `bearing` can move forwards (sign +1) or arrive
        // there driving forwards (sign -1) over drivable_radius_m on some steering.
        const auto usable = [&](const geo::XY& at, double bearing_deg, double sign) {
            if (!(drivable_radius_m > 0.0)) return true;
            const kinematics::Pose2 pose{at.x, at.y, (90.0 - bearing_deg) * M_PI / 180.0};
            for (const double kappa : {0.0, 1.0 / drivable_radius_m, -1.0 / drivable_radius_m}) {
                bool clear = true;
                for (double s = 0.1; s <= drivable_radius_m + 1e-9 && clear; s += 0.1) {
                    const auto q = kinematics::advance(pose, kappa, sign * s);
                    const geo::XY g = spec.planning_to_grid(q.x_m, q.y_m);
                    clear = grid.free(static_cast<int>(std::floor(g.x)), static_cast<int>(std::floor(g.y)));
                }
                if (clear) return true;
            }
            return false;
        };
        const auto draw_bearing = [&](const geo::XY& at, double sign, double& out) {
            for (int k = 0; k < 50; ++k) {
                out = std::floor(uniform(0.0, 360.0) * 10.0) / 10.0;
                if (usable(at, out, sign)) return true;
            }
            return false;
        };
        if (!draw_bearing(p.start_m, 1.0, p.start_bearing_deg) || !draw_bearing(p.goal_m, -1.0, p.goal_bearing_deg)) {
            ++rejected;
            continue;
        }
        pairs.push_back(p);
    }
    return pairs;
}

}  // namespace offroad::planner
