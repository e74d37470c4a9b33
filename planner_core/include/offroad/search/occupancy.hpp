#pragma once
// OccupancyGrid: the blocked/free bitmap the grid searches run on (1 bit per cell, row-major
// words plus a transposed column-major copy so that scans along columns are as fast as along rows).

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace offroad::map {
class IntermediateMap;
}

namespace offroad::search {

/// How the clearance of a cell is measured from the blocked cells.
enum class CellDistance {
    cell_squares,  ///< nearest point of the cell to nearest point of a blocked cell (conservative)
    centres,       ///< cell centre to blocked cell centre (optimistic by up to a cell diagonal)
};

/// Blocked/free bitmap of width x height cells; x = column (0 west), y = row (0 north).
///
/// A set bit means blocked. Rows are stored in `words_per_row()` 64-bit words (bit i of word k is
/// column 64k + i); the transposed copy stores each column in `words_per_column()` words (bit i of
/// word k is row 64k + i). Padding bits past the last column / row are set (blocked), rows -1 and
/// height and columns -1 and width are stored as all-blocked guards, and every cell outside the
/// grid reads as blocked, so scans stop at the border without special cases.
/// Both copies are kept in sync by every mutator. A grid has at most 2^32 - 2 cells so that the
/// searches can key cells by a 32-bit index y * width + x.
class OccupancyGrid {
  public:
    OccupancyGrid() = default;
    /// All cells free. Throws std::length_error when the size is negative or too large.
    OccupancyGrid(int width, int height);

    /// From one byte per cell, row-major (index y * width + x); nonzero = blocked.
    static OccupancyGrid from_cells(std::span<const std::uint8_t> blocked, int width, int height);

    /// The planning bitmap of an intermediate map at clearance_m. With CellDistance::cell_squares
    /// (the default, the ground rule of collision/ground_rule.hpp) a cell is free iff it is
    /// traversable (map::is_traversable) and every point of it is farther than clearance_m from
    /// every point of every non-traversable cell and of every cell outside the map
    /// (square-to-square distance), so any point anywhere in a free cell keeps the clearance from
    /// whatever the blocked cells hold. With CellDistance::centres the distance is measured between
    /// cell centres (the optimistic rule of the planner's first try, whose routes
    /// collision::check_path then measures on the ground). Distances are exact (squared Euclidean,
    /// cell size m.cell_size_m()); a distance equal to clearance_m (to 1e-9 relative) counts as too
    /// close. Memory is the two bitmaps plus O(width x stripe) for the distance transform (see
    /// distance_transform.hpp). cancel: polled every 64 rows; when set, throws common::Cancelled.
    static OccupancyGrid from_map(const map::IntermediateMap& m, double clearance_m,
                                  const std::atomic<bool>* cancel = nullptr,
                                  CellDistance rule = CellDistance::cell_squares);
    /// The grid from_map(m, clearance_m, cancel, rule) would give, from `old` (that grid of the
    /// map before its cells changed only inside the window changed, columns [c0, c1) x rows
    /// [r0, r1)): a copy of old in which only the cells within floor(clearance / cell) + 3 cells
    /// of the window are recomputed, from the map's cells within twice that. Equal to the full
    /// build cell for cell (tests check it on random edits). Throws std::invalid_argument when
    /// old's size is not the map's.
    static OccupancyGrid updated(const OccupancyGrid& old, const map::IntermediateMap& m, int c0,
                                 int r0, int c1, int r1, double clearance_m,
                                 const std::atomic<bool>* cancel = nullptr,
                                 CellDistance rule = CellDistance::cell_squares);

    int width() const { return width_; }
    int height() const { return height_; }
    std::size_t cell_count() const {
        return static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_);
    }
    bool contains(int x, int y) const { return x >= 0 && y >= 0 && x < width_ && y < height_; }

    /// Whether cell (x, y) is blocked; cells outside the grid are blocked.
    bool blocked(int x, int y) const {
        if (!contains(x, y)) return true;
        return ((row_words_unchecked(y)[static_cast<std::size_t>(x) >> 6] >> (x & 63)) & 1U) != 0;
    }
    bool free(int x, int y) const { return !blocked(x, y); }

