#pragma once
// TrailNetwork: the trail (and road) LineStrings noded at their intersections, densified, and
// checked against the clearance grid — the graph both trail-routing methods and the snapping
// (Algorithm 1) work on. Grid coordinates throughout (u = column, v = row, cells).

#include <array>
#include <cstdint>
#include <limits>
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

/// A directed step to a neighbour node, with its length in cells.
struct Edge {
    std::uint32_t to;
    float length_cells;
    /// The step lies on a sealed line (map::MapFeature::sealed: a road tunnel, or a
    /// limited-access road for a vehicle that drives them), off the surface grid.
    bool sealed = false;
    /// A sealed step's way is a road (priced as road; else as trail). Surface steps take the
    /// class of the cell under them.
    bool road = false;
    /// A sealed step's grade (rise over run) in its direction when its way is a tunnel or a
    /// bridge: its line's end nodes' (the DEM above or below is not the way's); NaN: the DEM at
    /// the step's ends (a motorway on the ground, and every surface step).
    float grade = std::numeric_limits<float>::quiet_NaN();
};

/// How a line of the network is driven: sealed (off the surface grid), its way a road, its
/// oneway direction (+1 forward, -1 backward, 0 both: map::MapFeature::oneway; 0 on the
/// surface).
struct LineKind {
    bool sealed = false;
    bool road = false;
    int oneway = 0;
    /// A sealed tunnel's or bridge's grade along the line (Edge::grade), else NaN.
    float grade = std::numeric_limits<float>::quiet_NaN();
};

/// The noded, densified network. A node is usable when its cell is free in the clearance grid
/// or it lies in a narrow passage's tube (collision::PassageSet::covers: a bridge deck the grid
/// cannot prove); an edge exists when both ends are usable and every cell the step touches is
/// free, or every point sampled along it (sample_step_m) is in a free cell or a tube. Snapping
/// (nodes_covered_by, boundary_crossings' nodes, nearest_usable) uses only usable nodes in free
/// cells, so a leg never ends inside a passage.
/// Sealed lines (MapFeature::sealed) are off the surface: their steps are not checked on the
/// grid, a node only on sealed lines is usable but never a snap target (sealed(i)), so such a
/// line is entered and left only at a node it shares with a surface line that is usable there.
/// A sealed line is driven in the directions its `oneway` allows: a one-way step has one
/// directed edge (neighbours() lists the steps leaving a node); surface lines both ways (an
/// off-road leg on their cells does not know the direction either).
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
    /// Steps with an edge in at least one direction.
    std::size_t edge_count() const { return step_count_; }
    /// The node lies only on sealed lines (off the surface: inside a tunnel, on a motorway).
    bool sealed(std::uint32_t i) const { return (on_lines_[i] & kOnSurface) == 0; }
    std::size_t usable_count() const;
    /// Source lines (after noding), as polylines of node ids.
    const std::vector<std::vector<std::uint32_t>>& lines() const { return lines_; }
    /// How each of lines() is driven.
    const std::vector<LineKind>& line_kinds() const { return line_kinds_; }
    /// The surface nodes where sealed steps begin or end (a tunnel's portal, a link's end at a
    /// road), each with the group of sealed steps it enters (ids equal when the sealed steps
    /// join, direction ignored): what joins parts of the grid off the grid.
    struct Gate {
        std::uint32_t node;
        std::uint32_t group;
    };
    const std::vector<Gate>& sealed_gates() const { return gates_; }

    /// Usable nodes covered by a convex polygon (Boost.Geometry R-tree, covered_by).
    std::vector<std::uint32_t> nodes_covered_by(const std::vector<geo::XY>& polygon) const;
    /// Points where usable network steps cross the polygon's boundary (R-tree intersects query
    /// over the steps, then segment/segment intersection), each with the nearer end node.
    struct Crossing {
        geo::XY point;
        std::uint32_t node;
    };
    std::vector<Crossing> boundary_crossings(const std::vector<geo::XY>& polygon) const;
    /// Whether p (grid coordinates) lies within tol_cells of a sealed step (in a tunnel, on a
    /// motorway: off the surface grid).
    bool on_sealed_step(const geo::XY& p, double tol_cells) const;
    /// Nearest usable node to p within max_dist_cells, or UINT32_MAX.
    std::uint32_t nearest_usable(const geo::XY& p, double max_dist_cells) const;

    double cell_size_m() const { return cell_size_m_; }
    std::size_t memory_bytes() const;

  private:
    /// Steps 4-5: usable nodes, clear steps (CSR) and the spatial indexes on grid.
    void check(const search::OccupancyGrid& grid, const collision::PassageSet* passages);
    static constexpr std::uint8_t kOnSurface = 1;  ///< on_lines_: on a line that is not sealed
    double cell_size_m_ = 1.0;
    std::size_t step_count_ = 0;
    std::vector<LineKind> line_kinds_;    ///< per line of lines_
    std::vector<std::uint8_t> on_lines_;  ///< per node: kOnSurface when on a surface line
    std::vector<Gate> gates_;
    std::vector<geo::XY> nodes_;
    std::vector<std::uint8_t> usable_;
    std::vector<std::uint32_t> offsets_;  ///< CSR: edges of node i in [offsets_[i], offsets_[i+1])
    std::vector<Edge> edges_;
    std::vector<std::vector<std::uint32_t>> lines_;
    struct Index;
    std::unique_ptr<Index> index_;
};

}  // namespace offroad::trails
