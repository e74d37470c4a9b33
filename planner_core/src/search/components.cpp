#include "offroad/search/components.hpp"

#include <algorithm>
#include <bit>
#include <numeric>

namespace offroad::search {

namespace {

std::uint32_t find(std::vector<std::uint32_t>& up, std::uint32_t i) {
    while (up[i] != i) {
        up[i] = up[up[i]];
        i = up[i];
    }
    return i;
}

}  // namespace

GridComponents::GridComponents(const OccupancyGrid& grid)
    : width_(grid.width()), height_(grid.height()) {
    // 1. The free runs of every row, from the row's words (a set bit is blocked; the padding
    // bits past the last column are set).
    row_first_.reserve(static_cast<std::size_t>(height_) + 1);
    const int words = grid.words_per_row();
    for (int y = 0; y < height_; ++y) {
        row_first_.push_back(static_cast<std::uint32_t>(run_c0_.size()));
        const std::uint64_t* row = grid.row_words(y);
        int c = 0;
        bool in_run = false;
        for (int k = 0; k < words; ++k) {
            std::uint64_t free_bits = ~row[k];
            int bit = 0;
            while (bit < 64) {
                const std::uint64_t rest = bit == 0 ? free_bits : free_bits >> bit;
                if (!in_run) {
                    if (rest == 0) break;
                    bit += std::countr_zero(rest);
                    c = k * 64 + bit;
                    if (c >= width_) break;
                    run_c0_.push_back(static_cast<std::uint32_t>(c));
                    in_run = true;
                } else {
                    const std::uint64_t blocked = ~rest;
                    const int n = blocked == 0 ? 64 - bit : std::countr_zero(blocked);
                    bit += n;
                    if (bit < 64) {
                        run_c1_.push_back(
                            static_cast<std::uint32_t>(std::min(k * 64 + bit, width_)));
                        in_run = false;
                    }
                }
            }
        }
        if (in_run) run_c1_.push_back(static_cast<std::uint32_t>(width_));
    }
    row_first_.push_back(static_cast<std::uint32_t>(run_c0_.size()));

    // 2. Union-find over the runs: a run joins every run of the next row it overlaps.
    std::vector<std::uint32_t> up(run_c0_.size());
    std::iota(up.begin(), up.end(), 0U);
    for (int y = 0; y + 1 < height_; ++y) {
        std::uint32_t j = row_first_[static_cast<std::size_t>(y) + 1];
        const std::uint32_t j_end = row_first_[static_cast<std::size_t>(y) + 2];
        for (std::uint32_t i = row_first_[static_cast<std::size_t>(y)];
             i < row_first_[static_cast<std::size_t>(y) + 1]; ++i) {
            while (j < j_end && run_c1_[j] <= run_c0_[i]) ++j;  // next-row runs left of run i
            for (std::uint32_t k = j; k < j_end && run_c0_[k] < run_c1_[i]; ++k) {
                const std::uint32_t a = find(up, i);
                const std::uint32_t b = find(up, k);
                if (a != b) up[std::max(a, b)] = std::min(a, b);
            }
        }
    }
    // 3. Dense labels.
    run_part_.assign(run_c0_.size(), kNone);
    std::vector<std::uint32_t> label(run_c0_.size(), kNone);
    for (std::uint32_t i = 0; i < run_c0_.size(); ++i) {
        const std::uint32_t r = find(up, i);
        if (label[r] == kNone) label[r] = static_cast<std::uint32_t>(parts_++);
        run_part_[i] = label[r];
    }
}

std::uint32_t GridComponents::part(int x, int y) const {
    if (x < 0 || y < 0 || x >= width_ || y >= height_) return kNone;
    const auto first = run_c0_.begin() + row_first_[static_cast<std::size_t>(y)];
    const auto last = run_c0_.begin() + row_first_[static_cast<std::size_t>(y) + 1];
    // The last run starting at or before x.
    const auto it = std::upper_bound(first, last, static_cast<std::uint32_t>(x));
    if (it == first) return kNone;
    const auto i = static_cast<std::size_t>(it - run_c0_.begin()) - 1;
    return static_cast<std::uint32_t>(x) < run_c1_[i] ? run_part_[i] : kNone;
}

}  // namespace offroad::search
