#pragma once
// Smoothing of chunks for the drivable stage (paper §3.7): one ChunkSmoother (Voronoi-field
// smoothing of a chunk in a local grid cut around it, accepted by the caller's rule and only when
// clear in the clearance grid), used by the two smoothing steps — presmooth (the off-road
// stretches of the global path, before corner detection) and smooth_between_pieces (the
// assembled route's stretches between Hybrid A* pieces).

#include <functional>
#include <optional>
#include <vector>

#include "offroad/collision/checker.hpp"
#include "offroad/map/intermediate_map.hpp"
#include "offroad/planner/drivable/assembly.hpp"
#include "offroad/planner/drivable/tagged.hpp"
#include "offroad/search/occupancy.hpp"
#include "offroad/smoothing/smoother.hpp"
#include "offroad/terrain/travel_cost.hpp"

namespace offroad::planner::drivable {

/// One chunk (planning metres) smoothed in a local grid cut around its bounding box (margin
/// d_max_m + 2 m, border as obstacle): the smoother's result, its points back in planning metres
/// (ends exactly the chunk's), and whether they are clear by the clearance in that grid
/// (collision::LocalChecker::polyline_free).
/// With a travel cost that is not uniform on that grid (hybrid::CostModel), `costed` is set and
/// the chunk's and the smoothed points' travel costs are given (hybrid::CostModel::polyline_cost).
struct SmoothedChunk {
    smoothing::SmoothResult result;
    std::vector<geo::XY> points_m;
    bool clear = false;
    bool costed = false;
    double cost_before = 0.0;
    double cost_after = 0.0;
};

SmoothedChunk smooth_chunk(const map::IntermediateMap& map, const std::vector<geo::XY>& chunk,
                           double rho_m, double clearance_m, const smoothing::SmootherParams& prm,
                           search::CellDistance rule, const terrain::TravelCost* cost = nullptr);

/// Smooths chunks with fixed ends and end headings (kappa_max 1 / rho_m) and counts what it did.
class ChunkSmoother {
  public:
    /// The caller's acceptance rule for a smoothed chunk (besides the clearance grid's check).
    using Accept = std::function<bool(const SmoothedChunk&)>;

    ChunkSmoother(const map::IntermediateMap& map, const collision::GridChecker& grid, double rho_m,
                  double clearance_m, const smoothing::SmootherParams& prm,
                  search::CellDistance rule, const terrain::TravelCost* cost = nullptr)
        : map_(map),
          grid_(grid),
          rho_m_(rho_m),
          clearance_m_(clearance_m),
          prm_(prm),
          rule_(rule),
          cost_(cost) {}

    /// The chunk smoothed (planning metres, ends the chunk's) when `accept` takes the result,
    /// (with a travel cost, `cost`, not uniform on the chunk's grid) it is not dearer than the
    /// chunk, and every point sampled along it is free in the clearance grid
    /// (GridChecker::samples_free); else nullopt. Counts the chunk as smoothed or rejected. `label`
    /// names the caller in traces.
    std::optional<std::vector<geo::XY>> smooth(const std::vector<geo::XY>& chunk,
                                               const Accept& accept, const char* label);

    double rho_m() const { return rho_m_; }
    const smoothing::SmootherParams& params() const { return prm_; }
    const collision::GridChecker& grid() const { return grid_; }
    int smoothed() const { return smoothed_; }  ///< chunks replaced so far
    int rejected() const { return rejected_; }  ///< chunks smoothed but not accepted so far

  private:
    const map::IntermediateMap& map_;
    const collision::GridChecker& grid_;
    double rho_m_;
    double clearance_m_;
    smoothing::SmootherParams prm_;
    search::CellDistance rule_;
    const terrain::TravelCost* cost_;  ///< not owned; null = length
    int smoothed_ = 0;
    int rejected_ = 0;
};

/// The presmoothing of the off-road stretches of t (paper §3.7): every run of offroad segments
/// is cut into ceil(length / chunk_m) chunks of equal arc length (joins inside straight segments
/// keep the path C1); a chunk is smoothed unless it is a straight segment clear in `comfort`
/// (when given: nothing to gain) or not longer than 4 smoother spacings, and replaced (kind
/// smoothed) only when the smoother lowered its cost and the result is clear in the smoothing
/// grid and in the clearance grid. Other segments are kept as they are. Returns the new path
/// (finished).
Tagged presmooth(const Tagged& t, ChunkSmoother& smoother, const collision::GridChecker* comfort,
                 double chunk_m);

/// The smoothing of the assembled route's stretches between Hybrid A* pieces: every run of
/// non-Hybrid segments is cut into chunks of at least chunk_m (the first segment that reaches
/// it ends the chunk; a run's end ends it too). A chunk of at least 4 points, longer than 4
/// smoother spacings and whose bounds are at most 2 chunk_m across is smoothed, and replaced
/// (kind smoothed, forwards) only when the smoother says it is feasible, its joins with the
/// unsmoothed neighbours turn no sharper than the vehicle can (turn <= mean segment length /
/// rho) and it is clear in the clearance grid. Lists of up to 3 points are returned unchanged.
std::vector<FlatPoint> smooth_between_pieces(const std::vector<FlatPoint>& flat,
                                             ChunkSmoother& smoother, double chunk_m);

}  // namespace offroad::planner::drivable
