// The cost searches' two coarse graphs of a CostField — the blocks of cost_search's bound and the
// regions of guided_cost_search's guide (cost_search.hpp says what each is) — and the one lazily
// settled search both run: a Dijkstra for the bound, an A* towards the start for the guide
// (internal to planner_core's cost searches).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <numbers>
#include <vector>

#include "cost_pricing.hpp"
#include "search_detail.hpp"

namespace offroad::search::detail {

/// A Dijkstra (or an A* towards a start) from the goal over a graph of blocks, settled on demand,
/// in a workspace's state. Graph gives node(k) (a block with free cells: a node),
/// for_each_edge(k, fn(n, cost)): the neighbours n that settling k relaxes and the cost of the
/// step from n to k, and toward(k): a consistent lower bound of the cost from the start to k
/// (0 everywhere: a Dijkstra; its keys are then the cost-to-go itself).
template <class Graph>
class BlockDijkstra {
  public:
    BlockDijkstra(const Graph& graph, BlockDijkstraState& s) : g_(graph), s_(s) {}

    /// Forgets every block (count of them): nothing reached, nothing open.
    void reset(std::size_t count) {
        s_.h.assign(count, kInf);
        s_.state.assign(count, 0);
        s_.open.clear();
        s_.settled_to = 0.0;
        s_.exhausted = false;
    }
    /// Opens block k at cost-to-go h when that is lower than what it has.
    void push(std::uint32_t k, double h) {
        if (!(h < s_.h[k])) return;
        s_.h[k] = h;
        s_.state[k] = 1;
        s_.open.emplace_back(h + g_.toward(k), k);
        std::push_heap(s_.open.begin(), s_.open.end(), std::greater<>{});
    }
    /// Settles the open block of least key and relaxes its edges; false when none is left.
    bool settle_one() {
        while (!s_.open.empty()) {
            std::pop_heap(s_.open.begin(), s_.open.end(), std::greater<>{});
            const auto [key, k] = s_.open.back();
            s_.open.pop_back();
            const double h = s_.h[k];
            if (s_.state[k] == 2 || key > h + g_.toward(k)) continue;
            s_.state[k] = 2;
            s_.settled_to = key;
            g_.for_each_edge(k, [&](std::uint32_t n, double cost) {
                if (s_.state[n] != 2 && g_.node(n)) push(n, h + cost);
            });
            return true;
        }
        s_.exhausted = true;
        return false;
    }
    /// Settles block `start`, then every block with key up to `factor` times its cost-to-go
    /// (a Dijkstra: the disc of cost-to-go up to that; an A* towards start: the ellipse of paths
    /// through the block up to that).
    void run_for(std::uint32_t start, double factor) {
        while (s_.state[start] != 2 && settle_one()) {
        }
        const double bound = factor * s_.h[start];
        while (!s_.open.empty() && s_.open.front().first <= bound && settle_one()) {
        }
    }
    bool settled(std::uint32_t k) const { return s_.state[k] == 2; }
    /// The settled cost-to-go of k (only meaningful when settled).
    double h(std::uint32_t k) const { return s_.h[k]; }
    /// Settled: its cost-to-go; else a lower bound — the last key settled less toward(k) (for a
    /// Dijkstra the last value settled) — or infinity when the search is exhausted (unreachable).
    double value(std::uint32_t k) const {
        if (s_.state[k] == 2) return s_.h[k];
        return s_.exhausted ? kInf : std::max(0.0, s_.settled_to - g_.toward(k));
    }
    /// value, but an open block's tentative cost-to-go (the cost of a path found: an estimate,
    /// not a bound) where that is higher.
    double estimate(std::uint32_t k) const {
        const double v = value(k);
        return s_.state[k] == 1 ? std::max(v, s_.h[k]) : v;
    }

