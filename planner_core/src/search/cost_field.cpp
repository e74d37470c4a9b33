// CostField: the per-block class summary and adjacency the cost searches' block graphs use.

#include <algorithm>
#include <array>
#include <atomic>
#include <bit>
#include <cstddef>
#include <stdexcept>
#include <utility>
#include <vector>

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
    if (block_cells < 2 || block_cells > 64)
        throw std::invalid_argument("CostField: blocks of 2 to 64 cells");
    if (std::has_single_bit(static_cast<unsigned>(block_)))
        shift_ = std::countr_zero(unsigned(block_));
    bx_ = (grid.width() + block_ - 1) / block_;
    by_ = (grid.height() + block_ - 1) / block_;
    const std::size_t count = static_cast<std::size_t>(bx_) * static_cast<std::size_t>(by_);
    masks_.assign(count, 0);
    shares_.assign(count * kLegSlots, 0);
    links_.assign(count, 0);
    fill_blocks(grid, 0, 0, bx_, by_);
    for (const auto m : masks_) all_ |= m;
    build_links(grid, 0, 0, bx_, by_);
    build_regions(grid, 0, 0, bx_, by_);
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
    f.build_regions(grid, bx0, by0, bx1, by1);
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

namespace {

/// The free cells of row y, columns x0 .. x0 + w - 1 (w <= 64), as bits (bit i: column x0 + i).
std::uint64_t free_bits(const OccupancyGrid& grid, int x0, int y, int w) {
    const std::uint64_t* row = grid.row_words(y);
    const auto k = static_cast<std::size_t>(x0 >> 6);
    const int shift = x0 & 63;
    std::uint64_t blocked = row[k] >> shift;
    if (shift != 0 && shift + w > 64) blocked |= row[k + 1] << (64 - shift);
    const std::uint64_t mask = w == 64 ? ~0ULL : ((1ULL << w) - 1);
    return ~blocked & mask;
}

/// Labels the 4-connected parts of the free cells of the w x h cells at (x0, y0) (w <= 64) into
/// `labels` (row-major, w x h; `blocked` where not free), numbered in the order of their first
/// cell in row-major order; returns their count. By row runs joined where they overlap the
/// previous row's (union-find over the runs).
std::uint32_t label_block(const OccupancyGrid& grid, int x0, int y0, int w, int h,
                          std::vector<std::uint16_t>& labels, std::vector<int>& parent,
                          std::uint16_t blocked) {
    struct Run {
        int y, begin, end;
    };
    static thread_local std::vector<Run> runs;
    runs.clear();
    parent.clear();
    const auto root = [&](int r) {
        while (parent[static_cast<std::size_t>(r)] != r) {
            parent[static_cast<std::size_t>(r)] =
                parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(r)])];
            r = parent[static_cast<std::size_t>(r)];
        }
        return r;
    };
    std::size_t prev_begin = 0;
    std::size_t prev_end = 0;
    for (int y = 0; y < h; ++y) {
        std::uint64_t bits = free_bits(grid, x0, y0 + y, w);
        const std::size_t row_begin = runs.size();
        while (bits != 0) {
            const int begin = std::countr_zero(bits);
            const std::uint64_t from = bits >> begin;
            const int len = from == ~0ULL ? 64 - begin : std::countr_one(from);
            const int end = begin + len;
            bits = end >= 64 ? 0 : bits & (~0ULL << end);
            const int id = static_cast<int>(runs.size());
            runs.push_back({y, begin, end});
            parent.push_back(id);
            for (std::size_t q = prev_begin; q < prev_end; ++q) {
                if (runs[q].end <= begin || runs[q].begin >= end) continue;  // no overlap
                const int a = root(static_cast<int>(q));
                const int b = root(id);
                if (a != b) parent[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
            }
        }
        prev_begin = row_begin;
        prev_end = runs.size();
    }
    // Number the parts by their first run (runs are in row-major order; a root is its part's
    // least run index, so its first).
    std::uint32_t count = 0;
    static thread_local std::vector<std::uint16_t> id_of;
    id_of.assign(runs.size(), 0);
    for (std::size_t r = 0; r < runs.size(); ++r) {
        const auto q = static_cast<std::size_t>(root(static_cast<int>(r)));
        id_of[r] = q == r ? static_cast<std::uint16_t>(count++) : id_of[q];
    }
    if (count <= 1) return count;
    labels.assign(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), blocked);
    for (std::size_t r = 0; r < runs.size(); ++r)
        std::fill_n(labels.begin() + runs[r].y * w + runs[r].begin, runs[r].end - runs[r].begin,
                    id_of[r]);
    return count;
}

}  // namespace

