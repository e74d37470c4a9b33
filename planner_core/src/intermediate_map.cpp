#include "offroad/map/intermediate_map.hpp"

#include <bit>

namespace offroad::map {

std::size_t BitLayer::count() const {
    std::size_t n = 0;
    for (const auto w : words_) n += static_cast<std::size_t>(std::popcount(w));
    return n;
}

IntermediateMap::IntermediateMap(const geo::GridSpec& grid)
    : grid_(grid),
      cells_(grid.cell_count(), static_cast<std::uint8_t>(CellClass::outside)),
      trail_lines_(grid.cell_count()) {}

ClassCounts IntermediateMap::count_classes() const {
    // Count in 64-bit lanes of row-local histograms; the map is large, keep it one pass.
    ClassCounts counts{};
    std::array<std::size_t, 256> hist{};
    for (const std::uint8_t v : cells_) ++hist[v];
    for (int i = 0; i < kCellClassCount; ++i) counts[static_cast<std::size_t>(i)] = hist[static_cast<std::size_t>(i)];
    return counts;
}

}  // namespace offroad::map
