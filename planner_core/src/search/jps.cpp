// Jump Point Search without corner cutting, with straight jumps as 64-bit word scans of the row
// bitmap (east/west) and of its transpose (north/south).
//
// Pruning (8-connected, a diagonal step needs both orthogonal neighbours free): arriving at n
// diagonally, the natural successors are the two orthogonal directions of the move and the
// diagonal itself, and there are no forced neighbours (the cells that could force one are the two
// orthogonal neighbours of the step, which are free). Arriving at n = (x, y) moving east, the
// natural successor is east; the cell (x, y + s) (s = -1, +1) is forced when (x - 1, y + s) is
// blocked and (x, y + s) is free, and then so is the diagonal (east, s). Other directions follow
// by symmetry. A straight jump therefore stops at the goal or at a cell with a forced neighbour,
// and dies at a blocked cell; a diagonal jump stops at the goal or where one of its two straight
// jumps stops, and dies where the next diagonal step is illegal.

#include <algorithm>
#include <bit>
#include <numbers>

#include "search_detail.hpp"

namespace offroad::search {

namespace detail {
namespace {

constexpr std::uint64_t kAll = ~std::uint64_t{0};

/// Scans a line (a row, or a column of the transpose) of `len` cells from position `from`
/// towards higher positions. `mid` is the line, `a` and `b` the two lines beside it (all ones
/// outside the grid). Returns the first position p > from that is `target`, or has a forced
/// neighbour (bit p - 1 of a or b set, bit p clear), or -1 if a blocked cell comes first.
int scan_forward(const std::uint64_t* mid, const std::uint64_t* a, const std::uint64_t* b,
                 int words, int len, int from, int target) {
    const int p = from + 1;
    int event = len;  // the border, when nothing else comes first
    if (p < len) {
        int k = p >> 6;
        std::uint64_t mask = kAll << (p & 63);
        std::uint64_t carry_a = k > 0 ? a[k - 1] >> 63 : 1;
        std::uint64_t carry_b = k > 0 ? b[k - 1] >> 63 : 1;
        for (; k < words; ++k) {
            const std::uint64_t fa = ((a[k] << 1) | carry_a) & ~a[k];
            const std::uint64_t fb = ((b[k] << 1) | carry_b) & ~b[k];
            const std::uint64_t ev = (mid[k] | fa | fb) & mask;
            if (ev != 0) {
                event = std::min(len, k * 64 + std::countr_zero(ev));
                break;
            }
            carry_a = a[k] >> 63;
            carry_b = b[k] >> 63;
            mask = kAll;
        }
    }
    if (target > from && target <= event) return target;
    if (event >= len || ((mid[event >> 6] >> (event & 63)) & 1U) != 0) return -1;
    return event;
}

/// The same towards lower positions: forced when bit p + 1 of a or b is set and bit p clear.
int scan_backward(const std::uint64_t* mid, const std::uint64_t* a, const std::uint64_t* b,
                  int words, int from, int target) {
    const int p = from - 1;
    int event = -1;
    if (p >= 0) {
        int k = p >> 6;
        std::uint64_t mask = kAll >> (63 - (p & 63));
        std::uint64_t carry_a = k + 1 < words ? (a[k + 1] & 1U) << 63 : std::uint64_t{1} << 63;
        std::uint64_t carry_b = k + 1 < words ? (b[k + 1] & 1U) << 63 : std::uint64_t{1} << 63;
        for (; k >= 0; --k) {
            const std::uint64_t fa = ((a[k] >> 1) | carry_a) & ~a[k];
            const std::uint64_t fb = ((b[k] >> 1) | carry_b) & ~b[k];
            const std::uint64_t ev = (mid[k] | fa | fb) & mask;
            if (ev != 0) {
                event = k * 64 + 63 - std::countl_zero(ev);
                break;
            }
            carry_a = (a[k] & 1U) << 63;
            carry_b = (b[k] & 1U) << 63;
            mask = kAll;
        }
    }
    if (target >= 0 && target < from && target >= event) return target;
    if (event < 0 || ((mid[event >> 6] >> (event & 63)) & 1U) != 0) return -1;
    return event;
}

/// Jumps from a cell in one direction on one grid towards one goal.
class Jumper {
  public:
    Jumper(const OccupancyGrid& grid, Cell goal) : grid_(grid), goal_(goal) {}

