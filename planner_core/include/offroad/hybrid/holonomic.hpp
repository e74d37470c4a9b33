#pragma once
// HolonomicField: the holonomic-with-obstacles half of Hybrid A*'s heuristic (2-D Dijkstra on a
// LocalGrid, computed lazily: only as far from the goal as the search asks).

#include <cstdint>
#include <functional>
#include <queue>
#include <utility>
#include <vector>

#include "offroad/local/local_grid.hpp"

namespace offroad::hybrid {

class CostModel;

/// Shortest 8-connected path length in metres from a cell to `goal_cell` (index j * width + i)
/// over the cells whose distance clears the clearance (collision::clears: d > clearance + 1e-4,
/// the rule of every stage; diagonal steps allowed between any two free
/// cells, so it never exceeds a drivable path's length by more than the octile excess);
/// +infinity for cells not free or not connected. A Dijkstra from the goal that settles cells in
/// order of distance only until the asked cell is settled: a search between close poses touches
/// a disc around the goal, not the whole slice. Values are exact whatever the order of queries.
/// With a CostModel, a step between two cells costs its length x the mean of the two cells'
/// per-metre costs (CostModel::per_m, level ground: grade factors only raise a cost) and cells of
/// infinite cost count as not free: the cheapest 8-connected path's cost, in the model's unit.
class HolonomicField {
  public:
    HolonomicField() = default;
    /// `cost` (may be null: lengths) is not owned and must outlive the field.
    HolonomicField(const local::LocalGrid& grid, double clearance_m, int goal_cell,
                   const CostModel* cost = nullptr);

    float at(int cell);
    /// Cells settled so far.
    std::size_t settled() const { return settled_; }

  private:
    bool free(std::size_t k) const;

    const local::LocalGrid* grid_ = nullptr;
    double clearance_m_ = 0.0;
    const CostModel* cost_ = nullptr;
    std::vector<float> dist_;
    std::vector<std::uint8_t> done_;
    using Entry = std::pair<float, int>;  // (distance, cell); ties by cell index: deterministic
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open_;
    std::size_t settled_ = 0;
};

}  // namespace offroad::hybrid
