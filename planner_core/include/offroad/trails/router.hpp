#pragma once
// Trail routing between candidate points: the paper's wavefront distance map on a downsampled
// trail raster (§3.4), and the vector-graph Dijkstra beside it. Both pick, over every start and
// goal candidate pair, the one with the least total cost (off-trail legs + trail).

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "offroad/geo/frame.hpp"
#include "offroad/search/occupancy.hpp"
#include "offroad/trails/network.hpp"

namespace offroad::trails {

enum class TrailMethod { graph, wavefront };

/// Cost of driving the network step `step` (an edge of neighbours(from)) from node `from`
/// (directional, e.g. travel time with the grade).
using NetworkStepCost = std::function<double(std::uint32_t from, const Edge& step)>;

/// Candidates on the network with the cost of the off-trail leg to or from each. Costs are in
/// one unit throughout: cells of length by default, or what step_cost measures (seconds for the
/// time objective).
struct TrailQuery {
    std::vector<std::uint32_t> start_nodes;
    std::vector<double> start_cost_cells;
    std::vector<std::uint32_t> goal_nodes;
    std::vector<double> goal_cost_cells;
    /// Empty: a step costs its length in cells (route_on_graph).
    NetworkStepCost step_cost = {};
    /// The wavefront's cost of one cell of network length (it has no per-edge kind or grade).
    double wavefront_per_cell = 1.0;
};

struct TrailPath {
    bool found = false;
    std::size_t start_choice = 0;  ///< index into TrailQuery::start_nodes
    std::size_t goal_choice = 0;   ///< index into TrailQuery::goal_nodes
    double length_cells = 0.0;     ///< trail part only, cells of length
    double total_cells = 0.0;      ///< cost of start leg + trail + goal leg (the query's unit)
    std::vector<geo::XY> points;   ///< grid coordinates, start candidate to goal candidate
    /// sealed_steps[k]: the step points[k] -> points[k+1] is on a sealed line (Edge::sealed: in
    /// a tunnel, along a motorway); route_on_graph fills it, the wavefront (no sealed steps)
    /// leaves it empty.
    std::vector<std::uint8_t> sealed_steps;
    std::size_t expanded = 0;
};

/// Multi-source Dijkstra on the network graph: exact polyline lengths along the lines, or the
/// query's step_cost.
TrailPath route_on_graph(const TrailNetwork& network, const TrailQuery& query);

/// The paper's §3.4: the trail raster (cells the usable network passes through) downsampled by
/// d_f, a wavefront (Dijkstra) distance map over it from the start candidates, the best pair by
/// total cost, a nanoflann KD-tree from full-resolution points to downsampled trail cells, and
/// the full-resolution trail path by Dijkstra on trail cells inside the corridor of the
/// downsampled path (falling back to all trail cells).
class WavefrontRouter {
  public:
    /// downsample: d_f [8] (1..32).
    WavefrontRouter(const TrailNetwork& network, const search::OccupancyGrid& grid,
                    int downsample = 8);
    ~WavefrontRouter();
    WavefrontRouter(const WavefrontRouter&) = delete;
    WavefrontRouter& operator=(const WavefrontRouter&) = delete;

    TrailPath route(const TrailQuery& query) const;
    std::size_t trail_cell_count() const;
    std::size_t coarse_cell_count() const;
    std::size_t memory_bytes() const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace offroad::trails
