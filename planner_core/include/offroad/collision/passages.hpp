#pragma once
// Narrow passages (issue 25): bridge decks, gaps in walls, hedges and fences, and drawn passable
// areas that the vehicle fits through on the true geometry but that a clearance grid cannot
// prove free (a 3 m deck needs about 2 x clearance + 3 cells of grid under the ground rule).
// Each becomes a portal: an exact axis through the passage (the bridge's line, the gap's
// perpendicular through its middle, the long axes of a passable area), measured on the true
// geometry (collision::BlockingArea), entered and left through cells the grid proves free.
//
// How the planner uses them (collision/ground_rule.hpp keeps the guarantee):
// - the searches run on search_grid(): the grid with the cells each passable axis passes through
//   (its chain, one cell wide) opened; a free cell from which a step enters a chain is one of its
//   two end cells, next to one, or an entry whose straight way to the axis keeps the clearance,
//   else it is closed in the search grid;
// - a cell path's stretch through a chain is replaced by the axis itself, joined to the cells
//   before and after it (polyline_through);
// - every check that asks "does this point keep the clearance?" (GridChecker, the trail network)
//   also accepts a point within tube_m of a passable axis: the axis keeps min_clearance_m, so such
//   a point keeps clearance - kCheckTolerance_m on the ground (distances are 1-Lipschitz);
// - the drivable stage keeps the stretches of a route in blocked cells as they are (no Hybrid A*
//   piece and no smoothing there), and the ground check measures them exactly as any route.
// Costs: one copy of the grid's two bitmaps (search_grid) when some passage is passable, a few
// hundred bytes a passage; building samples each candidate axis every 2 cm where the grid blocks
// it. What it cannot do: passages through blocked cells without geometry (land cover, steep
// ground), gaps between two polygons (an alley between buildings), a gap whose way through is not
// straight.

#include <atomic>
#include <cstddef>
#include <memory>
#include <optional>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "offroad/geo/frame.hpp"
#include "offroad/search/grid_search.hpp"
#include "offroad/search/occupancy.hpp"

namespace offroad::map {
class MapBuilder;
}

namespace offroad::collision {

enum class PassageKind { bridge, gap, area };
std::string_view to_string(PassageKind k);

/// One narrow passage on one clearance grid. Grid coordinates (cells) unless the name says m.
struct Passage {
    PassageKind kind = PassageKind::bridge;
    /// The way through, from the entry point (inside end_a, a free cell) to the exit point
    /// (inside end_b): the stretch of the candidate axis from where the grid blocks it back to
    /// the first cell whose eight neighbours are free too (within 3 m along a free axis: room to
    /// turn on leaving; else the last free cell) and on to the same on the other side (blocked
    /// stretches a few cells apart are one passage), in pieces of at most 0.5 m. Its other cells
    /// are the chain.
    std::vector<geo::XY> axis;
    search::Cell end_a;
    search::Cell end_b;
    /// A free cell beside the chain (not one of the ends or next to one) from which the search
    /// grid lets a path step into the chain: the way from its centre to the axis point nearest
    /// to it (at arc length s_cells along the axis) keeps the clearance (free cells or the tube).
    struct Entry {
        search::Cell cell;
        double s_cells = 0.0;
        geo::XY point;
    };
    std::vector<Entry> entries;
    /// Per axis segment (pieces of at most 0.5 m): a lower bound of the exact clearance of its
    /// points (sampled every 2 cm near the threshold; between samples 1-Lipschitz), so a point
    /// within lower_bound_m[i] - (clearance - kCheckTolerance_m) of segment i keeps clearance -
    /// kCheckTolerance_m.
    std::vector<double> lower_bound_m;
    /// The least exact clearance sampled along the axis (every 2 cm round the narrowest place):
    /// half the passage's width there, what messages report.
    double min_clearance_m = 0.0;
    geo::XY narrowest;  ///< where, grid coordinates
    /// Every lower_bound_m is at least clearance - kCheckTolerance_m: the vehicle fits through.
    bool passable = false;
    /// Passable: the least lower_bound_m less clearance - kCheckTolerance_m (the tube where the
    /// passage is narrowest).
    double tube_m = 0.0;
    /// Its blocked cells were opened in the search grid (a passable passage whose chain would
    /// touch another's is not, and stays a passage the searches cannot use).
    bool opened = false;
    double width_m() const { return 2.0 * min_clearance_m; }
};

/// The passages of one clearance grid and the grid the searches run on. Immutable once found;
/// safe to share read-only between threads.
class PassageSet {
  public:
    /// Finds the passages of the builder's features on `grid` (its rule) at clearance_m: every
    /// bridge line (extended straight by clearance + 3 cells at both ends), the gap at every end
    /// of a blocking line that stops within 2 x clearance + 3 cells of other blocking geometry,
    /// and the two long axes of every drawn passable area; the stretches where the grid blocks
    /// such an axis between free cells are measured on the true geometry. cancel: polled per
    /// candidate (throws common::Cancelled).
    static std::shared_ptr<const PassageSet> find(const map::MapBuilder& builder,
                                                  std::shared_ptr<const search::OccupancyGrid> grid,
                                                  double clearance_m,
                                                  const std::atomic<bool>* cancel = nullptr);

