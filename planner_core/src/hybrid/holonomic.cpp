#include "holonomic.hpp"

#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <queue>
#include <utility>

namespace offroad::hybrid::detail {

std::vector<float> holonomic_distances(const local::LocalGrid& grid, double clearance_m, int goal_cell) {
    const int w = grid.width;
    const int h = grid.height;
    const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
    constexpr float kInf = std::numeric_limits<float>::infinity();
    std::vector<float> dist(n, kInf);
    if (goal_cell < 0 || static_cast<std::size_t>(goal_cell) >= n) return dist;
    const auto free = [&](std::size_t k) { return local::clears(grid.distance_m[k], clearance_m); };
    if (!free(static_cast<std::size_t>(goal_cell))) return dist;

    const float straight = static_cast<float>(grid.cell_m);
    const float diagonal = static_cast<float>(grid.cell_m * std::sqrt(2.0));
    using Entry = std::pair<float, int>;  // (distance, cell); ties by cell index: deterministic
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
    dist[static_cast<std::size_t>(goal_cell)] = 0.0f;
    open.push({0.0f, goal_cell});
    while (!open.empty()) {
        const auto [d, c] = open.top();
        open.pop();
        if (d > dist[static_cast<std::size_t>(c)]) continue;
        const int i = c % w;
        const int j = c / w;
        for (int dj = -1; dj <= 1; ++dj) {
            const int nj = j + dj;
            if (nj < 0 || nj >= h) continue;
            for (int di = -1; di <= 1; ++di) {
                if (di == 0 && dj == 0) continue;
                const int ni = i + di;
                if (ni < 0 || ni >= w) continue;
                const std::size_t k = static_cast<std::size_t>(nj) * static_cast<std::size_t>(w) + static_cast<std::size_t>(ni);
                if (!free(k)) continue;
                const float nd = d + ((di != 0 && dj != 0) ? diagonal : straight);
                if (nd < dist[k]) {
                    dist[k] = nd;
                    open.push({nd, static_cast<int>(k)});
                }
            }
        }
    }
    return dist;
}

}  // namespace offroad::hybrid::detail
