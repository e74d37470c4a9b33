// cost_search: A* under a TravelCost with the coarse block heuristic (cost_search.hpp says why).

#include "offroad/search/cost_search.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "search_detail.hpp"

namespace offroad::search {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
using PerM = std::array<double, map::kCellClassCount>;

/// Per-metre cost a leg pays on each cell class (infinity where it may not go).
PerM leg_costs(const terrain::TravelCost& cost) {
    PerM per{};
    for (int i = 0; i < map::kCellClassCount; ++i) {
        const auto c = static_cast<map::CellClass>(i);
        per[static_cast<std::size_t>(i)] = map::is_traversable(c) ? cost.per_m(leg_class(c)) : kInf;
    }
    return per;
}

double mask_min(std::uint16_t mask, const PerM& per) {
    double m = kInf;
    for (unsigned b = mask; b != 0; b &= b - 1)
        m = std::min(m, per[static_cast<std::size_t>(std::countr_zero(b))]);
    return m;
}

/// Elevation at a cell centre (NaN when unknown or without a terrain).
float cell_elevation(const terrain::Terrain* t, const geo::GridSpec& g, int x, int y) {
    if (t == nullptr) return std::numeric_limits<float>::quiet_NaN();
    const auto z = t->elevation_m(g.grid_to_planning(x + 0.5, y + 0.5));
    return z ? static_cast<float>(*z) : std::numeric_limits<float>::quiet_NaN();
}

/// What one search needs to price a step.
struct Pricing {
    const map::IntermediateMap& map;
    const terrain::TravelCost& cost;
    PerM per;
    const terrain::Terrain* terrain;  ///< null unless the time objective has a terrain
    double cell_m;

    Pricing(const map::IntermediateMap& m, const terrain::TravelCost& c)
        : map(m),
          cost(c),
          per(leg_costs(c)),
          terrain(c.objective() == terrain::Objective::time ? c.terrain() : nullptr),
          cell_m(m.cell_size_m()) {}

    double per_at(std::uint32_t cell) const { return per[map.cells()[cell]]; }
    /// Step of length len_m from a cell (class cost pa, elevation za) to one of (pb, zb).
    double step(double len_m, double pa, double pb, float za, float zb) const {
        const double base = 0.5 * len_m * (pa + pb);
        if (terrain == nullptr || std::isnan(za) || std::isnan(zb)) return base;
        return base / cost.profile().grade_factor((static_cast<double>(zb) - za) / len_m);
    }
};

/// The coarse heuristic H of cost_search.hpp, computed lazily into the workspace.
class Coarse {
  public:
    Coarse(const CostField& field, const PerM& per, detail::CostSpace& s)
        : f_(field), per_(per), s_(s) {}

    /// Starts (or keeps, when field, goal block and costs are the same) the Dijkstra to goal.
    void begin(Cell goal) {
        const int b = f_.block_cells();
        const std::uint32_t gb = index(goal.x / b, goal.y / b);
        if (s_.field == &f_ && s_.goal_block == gb && s_.per_m == per_ &&
            s_.coarse_h.size() == count())
            return;
        s_.field = &f_;
        s_.goal_block = gb;
        s_.per_m = per_;
        s_.coarse_h.assign(count(), kInf);
        s_.coarse_state.assign(count(), 0);
        s_.coarse_open.clear();
        s_.settled_to = 0.0;
        s_.exhausted = false;
        const int gx = goal.x / b;
        const int gy = goal.y / b;
        for (int y = std::max(0, gy - 1); y <= std::min(f_.blocks_y() - 1, gy + 1); ++y)
            for (int x = std::max(0, gx - 1); x <= std::min(f_.blocks_x() - 1, gx + 1); ++x)
                if (std::isfinite(m(x, y))) push(index(x, y), 0.0);
    }
    /// Settles the start's block, then every block with H up to twice its value.
    void run_for(Cell start) {
        const int b = f_.block_cells();
        const std::uint32_t sb = index(start.x / b, start.y / b);
        while (s_.coarse_state[sb] != 2 && settle_one()) {
        }
        const double bound = 2.0 * s_.coarse_h[sb];
        while (!s_.coarse_open.empty() && s_.coarse_open.front().first <= bound && settle_one()) {
        }
    }
    /// A lower bound of the cost from any cell of the cell's block to the goal.
    double h(int x, int y) const {
        const int b = f_.block_cells();
        const std::uint32_t k = index(x / b, y / b);
        if (s_.coarse_state[k] == 2) return s_.coarse_h[k];
        return s_.exhausted ? kInf : s_.settled_to;
    }

