// cost_search: A* under a TravelCost with the coarse block heuristic (cost_search.hpp says why).

#include "offroad/search/cost_search.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "block_graphs.hpp"
#include "cost_pricing.hpp"
#include "offroad/common/stats.hpp"
#include "search_detail.hpp"

namespace offroad::search {

namespace {

using detail::cell_elevation;
using detail::Coarse;
using detail::Guide;
using detail::kAllClasses;
using detail::kInf;
using detail::leg_costs;
using detail::mask_min;
using detail::octile_length;
using detail::PerM;
using detail::priced;
using detail::Pricing;
using detail::straighten;
using Slot = detail::CostStore::Slot;

/// Exact mode's cell state: the hashed table of the touched cells.
struct HashCells {
    detail::CostStore& store;
    Slot* get(std::uint32_t cell, int /*x*/, int /*y*/, bool& fresh) {
        return &store.get(cell, fresh);
    }
    const Slot& at(std::uint32_t cell) const { return store.at(cell); }
    const Slot& at(std::uint32_t cell, int /*y*/) const { return store.at(cell); }
    Slot& mut(std::uint32_t cell, int /*y*/) {  // the table's slot (the store is not const)
        return const_cast<Slot&>(store.at(cell));
    }
};

/// Corridor mode's cell state: dense slots of the corridor's blocks; cells outside have none.
struct CorridorCells {
    detail::CorridorSpace& c;
    int b;
    int blocks_x;
    std::uint32_t w;
    int shift = -1;  ///< log2(b) when b is a power of two (the planner's 16), else -1
    CorridorCells(detail::CorridorSpace& space, int block, int bx, std::uint32_t width)
        : c(space), b(block), blocks_x(bx), w(width) {
        if (std::has_single_bit(static_cast<unsigned>(b))) shift = std::countr_zero(unsigned(b));
    }
    Slot* get(std::uint32_t cell, int x, int y, bool& fresh) {
        const int qx = shift >= 0 ? x >> shift : x / b;
        const int qy = shift >= 0 ? y >> shift : y / b;
        const std::int32_t k =
            c.block_slot[static_cast<std::size_t>(qy) * static_cast<std::size_t>(blocks_x) +
                         static_cast<std::size_t>(qx)];
        if (k < 0) return nullptr;
        const int local = (y - qy * b) * b + (x - qx * b);
        Slot& s = c.cells[static_cast<std::size_t>(k) + static_cast<std::size_t>(local)];
        fresh = s.cell == detail::kNone;
        if (fresh) s.cell = cell;
        return &s;
    }
    const Slot& at(std::uint32_t cell) const {
        bool fresh = false;
        return *const_cast<CorridorCells*>(this)->get(cell, static_cast<int>(cell % w),
                                                      static_cast<int>(cell / w), fresh);
    }
    const Slot& at(std::uint32_t cell, int y) const {
        bool fresh = false;
        return *const_cast<CorridorCells*>(this)->get(
            cell, static_cast<int>(cell - static_cast<std::uint32_t>(y) * w), y, fresh);
    }
    Slot& mut(std::uint32_t cell, int y) {
        bool fresh = false;
        return *get(cell, static_cast<int>(cell - static_cast<std::uint32_t>(y) * w), y, fresh);
    }
};

/// Marks the blocks within `radius` of the coarse path (nodes only) as the corridor and gives
/// each its slots.
template <class Graph>
void build_corridor(const Graph& coarse, const CostField& f, const std::vector<std::uint32_t>& path,
                    int radius, detail::CorridorSpace& c) {
    const std::size_t count =
        static_cast<std::size_t>(f.blocks_x()) * static_cast<std::size_t>(f.blocks_y());
    if (c.block_slot.size() != count) {
        c.block_slot.assign(count, -1);
    } else {
        for (const auto k : c.blocks) c.block_slot[k] = -1;
    }
    c.blocks.clear();
    const auto per_block = static_cast<std::int32_t>(f.block_cells() * f.block_cells());
    for (const auto k : path) {
        const int bx = static_cast<int>(k % static_cast<std::uint32_t>(f.blocks_x()));
        const int by = static_cast<int>(k / static_cast<std::uint32_t>(f.blocks_x()));
        for (int y = std::max(0, by - radius); y <= std::min(f.blocks_y() - 1, by + radius); ++y) {
            for (int x = std::max(0, bx - radius); x <= std::min(f.blocks_x() - 1, bx + radius);
                 ++x) {
                const std::uint32_t n = coarse.index(x, y);
                if (c.block_slot[n] >= 0 || !coarse.block_node(n)) continue;
                c.block_slot[n] = static_cast<std::int32_t>(c.blocks.size()) * per_block;
                c.blocks.push_back(n);
            }
        }
    }
    c.cells.assign(c.blocks.size() * static_cast<std::size_t>(per_block), Slot{});
}

float round_down(double h) {
    if (!std::isfinite(h)) return std::numeric_limits<float>::infinity();
    float f = static_cast<float>(h);
    if (static_cast<double>(f) > h) f = std::nextafter(f, 0.0F);
    return f;
}

/// Writes the found path (parents from goal to start) and its octile length into result.
template <class Cells>
void trace_path(const Cells& cells, std::uint32_t w, std::uint32_t start_cell,
                std::uint32_t goal_cell, CostSearchResult& result) {
    for (std::uint32_t c = goal_cell; c != detail::kNone; c = cells.at(c).parent) {
        result.path.push_back({static_cast<int>(c % w), static_cast<int>(c / w)});
        if (c == start_cell) break;
    }
    std::reverse(result.path.begin(), result.path.end());
    for (std::size_t i = 1; i < result.path.size(); ++i) {
        const bool diag =
            result.path[i].x != result.path[i - 1].x && result.path[i].y != result.path[i - 1].y;
        result.length_cells += diag ? std::numbers::sqrt2 : 1.0;
    }
}

/// cost_search's and corridor_cost_search's heuristic: the admissible max(octile x cell x
/// m_min, H), keys g + epsilon x h, pruned on g + h, closed cells reopened (h is inconsistent).
struct BoundHeuristic {
    static constexpr bool kReopen = true;
    const Coarse& coarse;
    Cell goal;
    double lb_m;  ///< cell x m_min
    double epsilon;
    float h(int x, int y) const {
        const double oct = detail::octile(x, y, goal.x, goal.y).value() * lb_m;
        return round_down(std::max(oct, coarse.h(x, y)));
    }
    double key(double g, float h) const { return g + epsilon * h; }
    double lower(float h, int /*x*/, int /*y*/) const { return h; }
};

/// guided_cost_search's heuristic: max(octile x cell x m_min, weight x interpolated H), an
/// estimate (not a bound); pruned on the octile bound only; closed cells stay closed.
struct GuidedHeuristic {
    static constexpr bool kReopen = false;
    const Guide& guide;
    Cell goal;
    double lb_m;
    double weight;
    double octile_m(int x, int y) const {
        return detail::octile(x, y, goal.x, goal.y).value() * lb_m;
    }
    float h(int x, int y) const {
        return static_cast<float>(std::max(octile_m(x, y), weight * guide.h(x, y)));
    }
    double key(double g, float h) const { return g + h; }
    double lower(float /*h*/, int x, int y) const { return round_down(octile_m(x, y)); }
};

/// The A* loop of all modes (start != goal, both free): keys and pruning by the heuristic
/// policy, cells without a slot (outside the corridor) skipped, successors whose lower bound
/// exceeds the cost bound dropped. Without reopening a closed cell's h is set to -1.
template <class Cells, class Heuristic>
void run_search(const OccupancyGrid& grid, const Pricing& pr, const Heuristic& heur, Cells cells,
                Cell start, Cell goal, std::vector<detail::OpenEntry>& heap,
                const SearchLimits& limits, CostSearchResult& result) {
    using detail::kLegalMoves;
    constexpr int kDx[9] = {-1, 0, 1, -1, 0, 1, -1, 0, 1};
    constexpr int kDy[9] = {-1, -1, -1, 0, 0, 0, 1, 1, 1};
    detail::LimitGuard guard(limits, 2048);
    const auto w = static_cast<std::uint32_t>(grid.width());
    const std::uint32_t start_cell = static_cast<std::uint32_t>(start.y) * w + start.x;
    const std::uint32_t goal_cell = static_cast<std::uint32_t>(goal.y) * w + goal.x;
    heap.clear();
    result.status = SearchStatus::no_path;
    bool fresh = false;
    Slot* s0 = cells.get(start_cell, start.x, start.y, fresh);
    if (s0 == nullptr) return;
    s0->g = 0.0;
    s0->elevation = cell_elevation(pr.terrain, pr.map.grid(), start.x, start.y);
    s0->h = heur.h(start.x, start.y);
    if (!std::isfinite(s0->h) || heur.lower(s0->h, start.x, start.y) > limits.max_cost_cells)
        return;
    detail::heap_push(heap, detail::open_entry(heur.key(0.0, s0->h), 0.0, start_cell, start.y));
    while (!heap.empty()) {
        const detail::OpenEntry top = detail::heap_pop(heap);
        Slot& cur = cells.mut(top.cell, static_cast<int>(top.y));
        const double g = cur.g;
        if (std::bit_cast<double>(top.g) != g) continue;   // stale: reached more cheaply since
        if constexpr (!Heuristic::kReopen) cur.h = -1.0F;  // closed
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
            Slot* n = cells.get(ncell, nx, ny, fresh);
            if (n == nullptr) continue;  // outside the corridor
            if (fresh) {
                n->elevation = cell_elevation(pr.terrain, pr.map.grid(), nx, ny);
                n->h = heur.h(nx, ny);
            }
            if (!std::isfinite(n->h)) continue;  // the coarse graph cannot reach the goal
            if constexpr (!Heuristic::kReopen) {
                if (n->h < 0.0F) continue;  // closed
            }
            const double len = (dir & 1) != 0 ? pr.cell_m : pr.cell_m * std::numbers::sqrt2;
            const double ng = g + pr.step(len, pa, pr.per_at(ncell), z, n->elevation);
            if (!(ng < n->g) || ng + heur.lower(n->h, nx, ny) > limits.max_cost_cells) continue;
            n->g = ng;
            n->parent = top.cell;
            detail::heap_push(heap, detail::open_entry(heur.key(ng, n->h), ng, ncell, ny));
        }
    }
    if (result.status == SearchStatus::found) trace_path(cells, w, start_cell, goal_cell, result);
    result.seconds = guard.seconds();
}

/// corridor_cost_search's step (3): JPS's shortest path, priced; no_path when it costs more than
/// the bound.
void shortest_fallback(const OccupancyGrid& grid, const Pricing& pr, Cell start, Cell goal,
                       SearchWorkspace& workspace, const SearchLimits& limits, double spent_s,
                       CostSearchResult& result) {
    SearchLimits l = limits;
    l.time_limit_s = std::max(0.0, limits.time_limit_s - spent_s);
    l.max_cost_cells = kInf;
    const SearchResult r = jps(grid, start, goal, workspace, l);
    result.shortest_fallback = true;
    result.corridor_radius_blocks = 0;
    result.expanded += r.expanded;
    result.status = r.status;
    if (r.status != SearchStatus::found) return;
    result.cost = priced(pr, r.path);
    if (result.cost > limits.max_cost_cells) {
        result.status = SearchStatus::no_path;
        result.cost = 0.0;
        return;
    }
    result.path = r.path;
    result.length_cells = r.length_cells;
}

void check_sizes(const OccupancyGrid& grid, const CostField& field, const char* what) {
    if (field.map().width() != grid.width() || field.map().height() != grid.height())
        throw std::invalid_argument(std::string(what) + ": the field and the grid differ in size");
}

}  // namespace
CostSearchResult cost_search(const OccupancyGrid& grid, const CostField& field,
                             const terrain::TravelCost& cost, Cell start, Cell goal,
                             SearchWorkspace& workspace, const SearchLimits& limits,
                             const ExactOptions& options) {
    CostSearchResult result;
    check_sizes(grid, field, "cost_search");
    if (detail::trivial_result(grid, start, goal, result)) return result;
    auto& s = workspace.impl().cost;
    const Pricing pr(field.map(), cost);
    Coarse coarse(field, pr.per, s);
    coarse.begin(goal);
    coarse.run_for(start, 1.0 + options.coarse_margin);
    s.store.begin();
    const BoundHeuristic heur{coarse, goal, mask_min(kAllClasses, pr.per) * pr.cell_m, 1.0};
    run_search(grid, pr, heur, HashCells{s.store}, start, goal, s.heap, limits, result);
    return result;
}

