#pragma once
// IntermediateMap: the planning grid of the paper's §3.2 — one class byte per cell in a flattened
// row-major array, plus the trail centrelines as their own bit layer.

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "offroad/geo/frame.hpp"
#include "offroad/map/classes.hpp"
#include "offroad/map/rasterize.hpp"

namespace offroad::map {

/// Per-class cell counts, indexed by CellClass.
using ClassCounts = std::array<std::size_t, kCellClassCount>;

/// One bit per cell, row-major; used for the trail centreline layer.
class BitLayer {
  public:
    BitLayer() = default;
    explicit BitLayer(std::size_t bits) : words_((bits + 63) / 64, 0) {}
    bool test(std::size_t i) const { return ((words_[i >> 6] >> (i & 63)) & 1U) != 0; }
    void set(std::size_t i) { words_[i >> 6] |= std::uint64_t{1} << (i & 63); }
    void reset(std::size_t i) { words_[i >> 6] &= ~(std::uint64_t{1} << (i & 63)); }
    std::size_t count() const;
    std::size_t memory_bytes() const { return words_.size() * sizeof(std::uint64_t); }
    bool operator==(const BitLayer&) const = default;

  private:
    std::vector<std::uint64_t> words_;
};

/// The intermediate map. Cell (c, r) is at index r * width + c; row 0 is north.
class IntermediateMap {
  public:
    IntermediateMap() = default;
    explicit IntermediateMap(const geo::GridSpec& grid);

    const geo::GridSpec& grid() const { return grid_; }
    int width() const { return grid_.width; }
    int height() const { return grid_.height; }
    double cell_size_m() const { return grid_.cell_size_m; }
    CellWindow full_window() const { return {0, 0, grid_.width, grid_.height}; }

    bool contains(int c, int r) const {
        return c >= 0 && r >= 0 && c < grid_.width && r < grid_.height;
    }
    std::size_t index(int c, int r) const {
        return static_cast<std::size_t>(r) * static_cast<std::size_t>(grid_.width) +
               static_cast<std::size_t>(c);
    }
    CellClass at(int c, int r) const { return static_cast<CellClass>(cells_[index(c, r)]); }
    bool traversable(int c, int r) const { return is_traversable(cells_[index(c, r)]); }
    /// Whether a trail centreline passes through the cell (independent of the cell's class).
    bool trail_line(int c, int r) const { return trail_lines_.test(index(c, r)); }

    std::span<const std::uint8_t> cells() const { return cells_; }
    std::span<std::uint8_t> mutable_cells() { return cells_; }
    const BitLayer& trail_lines() const { return trail_lines_; }
    BitLayer& mutable_trail_lines() { return trail_lines_; }

    ClassCounts count_classes() const;
    std::size_t memory_bytes() const { return cells_.size() + trail_lines_.memory_bytes(); }

  private:
    geo::GridSpec grid_;
    std::vector<std::uint8_t> cells_;
    BitLayer trail_lines_;
};

}  // namespace offroad::map
