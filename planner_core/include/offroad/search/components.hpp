#pragma once
// GridComponents: the connected parts of an OccupancyGrid's free cells, for answering "no path"
// without a search. An 8-connected step without corner cutting joins exactly the cells that
// 4-connected steps join (a diagonal step needs both cells beside it free), so the parts are the
// 4-connected ones: each row's runs of free cells, joined by union-find to the runs of the next
// row they overlap. Memory: 12 bytes per run (a few MB on a planning-size map). Immutable.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "offroad/search/occupancy.hpp"

namespace offroad::search {

class GridComponents {
  public:
    /// No part (a blocked cell or one off the grid).
    static constexpr std::uint32_t kNone = UINT32_MAX;

    explicit GridComponents(const OccupancyGrid& grid);

    /// The part of cell (x, y): equal for two free cells exactly when a grid path joins them;
    /// kNone for a blocked cell or one off the grid.
    std::uint32_t part(int x, int y) const;
    /// Number of parts (labels are 0 .. count() - 1).
    std::size_t count() const { return parts_; }
    std::size_t run_count() const { return run_c0_.size(); }
    std::size_t memory_bytes() const {
        return (row_first_.size() + run_c0_.size() + run_c1_.size() + run_part_.size()) *
               sizeof(std::uint32_t);
    }

  private:
    int width_ = 0;
    int height_ = 0;
    std::size_t parts_ = 0;
    std::vector<std::uint32_t> row_first_;  ///< runs of row y: [row_first_[y], row_first_[y+1])
    std::vector<std::uint32_t> run_c0_;     ///< first free column of each run
    std::vector<std::uint32_t> run_c1_;     ///< one past its last
    std::vector<std::uint32_t> run_part_;   ///< its part
};

}  // namespace offroad::search