namespace {

/// The corridor attempts of corridor_cost_search and guided_cost_search: A* with `heur` in the
/// corridor of `radius` blocks round `blocks`, then of twice that. On a path (or a time limit,
/// or cancellation) result is that search's, with its stage (0, 1), radius and elapsed time;
/// otherwise its status is no_path. Returns the expansions of all attempts.
template <class Graph, class Heuristic>
std::size_t search_corridors(const OccupancyGrid& grid, const CostField& field, const Pricing& pr,
                             const Graph& graph, const Heuristic& heur,
                             const std::vector<std::uint32_t>& blocks, int radius, Cell start,
                             Cell goal, detail::CostSpace& s, const SearchLimits& limits,
                             const common::Stopwatch& clock, CostSearchResult& result) {
    std::size_t expanded = 0;
    for (int attempt = 0; attempt < 2; ++attempt, radius *= 2) {
        build_corridor(graph, field, blocks, radius, s.corridor);
        SearchLimits l = limits;
        l.time_limit_s = std::max(0.0, limits.time_limit_s - clock.elapsed_s());
        result = CostSearchResult{};
        run_search(grid, pr, heur,
                   CorridorCells(s.corridor, field.block_cells(), field.blocks_x(),
                                 static_cast<std::uint32_t>(grid.width())),
                   start, goal, s.heap, l, result);
        expanded += result.expanded;
        result.expanded = expanded;
        result.stage = attempt;
        if (result.status != SearchStatus::no_path) {
            result.corridor_radius_blocks = radius;
            result.seconds = clock.elapsed_s();
            break;
        }
    }
    return expanded;
}

}  // namespace

