#pragma once
// Internals shared by astar.cpp and jps.cpp: exact path costs, the per-cell state tables (dense
// and hashed), the open list, limit checks and path reconstruction.

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <utility>
#include <vector>

#include "offroad/common/stats.hpp"
#include "offroad/map/classes.hpp"
#include "offroad/search/grid_search.hpp"

namespace offroad::terrain {
class Terrain;
class TravelCost;
}  // namespace offroad::terrain

namespace offroad::search::detail {

/// A path cost orth + diag * sqrt(2), kept exact as two integers (costs below 2^31 each).
struct Cost {
    std::int32_t orth = 0;
    std::int32_t diag = 0;

    Cost operator+(Cost o) const { return {orth + o.orth, diag + o.diag}; }
    bool operator==(const Cost&) const = default;
    /// The cost as a double, always computed from the two integers, never accumulated: equal
    /// costs give bit-identical keys, and distinct costs keep their exact order, since for
    /// integers p, q != 0 |p + q sqrt 2| >= 1 / (3 |q|) (> 3e-7 for |diag| < 2^20) while the
    /// rounding error stays below 1e-8 for costs below 2^26.
    double key() const { return orth + diag * std::numbers::sqrt2; }
    double value() const { return key(); }
};

/// Octile heuristic as an exact cost.
inline Cost octile(int x0, int y0, int x1, int y1) {
    const int dx = std::abs(x1 - x0);
    const int dy = std::abs(y1 - y0);
    return {std::max(dx, dy) - std::min(dx, dy), std::min(dx, dy)};
}

/// Bit (dy + 1) * 3 + (dx + 1) is set when cell (x + dx, y + dy) is free, dx, dy in -1..1.
inline unsigned free_neighbourhood(const OccupancyGrid& grid, int x, int y) {
    const int x0 = x - 1;
    if (x0 >= 0 && (x0 & 63) <= 61) {  // the three columns lie in one word (or its padding)
        const auto k = static_cast<std::size_t>(x0 >> 6);
        const int shift = x0 & 63;
        const auto bits = [&](int row) {
            return static_cast<unsigned>(~(grid.row_words_unchecked(row)[k] >> shift) & 7U);
        };
        return bits(y - 1) | (bits(y) << 3) | (bits(y + 1) << 6);
    }
    unsigned m = 0;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            if (grid.free(x0 + c, y - 1 + r)) m |= 1U << (3 * r + c);
    return m;
}

/// For a free_neighbourhood mask, the legal moves (same bit layout, centre clear): orthogonal
/// moves into free cells, diagonal moves into free cells whose two orthogonal neighbours are free.
inline constexpr auto kLegalMoves = [] {
    std::array<std::uint16_t, 512> t{};
    for (unsigned m = 0; m < 512; ++m) {
        const auto f = [m](unsigned bit) { return ((m >> bit) & 1U) != 0; };
        unsigned legal = m & 0xAAU;  // bits 1, 3, 5, 7: north, west, east, south
        if (f(0) && f(1) && f(3)) legal |= 1U << 0;
        if (f(2) && f(1) && f(5)) legal |= 1U << 2;
        if (f(6) && f(3) && f(7)) legal |= 1U << 6;
        if (f(8) && f(5) && f(7)) legal |= 1U << 8;
        t[m] = static_cast<std::uint16_t>(legal);
    }
    return t;
}();

inline constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

/// Direction codes: (dy + 1) * 3 + (dx + 1) for a move (dx, dy), the same layout as
/// free_neighbourhood; kNoDirection (the centre) marks the start.
inline constexpr int kNoDirection = 4;
inline constexpr int direction_code(int dx, int dy) {
    return (dy + 1) * 3 + (dx + 1);
}

/// Dense per-cell tables for grids where cells + width + height < 2^22. Two arrays: 2 bytes per
/// cell of state (an 11-bit search stamp, a closed flag, the direction of the move into the
/// cell), small enough to stay in cache, and 8 bytes per cell of exact cost (the counts are
/// below 2^22: a tree path on such a grid is an optimal path of at most cells - 1 steps plus one
/// segment), read only for cells not closed yet and to rebuild the path. Both are indexed by the
/// cell index. The parent is not stored: it is the first touched cell back along the direction
/// whose cost plus the segment cost is the cell's cost (the parent qualifies; any other cell that
/// does also ends an optimal path).
class DenseStore {
  public:
    void begin(int width, int height) {
        const std::size_t size = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
        width_ = width;
        height_ = height;
        if (state_.size() != size) {
            state_.assign(size, 0);
            cost_.assign(size, 0);
            stamp_ = 0;
        }
        if (++stamp_ == kStampLimit) {  // wrapped: forget every old stamp
            std::fill(state_.begin(), state_.end(), std::uint16_t{0});
            stamp_ = 1;
        }
        tag_ = static_cast<std::uint16_t>(stamp_ << 5);
    }
    /// Closes a touched cell and gives its cost; false when it was closed already (a stale
    /// open-list entry: with a consistent heuristic a cell's first pop has its best cost).
    bool close(std::uint32_t cell, int /*x*/, int /*y*/, Cost& g) {
        const std::size_t i = cell;
        std::uint16_t& st = state_[i];
        if ((st & kClosed) != 0) return false;
        st = static_cast<std::uint16_t>(st | kClosed);
        g = unpack(cost_[i]);
        return true;
    }
    /// Records cost g (g_key = g.key()) reached by a move of direction `dir` from `parent`,
    /// unless the cell is closed or already has a cost <= g; true when recorded.
    bool improve(std::uint32_t cell, int /*x*/, int /*y*/, Cost g, double g_key,
                 std::uint32_t /*parent*/, int dir) {
        const std::size_t i = cell;
        std::uint16_t& st = state_[i];
        if ((st & kTagMask) == tag_) {
            if ((st & kClosed) != 0 || unpack(cost_[i]).key() <= g_key) return false;
        }
        st = static_cast<std::uint16_t>(tag_ | dir);
        cost_[i] = (static_cast<std::uint64_t>(g.orth) << 32) | static_cast<std::uint32_t>(g.diag);
        return true;
    }
    /// The direction code of the move into a touched cell (kNoDirection for the start).
    int direction(std::uint32_t cell, int /*x*/, int /*y*/) const { return state_[cell] & 15; }
    /// The parent of a touched cell; false for the start.
    bool parent(std::uint32_t cell, int x, int y, Cell& out) const {
        const std::size_t i = cell;
        const int dir = state_[i] & 15;
        if (dir == kNoDirection) return false;
        const int dx = dir % 3 - 1;
        const int dy = dir / 3 - 1;
        const Cost g = unpack(cost_[i]);
        const Cost step = dx != 0 && dy != 0 ? Cost{0, 1} : Cost{1, 0};
        Cost back = step;
        for (int k = 1;; ++k, back = back + step) {
            const int px = x - k * dx;
            const int py = y - k * dy;
            if (px < 0 || py < 0 || px >= width_ || py >= height_) break;
            const std::size_t j = static_cast<std::size_t>(py) * static_cast<std::size_t>(width_) +
                                  static_cast<std::size_t>(px);
            if ((state_[j] & kTagMask) == tag_ && unpack(cost_[j]) + back == g) {
                out = {px, py};
                return true;
            }
        }
        throw std::logic_error("search: broken parent chain");
    }
    std::size_t memory_bytes() const {
        return state_.capacity() * sizeof(std::uint16_t) + cost_.capacity() * sizeof(std::uint64_t);
    }