    const std::vector<Passage>& passages() const { return passages_; }
    /// The grid the passages were found on (blocked chains).
    const search::OccupancyGrid& grid() const { return *grid_; }
    /// The grid the searches run on (see the file comment); the grid itself when no passage
    /// was opened.
    const search::OccupancyGrid& search_grid() const { return search_ ? *search_ : *grid_; }
    bool any_opened() const { return search_ != nullptr; }
    /// The opened passage whose chain holds cell (x, y), or -1.
    int chain_of(int x, int y) const;
    /// Whether grid point p lies within the tube of an opened passage's axis (between its ends;
    /// the tube of each axis segment is its lower_bound_m less clearance - kCheckTolerance_m), so
    /// that it keeps clearance - kCheckTolerance_m on the ground.
    bool covers(const geo::XY& p) const;
    /// A cell path on search_grid() as a polyline from exactly `from` (in its first cell) to
    /// exactly `to` (in its last): its turning points (cell centres), each stretch through a
    /// chain replaced by the axis between where the cells before and after it join it (an end:
    /// the axis's end point in it; a cell next to an end: that end's centre, then its point; an
    /// entry: its point). nullopt when a stretch is not entered and left that way (not a
    /// search_grid() path).
    /// axis_runs (optional): the index ranges [first, last] of the polyline's points that are a
    /// passage's axis (to be kept as they are by string pulling).
    std::optional<std::vector<geo::XY>> polyline_through(
        const std::vector<search::Cell>& path, const geo::XY& from, const geo::XY& to,
        std::vector<std::pair<std::size_t, std::size_t>>* axis_runs = nullptr) const;
    double cell_size_m() const { return cell_m_; }
    double clearance_m() const { return clearance_m_; }
    std::size_t memory_bytes() const;

  private:
    /// f as an entry of p: when the straight way from its centre to the nearest axis point is
    /// free cells of the grid or p's tube (sampled every 0.05 cell).
    static std::optional<Passage::Entry> entry_of(const PassageSet& set, const Passage& p,
                                                  const search::Cell& f);
    std::shared_ptr<const search::OccupancyGrid> grid_;
    std::unique_ptr<search::OccupancyGrid> search_;
    std::vector<Passage> passages_;
    std::unordered_map<std::uint64_t, int> chain_;  ///< cell index -> opened passage
    double cell_m_ = 1.0;
    double clearance_m_ = 0.0;
};

/// Cell path -> its turning points (cell centres, grid coordinates): the first and last cell and
/// every cell where the step direction changes.
std::vector<geo::XY> turning_points(const std::vector<search::Cell>& path);

}  // namespace offroad::collision