void CostField::build_regions(const OccupancyGrid& grid, int bx0, int by0, int bx1, int by1) {
    const std::size_t count = static_cast<std::size_t>(bx_) * static_cast<std::size_t>(by_);
    const auto area = static_cast<std::size_t>(block_) * static_cast<std::size_t>(block_);
    const bool old = region_first_.size() == count + 1;
    std::vector<std::uint32_t> first(count + 1, 0);
    std::vector<std::uint32_t> label_at(count, kNoLabels);
    std::vector<std::uint16_t> labels;
    std::vector<std::uint16_t> local;
    std::vector<int> stack;
    for (int by = 0; by < by_; ++by) {
        for (int bx = 0; bx < bx_; ++bx) {
            const std::size_t k = at(bx, by);
            const bool redo = !old || (bx >= bx0 && bx < bx1 && by >= by0 && by < by1);
            std::uint32_t n = 0;
            if (redo) {
                const int x0 = bx * block_;
                const int y0 = by * block_;
                const int w = std::min(grid.width(), x0 + block_) - x0;
                const int h = std::min(grid.height(), y0 + block_) - y0;
                n = masks_[k] == 0 ? 0
                                   : label_block(grid, x0, y0, w, h, local, stack, kBlockedLabel);
                if (n > 1) {  // stored block_cells wide, whatever the block's size on the map
                    label_at[k] = static_cast<std::uint32_t>(labels.size());
                    labels.resize(labels.size() + area, kBlockedLabel);
                    for (int y = 0; y < h; ++y)
                        std::copy_n(local.begin() + static_cast<std::ptrdiff_t>(y * w), w,
                                    labels.begin() + static_cast<std::ptrdiff_t>(label_at[k]) +
                                        static_cast<std::ptrdiff_t>(y * block_));
                }
            } else {
                n = region_first_[k + 1] - region_first_[k];
                if (label_at_[k] != kNoLabels) {
                    label_at[k] = static_cast<std::uint32_t>(labels.size());
                    labels.insert(
                        labels.end(), labels_.begin() + static_cast<std::ptrdiff_t>(label_at_[k]),
                        labels_.begin() + static_cast<std::ptrdiff_t>(label_at_[k] + area));
                }
            }
            first[k + 1] = first[k] + n;
        }
    }
    region_first_ = std::move(first);
    label_at_ = std::move(label_at);
    labels_ = std::move(labels);
    region_block_.resize(region_first_.back());
    for (std::size_t k = 0; k < count; ++k)
        for (std::uint32_t r = region_first_[k]; r < region_first_[k + 1]; ++r)
            region_block_[r] = static_cast<std::uint32_t>(k);
    build_adjacency(grid);
}