  private:
    static constexpr std::uint32_t kStampLimit = 1U << 11;
    static constexpr std::uint16_t kTagMask = 0xFFE0;
    static constexpr std::uint16_t kClosed = 0x10;

    static Cost unpack(std::uint64_t c) {
        return {static_cast<std::int32_t>(c >> 32), static_cast<std::int32_t>(c & 0xFFFFFFFFU)};
    }
    std::vector<std::uint16_t> state_;
    std::vector<std::uint64_t> cost_;
    int width_ = 0;
    int height_ = 0;
    std::uint32_t stamp_ = 0;
    std::uint16_t tag_ = 0;
};

/// The one open-addressing table of the searches' per-cell state, keyed by cell index: linear
/// probing, Fibonacci hashing, at most 70 % full (doubling when an insertion would pass that),
/// entries never removed during a search. Slot is the user's record; it has a std::uint32_t
/// `cell` member that is kNone in an empty (default-constructed) slot. HashStore and CostStore
/// are this table with their own slots.
template <class Slot>
class CellTable {
  public:
    static constexpr int kInitialBits = 12;  ///< 4096 slots at first and after a shrink

    /// Empties the table for a new search; back to the initial size when `shrink` (the last
    /// search was much larger than usual).
    void clear(bool shrink) {
        if (slots_.empty() || shrink) {
            slots_.assign(std::size_t{1} << kInitialBits, Slot{});
            shift_ = 64 - kInitialBits;
        } else if (size_ != 0) {
            std::fill(slots_.begin(), slots_.end(), Slot{});
        }
        size_ = 0;
    }
    std::size_t size() const { return size_; }              ///< cells in the table
    std::size_t capacity() const { return slots_.size(); }  ///< slots
    /// The cell's slot, or null when the cell is not in the table.
    const Slot* find(std::uint32_t cell) const {
        for (std::size_t i = slot(cell);; i = (i + 1) & (slots_.size() - 1)) {
            if (slots_[i].cell == cell) return &slots_[i];
            if (slots_[i].cell == kNone) return nullptr;
        }
    }
    Slot* find(std::uint32_t cell) {
        return const_cast<Slot*>(static_cast<const CellTable*>(this)->find(cell));
    }
    /// The cell's slot, added (a default slot with `cell` set) when absent; `fresh` says whether
    /// it was.
    Slot& get(std::uint32_t cell, bool& fresh) {
        if (10 * (size_ + 1) > 7 * slots_.size()) grow();
        std::size_t i = slot(cell);
        while (slots_[i].cell != cell && slots_[i].cell != kNone) i = (i + 1) & (slots_.size() - 1);
        fresh = slots_[i].cell == kNone;
        if (fresh) {
            slots_[i].cell = cell;
            ++size_;
        }
        return slots_[i];
    }
    std::size_t memory_bytes() const { return slots_.capacity() * sizeof(Slot); }

