// The cost searches' public step, path and segment prices (cost_search.hpp), by the one step
// pricer of the searches (cost_pricing.hpp's Pricing, TravelCost's step_between and step).

#include <cmath>

#include "cost_pricing.hpp"

namespace offroad::search {

using detail::kInf;

double step_cost(const map::IntermediateMap& map, const terrain::TravelCost& cost, Cell a, Cell b) {
    return detail::Pricing(map, cost).cell_step(a, b);
}

double path_cost(const map::IntermediateMap& map, const terrain::TravelCost& cost,
                 const std::vector<Cell>& path) {
    double sum = 0.0;
    for (std::size_t i = 1; i < path.size(); ++i) sum += step_cost(map, cost, path[i - 1], path[i]);
    return sum;
}

double segment_cost(const map::IntermediateMap& map, const terrain::TravelCost& cost,
                    const geo::XY& a, const geo::XY& b) {
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    const int n = std::max(1, static_cast<int>(std::ceil(len / 0.5)));
    const auto& spec = map.grid();
    if (cost.objective() != terrain::Objective::time || cost.terrain() == nullptr) {
        // No grade: every step costs its class's per-metre cost times the (equal) step length.
        const detail::PerM per = detail::leg_costs(cost);
        double per_sum = 0.0;
        geo::XY p = a;
        for (int i = 1; i <= n; ++i) {
            const double t = static_cast<double>(i) / n;
            const geo::XY q{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
            const int cx = static_cast<int>(std::floor(0.5 * (p.x + q.x)));
            const int cy = static_cast<int>(std::floor(0.5 * (p.y + q.y)));
            if (!map.contains(cx, cy)) return kInf;
            per_sum += per[map.cells()[map.index(cx, cy)]];
            p = q;
        }
        return per_sum * (len / n) * spec.cell_size_m;
    }
    double sum = 0.0;
    geo::XY p = a;
    for (int i = 1; i <= n; ++i) {
        const double t = static_cast<double>(i) / n;
        const geo::XY q{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
        const int cx = static_cast<int>(std::floor(0.5 * (p.x + q.x)));
        const int cy = static_cast<int>(std::floor(0.5 * (p.y + q.y)));
        const auto cls = map.contains(cx, cy) ? map.at(cx, cy) : map::CellClass::outside;
        if (!map::is_traversable(cls)) return kInf;
        sum += cost.step(leg_class(cls), spec.grid_to_planning(p.x, p.y),
                         spec.grid_to_planning(q.x, q.y));
        p = q;
    }
    return sum;
}

}  // namespace offroad::search