void CostField::build_adjacency(const OccupancyGrid& grid) {
    // Adjacent pairs (a < b: a's block before b's) across each block's east, south, south-east
    // and south-west borders; an orthogonal step between two free cells joins their regions (a
    // diagonal step across a border needs its corner cells free, so they are joined already).
    std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
    const auto add = [&](int xa, int ya, int xb, int yb) {
        const std::pair<std::uint32_t, std::uint32_t> p{region_of(xa, ya), region_of(xb, yb)};
        if (pairs.empty() || pairs.back() != p) pairs.push_back(p);
    };
    for (int by = 0; by < by_; ++by) {
        for (int bx = 0; bx < bx_; ++bx) {
            const int x0 = bx * block_;
            const int y0 = by * block_;
            const int x1 = std::min(grid.width(), x0 + block_) - 1;   // last column
            const int y1 = std::min(grid.height(), y0 + block_) - 1;  // last row
            if (masks_[at(bx, by)] == 0) continue;
            if (x1 + 1 < grid.width())
                for (int y = y0; y <= y1; ++y)
                    if (grid.free(x1, y) && grid.free(x1 + 1, y)) add(x1, y, x1 + 1, y);
            if (y1 + 1 < grid.height())
                for (int x = x0; x <= x1; ++x)
                    if (grid.free(x, y1) && grid.free(x, y1 + 1)) add(x, y1, x, y1 + 1);
            if (grid.free(x1, y1) && grid.free(x1 + 1, y1 + 1) && grid.free(x1 + 1, y1) &&
                grid.free(x1, y1 + 1))
                add(x1, y1, x1 + 1, y1 + 1);
            if (grid.free(x0, y1) && grid.free(x0 - 1, y1 + 1) && grid.free(x0 - 1, y1) &&
                grid.free(x0, y1 + 1))
                add(x0, y1, x0 - 1, y1 + 1);
        }
    }
    const std::uint32_t regions = region_first_.back();
    adjacent_first_.assign(static_cast<std::size_t>(regions) + 1, 0);
    for (const auto& [a, b] : pairs) {
        ++adjacent_first_[a + 1];
        ++adjacent_first_[b + 1];
    }
    for (std::uint32_t r = 0; r < regions; ++r) adjacent_first_[r + 1] += adjacent_first_[r];
    adjacent_.assign(adjacent_first_.back(), 0);
    std::vector<std::uint32_t> fill(adjacent_first_.begin(), adjacent_first_.end() - 1);
    for (const auto& [a, b] : pairs) {
        adjacent_[fill[a]++] = b;
        adjacent_[fill[b]++] = a;
    }
    // Each list sorted and without repeats, compacted in place.
    std::uint32_t out = 0;
    std::uint32_t begin = 0;
    for (std::uint32_t r = 0; r < regions; ++r) {
        const std::uint32_t end = adjacent_first_[r + 1];
        std::sort(adjacent_.begin() + begin, adjacent_.begin() + end);
        const auto last = std::unique(adjacent_.begin() + begin, adjacent_.begin() + end);
        const auto n = static_cast<std::uint32_t>(last - (adjacent_.begin() + begin));
        std::copy_n(adjacent_.begin() + begin, n, adjacent_.begin() + out);
        adjacent_first_[r] = out;
        out += n;
        begin = end;
    }
    adjacent_first_[regions] = out;
    adjacent_.resize(out);
    adjacent_.shrink_to_fit();
    adjacent_dir_.assign(out, 0);
    for (std::uint32_t r = 0; r < regions; ++r) {
        const auto rb = static_cast<int>(region_block_[r]);
        for (std::uint32_t e = adjacent_first_[r]; e < adjacent_first_[r + 1]; ++e) {
            const auto nb = static_cast<int>(region_block_[adjacent_[e]]);
            const int dx = nb % bx_ - rb % bx_;
            const int dy = nb / bx_ - rb / bx_;
            adjacent_dir_[e] = static_cast<std::uint8_t>((dy + 1) * 3 + dx + 1);
        }
    }
}

std::uint16_t CostField::local_label(int x, int y) const {
    const int bx = shift_ >= 0 ? x >> shift_ : x / block_;
    const int by = shift_ >= 0 ? y >> shift_ : y / block_;
    const std::uint32_t off = label_at_[at(bx, by)];
    if (off == kNoLabels) return 0;
    return labels_[off +
                   static_cast<std::uint32_t>((y - by * block_) * block_ + (x - bx * block_))];
}

std::uint32_t CostField::region_of(int x, int y) const {
    const std::size_t k = shift_ >= 0 ? at(x >> shift_, y >> shift_) : at(x / block_, y / block_);
    if (region_first_[k + 1] == region_first_[k]) return kNoRegion;
    const std::uint16_t label = local_label(x, y);
    return label == kBlockedLabel ? kNoRegion : region_first_[k] + label;
}

bool CostField::same_blocks(const CostField& o) const {
    if (!(block_ == o.block_ && bx_ == o.bx_ && by_ == o.by_ && masks_ == o.masks_ &&
          shares_ == o.shares_ && links_ == o.links_ && all_ == o.all_ &&
          region_first_ == o.region_first_ && adjacent_first_ == o.adjacent_first_ &&
          adjacent_ == o.adjacent_ && adjacent_dir_ == o.adjacent_dir_))
        return false;
    const auto area = static_cast<std::ptrdiff_t>(block_) * block_;
    for (std::size_t k = 0; k < label_at_.size(); ++k) {
        if ((label_at_[k] == kNoLabels) != (o.label_at_[k] == kNoLabels)) return false;
        if (label_at_[k] == kNoLabels) continue;
        if (!std::equal(labels_.begin() + label_at_[k], labels_.begin() + label_at_[k] + area,
                        o.labels_.begin() + o.label_at_[k]))
            return false;
    }
    return true;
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