CostSearchResult corridor_cost_search(const OccupancyGrid& grid, const CostField& field,
                                      const terrain::TravelCost& cost, Cell start, Cell goal,
                                      SearchWorkspace& workspace, const SearchLimits& limits,
                                      const CorridorOptions& options) {
    if (options.radius_blocks < 1 || !(options.epsilon >= 1.0) || !(options.coarse_margin >= 0.0))
        throw std::invalid_argument(
            "corridor_cost_search: radius_blocks >= 1, epsilon >= 1 and coarse_margin >= 0");
    CostSearchResult result;
    check_sizes(grid, field, "corridor_cost_search");
    if (detail::trivial_result(grid, start, goal, result)) return result;
    const common::Stopwatch clock;
    auto& s = workspace.impl().cost;
    const Pricing pr(field.map(), cost);
    Coarse coarse(field, pr.per, s);
    coarse.begin(goal);
    coarse.run_for(start, 1.0 + options.coarse_margin);
    if (!coarse.reaches(start)) return result;  // no_path: the fine graph is a subgraph
    const auto blocks = coarse.path(start);
    const BoundHeuristic heur{coarse, goal, mask_min(kAllClasses, pr.per) * pr.cell_m,
                              options.epsilon};
    const std::size_t expanded =
        search_corridors(grid, field, pr, coarse, heur, blocks, options.radius_blocks, start, goal,
                         s, limits, clock, result);
    if (result.status != SearchStatus::no_path) return result;
    result.expanded = expanded;
    shortest_fallback(grid, pr, start, goal, workspace, limits, clock.elapsed_s(), result);
    result.seconds = clock.elapsed_s();
    return result;
}