  private:
    std::size_t slot(std::uint32_t cell) const {
        return static_cast<std::size_t>((cell * 0x9E3779B97F4A7C15ULL) >> shift_);
    }
    void grow() {
        std::vector<Slot> old(slots_.size() * 2);
        old.swap(slots_);
        --shift_;
        for (const Slot& s : old) {
            if (s.cell == kNone) continue;
            std::size_t i = slot(s.cell);
            while (slots_[i].cell != kNone) i = (i + 1) & (slots_.size() - 1);
            slots_[i] = s;
        }
    }

    std::vector<Slot> slots_;
    std::size_t size_ = 0;
    int shift_ = 64 - kInitialBits;
};

/// The search state in a CellTable keyed by cell index, for large grids: memory follows the touched
/// cells (12 bytes per slot: the cell, the exact cost with up to 2^27 - 1 diagonal steps, a closed
/// flag and the direction of the move into the cell; parents are found back along the direction as
/// in DenseStore). Entries are never removed during a search.
class HashStore {
  public:
    void begin(int width, int height) {
        width_ = width;
        height_ = height;
        // Shrink when the last search filled a large table to under 1/8.
        table_.clear(table_.capacity() > (std::size_t{1} << 20) &&
                     table_.size() * 8 < table_.capacity());
    }
    bool close(std::uint32_t cell, int /*x*/, int /*y*/, Cost& g) {
        Slot& s = *lookup(cell);
        if ((s.packed & kClosed) != 0) return false;
        s.packed |= kClosed;
        g = cost(s);
        return true;
    }
    bool improve(std::uint32_t cell, int /*x*/, int /*y*/, Cost g, double g_key,
                 std::uint32_t /*parent*/, int dir) {
        bool fresh = false;
        Slot& s = table_.get(cell, fresh);
        if (!fresh && ((s.packed & kClosed) != 0 || cost(s).key() <= g_key)) return false;
        s = make(cell, g, dir);
        return true;
    }
    int direction(std::uint32_t cell, int /*x*/, int /*y*/) const {
        return static_cast<int>(lookup(cell)->packed & 15U);
    }
    bool parent(std::uint32_t cell, int x, int y, Cell& out) const {
        const Slot& s = *lookup(cell);
        const int dir = static_cast<int>(s.packed & 15U);
        if (dir == kNoDirection) return false;
        const int dx = dir % 3 - 1;
        const int dy = dir / 3 - 1;
        const Cost g = cost(s);
        const Cost step = dx != 0 && dy != 0 ? Cost{0, 1} : Cost{1, 0};
        Cost back = step;
        for (int k = 1;; ++k, back = back + step) {
            const int px = x - k * dx;
            const int py = y - k * dy;
            if (px < 0 || py < 0 || px >= width_ || py >= height_) break;
            const Slot* p =
                table_.find(static_cast<std::uint32_t>(py) * static_cast<std::uint32_t>(width_) +
                            static_cast<std::uint32_t>(px));
            if (p != nullptr && cost(*p) + back == g) {
                out = {px, py};
                return true;
            }
        }
        throw std::logic_error("search: broken parent chain");
    }
    std::size_t memory_bytes() const { return table_.memory_bytes(); }

