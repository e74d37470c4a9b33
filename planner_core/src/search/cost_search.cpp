// cost_search: A* under a TravelCost with the coarse block heuristic (cost_search.hpp says why).

#include "offroad/search/cost_search.hpp"

#include <algorithm>
#include <atomic>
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

/// Every cell class's bit: mask_min(kAllClasses, per) is the least per-metre cost of any class.
constexpr std::uint32_t kAllClasses = (std::uint32_t{1} << map::kCellClassCount) - 1;

double mask_min(std::uint32_t mask, const PerM& per) {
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
    /// Step of length len_m from a cell (class cost pa, elevation za) to one of (pb, zb): the
    /// TravelCost's step pricer.
    double step(double len_m, double pa, double pb, float za, float zb) const {
        return cost.step_between(pa, pb, len_m, za, zb);
    }
};

/// The coarse heuristic H of cost_search.hpp, computed lazily into the workspace.
class Coarse {
  public:
    Coarse(const CostField& field, const PerM& per, detail::CostSpace& s)
        : f_(field), per_(per), s_(s) {
        if (s_.m_field == f_.serial() && s_.m_per_m == per_ && s_.block_m.size() == count()) return;
        s_.m_field = f_.serial();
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
        if (s_.field == f_.serial() && s_.goal_block == gb && s_.per_m == per_ &&
            s_.coarse_h.size() == count())
            return;
        s_.field = f_.serial();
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

/// guided_cost_search's coarse graph (cost_search.hpp): representative costs, adjacency by
/// CostField::joined, the Dijkstra from the goal into the workspace, its interpolated H.
class Guide {
  public:
    Guide(const CostField& field, const PerM& per, double blend, detail::GuideSpace& s)
        : f_(field), s_(s), side_m_(field.block_cells() * field.map().cell_size_m()) {
        if (s_.rep_field == f_.serial() && s_.rep_per_m == per && s_.rep_blend == blend &&
            s_.rep.size() == count())
            return;
        s_.rep_field = f_.serial();
        s_.rep_per_m = per;
        s_.rep_blend = blend;
        s_.rep.assign(count(), kInf);
        std::array<double, CostField::kLegSlots> slot_m{};
        slot_m[0] = per[0];
        for (int k = 1; k < CostField::kLegSlots; ++k)
            slot_m[static_cast<std::size_t>(k)] = per[static_cast<std::size_t>(k + 7)];
        for (int y = 0; y < f_.blocks_y(); ++y)
            for (int x = 0; x < f_.blocks_x(); ++x)
                s_.rep[index(x, y)] = rep_of(x, y, slot_m, blend);
    }

    /// Starts (or keeps, when field, goal cell and costs are the same) the Dijkstra to goal.
    void begin(Cell goal) {
        const auto gx = static_cast<std::uint32_t>(goal.x);
        const auto gy = static_cast<std::uint32_t>(goal.y);
        if (s_.field == f_.serial() && s_.goal_cell_x == gx && s_.goal_cell_y == gy &&
            s_.per_m == s_.rep_per_m && s_.blend == s_.rep_blend && s_.h.size() == count())
            return;
        s_.field = f_.serial();
        s_.goal_cell_x = gx;
        s_.goal_cell_y = gy;
        s_.per_m = s_.rep_per_m;
        s_.blend = s_.rep_blend;
        s_.h.assign(count(), kInf);
        s_.state.assign(count(), 0);
        s_.open.clear();
        s_.settled_to = 0.0;
        s_.exhausted = false;
        const int b = f_.block_cells();
        const std::uint32_t k = index(goal.x / b, goal.y / b);
        const double cx = (goal.x / b + 0.5) * b;
        const double cy = (goal.y / b + 0.5) * b;
        const double d_m =
            std::hypot(goal.x + 0.5 - cx, goal.y + 0.5 - cy) * f_.map().cell_size_m();
        if (node(k)) push(k, d_m * s_.rep[k]);
    }
    /// Settles the start's block, then every block with H up to `factor` times its value.
    void run_for(Cell start, double factor) {
        const std::uint32_t sb = block_of(start);
        while (s_.state[sb] != 2 && settle_one()) {
        }
        const double bound = factor * s_.h[sb];
        while (!s_.open.empty() && s_.open.front().first <= bound && settle_one()) {
        }
    }
    bool reaches(Cell start) const { return s_.state[block_of(start)] == 2; }
    /// The coarse path from the start's block (settled) to the goal's, by Dijkstra's parents:
    /// the joined settled neighbour n of least H(n) + step(n) (the one that set H; H falls
    /// strictly along it).
    std::vector<std::uint32_t> path(Cell start, Cell goal) const;
    /// The heuristic at a cell: H interpolated bilinearly between the centres of the cell's
    /// block and of the neighbouring blocks joined to it (those unreached left out); infinity
    /// when the cell's block cannot reach the goal.
    double h(int x, int y) const;
    bool node(std::uint32_t k) const { return std::isfinite(s_.rep[k]); }
    std::uint32_t index(int bx, int by) const {
        return static_cast<std::uint32_t>(by) * static_cast<std::uint32_t>(f_.blocks_x()) +
               static_cast<std::uint32_t>(bx);
    }
    std::uint32_t block_of(Cell c) const {
        return index(c.x / f_.block_cells(), c.y / f_.block_cells());
    }

  private:
    std::size_t count() const {
        return static_cast<std::size_t>(f_.blocks_x()) * static_cast<std::size_t>(f_.blocks_y());
    }
    double rep_of(int x, int y, const std::array<double, CostField::kLegSlots>& slot_m,
                  double blend) const {
        double lo = kInf;
        double sum = 0.0;
        double weight = 0.0;
        for (int k = 0; k < CostField::kLegSlots; ++k) {
            const double share = f_.share(x, y, k);
            const double m = slot_m[static_cast<std::size_t>(k)];
            if (share <= 0.0 || !std::isfinite(m)) continue;
            lo = std::min(lo, m);
            sum += share * m;
            weight += share;
        }
        return weight > 0.0 ? lo + blend * (sum / weight - lo) : kInf;
    }
    /// Block value for interpolation: settled H, else the last settled value (unknown but at
    /// least that), or infinity when the Dijkstra is exhausted (unreachable).
    double value(std::uint32_t k) const {
        if (s_.state[k] == 2) return s_.h[k];
        return s_.exhausted ? kInf : s_.settled_to;
    }
    double step(std::uint32_t a, std::uint32_t b, bool diag) const {
        return (diag ? std::numbers::sqrt2 : 1.0) * side_m_ * 0.5 * (s_.rep[a] + s_.rep[b]);
    }
    void push(std::uint32_t k, double h) {
        if (!(h < s_.h[k])) return;
        s_.h[k] = h;
        s_.state[k] = 1;
        s_.open.emplace_back(h, k);
        std::push_heap(s_.open.begin(), s_.open.end(), std::greater<>{});
    }
    bool settle_one();

    const CostField& f_;
    detail::GuideSpace& s_;
    double side_m_;
};

bool Guide::settle_one() {
    while (!s_.open.empty()) {
        std::pop_heap(s_.open.begin(), s_.open.end(), std::greater<>{});
        const auto [h, k] = s_.open.back();
        s_.open.pop_back();
        if (s_.state[k] == 2 || h > s_.h[k]) continue;
        s_.state[k] = 2;
        s_.settled_to = h;
        const int bx = static_cast<int>(k % static_cast<std::uint32_t>(f_.blocks_x()));
        const int by = static_cast<int>(k / static_cast<std::uint32_t>(f_.blocks_x()));
        for (int dy = -1; dy <= 1; ++dy) {
            for (int dx = -1; dx <= 1; ++dx) {
                if (!f_.joined(bx, by, dx, dy)) continue;
                const std::uint32_t n = index(bx + dx, by + dy);
                if (s_.state[n] == 2 || !node(n)) continue;
                push(n, h + step(n, k, dx != 0 && dy != 0));
            }
        }
        return true;
    }
    s_.exhausted = true;
    return false;
}

std::vector<std::uint32_t> Guide::path(Cell start, Cell goal) const {
    const std::uint32_t gb = block_of(goal);
    std::vector<std::uint32_t> out{block_of(start)};
    while (out.back() != gb) {
        const std::uint32_t k = out.back();
        const int bx = static_cast<int>(k % static_cast<std::uint32_t>(f_.blocks_x()));
        const int by = static_cast<int>(k / static_cast<std::uint32_t>(f_.blocks_x()));
        std::uint32_t best = k;
        double best_key = kInf;
        for (int dy = -1; dy <= 1; ++dy) {
            for (int dx = -1; dx <= 1; ++dx) {
                if (!f_.joined(bx, by, dx, dy)) continue;
                const std::uint32_t n = index(bx + dx, by + dy);
                if (s_.state[n] != 2 || !(s_.h[n] < s_.h[k])) continue;
                const double key = s_.h[n] + step(k, n, dx != 0 && dy != 0);
                if (key < best_key) {
                    best_key = key;
                    best = n;
                }
            }
        }
        if (best == k) break;  // not reached: every settled block but the goal's has a parent
        out.push_back(best);
    }
    return out;
}

double Guide::h(int x, int y) const {
    const int b = f_.block_cells();
    const int ox = x / b;
    const int oy = y / b;
    const double own = value(index(ox, oy));
    if (!std::isfinite(own)) return kInf;
    // Position in block-centre coordinates: block (i, j)'s centre is at (i, j).
    const double px = (x + 0.5) / b - 0.5;
    const double py = (y + 0.5) / b - 0.5;
    const int i0 = static_cast<int>(std::floor(px));
    const int j0 = static_cast<int>(std::floor(py));
    const double tx = px - i0;
    const double ty = py - j0;
    double sum = 0.0;
    double wsum = 0.0;
    for (int dj = 0; dj <= 1; ++dj) {
        for (int di = 0; di <= 1; ++di) {
            const int i = i0 + di;
            const int j = j0 + dj;
            const double w = (di != 0 ? tx : 1.0 - tx) * (dj != 0 ? ty : 1.0 - ty);
            double v = own;
            if (i != ox || j != oy) {
                if (!f_.joined(ox, oy, i - ox, j - oy)) continue;
                v = value(index(i, j));
                if (!std::isfinite(v)) continue;
            }
            sum += w * v;
            wsum += w;
        }
    }
    return wsum > 0.0 ? sum / wsum : own;
}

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

double octile_length(const std::vector<Cell>& path) {
    double len = 0.0;
    for (std::size_t i = 1; i < path.size(); ++i)
        len +=
            (path[i].x != path[i - 1].x && path[i].y != path[i - 1].y) ? std::numbers::sqrt2 : 1.0;
    return len;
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

/// Appends to `out` the cells after a of the canonical octile path a -> b (the diagonal run,
/// then the straight one); false (out unchanged) when a step is not legal on the grid.
bool append_canonical(const OccupancyGrid& grid, Cell a, Cell b, std::vector<Cell>& out) {
    const std::size_t mark = out.size();
    const int sx = (b.x > a.x) - (b.x < a.x);
    const int sy = (b.y > a.y) - (b.y < a.y);
    for (Cell c = a; c != b;) {
        const bool dx = c.x != b.x && (std::abs(b.x - c.x) >= std::abs(b.y - c.y) || c.y != b.y);
        const bool diag = c.x != b.x && c.y != b.y;
        const Cell n{c.x + (diag || dx ? sx : 0), c.y + (diag || !dx ? sy : 0)};
        const bool ok =
            grid.free(n.x, n.y) && (!diag || (grid.free(n.x, c.y) && grid.free(c.x, n.y)));
        if (!ok) {
            out.resize(mark);
            return false;
        }
        out.push_back(n);
        c = n;
    }
    return true;
}

/// Fewer turns for the string pulling downstream: a path that follows a smooth heuristic is a
/// staircase of single turns. Greedily replaces stretches of up to window_steps steps (halved
/// down to 4) by the canonical octile path between their ends (same length when the stretch is
/// monotone) wherever that is legal and not costlier (relative slack 1e-12, summation order).
/// Returns the new path's cost.
double straighten(const OccupancyGrid& grid, const Pricing& pr, std::vector<Cell>& path,
                  std::size_t window_steps) {
    const auto step_of = [&pr](Cell a, Cell b) {
        const double len = (a.x != b.x && a.y != b.y) ? pr.cell_m * std::numbers::sqrt2 : pr.cell_m;
        return pr.step(len, pr.per[pr.map.cells()[pr.map.index(a.x, a.y)]],
                       pr.per[pr.map.cells()[pr.map.index(b.x, b.y)]],
                       cell_elevation(pr.terrain, pr.map.grid(), a.x, a.y),
                       cell_elevation(pr.terrain, pr.map.grid(), b.x, b.y));
    };
    std::vector<double> prefix(path.size(), 0.0);
    for (std::size_t k = 1; k < path.size(); ++k)
        prefix[k] = prefix[k - 1] + step_of(path[k - 1], path[k]);
    std::vector<Cell> out{path.front()};
    double total = 0.0;
    for (std::size_t i = 0; i + 1 < path.size();) {
        std::size_t next = i + 1;
        double piece = prefix[i + 1] - prefix[i];
        for (std::size_t win = window_steps; win >= 4; win /= 2) {
            const std::size_t j = std::min(path.size() - 1, i + win);
            if (j <= i + 2) continue;
            const std::size_t mark = out.size();
            if (!append_canonical(grid, path[i], path[j], out)) continue;
            double c = step_of(path[i], out[mark]);
            for (std::size_t k = mark + 1; k < out.size(); ++k) c += step_of(out[k - 1], out[k]);
            if (c <= (prefix[j] - prefix[i]) * (1.0 + 1e-12)) {
                next = j;
                piece = c;
                break;
            }
            out.resize(mark);
        }
        if (next == i + 1) out.push_back(path[i + 1]);
        total += piece;
        i = next;
    }
    path = std::move(out);
    return total;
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

namespace {
/// CostField::serial's source: 1, 2, ... in construction order, process-wide.
std::atomic<std::uint64_t> g_next_field_serial{1};
}  // namespace

CostField::CostField(const OccupancyGrid& grid, const map::IntermediateMap& map, int block_cells)
    : map_(&map), block_(block_cells), serial_(g_next_field_serial.fetch_add(1)) {
    if (map.width() != grid.width() || map.height() != grid.height())
        throw std::invalid_argument("CostField: the map and the grid differ in size");
    if (block_cells < 2) throw std::invalid_argument("CostField: blocks of at least 2 cells");
    bx_ = (grid.width() + block_ - 1) / block_;
    by_ = (grid.height() + block_ - 1) / block_;
    const std::size_t count = static_cast<std::size_t>(bx_) * static_cast<std::size_t>(by_);
    masks_.assign(count, 0);
    std::vector<std::uint32_t> counts(count * kLegSlots, 0);
    std::array<int, map::kCellClassCount> slot{};
    for (int c = 0; c < map::kCellClassCount; ++c)
        slot[static_cast<std::size_t>(c)] = leg_slot(static_cast<map::CellClass>(c));
    const auto cells = map.cells();
    for (int y = 0; y < grid.height(); ++y) {
        const std::size_t row0 = static_cast<std::size_t>(y / block_) * bx_;
        std::uint32_t* row = masks_.data() + row0;
        std::uint32_t* cnt = counts.data() + row0 * kLegSlots;
        const std::uint8_t* cls = cells.data() + map.index(0, y);
        for (int x = 0; x < grid.width(); ++x) {
            if (!grid.free(x, y)) continue;
            const int c = cls[x] < map::kCellClassCount ? cls[x] : 7;  // unknown bytes: outside
            row[x / block_] |= 1U << c;
            if (slot[static_cast<std::size_t>(c)] >= 0)
                ++cnt[static_cast<std::size_t>(x / block_) * kLegSlots +
                      static_cast<std::size_t>(slot[static_cast<std::size_t>(c)])];
        }
    }
    for (const auto m : masks_) all_ |= m;
    const std::uint64_t area =
        static_cast<std::uint64_t>(block_) * static_cast<std::uint64_t>(block_);
    shares_.resize(counts.size());
    for (std::size_t i = 0; i < counts.size(); ++i)
        shares_[i] = static_cast<std::uint8_t>((255ULL * counts[i] + area - 1) / area);
    build_links(grid);
}

void CostField::build_links(const OccupancyGrid& grid) {
    links_.assign(masks_.size(), 0);
    const int b = block_;
    for (int by = 0; by < by_; ++by) {
        for (int bx = 0; bx < bx_; ++bx) {
            const int x0 = bx * b;
            const int y0 = by * b;
            const int x1 = std::min(grid.width(), x0 + b) - 1;   // last column
            const int y1 = std::min(grid.height(), y0 + b) - 1;  // last row
            std::uint8_t bits = 0;
            for (int y = y0; y <= y1 && (bits & 1U) == 0; ++y)
                if (grid.free(x1, y) && grid.free(x1 + 1, y)) bits |= 1U;
            for (int x = x0; x <= x1 && (bits & 2U) == 0; ++x)
                if (grid.free(x, y1) && grid.free(x, y1 + 1)) bits |= 2U;
            if (grid.free(x1, y1) && grid.free(x1 + 1, y1 + 1) && grid.free(x1 + 1, y1) &&
                grid.free(x1, y1 + 1))
                bits |= 4U;
            if (grid.free(x0, y1) && grid.free(x0 - 1, y1 + 1) && grid.free(x0 - 1, y1) &&
                grid.free(x0, y1 + 1))
                bits |= 8U;
            links_[at(bx, by)] = bits;
        }
    }
}

bool CostField::joined(int bx, int by, int dx, int dy) const {
    const int nx = bx + dx;
    const int ny = by + dy;
    const auto inside = [this](int x, int y) { return x >= 0 && y >= 0 && x < bx_ && y < by_; };
    if (!inside(bx, by) || !inside(nx, ny) || (dx == 0 && dy == 0)) return false;
    if (dy < 0 || (dy == 0 && dx < 0)) return joined(nx, ny, -dx, -dy);  // the neighbour's bit
    // Now dy == 1, or dy == 0 and dx == 1.
    const unsigned bit = dy == 0 ? 1U : (dx == 0 ? 2U : (dx > 0 ? 4U : 8U));
    return (links_[at(bx, by)] & bit) != 0;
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
    if (cost.objective() != terrain::Objective::time || cost.terrain() == nullptr) {
        // No grade: every step costs its class's per-metre cost times the (equal) step length.
        const PerM per = leg_costs(cost);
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

}  // namespace

CostSearchResult guided_cost_search(const OccupancyGrid& grid, const CostField& field,
                                    const terrain::TravelCost& cost, Cell start, Cell goal,
                                    SearchWorkspace& workspace, const SearchLimits& limits,
                                    const GuidedOptions& options) {
    check_guided(options);
    CostSearchResult result;
    check_sizes(grid, field, "guided_cost_search");
    if (detail::trivial_result(grid, start, goal, result)) return result;
    const common::Stopwatch clock;
    auto& s = workspace.impl().cost;
    const Pricing pr(field.map(), cost);
    Guide guide(field, pr.per, options.blend, s.guide);
    guide.begin(goal);
    guide.run_for(start, 1.0 + options.coarse_margin);
    if (!guide.reaches(start)) return result;  // no_path: the block graph joins what the grid does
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
    Guide guide(field, per, options.blend, s.guide);
    guide.begin(goal);
    guide.run_for(start, 1.0 + options.coarse_margin);
    if (!guide.reaches(start)) return {};
    return guide.path(start, goal);
}

}  // namespace offroad::search
