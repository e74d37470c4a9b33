// A* on the occupancy bitmap, plus what both searches share (workspace, statuses, octile).

#include <bit>
#include <cmath>
#include <numbers>

#include "search_detail.hpp"

namespace offroad::search {

using detail::Cost;
using detail::OpenEntry;

std::string_view to_string(SearchStatus s) {
    switch (s) {
        case SearchStatus::found:
            return "found";
        case SearchStatus::no_path:
            return "no_path";
        case SearchStatus::start_blocked:
            return "start_blocked";
        case SearchStatus::goal_blocked:
            return "goal_blocked";
        case SearchStatus::time_limit:
            return "time_limit";
        case SearchStatus::cancelled:
            return "cancelled";
        case SearchStatus::expansion_limit:
            return "expansion_limit";
    }
    return "unknown";
}

SearchWorkspace::SearchWorkspace() : impl_(std::make_unique<Impl>()) {}
SearchWorkspace::~SearchWorkspace() = default;
SearchWorkspace::SearchWorkspace(SearchWorkspace&&) noexcept = default;
SearchWorkspace& SearchWorkspace::operator=(SearchWorkspace&&) noexcept = default;

std::size_t SearchWorkspace::memory_bytes() const {
    return impl_->dense.memory_bytes() + impl_->hashed.memory_bytes() + impl_->open.memory_bytes() +
           impl_->buckets.memory_bytes() + impl_->corners.capacity() * sizeof(Cell) +
           impl_->cost.memory_bytes();
}

double octile_distance(Cell a, Cell b) {
    return detail::octile(a.x, a.y, b.x, b.y).value();
}

namespace detail {

bool use_dense_store(const OccupancyGrid& grid) {
    return grid.cell_count() + static_cast<std::size_t>(grid.width()) +
               static_cast<std::size_t>(grid.height()) <
           SearchWorkspace::kDenseCellLimit;
}

bool trivial_result(const OccupancyGrid& grid, Cell start, Cell goal, SearchResult& result) {
    if (grid.blocked(start.x, start.y)) {
        result.status = SearchStatus::start_blocked;
        return true;
    }
    if (grid.blocked(goal.x, goal.y)) {
        result.status = SearchStatus::goal_blocked;
        return true;
    }
    if (start == goal) {
        result.status = SearchStatus::found;
        result.path = {start};
        return true;
    }
    return false;
}

namespace {

template <class Store>
SearchResult run_astar(const OccupancyGrid& grid, Cell start, Cell goal, Store& store,
                       SearchWorkspace::Impl& ws, const SearchLimits& limits) {
    SearchResult result;
    LimitGuard guard(limits, 4096);
    const auto w = static_cast<std::uint32_t>(grid.width());
    const auto index = [w](int x, int y) {
        return static_cast<std::uint32_t>(y) * w + static_cast<std::uint32_t>(x);
    };
    const std::uint32_t goal_cell = index(goal.x, goal.y);

    // Per direction code: the step in x, in y and in cell index.
    constexpr int kDx[9] = {-1, 0, 1, -1, 0, 1, -1, 0, 1};
    constexpr int kDy[9] = {-1, -1, -1, 0, 0, 0, 1, 1, 1};
    std::int64_t offset[9];
    for (int d = 0; d < 9; ++d) offset[d] = static_cast<std::int64_t>(kDy[d]) * w + kDx[d];

    BucketQueue& open = ws.buckets;
    open.configure(2.0 * std::numbers::sqrt2, 256.0);  // two diagonal steps, 1/256-cell buckets
    open.clear();
    store.improve(index(start.x, start.y), start.x, start.y, Cost{}, 0.0, kNone, kNoDirection);
    const double f0 = octile(start.x, start.y, goal.x, goal.y).key();
    open.push(f0, 0.0, index(start.x, start.y), start.y);
    result.status = SearchStatus::no_path;
    while (!open.empty()) {
        const OpenEntry top = open.pop();
        if (std::bit_cast<double>(top.f) > limits.max_cost_cells)
            break;  // no path within the bound
        const int y = static_cast<int>(top.y);
        const int x = static_cast<int>(top.cell - top.y * w);
        Cost g;
        if (!store.close(top.cell, x, y, g)) continue;  // stale: reached more cheaply since
        ++result.expanded;
        if (!guard.tick()) {
            result.status = guard.status();
            break;
        }
        if (top.cell == goal_cell) {
            result.status = SearchStatus::found;
            result.length_cells = g.value();
            break;
        }
        unsigned moves = kLegalMoves[free_neighbourhood(grid, x, y)];
        while (moves != 0) {
            const int dir = std::countr_zero(moves);  // a direction code
            moves &= moves - 1;
            const int nx = x + kDx[dir];
            const int ny = y + kDy[dir];
            const Cost ng = g + ((dir & 1) != 0 ? Cost{1, 0} : Cost{0, 1});  // odd: orthogonal
            const auto ncell = static_cast<std::uint32_t>(top.cell + offset[dir]);
            const double g_key = ng.key();
            if (!store.improve(ncell, nx, ny, ng, g_key, top.cell, dir)) continue;
            const double f_key = (ng + octile(nx, ny, goal.x, goal.y)).key();
            open.push(f_key, g_key, ncell, ny);
        }
    }
    if (result.status == SearchStatus::found)
        build_path(store, grid.width(), goal, ws.corners, result.path);
    result.seconds = guard.seconds();
    return result;
}

}  // namespace
}  // namespace detail

SearchResult astar(const OccupancyGrid& grid, Cell start, Cell goal, SearchWorkspace& workspace,
                   const SearchLimits& limits) {
    SearchResult result;
    if (detail::trivial_result(grid, start, goal, result)) return result;
    auto& ws = workspace.impl();
    if (detail::use_dense_store(grid)) {
        ws.dense.begin(grid.width(), grid.height());
        return detail::run_astar(grid, start, goal, ws.dense, ws, limits);
    }
    ws.hashed.begin(grid.width(), grid.height());
    return detail::run_astar(grid, start, goal, ws.hashed, ws, limits);
}

SearchResult astar(const OccupancyGrid& grid, Cell start, Cell goal, const SearchLimits& limits) {
    SearchWorkspace workspace;
    return astar(grid, start, goal, workspace, limits);
}

}  // namespace offroad::search