  private:
    struct Slot {
        std::uint32_t cell = kNone;  ///< kNone: empty
        std::int32_t orth = 0;
        std::uint32_t packed = 0;  ///< diag << 5 | closed << 4 | direction
    };
    static_assert(sizeof(Slot) == 12);
    static constexpr std::uint32_t kClosed = 16;

    static Slot make(std::uint32_t cell, Cost g, int dir) {
        return {cell, g.orth,
                (static_cast<std::uint32_t>(g.diag) << 5) | static_cast<std::uint32_t>(dir)};
    }
    static Cost cost(const Slot& s) { return {s.orth, static_cast<std::int32_t>(s.packed >> 5)}; }
    /// The slot of a cell that is in the table (throws when it is not: a bug).
    const Slot* lookup(std::uint32_t cell) const {
        const Slot* s = table_.find(cell);
        if (s == nullptr) throw std::logic_error("search: cell not in the table");
        return s;
    }
    Slot* lookup(std::uint32_t cell) {
        return const_cast<Slot*>(static_cast<const HashStore*>(this)->lookup(cell));
    }

    CellTable<Slot> table_;
    int width_ = 0;
    int height_ = 0;
};

/// Open-list entry: f and g keys (Cost::key) and the cell.
struct OpenEntry {
    std::uint64_t f;  ///< bits of Cost::key() (non-negative doubles order like their bits)
    std::uint64_t g;  ///< bits of Cost::key()
    std::uint32_t cell;
    std::uint32_t y;  ///< the cell's row (saves a division when popping)
};
static_assert(sizeof(OpenEntry) == 24);

inline OpenEntry open_entry(double f_key, double g_key, std::uint32_t cell, int y) {
    return {std::bit_cast<std::uint64_t>(f_key), std::bit_cast<std::uint64_t>(g_key), cell,
            static_cast<std::uint32_t>(y)};
}

/// Strict order of open entries: lower f, then higher g, then lower cell index. Written without
/// branches (heap comparisons are unpredictable).
inline bool before(const OpenEntry& a, const OpenEntry& b) {
    return (a.f < b.f) | ((a.f == b.f) & ((a.g > b.g) | ((a.g == b.g) & (a.cell < b.cell))));
}

/// Binary min-heap (under `before`) kept in a vector.
inline void heap_push(std::vector<OpenEntry>& heap, const OpenEntry& e) {
    std::size_t i = heap.size();
    heap.push_back(e);
    OpenEntry* h = heap.data();
    while (i > 0) {  // sift the hole up
        const std::size_t parent = (i - 1) / 2;
        if (!before(e, h[parent])) break;
        h[i] = h[parent];
        i = parent;
    }
    h[i] = e;
}

inline OpenEntry heap_pop(std::vector<OpenEntry>& heap) {
    const OpenEntry top = heap.front();
    const OpenEntry last = heap.back();
    heap.pop_back();
    const std::size_t n = heap.size();
    if (n == 0) return top;
    OpenEntry* h = heap.data();
    std::size_t i = 0;
    for (;;) {  // sift the hole down
        std::size_t child = 2 * i + 1;
        if (child >= n) break;
        if (child + 1 < n) child += before(h[child + 1], h[child]) ? 1 : 0;
        if (!before(h[child], last)) break;
        h[i] = h[child];
        i = child;
    }
    h[i] = last;
    return top;
}

inline void heap_make(std::vector<OpenEntry>& heap) {
    std::make_heap(heap.begin(), heap.end(),
                   [](const OpenEntry& a, const OpenEntry& b) { return before(b, a); });
}

/// The ties at the front of an open list. Let n be the entry popped last (the minimum then). A
/// successor of n with the same f has a larger g than n, so (consistent heuristic, positive
/// steps) it comes before every other open entry: those with n's f had g <= n's, the others a
/// larger f. Such entries are kept here, in order, with the best at the back: each new batch
/// (the successors of the entry just popped from here) comes before all older ones, so only the
/// batch itself needs sorting. Runs of equal f (open ground, corridors) then cost no heap work.
class TieFront {
  public:
    void clear() {
        front_.clear();
        have_last_ = false;
    }
    bool empty() const { return front_.empty(); }
    /// Takes e when it ties with the last popped entry; false otherwise (the caller queues it).
    bool offer(const OpenEntry& e) {
        if (!have_last_ || e.f != last_f_) return false;
        front_.push_back(e);
        for (std::size_t i = front_.size() - 1; i > 0 && before(front_[i - 1], front_[i]); --i)
            std::swap(front_[i - 1], front_[i]);
        return true;
    }
    OpenEntry pop() {
        const OpenEntry e = front_.back();
        front_.pop_back();
        return e;
    }
    /// Every pop of the owning queue reports its entry here.
    void popped(const OpenEntry& e) {
        last_f_ = e.f;
        have_last_ = true;
    }
    std::size_t memory_bytes() const { return front_.capacity() * sizeof(OpenEntry); }

