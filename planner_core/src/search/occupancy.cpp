#include "offroad/search/occupancy.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "offroad/common/error.hpp"
#include "offroad/map/intermediate_map.hpp"
#include "offroad/search/distance_transform.hpp"

namespace offroad::search {

namespace {

constexpr std::uint64_t kAll = ~std::uint64_t{0};

/// Mask of the padding bits (positions >= len) in the last word of a line of `len` bits.
std::uint64_t padding_mask(int len) {
    const int used = len & 63;
    return used == 0 ? 0 : kAll << used;
}

/// Distance from `from` to the first set bit at a larger position (len when none before len).
int scan_up(const std::uint64_t* line, int len, int from) {
    int pos = from + 1;
    while (pos < len) {
        const std::uint64_t word = line[pos >> 6] >> (pos & 63);
        if (word != 0) return std::min(pos + std::countr_zero(word), len) - from;
        pos = (pos | 63) + 1;
    }
    return len - from;
}

/// Distance from `from` to the first set bit at a smaller position (from + 1 when none).
int scan_down(const std::uint64_t* line, int from) {
    int pos = from - 1;
    while (pos >= 0) {
        const std::uint64_t word = line[pos >> 6] << (63 - (pos & 63));
        if (word != 0) return from - (pos - std::countl_zero(word));
        pos = (pos & ~63) - 1;
    }
    return from + 1;
}

}  // namespace

void transpose_64x64(std::uint64_t* m) {
    // Recursive block swap: at block size s, the upper-right s x s block of every 2s x 2s block
    // (rows k, columns k + s..) trades places with the lower-left one (rows k + s, columns k..).
    std::uint64_t mask = 0x00000000FFFFFFFFULL;
    for (int s = 32; s != 0; s >>= 1, mask ^= mask << s) {
        for (int k = 0; k < 64; k = ((k | s) + 1) & ~s) {
            const std::uint64_t t = ((m[k] >> s) ^ m[k + s]) & mask;
            m[k + s] ^= t;
            m[k] ^= t << s;
        }
    }
}

OccupancyGrid::OccupancyGrid(int width, int height) : width_(width), height_(height) {
    if (width < 0 || height < 0) throw std::length_error("OccupancyGrid: negative size");
    if (cell_count() > std::numeric_limits<std::uint32_t>::max() - 1ULL)
        throw std::length_error("OccupancyGrid: " + std::to_string(width) + " x " +
                                std::to_string(height) + " cells is more than 2^32 - 2");
    words_per_row_ = (static_cast<std::size_t>(width) + 63) / 64;
    words_per_column_ = (static_cast<std::size_t>(height) + 63) / 64;
    // Guard rows (-1 and height) and columns (-1 and width) are all blocked.
    rows_.assign(words_per_row_ * (static_cast<std::size_t>(height) + 2), kAll);
    columns_.assign(words_per_column_ * (static_cast<std::size_t>(width) + 2), kAll);
    outside_.assign(std::max<std::size_t>({words_per_row_, words_per_column_, 1}), kAll);
    const std::uint64_t row_pad = padding_mask(width);
    for (int y = 0; y < height; ++y) {
        std::uint64_t* r = row_ptr(y);
        std::fill(r, r + words_per_row_, std::uint64_t{0});
        if (row_pad != 0) r[words_per_row_ - 1] = row_pad;
    }
    const std::uint64_t column_pad = padding_mask(height);
    for (int x = 0; x < width; ++x) {
        std::uint64_t* c = column_ptr(x);
        std::fill(c, c + words_per_column_, std::uint64_t{0});
        if (column_pad != 0) c[words_per_column_ - 1] = column_pad;
    }
}

OccupancyGrid OccupancyGrid::from_cells(std::span<const std::uint8_t> blocked, int width,
                                        int height) {
    OccupancyGrid g(width, height);
    if (blocked.size() != g.cell_count())
        throw std::invalid_argument("OccupancyGrid::from_cells: wrong number of cells");
    for (int y = 0; y < height; ++y)
        g.set_row(y,
                  blocked.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(width));
    g.rebuild_columns();
    return g;
}

namespace {

/// The inflated rows of the map's cells [x0, x0 + w) x [y0, y0 + h) (cells beyond the region
/// count as blocked, as cells beyond the map do), each passed to write(y - y0, row).
void inflate_region(const map::IntermediateMap& m, double clearance_m,
                    const std::atomic<bool>* cancel, CellDistance rule, int x0, int y0, int w,
                    int h, const InflatedRowWriter& write) {
    const auto cells = m.cells();
    const auto mw = static_cast<std::size_t>(m.width());
    const auto n = static_cast<std::size_t>(w);
    InflateParams params;
    params.width = w;
    params.height = h;
    params.radius_cells = clearance_m / m.cell_size_m();
    params.border_is_obstacle = true;
    // Raw row y of the region (1 = not traversable); rows outside the map are all blocked.
    const auto raw_row = [&](int y, std::span<std::uint8_t> out) {
        const int gy = y0 + y;
        if (gy < 0 || gy >= m.height()) {
            std::fill(out.begin(), out.end(), std::uint8_t{1});
            return;
        }
        const std::uint8_t* src =
            cells.data() + static_cast<std::size_t>(gy) * mw + static_cast<std::size_t>(x0);
        for (std::size_t x = 0; x < n; ++x) out[x] = map::is_traversable(src[x]) ? 0 : 1;
    };
    std::vector<std::uint8_t> rows(3 * n);
    const auto read = [&](int y, std::span<std::uint8_t> out) {
        if ((y & 63) == 0 && cancel != nullptr && cancel->load(std::memory_order_relaxed))
            throw common::Cancelled();
        if (rule == CellDistance::centres) {
            raw_row(y, out);
            return;
        }
        // Square-to-square distance: the blocked set dilated by one cell in the 8 directions
        // (cells beyond the border count as blocked, as in the inflation itself).
        const std::span<std::uint8_t> up(rows.data(), n), mid(rows.data() + n, n),
            down(rows.data() + 2 * n, n);
        raw_row(y - 1, up);
        raw_row(y, mid);
        raw_row(y + 1, down);
        for (std::size_t x = 0; x < n; ++x)
            mid[x] = static_cast<std::uint8_t>(up[x] | mid[x] | down[x]);
        for (std::size_t x = 0; x < n; ++x) {
            const bool left = x == 0 || mid[x - 1] != 0;
            const bool right = x + 1 == n || mid[x + 1] != 0;
            out[x] = static_cast<std::uint8_t>(left || right || mid[x] != 0 ? 1 : 0);
        }
    };
    inflate_obstacles(params, read, write);
}

}  // namespace

OccupancyGrid OccupancyGrid::from_map(const map::IntermediateMap& m, double clearance_m,
                                      const std::atomic<bool>* cancel, CellDistance rule) {
    if (!(clearance_m >= 0.0))
        throw std::invalid_argument("OccupancyGrid::from_map: clearance_m must be >= 0");
    OccupancyGrid g(m.width(), m.height());
    inflate_region(
        m, clearance_m, cancel, rule, 0, 0, m.width(), m.height(),
        [&](int y, std::span<const std::uint8_t> inflated) { g.set_row(y, inflated.data()); });
    g.rebuild_columns();
    return g;
}

OccupancyGrid OccupancyGrid::updated(const OccupancyGrid& old, const map::IntermediateMap& m,
                                     int c0, int r0, int c1, int r1, double clearance_m,
                                     const std::atomic<bool>* cancel, CellDistance rule) {
    if (!(clearance_m >= 0.0))
        throw std::invalid_argument("OccupancyGrid::updated: clearance_m must be >= 0");
    if (old.width() != m.width() || old.height() != m.height())
        throw std::invalid_argument("OccupancyGrid::updated: the grid and the map differ in size");
    OccupancyGrid g = old;
    c0 = std::max(c0, 0);
    r0 = std::max(r0, 0);
    c1 = std::min(c1, m.width());
    r1 = std::min(r1, m.height());
    if (c0 >= c1 || r0 >= r1) return g;
    // Cells within `margin` of the window may change (the clearance, plus the square rule's one
    // cell, plus slack); they depend on cells within `margin` of them, and the region's own
    // border (taken as blocked) is then farther than the clearance from every one of them.
    const int margin = static_cast<int>(std::floor(clearance_m / m.cell_size_m())) + 3;
    const int ox0 = std::max(0, c0 - margin), oy0 = std::max(0, r0 - margin);
    const int ox1 = std::min(m.width(), c1 + margin), oy1 = std::min(m.height(), r1 + margin);
    const int ix0 = std::max(0, ox0 - margin), iy0 = std::max(0, oy0 - margin);
    const int ix1 = std::min(m.width(), ox1 + margin), iy1 = std::min(m.height(), oy1 + margin);
    inflate_region(m, clearance_m, cancel, rule, ix0, iy0, ix1 - ix0, iy1 - iy0,
                   [&](int y, std::span<const std::uint8_t> inflated) {
                       const int gy = iy0 + y;
                       if (gy < oy0 || gy >= oy1) return;
                       g.set_row_span(gy, ox0, inflated.data() + (ox0 - ix0), ox1 - ox0);
                   });
    g.rebuild_columns(static_cast<std::size_t>(oy0) / 64, (static_cast<std::size_t>(oy1) + 63) / 64,
                      static_cast<std::size_t>(ox0) / 64,
                      (static_cast<std::size_t>(ox1) + 63) / 64);
    return g;
}

void OccupancyGrid::set_row_span(int y, int x0, const std::uint8_t* blocked, int n) {
    std::uint64_t* dst = row_ptr(y);
    for (int i = 0; i < n; ++i) {
        const int x = x0 + i;
        const std::uint64_t bit = std::uint64_t{1} << (x & 63);
        std::uint64_t& word = dst[static_cast<std::size_t>(x) >> 6];
        word = blocked[i] != 0 ? (word | bit) : (word & ~bit);
    }
}

void OccupancyGrid::set_row(int y, const std::uint8_t* blocked_row) {
    std::uint64_t* dst = row_ptr(y);
    const auto w = static_cast<std::size_t>(width_);
    for (std::size_t k = 0; k < words_per_row_; ++k) {
        const std::size_t x0 = k * 64;
        const std::size_t n = std::min<std::size_t>(64, w - x0);
        std::uint64_t word = n == 64 ? 0 : kAll << n;  // padding stays blocked
        for (std::size_t i = 0; i < n; ++i)
            word |= static_cast<std::uint64_t>(blocked_row[x0 + i] != 0 ? 1 : 0) << i;
        dst[k] = word;
    }
}

void OccupancyGrid::rebuild_columns(std::size_t by0, std::size_t by1, std::size_t bx0,
                                    std::size_t bx1) {
    std::array<std::uint64_t, 64> block{};
    for (std::size_t by = by0; by < std::min(by1, words_per_column_); ++by) {
        const std::size_t y0 = by * 64;
        for (std::size_t bx = bx0; bx < std::min(bx1, words_per_row_); ++bx) {
            for (std::size_t i = 0; i < 64; ++i) {
                const std::size_t y = y0 + i;
                block[i] = y < static_cast<std::size_t>(height_) ? row_ptr(static_cast<int>(y))[bx]
                                                                 : kAll;  // padding rows
            }
            transpose_64x64(block.data());
            const std::size_t x0 = bx * 64;
            const std::size_t n = std::min<std::size_t>(64, static_cast<std::size_t>(width_) - x0);
            for (std::size_t j = 0; j < n; ++j) column_ptr(static_cast<int>(x0 + j))[by] = block[j];
        }
    }
}

void OccupancyGrid::set_blocked(int x, int y, bool is_blocked) {
    if (!contains(x, y))
        throw std::out_of_range("OccupancyGrid::set_blocked: cell outside the grid");
    const std::uint64_t row_bit = std::uint64_t{1} << (x & 63);
    std::uint64_t& rw = row_ptr(y)[static_cast<std::size_t>(x) >> 6];
    const std::uint64_t col_bit = std::uint64_t{1} << (y & 63);
    std::uint64_t& cw = column_ptr(x)[static_cast<std::size_t>(y) >> 6];
    if (is_blocked) {
        rw |= row_bit;
        cw |= col_bit;
    } else {
        rw &= ~row_bit;
        cw &= ~col_bit;
    }
}

std::size_t OccupancyGrid::blocked_count() const {
    std::size_t n = 0;
    const std::uint64_t pad = padding_mask(width_);
    for (std::size_t y = 0; y < static_cast<std::size_t>(height_); ++y) {
        for (std::size_t k = 0; k < words_per_row_; ++k) {
            std::uint64_t word = row_words_unchecked(static_cast<int>(y))[k];
            if (k + 1 == words_per_row_) word &= ~pad;
            n += static_cast<std::size_t>(std::popcount(word));
        }
    }
    return n;
}

int OccupancyGrid::distance_to_blocked_east(int x, int y) const {
    return scan_up(row_words(y), width_, x);
}
int OccupancyGrid::distance_to_blocked_west(int x, int y) const {
    return scan_down(row_words(y), x);
}
int OccupancyGrid::distance_to_blocked_south(int x, int y) const {
    return scan_up(column_words(x), height_, y);
}
int OccupancyGrid::distance_to_blocked_north(int x, int y) const {
    return scan_down(column_words(x), y);
}

}  // namespace offroad::search