    /// Sets or clears one cell (both copies). (x, y) must be inside the grid.
    void set_blocked(int x, int y, bool is_blocked = true);

    /// Number of blocked cells inside the grid.
    std::size_t blocked_count() const;
    /// Bytes held by the two bitmaps.
    std::size_t memory_bytes() const {
        return (rows_.size() + columns_.size() + outside_.size()) * sizeof(std::uint64_t);
    }

    /// Distance in cells from (x, y) to the next blocked cell (or the border) going east
    /// (x increasing), west, north (y decreasing) or south: the smallest d >= 1 such that the cell
    /// d steps away is blocked. (x, y) must be inside the grid; uses 64-bit word scans.
    int distance_to_blocked_east(int x, int y) const;
    int distance_to_blocked_west(int x, int y) const;
    int distance_to_blocked_north(int x, int y) const;
    int distance_to_blocked_south(int x, int y) const;

    int words_per_row() const { return static_cast<int>(words_per_row_); }
    int words_per_column() const { return static_cast<int>(words_per_column_); }
    /// The words of row y; for y outside [0, height) a row of set bits (all blocked).
    const std::uint64_t* row_words(int y) const {
        if (y < -1 || y > height_) return outside_.data();
        return row_words_unchecked(y);
    }
    /// The words of column x (transposed copy); for x outside [0, width) all blocked.
    const std::uint64_t* column_words(int x) const {
        if (x < -1 || x > width_) return outside_.data();
        return column_words_unchecked(x);
    }
    /// row_words without the range check, for -1 <= y <= height (the guard rows included).
    const std::uint64_t* row_words_unchecked(int y) const {
        return rows_.data() + static_cast<std::size_t>(y + 1) * words_per_row_;
    }
    /// column_words without the range check, for -1 <= x <= width.
    const std::uint64_t* column_words_unchecked(int x) const {
        return columns_.data() + static_cast<std::size_t>(x + 1) * words_per_column_;
    }

    bool operator==(const OccupancyGrid& o) const {
        return width_ == o.width_ && height_ == o.height_ && rows_ == o.rows_;
    }

  private:
    /// Writes row y from one byte per cell (nonzero = blocked); the column copy is stale until
    /// rebuild_columns().
    void set_row(int y, const std::uint8_t* blocked_row);
    /// Rebuilds the column-major copy from the rows (64 x 64 bit-block transposes).
    void rebuild_columns() { rebuild_columns(0, words_per_column_, 0, words_per_row_); }
    /// The same for the 64 x 64 blocks of row words [by0, by1) and column words [bx0, bx1).
    void rebuild_columns(std::size_t by0, std::size_t by1, std::size_t bx0, std::size_t bx1);
    /// Rewrites the cells [x0, x0 + n) of row y from one byte per cell (nonzero = blocked).
    void set_row_span(int y, int x0, const std::uint8_t* blocked, int n);
    std::uint64_t* row_ptr(int y) {
        return rows_.data() + static_cast<std::size_t>(y + 1) * words_per_row_;
    }
    std::uint64_t* column_ptr(int x) {
        return columns_.data() + static_cast<std::size_t>(x + 1) * words_per_column_;
    }

    int width_ = 0;
    int height_ = 0;
    std::size_t words_per_row_ = 0;
    std::size_t words_per_column_ = 0;
    std::vector<std::uint64_t> rows_;     ///< rows -1 .. height, words_per_row_ words each
    std::vector<std::uint64_t> columns_;  ///< columns -1 .. width, words_per_column_ words each
    std::vector<std::uint64_t> outside_;  ///< all ones, max(words_per_row, words_per_column) long
};

/// Transposes a 64 x 64 bit matrix in place: afterwards bit i of m[j] is what bit j of m[i] was.
void transpose_64x64(std::uint64_t* m);

}  // namespace offroad::search