std::vector<std::uint32_t> cost_corridor(const OccupancyGrid& grid, const CostField& field,
                                         const terrain::TravelCost& cost, Cell start, Cell goal,
                                         int radius_blocks, SearchWorkspace& workspace,
                                         double coarse_margin) {
    check_sizes(grid, field, "cost_corridor");
    CostSearchResult trivial;
    if (detail::trivial_result(grid, start, goal, trivial) && trivial.status != SearchStatus::found)
        return {};
    auto& s = workspace.impl().cost;
    const PerM per = leg_costs(cost);
    Coarse coarse(field, per, s);
    coarse.begin(goal);
    coarse.run_for(start, 1.0 + coarse_margin);
    if (!coarse.reaches(start)) return {};
    build_corridor(coarse, field, coarse.path(start), radius_blocks, s.corridor);
    return s.corridor.blocks;
}

namespace {

void check_guided(const GuidedOptions& o) {
    if (o.radius_blocks < 1 || !(o.heuristic_weight > 0.0) || !(o.blend >= 0.0 && o.blend <= 1.0) ||
        !(o.coarse_margin >= 0.0) || o.straighten_window_steps < 4)
        throw std::invalid_argument(
            "guided_cost_search: radius_blocks >= 1, heuristic_weight > 0, blend in [0, 1], "
            "coarse_margin >= 0 and straighten_window_steps >= 4");
}

/// The grid the guide reads its crossing rates on: GuidedOptions::field_grid, else the one
/// searched.
const OccupancyGrid& rates_grid(const OccupancyGrid& grid, const GuidedOptions& o) {
    return o.field_grid != nullptr ? *o.field_grid : grid;
}

}  // namespace