  private:
    const Graph& g_;
    BlockDijkstraState& s_;
};

/// Row-major block index helpers of a field.
struct BlockIndex {
    const CostField& f;
    std::uint32_t index(int bx, int by) const {
        return static_cast<std::uint32_t>(by) * static_cast<std::uint32_t>(f.blocks_x()) +
               static_cast<std::uint32_t>(bx);
    }
    std::uint32_t block_of(Cell c) const {
        return index(c.x / f.block_cells(), c.y / f.block_cells());
    }
    int bx(std::uint32_t k) const {
        return static_cast<int>(k % static_cast<std::uint32_t>(f.blocks_x()));
    }
    int by(std::uint32_t k) const {
        return static_cast<int>(k / static_cast<std::uint32_t>(f.blocks_x()));
    }
    std::size_t count() const {
        return static_cast<std::size_t>(f.blocks_x()) * static_cast<std::size_t>(f.blocks_y());
    }
};

/// cost_search's coarse heuristic H (cost_search.hpp): a block's m (least per-metre cost of its
/// free classes) and M (least m over it and its 8 neighbours), the step from block n to an
/// 8-neighbour at B x cell x M(n), and the Dijkstra from the goal's blocks, in the workspace.
class Coarse : public BlockIndex {
  public:
    Coarse(const CostField& field, const PerM& per, CostSpace& s);
    Coarse(const Coarse&) = delete;  // its Dijkstra refers to it
    Coarse& operator=(const Coarse&) = delete;

    /// Starts (or keeps, when field, goal block and costs are the same) the Dijkstra to goal.
    void begin(Cell goal);
    /// Settles the start's block, then every block with H up to `factor` times its value.
    void run_for(Cell start, double factor) { dijkstra_.run_for(block_of(start), factor); }
    /// Whether the coarse graph connects the (settled) start's block with the goal.
    bool reaches(Cell start) const { return dijkstra_.settled(block_of(start)); }
    /// The coarse optimal block path from the start's block (settled) to a block of H 0, by
    /// steps to the 8-neighbour of least settled H (H falls strictly along it).
    std::vector<std::uint32_t> path(Cell start) const;
    /// A lower bound of the cost from any cell of the cell's block to the goal.
    double h(int x, int y) const {
        return dijkstra_.value(index(x / f.block_cells(), y / f.block_cells()));
    }
    bool node(std::uint32_t k) const { return std::isfinite(s_.block_m[k]); }
    bool block_node(std::uint32_t k) const { return node(k); }
    /// A Dijkstra (its values are the admissible bound for every start).
    double toward(std::uint32_t /*k*/) const { return 0.0; }
    /// The Dijkstra's edges: every 8-neighbour n of k (k too: settled, so skipped), at
    /// side x M(n) (the step from n towards the goal).
    template <class Fn>
    void for_each_edge(std::uint32_t k, Fn&& fn) const {
        const int x0 = bx(k);
        const int y0 = by(k);
        for (int y = std::max(0, y0 - 1); y <= std::min(f.blocks_y() - 1, y0 + 1); ++y)
            for (int x = std::max(0, x0 - 1); x <= std::min(f.blocks_x() - 1, x0 + 1); ++x)
                fn(index(x, y), side_m_ * s_.block_big_m[index(x, y)]);
    }

  private:
    const PerM& per_;
    CostSpace& s_;
    double side_m_;
    BlockDijkstra<Coarse> dijkstra_;
};

/// guided_cost_search's coarse graph (cost_search.hpp): its nodes are the field's regions (the
/// connected parts of the blocks' free cells), joined when adjacent (CostField::adjacent_*), a
/// step between two priced at their blocks' crossing rates along it (rates; and the grade
/// between the block centres); the A* from the goal's region towards the start's into the
/// workspace, its interpolated H.
class Guide : public BlockIndex {
  public:
    /// grade: the query's TravelCost when its grade steers the search (time objective with a
    /// terrain): a coarse step is then priced by it between the two block centres' elevations
    /// (TravelCost::step_between: slower uphill and steeply down, as the cell steps are), else
    /// null or a cost without a terrain: by the blocks' costs alone.
    /// grid: the grid whose free cells the crossing rates are read on (the grid searched, or
    /// the field's own: GuidedOptions::field_grid).
    Guide(const OccupancyGrid& grid, const CostField& field, const PerM& per, double blend,
          GuideSpace& s, const terrain::TravelCost* grade = nullptr);
    Guide(const Guide&) = delete;  // its A* refers to it
    Guide& operator=(const Guide&) = delete;

