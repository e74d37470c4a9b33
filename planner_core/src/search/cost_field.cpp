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
    shares_.assign(count * kLegSlots, 0);
    links_.assign(count, 0);
    fill_blocks(grid, 0, 0, bx_, by_);
    for (const auto m : masks_) all_ |= m;
    build_links(grid, 0, 0, bx_, by_);
}

namespace {

/// The bounding box [x0, x1) x [y0, y1) of the cells where grids a and b differ (x0 >= x1:
/// none), by whole 64-cell row words.
std::array<int, 4> differing_cells(const OccupancyGrid& a, const OccupancyGrid& b) {
    std::array<int, 4> box{a.width(), a.height(), 0, 0};
    const auto words = static_cast<std::size_t>(a.words_per_row());
    for (int y = 0; y < a.height(); ++y) {
        const std::uint64_t* ra = a.row_words(y);
        const std::uint64_t* rb = b.row_words(y);
        for (std::size_t k = 0; k < words; ++k) {
            if (ra[k] == rb[k]) continue;
            const int x = static_cast<int>(k * 64);
            box = {std::min(box[0], x), std::min(box[1], y), std::max(box[2], x + 64),
                   std::max(box[3], y + 1)};
        }
    }
    return box;
}

}  // namespace

CostField CostField::updated(const CostField& old, const OccupancyGrid& old_grid,
                             const OccupancyGrid& grid, const map::IntermediateMap& map, int c0,
                             int r0, int c1, int r1) {
    if (map.width() != grid.width() || map.height() != grid.height() ||
        old_grid.width() != grid.width() || old_grid.height() != grid.height() ||
        old.map().width() != map.width() || old.map().height() != map.height())
        throw std::invalid_argument(
            "CostField::updated: the field, the grids and the map differ "
            "in size");
    CostField f = old;
    f.map_ = &map;
    f.serial_ = g_next_field_serial.fetch_add(1);
    const auto diff = differing_cells(old_grid, grid);
    int x0 = std::max(0, c0), y0 = std::max(0, r0);
    int x1 = std::min(map.width(), c1), y1 = std::min(map.height(), r1);
    if (x0 >= x1 || y0 >= y1) {
        x0 = diff[0], y0 = diff[1], x1 = diff[2], y1 = diff[3];
    } else if (diff[0] < diff[2]) {
        x0 = std::min(x0, diff[0]), y0 = std::min(y0, diff[1]);
        x1 = std::max(x1, diff[2]), y1 = std::max(y1, diff[3]);
    }
    if (x0 >= x1 || y0 >= y1) return f;  // nothing changed
    const int b = f.block_;
    const int bx0 = x0 / b, by0 = y0 / b;
    const int bx1 = std::min(f.bx_, (x1 + b - 1) / b), by1 = std::min(f.by_, (y1 + b - 1) / b);
    f.fill_blocks(grid, bx0, by0, bx1, by1);
    f.all_ = 0;
    for (const auto m : f.masks_) f.all_ |= m;
    // A block's links read its last column and row and its neighbours' first ones.
    f.build_links(grid, std::max(0, bx0 - 1), std::max(0, by0 - 1), std::min(f.bx_, bx1 + 1),
                  std::min(f.by_, by1 + 1));
    return f;
}

void CostField::fill_blocks(const OccupancyGrid& grid, int bx0, int by0, int bx1, int by1) {
    const map::IntermediateMap& map = *map_;
    std::array<int, map::kCellClassCount> slot{};
    for (int c = 0; c < map::kCellClassCount; ++c)
        slot[static_cast<std::size_t>(c)] = leg_slot(static_cast<map::CellClass>(c));
    const auto cells = map.cells();
    const int x_begin = bx0 * block_;
    const int x_end = std::min(grid.width(), bx1 * block_);
    const std::uint64_t area =
        static_cast<std::uint64_t>(block_) * static_cast<std::uint64_t>(block_);
    std::vector<std::uint32_t> counts(static_cast<std::size_t>(bx1 - bx0) * kLegSlots);
    for (int by = by0; by < by1; ++by) {
        std::fill(counts.begin(), counts.end(), 0U);
        std::uint32_t* row = masks_.data() + at(0, by);
        for (int bx = bx0; bx < bx1; ++bx) row[bx] = 0;
        for (int y = by * block_; y < std::min(grid.height(), (by + 1) * block_); ++y) {
            const std::uint8_t* cls = cells.data() + map.index(0, y);
            for (int x = x_begin; x < x_end; ++x) {
                if (!grid.free(x, y)) continue;
                const int c = cls[x] < map::kCellClassCount ? cls[x] : 7;  // unknown: outside
                row[x / block_] |= 1U << c;
                if (slot[static_cast<std::size_t>(c)] >= 0)
                    ++counts[static_cast<std::size_t>(x / block_ - bx0) * kLegSlots +
                             static_cast<std::size_t>(slot[static_cast<std::size_t>(c)])];
            }
        }
        for (int bx = bx0; bx < bx1; ++bx)
            for (int k = 0; k < kLegSlots; ++k) {
                const std::uint64_t n = counts[static_cast<std::size_t>(bx - bx0) * kLegSlots +
                                               static_cast<std::size_t>(k)];
                shares_[at(bx, by) * kLegSlots + static_cast<std::size_t>(k)] =
                    static_cast<std::uint8_t>((255ULL * n + area - 1) / area);
            }
    }
}

void CostField::build_links(const OccupancyGrid& grid, int bx0, int by0, int bx1, int by1) {
    const int b = block_;
    for (int by = by0; by < by1; ++by) {
        for (int bx = bx0; bx < bx1; ++bx) {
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