  private:
    std::vector<OpenEntry> front_;
    std::uint64_t last_f_ = 0;
    bool have_last_ = false;
};

/// JPS open list: a binary heap on `before` behind a TieFront.
class OpenList {
  public:
    void clear() {
        heap_.clear();
        front_.clear();
    }
    bool empty() const { return front_.empty() && heap_.empty(); }
    /// Takes the entry's fields rather than an OpenEntry: built here, it never makes a round trip
    /// through the caller's stack (a store-forwarding stall on this hot path).
    void push(double f_key, double g_key, std::uint32_t cell, int y) {
        const OpenEntry e = open_entry(f_key, g_key, cell, y);
        if (!front_.offer(e)) heap_push(heap_, e);
    }
    OpenEntry pop() {
        const OpenEntry e = front_.empty() ? heap_pop(heap_) : front_.pop();
        front_.popped(e);
        return e;
    }
    std::size_t memory_bytes() const {
        return heap_.capacity() * sizeof(OpenEntry) + front_.memory_bytes();
    }

  private:
    std::vector<OpenEntry> heap_;
    TieFront front_;
};

/// Open list in the same order as OpenList, with the heap replaced by a ring of buckets of f
/// width 1 / per_cell and a binary heap in the current bucket only (a bitmap finds the next
/// non-empty bucket). With a consistent heuristic every open f lies within a bounded span above
/// the smallest: a successor's f exceeds its parent's (at most the smallest f) by at most twice
/// the step cost. configure() sizes the ring for that span, so it never wraps, and each heap
/// holds only the entries of one narrow f band.
class BucketQueue {
  public:
    /// Ring for open f values spanning at most span_cells, in buckets of width 1 / per_cell.
    void configure(double span_cells, double per_cell) {
        const auto needed = static_cast<std::size_t>(span_cells * per_cell) + 3;
        const std::size_t ring = std::max<std::size_t>(64, std::bit_ceil(needed));
        per_cell_ = per_cell;
        if (ring == buckets_.size()) return;
        buckets_ = std::vector<std::vector<OpenEntry>>(ring);
        occupied_.assign(ring / 64, 0);
        used_.assign(ring / 64, 0);
        mask_ = ring - 1;
        queued_ = 0;
    }
    void clear() {
        for (std::size_t w = 0; w < used_.size(); ++w) {
            for (std::uint64_t m = used_[w]; m != 0; m &= m - 1) {
                // A slot keeps its capacity unless that grew large: over many searches the
                // slots would otherwise add up to far more than any one search needs.
                std::vector<OpenEntry>& b =
                    buckets_[w * 64 + static_cast<std::size_t>(std::countr_zero(m))];
                if (b.capacity() > kKeptCapacity) {
                    std::vector<OpenEntry>().swap(b);
                } else {
                    b.clear();
                }
            }
            used_[w] = 0;
            occupied_[w] = 0;
        }
        queued_ = 0;
        started_ = false;
        front_.clear();
    }
    bool empty() const { return queued_ == 0 && front_.empty(); }
    /// Takes the entry's fields rather than an OpenEntry (see OpenList::push).
    [[gnu::always_inline]] void push(double f_key, double g_key, std::uint32_t cell, int y) {
        const OpenEntry e = open_entry(f_key, g_key, cell, y);
        if (front_.offer(e)) return;
        const auto b = static_cast<std::uint64_t>(f_key * per_cell_);
        if (!started_) {
            current_ = b;
            started_ = true;
        }
        if (b < current_ || b > current_ + mask_)
            throw std::logic_error("search: f outside the bucket ring (inconsistent heuristic)");
        ++queued_;
        const std::size_t i = b & mask_;
        const std::uint64_t bit = std::uint64_t{1} << (i & 63);
        occupied_[i >> 6] |= bit;
        used_[i >> 6] |= bit;
        if (b == current_) {
            heap_push(buckets_[i], e);
        } else {
            buckets_[i].push_back(e);  // made a heap when its bucket becomes current
        }
    }
    /// Precondition: !empty().
    [[gnu::always_inline]] OpenEntry pop() {
        OpenEntry e;
        if (!front_.empty()) {
            e = front_.pop();
        } else {
            std::size_t i = current_ & mask_;
            if (buckets_[i].empty()) {
                const std::size_t next = next_occupied(i);
                current_ += (next - i) & mask_;
                i = next;
                heap_make(buckets_[i]);
            }
            --queued_;
            e = heap_pop(buckets_[i]);
            if (buckets_[i].empty()) occupied_[i >> 6] &= ~(std::uint64_t{1} << (i & 63));
        }
        front_.popped(e);
        return e;
    }
    std::size_t memory_bytes() const {
        std::size_t n = 0;
        for (const auto& b : buckets_) n += b.capacity();
        return n * sizeof(OpenEntry) + buckets_.capacity() * sizeof(std::vector<OpenEntry>) +
               (occupied_.capacity() + used_.capacity()) * sizeof(std::uint64_t) +
               front_.memory_bytes();
    }