    /// Straight jump from (x, y) along (dx, dy), one of them 0: the jump point's coordinate along
    /// the line (x for rows, y for columns), or -1 when the jump dies.
    int straight(int x, int y, int dx, int dy) const {
        if (dy == 0) {
            const std::uint64_t* mid = grid_.row_words_unchecked(y);  // (x, y) is in the grid
            const std::uint64_t* a = grid_.row_words_unchecked(y - 1);
            const std::uint64_t* b = grid_.row_words_unchecked(y + 1);
            const int target = goal_.y == y ? goal_.x : -1;
            return dx > 0 ? scan_forward(mid, a, b, grid_.words_per_row(), grid_.width(), x, target)
                          : scan_backward(mid, a, b, grid_.words_per_row(), x, target);
        }
        const std::uint64_t* mid = grid_.column_words_unchecked(x);
        const std::uint64_t* a = grid_.column_words_unchecked(x - 1);
        const std::uint64_t* b = grid_.column_words_unchecked(x + 1);
        const int target = goal_.x == x ? goal_.y : -1;
        return dy > 0 ? scan_forward(mid, a, b, grid_.words_per_column(), grid_.height(), y, target)
                      : scan_backward(mid, a, b, grid_.words_per_column(), y, target);
    }

    /// Diagonal jump from (x, y) along (dx, dy); true with the jump point in `out`.
    bool diagonal(int x, int y, int dx, int dy, Cell& out) const {
        for (;;) {
            // (x, y) is in the grid, so the guard column / row answer for the orthogonal
            // neighbours; when both are free the diagonal one is inside the grid too.
            if (blocked_in_column(x + dx, y) || blocked_in_row(x, y + dy) ||
                blocked_in_row(x + dx, y + dy))
                return false;
            x += dx;
            y += dy;
            if ((x == goal_.x && y == goal_.y) || straight(x, y, dx, 0) >= 0 ||
                straight(x, y, 0, dy) >= 0) {
                out = {x, y};
                return true;
            }
        }
    }

  private:
    /// Whether (x, y) is blocked, for -1 <= x <= width and 0 <= y < height.
    bool blocked_in_column(int x, int y) const {
        return ((grid_.column_words_unchecked(x)[y >> 6] >> (y & 63)) & 1U) != 0;
    }
    /// Whether (x, y) is blocked, for 0 <= x < width and -1 <= y <= height.
    bool blocked_in_row(int x, int y) const {
        return ((grid_.row_words_unchecked(y)[x >> 6] >> (x & 63)) & 1U) != 0;
    }

