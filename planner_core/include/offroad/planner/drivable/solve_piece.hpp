#pragma once
// solve_piece: one piece of the drivable stage solved by Hybrid A* on a dynamic slice of the map
// (paper §3.5), with the slice's regrowth, the berth policy, the refusal of detours and the
// clean-up of the path's directions; and the extension of a piece that failed.

#include <string>

#include "offroad/collision/checker.hpp"
#include "offroad/common/stats.hpp"
#include "offroad/hybrid/hybrid_astar.hpp"
#include "offroad/local/local_grid.hpp"
#include "offroad/map/intermediate_map.hpp"
#include "offroad/planner/drivable.hpp"
#include "offroad/planner/drivable/pieces.hpp"
#include "offroad/planner/drivable/tagged.hpp"

namespace offroad::planner::drivable {

/// What solve_piece needs besides the piece (nothing owned; all must outlive the call).
struct PieceSearch {
    const Tagged& path;
    const EndPoses& ends;
    const map::IntermediateMap& map;
    const collision::GridChecker& grid;  ///< the clearance grid, the final check of a path
    const DrivableParams& params;
    double rho_m;
    double clearance_m;
    const common::Stopwatch& budget;  ///< started with the stage's Hybrid A* searches
};

/// Why a piece was not solved.
enum class PieceFailure {
    none,        ///< solved
    time_limit,  ///< the stage's time_limit_s was used up before a search
    cancelled,   ///< a search was cancelled (HybridParams::cancel)
    search,      ///< the last search found no path (its status and message are in `why`)
    detour,      ///< the path found was refused as a detour (see DrivableParams::detour_levels)
    blocked,     ///< the last path found entered a cell blocked in the clearance grid
};

struct PieceOutcome {
    PieceFailure failure = PieceFailure::none;
    std::string why;    ///< for the error message: empty when solved
    int regrowths = 0;  ///< slice regrowths made
    bool solved() const { return failure == PieceFailure::none; }
};

/// The slice of a piece from q1 to q2 (planning metres; h1_rad the path's heading at q1, used
/// when the ends nearly coincide), offset_m to each side: the paper's oriented slice, cut as its
/// axis-aligned bounding box snapped to the map's cells, with the map's border as obstacle. The
/// slice then holds exactly the map's cells and distances, so a pose that is clear on the global
/// path is clear in the slice too.
local::LocalGrid cut_slice(const map::IntermediateMap& map, const geo::XY& q1, const geo::XY& q2,
                           double offset_m, double h1_rad, search::CellDistance rule);

/// The least obstacle distance of the path over r, sampled every 0.1 m in the slice (points
/// outside it are skipped), starting from proximity_m and stopping once it is not above the
/// clearance: what the replaced stretch kept from obstacles, up to the proximity distance.
double stretch_berth_m(const Tagged& t, const Range& r, const local::LocalGrid& lg,
                       double proximity_m, double clearance_m);

/// The Hybrid A* search of a piece with the berth policy: when `hard_first`, first a short
/// search (hard_expansions) that keeps the berth less hard_margin_m as a hard clearance, so the
/// new path keeps what the global route kept; when that finds nothing (or without hard_first) the
/// normal search, the berth a preference only.
hybrid::HybridResult search_with_berth(const hybrid::HybridRequest& req,
                                       const hybrid::HybridParams& hp, bool hard_first,
                                       double hard_margin_m, std::size_t hard_expansions);

/// A run of the path in one direction shorter than 5 cm (a vanishing segment of a curve word) is
/// no manoeuvre: it takes its neighbour's direction (the previous run's, or the next one's for a
/// first run), so that it makes no cusp. A path that is one such run keeps its direction.
/// rev[i] is the direction of the segment pts[i] -> pts[i+1]; both have the same size.
void merge_short_runs(const std::vector<geo::XY>& pts, std::vector<bool>& rev);

/// A first or last run shorter than 5 cm that turns back (the path overshoots its end and backs
/// onto it, or backs off its start first) is cut off with its points: the neighbouring run then
/// ends on the end point itself (or starts on the start point). Relabelling such a run
/// (merge_short_runs) would keep a turn-back of up to 5 cm inside one direction. A path that is
/// one run is kept.
void drop_short_end_runs(std::vector<geo::XY>& pts, std::vector<bool>& rev);

/// Solves pc (Hybrid A* between the poses at its ends, ends.pose_at): in a slice of
/// max(slice_offset_cells cells, slice_min_offset_m) to each side, regrown by slice_growth up to
/// max_regrowths times when the search exhausts it or its path is not clear in the grid (not
/// when the search stopped at its limit); at most piece_expansions << level expansions and
/// min(search_time_limit_s, what is left of time_limit_s) per search; the berth policy of
/// search_with_berth (hard first only at level 0, attempt 0, berth > clearance + margin); no
/// berth preference once the piece found no path twice or in a regrown slice; detours refused
/// below detour_levels. A solved piece gets its path (ends exactly the path's points at its
/// range, directions cleaned by merge_short_runs), its slice size and path length.
PieceOutcome solve_piece(Piece& pc, const PieceSearch& search);

/// After a failure: the piece's level goes up, and (unless the path was refused as a detour) its
/// count of infeasible tries; both of its ends move extension_m * 2^(level - 1) along the path
/// (within [0, total_m]).
void extend_piece(Piece& pc, bool refused_detour, double extension_m, double total_m);

}  // namespace offroad::planner::drivable
