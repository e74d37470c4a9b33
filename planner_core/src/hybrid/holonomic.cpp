#include "offroad/hybrid/holonomic.hpp"

#include <cmath>
#include <limits>

#include "offroad/collision/checker.hpp"
#include "offroad/hybrid/cost_model.hpp"

namespace offroad::hybrid {

namespace {
constexpr float kInf = std::numeric_limits<float>::infinity();
}

HolonomicField::HolonomicField(const local::LocalGrid& grid, double clearance_m, int goal_cell,
                               const CostModel* cost)
    : grid_(&grid), clearance_m_(clearance_m), cost_(cost) {
    const std::size_t n =
        static_cast<std::size_t>(grid.width) * static_cast<std::size_t>(grid.height);
    dist_.assign(n, kInf);
    done_.assign(n, 0);
    if (goal_cell < 0 || static_cast<std::size_t>(goal_cell) >= n) return;
    if (!free(static_cast<std::size_t>(goal_cell))) return;
    dist_[static_cast<std::size_t>(goal_cell)] = 0.0f;
    open_.push({0.0f, goal_cell});
}

bool HolonomicField::free(std::size_t k) const {
    return collision::clears(static_cast<double>(grid_->distance_m[k]), clearance_m_) &&
           (cost_ == nullptr || std::isfinite(cost_->per_m(k)));
}

float HolonomicField::at(int cell) {
    if (grid_ == nullptr || cell < 0 || static_cast<std::size_t>(cell) >= dist_.size()) return kInf;
    const auto target = static_cast<std::size_t>(cell);
    if (done_[target] != 0) return dist_[target];
    if (!free(target)) return kInf;
    const int w = grid_->width;
    const int h = grid_->height;
    const float straight = static_cast<float>(grid_->cell_m);
    const float diagonal = static_cast<float>(grid_->cell_m * std::sqrt(2.0));
    const auto weight = [&](std::size_t k) {
        return cost_->per_m_table()[static_cast<std::size_t>(grid_->class_of(k))];
    };
    while (!open_.empty() && done_[target] == 0) {
        const auto [d, c] = open_.top();
        open_.pop();
        const auto ck = static_cast<std::size_t>(c);
        if (done_[ck] != 0 || d > dist_[ck]) continue;
        done_[ck] = 1;
        ++settled_;
        const int i = c % w;
        const int j = c / w;
        for (int dj = -1; dj <= 1; ++dj) {
            const int nj = j + dj;
            if (nj < 0 || nj >= h) continue;
            for (int di = -1; di <= 1; ++di) {
                if (di == 0 && dj == 0) continue;
                const int ni = i + di;
                if (ni < 0 || ni >= w) continue;
                const std::size_t k = static_cast<std::size_t>(nj) * static_cast<std::size_t>(w) +
                                      static_cast<std::size_t>(ni);
                if (done_[k] != 0 || !free(k)) continue;
                const float step = (di != 0 && dj != 0) ? diagonal : straight;
                const float nd =
                    cost_ == nullptr ? d + step : d + step * 0.5f * (weight(ck) + weight(k));
                if (nd < dist_[k]) {
                    dist_[k] = nd;
                    open_.push({nd, static_cast<int>(k)});
                }
            }
        }
    }
    return done_[target] != 0 ? dist_[target] : kInf;
}

}  // namespace offroad::hybrid