  private:
    static constexpr std::size_t kKeptCapacity = 256;

    /// The first occupied bucket at or after ring position i (there is one: queued_ > 0).
    std::size_t next_occupied(std::size_t i) const {
        std::size_t w = i >> 6;
        std::uint64_t m = occupied_[w] & (~std::uint64_t{0} << (i & 63));
        while (m == 0) {
            w = (w + 1) & (occupied_.size() - 1);
            m = occupied_[w];
        }
        return w * 64 + static_cast<std::size_t>(std::countr_zero(m));
    }

    std::vector<std::vector<OpenEntry>> buckets_;
    std::vector<std::uint64_t> occupied_;  ///< buckets holding entries
    std::vector<std::uint64_t> used_;      ///< buckets used in this search
    std::size_t mask_ = 0;
    double per_cell_ = 1.0;
    std::size_t queued_ = 0;
    std::uint64_t current_ = 0;
    bool started_ = false;
    TieFront front_;
};

/// Checks the time limit and the cancel flag every `period` calls of tick().
class LimitGuard {
  public:
    LimitGuard(const SearchLimits& limits, std::uint32_t period)
        : limits_(limits), period_(period) {}
    /// False when the search must stop; status() then says why.
    bool tick() {
        if (++total_ > limits_.max_expanded) {
            status_ = SearchStatus::expansion_limit;
            return false;
        }
        if (++count_ < period_) return true;
        count_ = 0;
        return check();
    }
    bool check() {
        if (limits_.cancel != nullptr && limits_.cancel->load(std::memory_order_relaxed)) {
            status_ = SearchStatus::cancelled;
            return false;
        }
        if (clock_.elapsed_s() > limits_.time_limit_s) {
            status_ = SearchStatus::time_limit;
            return false;
        }
        return true;
    }
    SearchStatus status() const { return status_; }
    double seconds() const { return clock_.elapsed_s(); }

  private:
    const SearchLimits& limits_;
    std::uint32_t period_;
    std::uint32_t count_ = 0;
    std::size_t total_ = 0;
    SearchStatus status_ = SearchStatus::found;
    common::Stopwatch clock_;
};

}  // namespace offroad::search::detail

namespace offroad::search::detail {

/// cost_search's per-cell state of the touched cells only: a CellTable of 24-byte slots — cost so
/// far, parent cell, the cell's elevation and heuristic (computed once per cell).
class CostStore {
  public:
    struct Slot {
        std::uint32_t cell = kNone;  ///< kNone: empty
        std::uint32_t parent = kNone;
        double g = std::numeric_limits<double>::infinity();
        float elevation = 0.0F;  ///< NaN: unknown
        float h = 0.0F;
    };
    static_assert(sizeof(Slot) == 24);

