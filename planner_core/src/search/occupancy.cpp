#include "offroad/search/occupancy.hpp"

#include <algorithm>
#include <array>
#include <bit>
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

OccupancyGrid OccupancyGrid::from_map(const map::IntermediateMap& m, double clearance_m,
                                      const std::atomic<bool>* cancel, CellDistance rule) {
    if (!(clearance_m >= 0.0))
        throw std::invalid_argument("OccupancyGrid::from_map: clearance_m must be >= 0");
    OccupancyGrid g(m.width(), m.height());
    const auto cells = m.cells();
    const int width = m.width();
    const int height = m.height();
    const auto w = static_cast<std::size_t>(width);
    InflateParams params;
    params.width = width;
    params.height = height;
    params.radius_cells = clearance_m / m.cell_size_m();
    params.border_is_obstacle = true;
    // Raw row y (1 = not traversable); rows outside the map are all blocked.
    const auto raw_row = [&](int y, std::span<std::uint8_t> out) {
        if (y < 0 || y >= height) {
            std::fill(out.begin(), out.end(), std::uint8_t{1});
            return;
        }
        const std::uint8_t* src = cells.data() + static_cast<std::size_t>(y) * w;
        for (std::size_t x = 0; x < w; ++x) out[x] = map::is_traversable(src[x]) ? 0 : 1;
    };
    std::vector<std::uint8_t> rows(3 * w);
    const auto read = [&](int y, std::span<std::uint8_t> out) {
        if ((y & 63) == 0 && cancel != nullptr && cancel->load(std::memory_order_relaxed))
            throw common::Cancelled();
        if (rule == CellDistance::centres) {
            raw_row(y, out);
            return;
        }
        // Square-to-square distance: the blocked set dilated by one cell in the 8 directions
        // (cells beyond the border count as blocked, as in the inflation itself).
        const std::span<std::uint8_t> up(rows.data(), w), mid(rows.data() + w, w),
            down(rows.data() + 2 * w, w);
        raw_row(y - 1, up);
        raw_row(y, mid);
        raw_row(y + 1, down);
        for (std::size_t x = 0; x < w; ++x) mid[x] = static_cast<std::uint8_t>(up[x] | mid[x] | down[x]);
        for (std::size_t x = 0; x < w; ++x) {
            const bool left = x == 0 || mid[x - 1] != 0;
            const bool right = x + 1 == w || mid[x + 1] != 0;
            out[x] = static_cast<std::uint8_t>(left || right || mid[x] != 0 ? 1 : 0);
        }
    };
    inflate_obstacles(params, read, [&](int y, std::span<const std::uint8_t> inflated) {
        g.set_row(y, inflated.data());
    });
    g.rebuild_columns();
    return g;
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

void OccupancyGrid::rebuild_columns() {
    std::array<std::uint64_t, 64> block{};
    for (std::size_t by = 0; by < words_per_column_; ++by) {
        const std::size_t y0 = by * 64;
        for (std::size_t bx = 0; bx < words_per_row_; ++bx) {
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
