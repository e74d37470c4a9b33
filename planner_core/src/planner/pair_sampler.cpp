#include "offroad/planner/pair_sampler.hpp"

#include <cmath>
#include <cstdint>
#include <random>
#include <unordered_set>
#include <vector>

#include "offroad/collision/checker.hpp"
#include "offroad/kinematics/curves.hpp"

namespace offroad::planner {

std::vector<SampledPair> sample_pairs(const search::OccupancyGrid& grid, const geo::GridSpec& spec,
                                      std::size_t count, double min_distance_m, std::uint64_t seed,
                                      double drivable_radius_m) {
    std::mt19937_64 rng(seed);
    const collision::GridChecker checker(grid, spec);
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
        // Whether a forward-only vehicle at `at` heading along `bearing` can get away from it
        // (sign +1), or come to it driving forwards (sign -1): a small search over 1 m arcs of
        // curvature 0 and +-1/radius must reach 3 radii from the pose (a pose facing a wall, or in
        // a pocket only reversing leaves, has no forward route at all).
        const auto usable = [&](const geo::XY& at, double bearing_deg, double sign) {
            if (!(drivable_radius_m > 0.0)) return true;
            std::vector<kinematics::Pose2> open{{at.x, at.y, (90.0 - bearing_deg) * M_PI / 180.0}};
            std::unordered_set<std::uint64_t> seen;
            const auto key = [&](const kinematics::Pose2& q) {
                const auto i =
                    static_cast<std::int64_t>(std::floor((q.x_m - at.x) / 0.5)) + (1 << 20);
                const auto j =
                    static_cast<std::int64_t>(std::floor((q.y_m - at.y) / 0.5)) + (1 << 20);
                const auto h = static_cast<std::int64_t>(std::floor(
                                   std::remainder(q.theta_rad, 2 * M_PI) / (M_PI / 8) + 8.5)) &
                               15;
                return static_cast<std::uint64_t>((i << 26) ^ (j << 5) ^ h);
            };
            for (std::size_t n = 0; n < open.size() && n < 3000; ++n) {
                const kinematics::Pose2 from = open[n];
                for (const double kappa :
                     {0.0, 1.0 / drivable_radius_m, -1.0 / drivable_radius_m}) {
                    bool clear = true;
                    kinematics::Pose2 q = from;
                    for (double s = 0.1; s <= 1.0 + 1e-9 && clear; s += 0.1) {
                        q = kinematics::advance(from, kappa, sign * s);
                        clear = checker.point_free({q.x_m, q.y_m});
                    }
                    if (!clear) continue;
                    if (std::hypot(q.x_m - at.x, q.y_m - at.y) >= 3.0 * drivable_radius_m)
                        return true;
                    if (seen.insert(key(q)).second) open.push_back(q);
                }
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
        if (!draw_bearing(p.start_m, 1.0, p.start_bearing_deg) ||
            !draw_bearing(p.goal_m, -1.0, p.goal_bearing_deg)) {
            ++rejected;
            continue;
        }
        pairs.push_back(p);
    }
    return pairs;
}

}  // namespace offroad::planner