CostSearchResult guided_cost_search(const OccupancyGrid& grid, const CostField& field,
                                    const terrain::TravelCost& cost, Cell start, Cell goal,
                                    SearchWorkspace& workspace, const SearchLimits& limits,
                                    const GuidedOptions& options) {
    check_guided(options);
    CostSearchResult result;
    check_sizes(grid, field, "guided_cost_search");
    if (options.field_grid != nullptr)
        check_sizes(*options.field_grid, field, "guided_cost_search");
    if (detail::trivial_result(grid, start, goal, result)) return result;
    const common::Stopwatch clock;
    auto& s = workspace.impl().cost;
    const Pricing pr(field.map(), cost);
    const OccupancyGrid& read = rates_grid(grid, options);
    Guide guide(read, field, pr.per, options.blend, s.guide_for(field.serial(), &read), &cost);
    guide.begin(goal, start);
    guide.run_for(start, 1.0 + options.coarse_margin);
    if (!guide.reaches(start)) return result;  // no_path: the region graph joins what the grid does
    const auto blocks = guide.path(start, goal);
    const GuidedHeuristic heur{guide, goal, mask_min(kAllClasses, pr.per) * pr.cell_m,
                               options.heuristic_weight};
    const std::size_t expanded =
        search_corridors(grid, field, pr, guide, heur, blocks, options.radius_blocks, start, goal,
                         s, limits, clock, result);
    if (result.status != SearchStatus::no_path) {
        if (result.status == SearchStatus::found) {
            result.cost = straighten(grid, pr, result.path, options.straighten_window_steps);
            result.length_cells = octile_length(result.path);
        }
        return result;
    }
    if (!options.fallback_stages) {
        result.expanded = expanded;
        result.seconds = clock.elapsed_s();
        return result;
    }
    SearchLimits l = limits;
    l.time_limit_s = std::max(0.0, limits.time_limit_s - clock.elapsed_s());
    result = corridor_cost_search(grid, field, cost, start, goal, workspace, l, options.fallback);
    result.expanded += expanded;
    result.stage = result.shortest_fallback ? 3 : 2;
    result.seconds = clock.elapsed_s();
    return result;
}

std::vector<std::uint32_t> guided_block_path(const OccupancyGrid& grid, const CostField& field,
                                             const terrain::TravelCost& cost, Cell start, Cell goal,
                                             SearchWorkspace& workspace,
                                             const GuidedOptions& options) {
    check_guided(options);
    check_sizes(grid, field, "guided_block_path");
    if (grid.blocked(start.x, start.y) || grid.blocked(goal.x, goal.y)) return {};
    auto& s = workspace.impl().cost;
    const PerM per = leg_costs(cost);
    const OccupancyGrid& read = rates_grid(grid, options);
    Guide guide(read, field, per, options.blend, s.guide_for(field.serial(), &read), &cost);
    guide.begin(goal, start);
    guide.run_for(start, 1.0 + options.coarse_margin);
    if (!guide.reaches(start)) return {};
    return guide.path(start, goal);
}

}  // namespace offroad::search
