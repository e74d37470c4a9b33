// CostField: the per-block class summary and adjacency the cost searches' block graphs use.

#include <algorithm>
#include <array>
#include <atomic>
#include <stdexcept>

#include "offroad/search/cost_search.hpp"

namespace offroad::search {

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

}  // namespace offroad::search