  private:
    std::size_t count() const {
        return static_cast<std::size_t>(f_.blocks_x()) * static_cast<std::size_t>(f_.blocks_y());
    }
    std::uint32_t index(int bx, int by) const {
        return static_cast<std::uint32_t>(by) * static_cast<std::uint32_t>(f_.blocks_x()) +
               static_cast<std::uint32_t>(bx);
    }
    double m(int bx, int by) const { return mask_min(f_.classes(bx, by), per_); }
    /// Least m over the block and its 8 neighbours.
    double big_m(int bx, int by) const {
        double best = kInf;
        for (int y = std::max(0, by - 1); y <= std::min(f_.blocks_y() - 1, by + 1); ++y)
            for (int x = std::max(0, bx - 1); x <= std::min(f_.blocks_x() - 1, bx + 1); ++x)
                best = std::min(best, m(x, y));
        return best;
    }
    void push(std::uint32_t k, double h) {
        if (!(h < s_.coarse_h[k])) return;
        s_.coarse_h[k] = h;
        s_.coarse_state[k] = 1;
        s_.coarse_open.emplace_back(h, k);
        std::push_heap(s_.coarse_open.begin(), s_.coarse_open.end(), std::greater<>{});
    }
    /// Settles the cheapest open block; false when none is left.
    bool settle_one() {
        while (!s_.coarse_open.empty()) {
            std::pop_heap(s_.coarse_open.begin(), s_.coarse_open.end(), std::greater<>{});
            const auto [h, k] = s_.coarse_open.back();
            s_.coarse_open.pop_back();
            if (s_.coarse_state[k] == 2 || h > s_.coarse_h[k]) continue;
            s_.coarse_state[k] = 2;
            s_.settled_to = h;
            const int bx = static_cast<int>(k % static_cast<std::uint32_t>(f_.blocks_x()));
            const int by = static_cast<int>(k / static_cast<std::uint32_t>(f_.blocks_x()));
            const double side_m = f_.block_cells() * f_.map().cell_size_m();
            for (int y = std::max(0, by - 1); y <= std::min(f_.blocks_y() - 1, by + 1); ++y) {
                for (int x = std::max(0, bx - 1); x <= std::min(f_.blocks_x() - 1, bx + 1); ++x) {
                    const std::uint32_t n = index(x, y);
                    if (s_.coarse_state[n] == 2 || !std::isfinite(m(x, y))) continue;
                    push(n, h + side_m * big_m(x, y));  // the step from n towards the goal
                }
            }
            return true;
        }
        s_.exhausted = true;
        return false;
    }

    const CostField& f_;
    const PerM& per_;
    detail::CostSpace& s_;
};

float round_down(double h) {
    if (!std::isfinite(h)) return std::numeric_limits<float>::infinity();
    float f = static_cast<float>(h);
    if (static_cast<double>(f) > h) f = std::nextafter(f, 0.0F);
    return f;
}

/// The A* loop of cost_search (start != goal, both free).
void run_search(const OccupancyGrid& grid, const Pricing& pr, Coarse& coarse, Cell start, Cell goal,
                detail::CostSpace& s, const SearchLimits& limits, CostSearchResult& result) {
    using detail::kLegalMoves;
    constexpr int kDx[9] = {-1, 0, 1, -1, 0, 1, -1, 0, 1};
    constexpr int kDy[9] = {-1, -1, -1, 0, 0, 0, 1, 1, 1};
    detail::LimitGuard guard(limits, 2048);
    const auto w = static_cast<std::uint32_t>(grid.width());
    const double lb_m = mask_min(0xFFFF, pr.per) * pr.cell_m;  // octile x cell x m_min
    const auto heuristic = [&](int x, int y) {
        const double oct = detail::octile(x, y, goal.x, goal.y).value() * lb_m;
        return round_down(std::max(oct, coarse.h(x, y)));
    };
    const std::uint32_t start_cell = static_cast<std::uint32_t>(start.y) * w + start.x;
    const std::uint32_t goal_cell = static_cast<std::uint32_t>(goal.y) * w + goal.x;
    s.store.begin();
    s.heap.clear();
    bool fresh = false;
    auto& s0 = s.store.get(start_cell, fresh);
    s0.g = 0.0;
    s0.elevation = cell_elevation(pr.terrain, pr.map.grid(), start.x, start.y);
    s0.h = heuristic(start.x, start.y);
    detail::heap_push(s.heap, detail::open_entry(s0.h, 0.0, start_cell, start.y));
    result.status = SearchStatus::no_path;
    while (!s.heap.empty()) {
        const detail::OpenEntry top = detail::heap_pop(s.heap);
        if (std::bit_cast<double>(top.f) > limits.max_cost_cells) break;
        const auto& cur = s.store.at(top.cell);
        const double g = cur.g;
        if (std::bit_cast<double>(top.g) != g) continue;  // stale: reached more cheaply since
        const float z = cur.elevation;
        ++result.expanded;
        if (!guard.tick()) {
            result.status = guard.status();
            break;
        }
        if (top.cell == goal_cell) {
            result.status = SearchStatus::found;
            result.cost = g;
            break;
        }
        const int y = static_cast<int>(top.y);
        const int x = static_cast<int>(top.cell - top.y * w);
        const double pa = pr.per_at(top.cell);
        unsigned moves = kLegalMoves[detail::free_neighbourhood(grid, x, y)];
        while (moves != 0) {
            const int dir = std::countr_zero(moves);
            moves &= moves - 1;
            const int nx = x + kDx[dir];
            const int ny = y + kDy[dir];
            const std::uint32_t ncell = static_cast<std::uint32_t>(ny) * w + nx;
            auto& n = s.store.get(ncell, fresh);
            if (fresh) {
                n.elevation = cell_elevation(pr.terrain, pr.map.grid(), nx, ny);
                n.h = heuristic(nx, ny);
            }
            if (!std::isfinite(n.h)) continue;  // the coarse graph cannot reach the goal
            const double len = (dir & 1) != 0 ? pr.cell_m : pr.cell_m * std::numbers::sqrt2;
            const double ng = g + pr.step(len, pa, pr.per_at(ncell), z, n.elevation);
            if (!(ng < n.g)) continue;
            n.g = ng;
            n.parent = top.cell;
            detail::heap_push(s.heap, detail::open_entry(ng + n.h, ng, ncell, ny));
        }
    }
    if (result.status == SearchStatus::found) {
        for (std::uint32_t c = goal_cell; c != detail::kNone; c = s.store.at(c).parent) {
            result.path.push_back({static_cast<int>(c % w), static_cast<int>(c / w)});
            if (c == start_cell) break;
        }
        std::reverse(result.path.begin(), result.path.end());
        for (std::size_t i = 1; i < result.path.size(); ++i) {
            const bool diag = result.path[i].x != result.path[i - 1].x &&
                              result.path[i].y != result.path[i - 1].y;
            result.length_cells += diag ? std::numbers::sqrt2 : 1.0;
        }
    }
    result.seconds = guard.seconds();
}

}  // namespace

