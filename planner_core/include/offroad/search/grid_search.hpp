#pragma once
// Optimal 8-connected grid searches on an OccupancyGrid: A* and Jump Point Search, both without
// corner cutting, with the octile heuristic and deterministic tie-breaking.

#include <atomic>
#include <limits>
#include <cstddef>
#include <memory>
#include <string_view>
#include <vector>

#include "offroad/search/occupancy.hpp"

namespace offroad::search {

/// A grid cell: x = column, y = row (row 0 north).
struct Cell {
    int x = 0;
    int y = 0;
    bool operator==(const Cell&) const = default;
};

/// When a search gives up. The time limit and the cancel flag are checked every few thousand
/// A* expansions and every few hundred JPS expansions.
struct SearchLimits {
    double time_limit_s = 10.0;
    const std::atomic<bool>* cancel = nullptr;  ///< search stops soon after it becomes true
    /// Expansions before the search gives up with SearchStatus::expansion_limit (deterministic,
    /// unlike the time limit). Default: no limit.
    std::size_t max_expanded = static_cast<std::size_t>(-1);
    /// Paths longer than this (cells, octile units) are not wanted: the search ends with no_path
    /// once every open node's f exceeds it. Default: no bound.
    double max_cost_cells = std::numeric_limits<double>::infinity();
};

enum class SearchStatus { found, no_path, start_blocked, goal_blocked, time_limit, cancelled, expansion_limit };

std::string_view to_string(SearchStatus s);

/// Outcome of one search. Unless status == found, path is empty and length_cells is 0.
struct SearchResult {
    SearchStatus status = SearchStatus::no_path;
    /// Every cell from start to goal inclusive; consecutive cells are 8-neighbours and each step
    /// is legal (free cells; a diagonal step only when both orthogonal neighbours are free).
    std::vector<Cell> path;
    double length_cells = 0.0;  ///< orthogonal steps cost 1, diagonal steps sqrt(2)
    std::size_t expanded = 0;   ///< nodes (A*: cells, JPS: jump points) taken off the open list
    double seconds = 0.0;
};

/// Search memory reused between queries (state table, open list). Grids with
/// cells + width + height < kDenseCellLimit use dense per-cell arrays (10 bytes per cell, kept
/// for the next query on a grid of the same size, cleared lazily by a search stamp); larger grids
/// use an open-addressing hash table of the touched cells only (12 bytes per slot, at most 70 %
/// full), so memory follows the search, not the grid. Open-list entries take 24 bytes (A*: a ring
/// of f buckets; JPS: the same ring on dense grids, a binary heap on large ones). Buffers are
/// kept for the next query (large open-list buckets are released). One workspace per thread.
class SearchWorkspace {
public:
    static constexpr std::size_t kDenseCellLimit = std::size_t{1} << 22;  // 4 M cells

    SearchWorkspace();
    ~SearchWorkspace();
    SearchWorkspace(SearchWorkspace&&) noexcept;
    SearchWorkspace& operator=(SearchWorkspace&&) noexcept;
    SearchWorkspace(const SearchWorkspace&) = delete;
    SearchWorkspace& operator=(const SearchWorkspace&) = delete;

    /// Bytes currently held (state tables and open list capacity).
    std::size_t memory_bytes() const;

    struct Impl;                     ///< defined by the search implementation
    Impl& impl() { return *impl_; }  ///< for the search implementation only

private:
    std::unique_ptr<Impl> impl_;
};

/// Octile distance between two cells: max - min + sqrt(2) * min of |dx|, |dy|.
double octile_distance(Cell a, Cell b);

/// A*: 8-connected, no corner cutting, octile heuristic. Ties in f = g + h go to the larger g,
/// then to the lower cell index y * width + x; costs are compared exactly (a + b sqrt 2 with
/// integer a, b; keys are computed from the integers, never accumulated), so results do not
/// depend on rounding. Start (then goal) outside the grid or blocked gives start_blocked
/// (goal_blocked); start == goal gives found with length 0. A path may have at most 2^31 - 1
/// orthogonal and 2^27 - 1 diagonal steps.
SearchResult astar(const OccupancyGrid& grid, Cell start, Cell goal, SearchWorkspace& workspace,
                   const SearchLimits& limits = {});
SearchResult astar(const OccupancyGrid& grid, Cell start, Cell goal,
                   const SearchLimits& limits = {});

/// Jump Point Search (Harabor & Grastien) in its no-corner-cutting form: a diagonal move needs
/// both orthogonal neighbours free, so diagonal moves have no forced neighbours and a straight
/// move has a forced neighbour beside it where the cell beside the previous cell is blocked.
/// Straight jumps scan 64 cells per step along the row bitmap or its transpose. Same optimal
/// lengths, statuses and tie-breaking as astar; the path is expanded cell by cell.
SearchResult jps(const OccupancyGrid& grid, Cell start, Cell goal, SearchWorkspace& workspace,
                 const SearchLimits& limits = {});
SearchResult jps(const OccupancyGrid& grid, Cell start, Cell goal, const SearchLimits& limits = {});

}  // namespace offroad::search
