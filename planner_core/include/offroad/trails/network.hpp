#pragma once
// TrailNetwork: the trail (and road) LineStrings noded at their intersections, densified, and
// checked against the clearance grid — the graph both trail-routing methods and the snapping
// (Algorithm 1) work on. Grid coordinates throughout (u = column, v = row, cells).

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "offroad/geo/frame.hpp"
#include "offroad/map/map_builder.hpp"
#include "offroad/search/occupancy.hpp"

namespace offroad::collision {
class PassageSet;
}

namespace offroad::trails {

/// How the network is made. Defaults in brackets; tuning ranges in the comments.
struct NetworkParams {
    bool include_roads = true;     ///< [true] roads are part of the network, not only trails
    double point_spacing_m = 2.0;  ///< [2] densification of the lines (0.5..10 m); the nodes
                                   ///< are also the points Algorithm 1 snaps to
    double junction_snap_m = 0.5;  ///< [0.5] line ends this close to another line join it
};

/// An undirected edge to a neighbour node, with its length in cells.
struct Edge {
    std::uint32_t to;
    float length_cells;
};

/// The noded, densified network. A node is usable when its cell is free in the clearance grid
/// or it lies in a narrow passage's tube (collision::PassageSet::covers: a bridge deck the grid
/// cannot prove); an edge exists when both ends are usable and every cell the step touches is
/// free, or every point sampled along it (sample_step_m) is in a free cell or a tube. Snapping
/// (nodes_covered_by, boundary_crossings' nodes, nearest_usable) uses only usable nodes in free
/// cells, so a leg never ends inside a passage.
class TrailNetwork {
  public:
    TrailNetwork(const map::MapBuilder& builder, const search::OccupancyGrid& grid,
                 const NetworkParams& params = {}, const collision::PassageSet* passages = nullptr);
    /// The network `geometry`'s noded, densified lines (of the same builder's ways, which have
    /// not changed since) checked against another grid of the map and its passages: what the
    /// constructor above gives on that grid, without noding the lines again (after an area
    /// edit the ways are the same; only the grid changed).
    TrailNetwork(const TrailNetwork& geometry, const search::OccupancyGrid& grid,
                 const collision::PassageSet* passages = nullptr);
    ~TrailNetwork();
    TrailNetwork(TrailNetwork&&) noexcept;
    TrailNetwork& operator=(TrailNetwork&&) noexcept;

    std::size_t node_count() const { return nodes_.size(); }
    const geo::XY& node(std::uint32_t i) const { return nodes_[i]; }
    bool usable(std::uint32_t i) const { return usable_[i] != 0; }
    std::span<const Edge> neighbours(std::uint32_t i) const {
        return {edges_.data() + offsets_[i], edges_.data() + offsets_[i + 1]};
    }
    std::size_t edge_count() const { return edges_.size() / 2; }
    std::size_t usable_count() const;
    /// Source lines (after noding), as polylines of node ids.
    const std::vector<std::vector<std::uint32_t>>& lines() const { return lines_; }

    /// Usable nodes covered by a convex polygon (Boost.Geometry R-tree, covered_by).
    std::vector<std::uint32_t> nodes_covered_by(const std::vector<geo::XY>& polygon) const;
    /// Points where usable network steps cross the polygon's boundary (R-tree intersects query
    /// over the steps, then segment/segment intersection), each with the nearer end node.
    struct Crossing {
        geo::XY point;
        std::uint32_t node;
    };
    std::vector<Crossing> boundary_crossings(const std::vector<geo::XY>& polygon) const;
    /// Nearest usable node to p within max_dist_cells, or UINT32_MAX.
    std::uint32_t nearest_usable(const geo::XY& p, double max_dist_cells) const;

    double cell_size_m() const { return cell_size_m_; }
    std::size_t memory_bytes() const;

  private:
    /// Steps 4-5: usable nodes, clear steps (CSR) and the spatial indexes on grid.
    void check(const search::OccupancyGrid& grid, const collision::PassageSet* passages);
    double cell_size_m_ = 1.0;
    std::vector<geo::XY> nodes_;
    std::vector<std::uint8_t> usable_;
    std::vector<std::uint32_t> offsets_;  ///< CSR: edges of node i in [offsets_[i], offsets_[i+1])
    std::vector<Edge> edges_;
    std::vector<std::vector<std::uint32_t>> lines_;
    struct Index;
    std::unique_ptr<Index> index_;
};

}  // namespace offroad::trails