    /// Starts (or keeps, when field, goal cell, start's block and costs are the same) the A*
    /// from goal towards start (its lower bound: the distance between the block centres times
    /// the least class cost of any block, which no rate is below: consistent).
    void begin(Cell goal, Cell start);
    /// Settles the start's region, then every region whose key (H plus the bound from start)
    /// is up to `factor` times its H: the ellipse round the coarse path.
    void run_for(Cell start, double factor) {
        const std::uint32_t r = f.region_of(start.x, start.y);
        if (r != CostField::kNoRegion) dijkstra_.run_for(r, factor);
    }
    /// The A*'s lower bound of the cost from the start's block to region k's block.
    double toward(std::uint32_t k) const {
        const std::uint32_t b = f.region_block(k);
        const double dx = bx(b) - s_.start_bx;
        const double dy = by(b) - s_.start_by;
        return side_m_ * s_.rep_min * std::sqrt(dx * dx + dy * dy);
    }
    bool reaches(Cell start) const {
        const std::uint32_t r = f.region_of(start.x, start.y);
        return r != CostField::kNoRegion && dijkstra_.settled(r);
    }
    /// The blocks of the coarse path from the start's region (settled) to the goal's, by
    /// A*'s parents: the adjacent settled region n of least H(n) + step(n) (the one that
    /// set H; H falls strictly along it). Its regions form a chain of adjacent regions, so the
    /// cells of its blocks hold a grid path from start to goal.
    std::vector<std::uint32_t> path(Cell start, Cell goal) const;
    /// The heuristic at a free cell: its region's H interpolated bilinearly with the H of the
    /// neighbouring blocks' regions adjacent to it (the least of them; blocks with none, or
    /// unreached, left out); infinity when the cell's region cannot reach the goal.
    double h(int x, int y) const;
    /// Every region is a node (it has free cells).
    bool node(std::uint32_t /*region*/) const { return true; }
    /// Whether block k has free cells of finite cost (a corridor block).
    bool block_node(std::uint32_t k) const { return std::isfinite(s_.rep[k]); }
    /// The A*'s edges: the regions n adjacent to k, at the step from n to k.
    template <class Fn>
    void for_each_edge(std::uint32_t k, Fn&& fn) const {
        const std::uint8_t* dir = f.adjacent_dirs(k);
        for (const std::uint32_t* it = f.adjacent_begin(k); it != f.adjacent_end(k); ++it, ++dir)
            fn(*it, step(*it, k, *dir));
    }

  private:
    double rep_of(int x, int y, const std::array<double, CostField::kLegSlots>& slot_m,
                  double blend) const;
    /// Block k's crossing rates (computed on first use, kept in the workspace): per metre of
    /// the crossing, the cheapest way across its cells east-west and north-south — a
    /// column-to-column (row-to-row) dynamic programme over the per-class costs of the grid's
    /// free cells, straight and diagonal steps, its cost divided by its length; where none,
    /// rep. A fast strip through a slow block — a track through forest — sets the rate along
    /// it, which rep (a mean of the block's classes) hides.
    const std::array<float, 2>& rates(std::uint32_t k) const;
    /// The coarse step between regions a and b (8-neighbouring blocks; dir: the direction code
    /// (dy + 1) x 3 + dx + 1 between them, either way: only its axis counts): the length
    /// between the block centres at the mean of the two blocks' rates along that axis (a
    /// diagonal step at the lesser of each block's two), or with the grade between the centres.
    double step(std::uint32_t a, std::uint32_t b, std::uint8_t dir) const {
        const std::uint32_t ba = f.region_block(a);
        const std::uint32_t bb = f.region_block(b);
        const bool diag = (dir & 1U) == 0;
        const auto rate = [&](std::uint32_t k) -> double {
            const auto& r = rates(k);
            if (diag) return std::min(r[0], r[1]);
            return (dir == 3 || dir == 5) ? r[0] : r[1];
        };
        const double len = (diag ? std::numbers::sqrt2 : 1.0) * side_m_;
        const double ra = rate(ba);
        const double rb = rate(bb);
        if (grade_ != nullptr) return grade_->step_between(ra, rb, len, s_.z[ba], s_.z[bb]);
        return len * 0.5 * (ra + rb);
    }

    /// The least settled value over the regions adjacent to r in each of the 8 neighbouring
    /// blocks (kInf: none; index (dy + 1) * 3 + dx + 1), for h.
    const std::array<double, 9>& around(std::uint32_t r) const;

    const PerM& per_;
    const OccupancyGrid& grid_;
    GuideSpace& s_;
    double side_m_;
    const terrain::TravelCost* grade_;  ///< null: no grade in the coarse steps
    BlockDijkstra<Guide> dijkstra_;
    /// around's memo of the last region asked (the A* asks for one region's cells in runs; the
    /// coarse A* does not move while the fine one runs, so the values hold).
    mutable std::uint32_t around_region_ = CostField::kNoRegion;
    mutable std::array<double, 9> around_{};
    mutable std::vector<double> cost_, prev_, cur_, prev_len_, cur_len_;  ///< rates' scratch
};

}  // namespace offroad::search::detail