    /// Empties the table; back to the initial size when the last search used over 2^16 slots.
    void begin() { table_.clear(table_.capacity() > (std::size_t{1} << 16)); }
    /// The cell's slot; `fresh` says whether it was just added (its g is then infinity).
    Slot& get(std::uint32_t cell, bool& fresh) { return table_.get(cell, fresh); }
    /// The slot of a cell in the table (throws when it is not: a bug).
    const Slot& at(std::uint32_t cell) const {
        const Slot* s = table_.find(cell);
        if (s == nullptr) throw std::logic_error("cost_search: cell not in table");
        return *s;
    }
    std::size_t memory_bytes() const { return table_.memory_bytes(); }

  private:
    CellTable<Slot> table_;
};

/// corridor_cost_search's cell state: dense slots for the blocks of the corridor only (block_slot
/// gives a block's first slot, -1 outside the corridor), and the per-block class costs m and M
/// of the coarse graph (kept while the field and the per-class costs are the same).
struct CorridorSpace {
    std::vector<std::int32_t> block_slot;  ///< per block of the field
    std::vector<std::uint32_t> blocks;     ///< the corridor's blocks (to reset block_slot)
    std::vector<CostStore::Slot> cells;    ///< block_cells^2 slots per corridor block
    std::size_t memory_bytes() const {
        return block_slot.capacity() * sizeof(std::int32_t) +
               blocks.capacity() * sizeof(std::uint32_t) +
               cells.capacity() * sizeof(CostStore::Slot);
    }
};

/// The state of one lazily settled block Dijkstra (block_graphs.hpp's BlockDijkstra): the
/// cost-to-go per block, each block's state and the open heap.
struct BlockDijkstraState {
    std::vector<double> h;            ///< cost-to-go per block; infinity: not reached
    std::vector<std::uint8_t> state;  ///< 0 unseen, 1 open, 2 settled
    std::vector<std::pair<double, std::uint32_t>> open;
    double settled_to = 0.0;  ///< the last key settled (keys of blocks not settled: at least)
    bool exhausted = false;   ///< the Dijkstra ran out of blocks: unsettled = unreachable
    std::size_t memory_bytes() const {
        return h.capacity() * sizeof(double) + state.capacity() +
               open.capacity() * sizeof(std::pair<double, std::uint32_t>);
    }
};

/// guided_cost_search's coarse graph state: representative per-metre cost and crossing rates per
/// block (kept while the field, the grid read, the per-class costs and the blend are the same;
/// the rates filled in as the A* needs them), the blocks' centre elevations
/// (while the field and the terrain are) and the coarse A* from the last goal towards the last
/// start's block (kept while also those and the grade cost are the same).
struct GuideSpace {
    std::vector<float> rep;                   ///< per block; infinity: no free cell (not a node)
    std::uint64_t rep_field = 0;              ///< CostField::serial() rep was computed on (0: none)
    const OccupancyGrid* rep_grid = nullptr;  ///< the grid the rates are read on
    std::array<double, map::kCellClassCount> rep_per_m{};
    double rep_blend = -1.0;
    BlockDijkstraState dijkstra;  ///< the A* from the goal towards the start below
    /// The least per-metre cost of any block's cheapest free class (the A*'s lower bound per
    /// metre: no rep nor crossing rate is below it).
    double rep_min = 0.0;
    /// Per block, computed when a coarse step first needs it (NaN: not yet; reset with rep): the
    /// per-metre rates of the cheapest crossing of the block east-west and north-south
    /// (Guide::rates).
    std::vector<std::array<float, 2>> rates;
    /// Per block: the elevation at its centre cell (NaN: unknown), for coarse steps with grade;
    /// kept while the field and the terrain are the same.
    std::vector<float> z;
    std::uint64_t z_field = 0;
    const terrain::Terrain* z_terrain = nullptr;
    const terrain::TravelCost* grade = nullptr;  ///< the A*'s grade cost (null: none)
    std::uint64_t field = 0;                     ///< CostField::serial() the A* ran on (0: none)
    std::uint32_t goal_cell_x = kNone;
    std::uint32_t goal_cell_y = kNone;
    int start_bx = -1;  ///< the block the A* went towards
    int start_by = -1;
    std::array<double, map::kCellClassCount> per_m{};
    double blend = -1.0;
    std::size_t memory_bytes() const {
        return rep.capacity() * sizeof(float) + z.capacity() * sizeof(float) +
               rates.capacity() * sizeof(std::array<float, 2>) + dijkstra.memory_bytes();
    }
};

/// cost_search's memory: the cell table, the open heap and the coarse heuristic of the last goal
/// (H per block, kept while the field, the goal's block and the per-class costs are the same).
struct CostSpace {
    CorridorSpace corridor;
    /// guided_cost_search's coarse graphs of the last two (field, grid read) pairs searched: the
    /// planner's leg search reads the search grid with its field (and so does its comfort
    /// re-search on that field, by GuidedOptions::field_grid), the comfort re-search on the
    /// comfort grid's own field that grid. guide_for picks the one of a pair, so the crossing
    /// rates (read on that grid's free cells) and the coarse A* of one pair are never another's.
    std::array<GuideSpace, 2> guides;
    std::uint64_t guide_tick = 0;
    std::array<std::uint64_t, 2> guide_used{};
    /// The guide slot of this field (serial) and grid: the one made for them, else the least
    /// recently used (its memos then fail their keys and are made again).
    GuideSpace& guide_for(std::uint64_t field_serial, const OccupancyGrid* grid) {
        std::size_t k = 0;
        for (std::size_t i = 0; i < guides.size(); ++i) {
            if (guides[i].rep_field == field_serial && guides[i].rep_grid == grid) {
                k = i;
                break;
            }
            if (guide_used[i] < guide_used[k]) k = i;
        }
        guide_used[k] = ++guide_tick;
        return guides[k];
    }
    std::vector<double> block_m;      ///< per block: least per-metre cost of its free classes
    std::vector<double> block_big_m;  ///< per block: least block_m over it and its 8 neighbours
    std::uint64_t m_field = 0;        ///< CostField::serial() block_m was computed on (0: none)
    std::array<double, map::kCellClassCount> m_per_m{};
    CostStore store;
    std::vector<OpenEntry> heap;
    BlockDijkstraState coarse;  ///< the coarse heuristic H's Dijkstra from the goal's blocks
    std::uint64_t field = 0;    ///< CostField::serial() H was computed on (0: none)
    std::uint32_t goal_block = kNone;
    std::array<double, map::kCellClassCount> per_m{};
    std::size_t memory_bytes() const {
        std::size_t guide_bytes = 0;
        for (const auto& g : guides) guide_bytes += g.memory_bytes();
        return corridor.memory_bytes() + guide_bytes +
               (block_m.capacity() + block_big_m.capacity()) * sizeof(double) +
               store.memory_bytes() + heap.capacity() * sizeof(OpenEntry) + coarse.memory_bytes();
    }
};

}  // namespace offroad::search::detail

