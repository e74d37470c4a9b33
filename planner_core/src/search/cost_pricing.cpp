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

namespace {

/// Calls piece(p, q, cls) for the n equal pieces p -> q of the segment a -> b (grid
/// coordinates), cls the class of the cell under the piece's midpoint (outside off the map).
template <class Piece>
void for_each_piece(const map::IntermediateMap& map, const geo::XY& a, const geo::XY& b, int n,
                    Piece&& piece) {
    geo::XY p = a;
    for (int i = 1; i <= n; ++i) {
        const double t = static_cast<double>(i) / n;
        const geo::XY q{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
        const int cx = static_cast<int>(std::floor(0.5 * (p.x + q.x)));
        const int cy = static_cast<int>(std::floor(0.5 * (p.y + q.y)));
        piece(p, q, map.contains(cx, cy) ? map.at(cx, cy) : map::CellClass::outside);
        p = q;
    }
}

}  // namespace

double segment_cost(const map::IntermediateMap& map, const terrain::TravelCost& cost,
                    const geo::XY& a, const geo::XY& b) {
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    const int n = std::max(1, static_cast<int>(std::ceil(len / 0.5)));
    const auto& spec = map.grid();
    const bool grade = cost.objective() == terrain::Objective::time && cost.terrain() != nullptr;
    const detail::PerM per = detail::leg_costs(cost);
    bool outside = false;
    double sum = 0.0;  // no grade: of the per-metre costs (the pieces are equal); else of steps
    for_each_piece(map, a, b, n, [&](const geo::XY& p, const geo::XY& q, map::CellClass cls) {
        if (cls == map::CellClass::outside || (grade && !map::is_traversable(cls))) {
            outside = true;  // (no grade: other blocked classes cost infinity per metre)
            return;
        }
        sum += grade ? cost.step(leg_class(cls), spec.grid_to_planning(p.x, p.y),
                                 spec.grid_to_planning(q.x, q.y))
                     : per[static_cast<std::size_t>(cls)];
    });
    if (outside) return kInf;
    return grade ? sum : sum * (len / n) * spec.cell_size_m;
}

}  // namespace offroad::search
