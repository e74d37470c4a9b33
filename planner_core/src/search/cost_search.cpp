// cost_search: A* under a TravelCost with the coarse block heuristic (cost_search.hpp says why).

#include "offroad/search/cost_search.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "offroad/common/stats.hpp"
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
        : f_(field), per_(per), s_(s) {
        if (s_.m_field == &f_ && s_.m_per_m == per_ && s_.block_m.size() == count()) return;
        s_.m_field = &f_;
        s_.m_per_m = per_;
        s_.block_m.resize(count());
        s_.block_big_m.resize(count());
        for (int y = 0; y < f_.blocks_y(); ++y)
            for (int x = 0; x < f_.blocks_x(); ++x)
                s_.block_m[index(x, y)] = mask_min(f_.classes(x, y), per_);
        for (int y = 0; y < f_.blocks_y(); ++y) {
            for (int x = 0; x < f_.blocks_x(); ++x) {
                double best = kInf;
                for (int v = std::max(0, y - 1); v <= std::min(f_.blocks_y() - 1, y + 1); ++v)
                    for (int u = std::max(0, x - 1); u <= std::min(f_.blocks_x() - 1, x + 1); ++u)
                        best = std::min(best, s_.block_m[index(u, v)]);
                s_.block_big_m[index(x, y)] = best;
            }
        }
    }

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
                if (node(index(x, y))) push(index(x, y), 0.0);
    }
    /// Settles the start's block, then every block with H up to `factor` times its value.
    void run_for(Cell start, double factor) {
        const std::uint32_t sb = block_of(start);
        while (s_.coarse_state[sb] != 2 && settle_one()) {
        }
        const double bound = factor * s_.coarse_h[sb];
        while (!s_.coarse_open.empty() && s_.coarse_open.front().first <= bound && settle_one()) {
        }
    }
    /// Whether the coarse graph connects the (settled) start's block with the goal.
    bool reaches(Cell start) const { return s_.coarse_state[block_of(start)] == 2; }
    /// The coarse optimal block path from the start's block (settled) to a block of H 0, by
    /// steps to the 8-neighbour of least settled H (H falls strictly along it).
    std::vector<std::uint32_t> path(Cell start) const {
        std::vector<std::uint32_t> out{block_of(start)};
        for (;;) {
            const std::uint32_t k = out.back();
            if (s_.coarse_h[k] <= 0.0) break;
            const int bx = static_cast<int>(k % static_cast<std::uint32_t>(f_.blocks_x()));
            const int by = static_cast<int>(k / static_cast<std::uint32_t>(f_.blocks_x()));
            // Among the settled neighbours of lower H, the least H + step length x M: the
            // coarse steps all cost one block side, so without the length the path would
            // wander diagonally within the many equal-H ones.
            std::uint32_t best = k;
            double best_key = kInf;
            const double side_m = f_.block_cells() * f_.map().cell_size_m();
            for (int y = std::max(0, by - 1); y <= std::min(f_.blocks_y() - 1, by + 1); ++y) {
                for (int x = std::max(0, bx - 1); x <= std::min(f_.blocks_x() - 1, bx + 1); ++x) {
                    const std::uint32_t n = index(x, y);
                    if (s_.coarse_state[n] != 2 || !(s_.coarse_h[n] < s_.coarse_h[k])) continue;
                    const double len = (x != bx && y != by) ? std::numbers::sqrt2 : 1.0;
                    const double key = s_.coarse_h[n] + len * side_m * s_.block_big_m[k];
                    if (key < best_key) {
                        best_key = key;
                        best = n;
                    }
                }
            }
            if (best == k) break;  // not reached: a settled block has a lower settled neighbour
            out.push_back(best);
        }
        return out;
    }
    /// A lower bound of the cost from any cell of the cell's block to the goal.
    double h(int x, int y) const {
        const int b = f_.block_cells();
        const std::uint32_t k = index(x / b, y / b);
        if (s_.coarse_state[k] == 2) return s_.coarse_h[k];
        return s_.exhausted ? kInf : s_.settled_to;
    }
    bool node(std::uint32_t k) const { return std::isfinite(s_.block_m[k]); }
    std::uint32_t block_of(Cell c) const {
        return index(c.x / f_.block_cells(), c.y / f_.block_cells());
    }
    std::uint32_t index(int bx, int by) const {
        return static_cast<std::uint32_t>(by) * static_cast<std::uint32_t>(f_.blocks_x()) +
               static_cast<std::uint32_t>(bx);
    }

  private:
    std::size_t count() const {
        return static_cast<std::size_t>(f_.blocks_x()) * static_cast<std::size_t>(f_.blocks_y());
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
                    if (s_.coarse_state[n] == 2 || !node(n)) continue;
                    push(n, h + side_m * s_.block_big_m[n]);  // the step from n towards the goal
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

using Slot = detail::CostStore::Slot;

/// Exact mode's cell state: the hashed table of the touched cells.
struct HashCells {
    detail::CostStore& store;
    Slot* get(std::uint32_t cell, int /*x*/, int /*y*/, bool& fresh) {
        return &store.get(cell, fresh);
    }
    const Slot& at(std::uint32_t cell) const { return store.at(cell); }
    const Slot& at(std::uint32_t cell, int /*y*/) const { return store.at(cell); }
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
};

/// Marks the blocks within `radius` of the coarse path (nodes only) as the corridor and gives
/// each its slots.
void build_corridor(const Coarse& coarse, const CostField& f,
                    const std::vector<std::uint32_t>& path, int radius, detail::CorridorSpace& c) {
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
                if (c.block_slot[n] >= 0 || !coarse.node(n)) continue;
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

/// The A* loop of both modes (start != goal, both free): keys g + epsilon x h, cells without a
/// slot (outside the corridor) skipped, successors whose g + h exceeds the cost bound dropped.
template <class Cells>
void run_search(const OccupancyGrid& grid, const Pricing& pr, const Coarse& coarse, Cells cells,
                Cell start, Cell goal, std::vector<detail::OpenEntry>& heap,
                const SearchLimits& limits, double epsilon, CostSearchResult& result) {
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
    heap.clear();
    result.status = SearchStatus::no_path;
    bool fresh = false;
    Slot* s0 = cells.get(start_cell, start.x, start.y, fresh);
    if (s0 == nullptr) return;
    s0->g = 0.0;
    s0->elevation = cell_elevation(pr.terrain, pr.map.grid(), start.x, start.y);
    s0->h = heuristic(start.x, start.y);
    if (s0->h > limits.max_cost_cells) return;
    detail::heap_push(heap, detail::open_entry(epsilon * s0->h, 0.0, start_cell, start.y));
    while (!heap.empty()) {
        const detail::OpenEntry top = detail::heap_pop(heap);
        const auto& cur = cells.at(top.cell, static_cast<int>(top.y));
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
            Slot* n = cells.get(ncell, nx, ny, fresh);
            if (n == nullptr) continue;  // outside the corridor
            if (fresh) {
                n->elevation = cell_elevation(pr.terrain, pr.map.grid(), nx, ny);
                n->h = heuristic(nx, ny);
            }
            if (!std::isfinite(n->h)) continue;  // the coarse graph cannot reach the goal
            const double len = (dir & 1) != 0 ? pr.cell_m : pr.cell_m * std::numbers::sqrt2;
            const double ng = g + pr.step(len, pa, pr.per_at(ncell), z, n->elevation);
            if (!(ng < n->g) || ng + n->h > limits.max_cost_cells) continue;
            n->g = ng;
            n->parent = top.cell;
            detail::heap_push(heap, detail::open_entry(ng + epsilon * n->h, ng, ncell, ny));
        }
    }
    if (result.status == SearchStatus::found) trace_path(cells, w, start_cell, goal_cell, result);
    result.seconds = guard.seconds();
}

/// Sum of the steps' costs along a cell path.
double priced(const Pricing& pr, const std::vector<Cell>& path) {
    double sum = 0.0;
    for (std::size_t i = 1; i < path.size(); ++i) {
        const Cell a = path[i - 1];
        const Cell b = path[i];
        const double len = (a.x != b.x && a.y != b.y) ? pr.cell_m * std::numbers::sqrt2 : pr.cell_m;
        sum += pr.step(len, pr.per[pr.map.cells()[pr.map.index(a.x, a.y)]],
                       pr.per[pr.map.cells()[pr.map.index(b.x, b.y)]],
                       cell_elevation(pr.terrain, pr.map.grid(), a.x, a.y),
                       cell_elevation(pr.terrain, pr.map.grid(), b.x, b.y));
    }
    return sum;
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
    check_sizes(grid, field, "cost_search");
    if (detail::trivial_result(grid, start, goal, result)) return result;
    auto& s = workspace.impl().cost;
    const Pricing pr(field.map(), cost);
    Coarse coarse(field, pr.per, s);
    coarse.begin(goal);
    coarse.run_for(start, 2.0);
    s.store.begin();
    run_search(grid, pr, coarse, HashCells{s.store}, start, goal, s.heap, limits, 1.0, result);
    return result;
}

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
    std::size_t expanded = 0;
    int radius = options.radius_blocks;
    for (int attempt = 0; attempt < 2; ++attempt, radius *= 2) {
        build_corridor(coarse, field, blocks, radius, s.corridor);
        SearchLimits l = limits;
        l.time_limit_s = std::max(0.0, limits.time_limit_s - clock.elapsed_s());
        result = CostSearchResult{};
        run_search(grid, pr, coarse,
                   CorridorCells(s.corridor, field.block_cells(), field.blocks_x(),
                                 static_cast<std::uint32_t>(grid.width())),
                   start, goal, s.heap, l, options.epsilon, result);
        expanded += result.expanded;
        result.expanded = expanded;
        if (result.status != SearchStatus::no_path) {
            result.corridor_radius_blocks = radius;
            result.seconds = clock.elapsed_s();
            return result;
        }
    }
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

}  // namespace offroad::search