    const OccupancyGrid& grid_;
    Cell goal_;
};

struct Dir {
    int dx;
    int dy;
};

template <class Store, class Queue>
SearchResult run_jps(const OccupancyGrid& grid, Cell start, Cell goal, Store& store, Queue& open,
                     SearchWorkspace::Impl& ws, const SearchLimits& limits) {
    SearchResult result;
    LimitGuard guard(limits, 256);
    const Jumper jumper(grid, goal);
    const auto w = static_cast<std::uint32_t>(grid.width());
    const auto index = [w](int x, int y) {
        return static_cast<std::uint32_t>(y) * w + static_cast<std::uint32_t>(x);
    };
    const std::uint32_t goal_cell = index(goal.x, goal.y);

    open.clear();
    store.improve(index(start.x, start.y), start.x, start.y, Cost{}, 0.0, kNone, kNoDirection);
    open.push(octile(start.x, start.y, goal.x, goal.y).key(), 0.0, index(start.x, start.y),
              start.y);
    result.status = SearchStatus::no_path;
    Dir dirs[8];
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
        // Successor directions as a mask of direction codes, limited to legal first steps
        // (read from the 3 x 3 neighbourhood once instead of cell by cell).
        const unsigned near = free_neighbourhood(grid, x, y);
        const auto is_free = [near](int dx, int dy) {
            return ((near >> direction_code(dx, dy)) & 1U) != 0;
        };
        const auto bit = [](int dx, int dy) { return 1U << direction_code(dx, dy); };
        unsigned wanted = 0;
        const int from = store.direction(top.cell, x, y);
        if (from == kNoDirection) {  // the start: every direction
            wanted = 0x1EFU;
        } else {
            const int dx = from % 3 - 1;
            const int dy = from / 3 - 1;
            if (dx != 0 && dy != 0) {
                wanted = bit(dx, 0) | bit(0, dy) | bit(dx, dy);
            } else if (dy == 0) {
                wanted = bit(dx, 0);
                for (const int s : {-1, 1})
                    if (!is_free(-dx, s) && is_free(0, s)) wanted |= bit(0, s) | bit(dx, s);
            } else {
                wanted = bit(0, dy);
                for (const int s : {-1, 1})
                    if (!is_free(s, -dy) && is_free(s, 0)) wanted |= bit(s, 0) | bit(s, dy);
            }
        }
        int n = 0;
        for (unsigned m = wanted & kLegalMoves[near]; m != 0; m &= m - 1) {
            const int code = std::countr_zero(m);
            dirs[n++] = {code % 3 - 1, code / 3 - 1};
        }
        for (int i = 0; i < n; ++i) {
            const Dir d = dirs[i];
            Cell to{};
            Cost step{};
            if (d.dx == 0 || d.dy == 0) {
                const int p = jumper.straight(x, y, d.dx, d.dy);
                if (p < 0) continue;
                to = d.dy == 0 ? Cell{p, y} : Cell{x, p};
                step = {std::abs(p - (d.dy == 0 ? x : y)), 0};
            } else {
                if (!jumper.diagonal(x, y, d.dx, d.dy, to)) continue;
                step = {0, std::abs(to.x - x)};
            }
            const Cost ng = g + step;
            const std::uint32_t cell = index(to.x, to.y);
            const double g_key = ng.key();
            if (!store.improve(cell, to.x, to.y, ng, g_key, top.cell, direction_code(d.dx, d.dy)))
                continue;
            open.push((ng + octile(to.x, to.y, goal.x, goal.y)).key(), g_key, cell, to.y);
        }
    }
    if (result.status == SearchStatus::found)
        build_path(store, grid.width(), goal, ws.corners, result.path);
    result.seconds = guard.seconds();
    return result;
}

}  // namespace
}  // namespace detail

SearchResult jps(const OccupancyGrid& grid, Cell start, Cell goal, SearchWorkspace& workspace,
                 const SearchLimits& limits) {
    SearchResult result;
    if (detail::trivial_result(grid, start, goal, result)) return result;
    auto& ws = workspace.impl();
    if (detail::use_dense_store(grid)) {
        // Small grid: dense state and the bucket ring. A successor's f exceeds its parent's by at
        // most twice the longest segment, a row, a column or a diagonal of the grid.
        ws.dense.begin(grid.width(), grid.height());
        const double longest =
            std::max({static_cast<double>(grid.width()), static_cast<double>(grid.height()),
                      std::numbers::sqrt2 * std::min(grid.width(), grid.height())});
        ws.buckets.configure(2.0 * longest + 3.0, 4.0);
        return detail::run_jps(grid, start, goal, ws.dense, ws.buckets, ws, limits);
    }
    ws.hashed.begin(grid.width(), grid.height());
    return detail::run_jps(grid, start, goal, ws.hashed, ws.open, ws, limits);
}

SearchResult jps(const OccupancyGrid& grid, Cell start, Cell goal, const SearchLimits& limits) {
    SearchWorkspace workspace;
    return jps(grid, start, goal, workspace, limits);
}

}  // namespace offroad::search