CostField::CostField(const OccupancyGrid& grid, const map::IntermediateMap& map, int block_cells)
    : map_(&map), block_(block_cells) {
    if (map.width() != grid.width() || map.height() != grid.height())
        throw std::invalid_argument("CostField: the map and the grid differ in size");
    if (block_cells < 2) throw std::invalid_argument("CostField: blocks of at least 2 cells");
    bx_ = (grid.width() + block_ - 1) / block_;
    by_ = (grid.height() + block_ - 1) / block_;
    masks_.assign(static_cast<std::size_t>(bx_) * static_cast<std::size_t>(by_), 0);
    const auto cells = map.cells();
    for (int y = 0; y < grid.height(); ++y) {
        std::uint16_t* row = masks_.data() + static_cast<std::size_t>(y / block_) * bx_;
        const std::uint8_t* cls = cells.data() + map.index(0, y);
        for (int x = 0; x < grid.width(); ++x)
            if (grid.free(x, y)) row[x / block_] |= static_cast<std::uint16_t>(1U << (cls[x] & 15));
    }
    for (const auto m : masks_) all_ |= m;
}

double step_cost(const map::IntermediateMap& map, const terrain::TravelCost& cost, Cell a, Cell b) {
    const Pricing pr(map, cost);
    const bool diag = a.x != b.x && a.y != b.y;
    const double len = diag ? pr.cell_m * std::numbers::sqrt2 : pr.cell_m;
    return pr.step(len, pr.per[map.cells()[map.index(a.x, a.y)]],
                   pr.per[map.cells()[map.index(b.x, b.y)]],
                   cell_elevation(pr.terrain, map.grid(), a.x, a.y),
                   cell_elevation(pr.terrain, map.grid(), b.x, b.y));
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

CostSearchResult cost_search(const OccupancyGrid& grid, const CostField& field,
                             const terrain::TravelCost& cost, Cell start, Cell goal,
                             SearchWorkspace& workspace, const SearchLimits& limits) {
    CostSearchResult result;
    const auto& map = field.map();
    if (map.width() != grid.width() || map.height() != grid.height())
        throw std::invalid_argument("cost_search: the field and the grid differ in size");
    if (detail::trivial_result(grid, start, goal, result)) return result;
    auto& s = workspace.impl().cost;
    const Pricing pr(map, cost);
    Coarse coarse(field, pr.per, s);
    coarse.begin(goal);
    coarse.run_for(start);
    run_search(grid, pr, coarse, start, goal, s, limits, result);
    return result;
}

}  // namespace offroad::search