namespace offroad::search {

/// The memory behind a SearchWorkspace.
struct SearchWorkspace::Impl {
    detail::DenseStore dense;
    detail::HashStore hashed;
    detail::OpenList open;
    detail::BucketQueue buckets;
    std::vector<Cell> corners;  ///< scratch for path reconstruction
    detail::CostSpace cost;     ///< cost_search's tables
};

}  // namespace offroad::search

namespace offroad::search::detail {

/// Whether a grid is small enough for the dense state table.
bool use_dense_store(const OccupancyGrid& grid);

/// Statuses decided before any search: blocked endpoints and start == goal. True when `result`
/// is final.
bool trivial_result(const OccupancyGrid& grid, Cell start, Cell goal, SearchResult& result);

/// Follows parents from goal to start and writes every cell of the path into `path`; the
/// parent links are straight or diagonal segments (A*: single steps).
template <class Store>
void build_path(const Store& store, int width, Cell goal, std::vector<Cell>& corners,
                std::vector<Cell>& path) {
    const auto w = static_cast<std::uint32_t>(width);
    corners.clear();
    Cell c = goal;
    for (;;) {
        corners.push_back(c);
        Cell p;
        if (!store.parent(static_cast<std::uint32_t>(c.y) * w + static_cast<std::uint32_t>(c.x),
                          c.x, c.y, p))
            break;
        c = p;
    }
    path.clear();
    path.push_back(corners.back());
    for (std::size_t i = corners.size() - 1; i > 0; --i) {
        const Cell a = corners[i];
        const Cell b = corners[i - 1];
        const int sx = (b.x > a.x) - (b.x < a.x);
        const int sy = (b.y > a.y) - (b.y < a.y);
        for (Cell q = a; q != b;) {
            q.x += sx;
            q.y += sy;
            path.push_back(q);
        }
    }
}

}  // namespace offroad::search::detail
