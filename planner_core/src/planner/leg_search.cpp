#include "offroad/planner/leg_search.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <queue>
#include <stdexcept>
#include <utility>

#include "offroad/collision/passages.hpp"
#include "offroad/planner/shortcut.hpp"
#include "offroad/route/route.hpp"

namespace offroad::planner {

using geo::XY;
using search::Cell;
using search::SearchStatus;

double SearchBudget::left_s() const {
    return std::max(0.0, deadline_s - clock->elapsed_s());
}

search::SearchLimits SearchBudget::limits() const {
    search::SearchLimits l;
    l.time_limit_s = left_s();
    l.cancel = cancel;
    return l;
}

namespace {

double octile_step(const Cell& a, const Cell& b) {
    return (a.x != b.x && a.y != b.y) ? std::numbers::sqrt2 : 1.0;
}

}  // namespace

Cell cell_of(const XY& g) {
    return {static_cast<int>(std::floor(g.x)), static_cast<int>(std::floor(g.y))};
}

double path_cells(const std::vector<Cell>& path) {
    double len = 0.0;
    for (std::size_t i = 1; i < path.size(); ++i) len += octile_step(path[i - 1], path[i]);
    return len;
}

std::vector<Cell> escape_path(const search::OccupancyGrid& grid,
                              const search::OccupancyGrid& target, const Cell& from, int radius) {
    if (target.free(from.x, from.y)) return {from};
    if (grid.blocked(from.x, from.y)) return {};
    const int side = 2 * radius + 1;
    const auto idx = [&](int x, int y) {
        return static_cast<std::size_t>(y - from.y + radius) * side +
               static_cast<std::size_t>(x - from.x + radius);
    };
    std::vector<double> dist(static_cast<std::size_t>(side) * side,
                             std::numeric_limits<double>::infinity());
    std::vector<int> parent(dist.size(), -1);
    using Item = std::pair<double, std::size_t>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
    dist[idx(from.x, from.y)] = 0.0;
    open.push({0.0, idx(from.x, from.y)});
    while (!open.empty()) {
        const auto [d, k] = open.top();
        open.pop();
        if (d > dist[k]) continue;
        const int x = from.x - radius + static_cast<int>(k % side);
        const int y = from.y - radius + static_cast<int>(k / side);
        if (target.free(x, y)) {
            std::vector<Cell> out;
            for (int q = static_cast<int>(k); q >= 0; q = parent[static_cast<std::size_t>(q)])
                out.push_back({from.x - radius + q % side, from.y - radius + q / side});
            std::reverse(out.begin(), out.end());
            return out;
        }
        for (int dy = -1; dy <= 1; ++dy) {
            for (int dx = -1; dx <= 1; ++dx) {
                if (dx == 0 && dy == 0) continue;
                const int nx = x + dx;
                const int ny = y + dy;
                if (std::abs(nx - from.x) > radius || std::abs(ny - from.y) > radius) continue;
                if (grid.blocked(nx, ny)) continue;
                if (dx != 0 && dy != 0 && (grid.blocked(x + dx, y) || grid.blocked(x, y + dy)))
                    continue;
                const double nd = d + ((dx != 0 && dy != 0) ? std::numbers::sqrt2 : 1.0);
                const std::size_t nk = idx(nx, ny);
                if (nd < dist[nk]) {
                    dist[nk] = nd;
                    parent[nk] = static_cast<int>(k);
                    open.push({nd, nk});
                }
            }
        }
    }
    return {};
}

std::vector<XY> leg_polyline(const std::vector<Cell>& path, const XY& from, const XY& to,
                             const collision::PassageSet* passages) {
    if (passages != nullptr && passages->any_opened()) {
        auto through = passages->polyline_through(path, from, to);
        if (!through)
            throw std::logic_error("leg_polyline: a path through a passage that is not end to end");
        return std::move(*through);
    }
    std::vector<XY> c = collision::turning_points(path);
    std::vector<XY> out{from};
    for (std::size_t i = 1; i + 1 < c.size(); ++i) out.push_back(c[i]);
    out.push_back(to);
    return out;
}

LegSearcher::LegSearcher(const search::OccupancyGrid& grid, const search::OccupancyGrid* comfort,
                         double cell_size_m, search::SearchWorkspace& workspace,
                         const PlannerParams& p, SearchBudget budget, LegPricing pricing,
                         const collision::PassageSet* passages)
    : grid_(passages != nullptr ? passages->search_grid() : grid),
      pull_(grid),
      comfort_(comfort),
      passages_(passages),
      workspace_(workspace),
      method_(p.search),
      comfort_detour_(p.comfort_detour),
      shortcut_(p.shortcut_legs),
      tighten_passes_(p.tighten_passes),
      budget_(budget),
      pricing_(pricing) {
    if (pricing.field != nullptr && pricing.cost == nullptr)
        throw std::invalid_argument("LegSearcher: a cost field needs its travel cost");
    if (budget.clock == nullptr)
        throw std::invalid_argument("LegSearcher: the budget has no clock");
    if (!(cell_size_m > 0.0))
        throw std::invalid_argument("LegSearcher: cell size must be positive");
    if (comfort && (comfort->width() != grid.width() || comfort->height() != grid.height()))
        throw std::invalid_argument("LegSearcher: the comfort grid differs in size from the grid");
    if (passages != nullptr && &passages->grid() != &grid)
        throw std::invalid_argument("LegSearcher: the passages are of another grid");
    // Escapes search this many cells round an end: twice the band between the two clearances,
    // in cells, plus 4.
    if (comfort)
        escape_radius_ = static_cast<int>(std::ceil(2.0 * (p.comfort_clearance_m - p.clearance_m) /
                                                    cell_size_m)) +
                         4;
}

search::SearchResult LegSearcher::run(const search::OccupancyGrid& g, const Cell& a, const Cell& b,
                                      const search::SearchLimits& l, double& cost, bool comfort,
                                      const search::CostField* comfort_field) {
    search::SearchResult r;
    if (uniform()) {
        r = method_ == SearchMethod::jps ? search::jps(g, a, b, workspace_, l)
                                         : search::astar(g, a, b, workspace_, l);
        cost = pricing_.per_cell * r.length_cells;
    } else {
        const bool own = comfort && comfort_field != nullptr;
        const search::CostField& field = own ? *comfort_field : *pricing_.field;
        auto cr = pricing_.exact
                      ? search::cost_search(g, field, *pricing_.cost, a, b, workspace_, l,
                                            pricing_.options.exact)
                      : search::guided_cost_search(g, field, *pricing_.cost, a, b, workspace_, l,
                                                   guided(!comfort || own, comfort && !own));
        cost = cr.cost;
        if (cr.shortest_fallback) ++fallbacks_;
        r = std::move(cr);
    }
    expanded_ += r.expanded;
    return r;
}

Leg LegSearcher::search(const Cell& a, const Cell& b) {
    Leg out;
    out.r = run(grid_, a, b, budget_.limits(), out.cost);
    out.optimum_cells = out.r.length_cells;
    // A path must go through every passage it enters end to end (it does on the search grid;
    // this keeps a polyline through blocked cells from ever being made).
    const auto through = [this](const std::vector<Cell>& path) {
        if (passages_ == nullptr || !passages_->any_opened() || path.empty()) return true;
        const XY c0{path.front().x + 0.5, path.front().y + 0.5};
        const XY c1{path.back().x + 0.5, path.back().y + 0.5};
        return passages_->polyline_through(path, c0, c1).has_value();
    };
    if (out.r.status == SearchStatus::found && !through(out.r.path)) {
        out.r.status = SearchStatus::no_path;
        out.r.path.clear();
    }
    if (out.r.status != SearchStatus::found || !comfort_) return out;
    const auto ea = escape_path(grid_, *comfort_, a, escape_radius_);
    const auto eb = escape_path(grid_, *comfort_, b, escape_radius_);
    if (ea.empty() || eb.empty()) return out;
    const double ends = path_cells(ea) + path_cells(eb);
    auto l = budget_.limits();
    double ends_cost = 0.0;
    if (uniform()) {
        l.max_cost_cells = (1.0 + comfort_detour_) * out.r.length_cells - ends + 1e-9;
    } else {  // the bound is on the cost; eb is driven from the comfort grid to b
        const std::vector<Cell> back(eb.rbegin(), eb.rend());
        const auto& m = pricing_.field->map();
        ends_cost =
            search::path_cost(m, *pricing_.cost, ea) + search::path_cost(m, *pricing_.cost, back);
        l.max_cost_cells = (1.0 + comfort_detour_) * out.cost - ends_cost + 1e-9;
    }
    if (l.max_cost_cells < 0.0) return out;
    double comfort_cost = 0.0;
    auto rc = comfort_search(ea.back(), eb.back(), l, comfort_cost);
    if (rc.status != SearchStatus::found) return out;
    std::vector<Cell> path = ea;
    path.insert(path.end(), rc.path.begin() + 1, rc.path.end());
    for (auto it = eb.rbegin() + 1; it != eb.rend(); ++it) path.push_back(*it);
    if (!through(path)) return out;
    out.plain_path = std::move(out.r.path);
    out.r.path = std::move(path);
    out.r.length_cells = rc.length_cells + ends;
    out.cost = uniform() ? pricing_.per_cell * out.r.length_cells : comfort_cost + ends_cost;
    out.comfort = true;
    return out;
}

// Under a non-uniform cost: none when the comfort grid's parts say no path joins the ends; then
// on the search grid's field (whose Dijkstra from this goal the plain search has just made, so
// only the corridor is searched), and when its corridors miss, on the comfort grid's own field
// (whose corridor holds a path).
search::SearchResult LegSearcher::comfort_search(const Cell& a, const Cell& b,
                                                 const search::SearchLimits& l, double& cost) {
    if (uniform()) return run(*comfort_, a, b, l, cost, true);
    if (pricing_.comfort_parts != nullptr &&
        pricing_.comfort_parts->part(a.x, a.y) != pricing_.comfort_parts->part(b.x, b.y)) {
        search::SearchResult none;
        none.status = SearchStatus::no_path;
        return none;
    }
    auto r = run(*comfort_, a, b, l, cost, true);
    if (r.status != SearchStatus::no_path || pricing_.comfort_field == nullptr) return r;
    const std::size_t spent = r.expanded;
    r = run(*comfort_, a, b, l, cost, true, pricing_.comfort_field);
    r.expanded += spent;
    return r;
}

double LegSearcher::polyline_cost(const std::vector<XY>& pts) const {
    double sum = 0.0;
    for (std::size_t i = 1; i < pts.size(); ++i)
        sum += search::segment_cost(pricing_.field->map(), *pricing_.cost, pts[i - 1], pts[i]);
    return sum;
}

std::vector<XY> LegSearcher::pull(const std::vector<Cell>& path, const search::OccupancyGrid& g,
                                  const XY& from, const XY& to) const {
    std::vector<std::pair<std::size_t, std::size_t>> axes;
    std::vector<XY> pts;
    if (passages_ != nullptr && passages_->any_opened()) {
        auto through = passages_->polyline_through(path, from, to, &axes);
        if (!through)
            throw std::logic_error("LegSearcher: a path through a passage that is not end to end");
        pts = std::move(*through);
    } else {
        pts = leg_polyline(path, from, to);
    }
    if (!shortcut_) return pts;
    SegmentCost cost;
    if (!uniform())
        cost = [this](const XY& a, const XY& b) {
            return search::segment_cost(pricing_.field->map(), *pricing_.cost, a, b);
        };
    const auto pull_part = [&](std::vector<XY> part) {
        auto out = shortcut_path(part, g, cost);
        if (tighten_passes_ > 0) out = tighten_path(std::move(out), g, cost, tighten_passes_);
        return out;
    };
    // The stretches between passages are pulled on their own; an axis is kept as it is, so the
    // route leaves a passage along it as far as its end (where there is room to turn).
    std::vector<XY> out;
    std::size_t start = 0;
    const auto append = [&out](const std::vector<XY>& part) {
        for (const auto& q : part)
            if (out.empty() || q.x != out.back().x || q.y != out.back().y) out.push_back(q);
    };
    for (const auto& [a, b] : axes) {
        append(pull_part({pts.begin() + static_cast<std::ptrdiff_t>(start),
                          pts.begin() + static_cast<std::ptrdiff_t>(a) + 1}));
        append({pts.begin() + static_cast<std::ptrdiff_t>(a),
                pts.begin() + static_cast<std::ptrdiff_t>(b) + 1});
        start = b;
    }
    append(pull_part({pts.begin() + static_cast<std::ptrdiff_t>(start), pts.end()}));
    return out;
}

std::vector<XY> LegSearcher::polyline(const Leg& l, const XY& from, const XY& to) const {
    if (!l.comfort) return pull(l.r.path, pull_, from, to);
    auto comfy = pull(l.r.path, *comfort_, from, to);
    auto plain = pull(l.plain_path, pull_, from, to);
    if (!uniform())
        return polyline_cost(comfy) <= (1.0 + comfort_detour_) * polyline_cost(plain) ? comfy
                                                                                      : plain;
    return route::polyline_length(comfy) <= (1.0 + comfort_detour_) * route::polyline_length(plain)
               ? comfy
               : plain;
}

}  // namespace offroad::planner
