#pragma once
// Drivable route (paper §3.5–3.7): corner detection along the global route, Hybrid A* on dynamic
// map slices for the corners the turning circle does not fit, fillet arcs for those it does, and
// Voronoi-field smoothing of the rest — every piece verified, the unsmoothed one kept on failure.
// make_drivable runs the steps declared in planner/drivable/: the tagged path (tagged.hpp), the
// piece set (pieces.hpp), the fillet planner (fillets.hpp), solve_piece (solve_piece.hpp), the
// smoothing of chunks (chunk_smoothing.hpp) and the route assembly (assembly.hpp).

#include <optional>
#include <string>
#include <vector>

#include "offroad/hybrid/hybrid_astar.hpp"
#include "offroad/kinematics/vehicle.hpp"
#include "offroad/map/intermediate_map.hpp"
#include "offroad/route/route.hpp"
#include "offroad/search/occupancy.hpp"
#include "offroad/smoothing/smoother.hpp"
#include "offroad/terrain/travel_cost.hpp"

namespace offroad::collision {
class PassageSet;
}

namespace offroad::planner {

/// Parameters of the drivable stage. Defaults in brackets.
struct DrivableParams {
    kinematics::Vehicle vehicle;
    double clearance_m = -1.0;  ///< [-1 = vehicle.clearance_m()] must match the grid's
    hybrid::HybridParams hybrid;
    smoothing::SmootherParams smoother;
    /// [false] smooth the off-road stretches of the global path first (before corner detection)
    bool presmooth = false;
    /// [false] smooth the stretches between Hybrid A* pieces afterwards (curvature-verified).
    /// The planner copies PlannerParams::smooth here; the app's default is on
    /// (planner::app_default_params()).
    bool smooth = false;
    /// [nullptr = length] what the Hybrid A* searches minimise (ground speed, and the grade when
    /// the cost has a terrain). The planner sets its query's cost by ground speed alone (a
    /// piece repairs a corner over a few tens of metres). Not owned. A slice where it is uniform
    /// (hybrid::CostModel: no grade, every traversable class present costs the same per metre) is
    /// searched by length exactly as without it.
    const terrain::TravelCost* travel_cost = nullptr;
    /// [nullptr] the planner's grid at its comfort clearance: straight chunks clear in it are not
    /// smoothed (nothing to gain). Not owned.
    const search::OccupancyGrid* comfort_grid = nullptr;
    /// [nullptr] the clearance grid's narrow passages (collision/passages.hpp): the stage's grid
    /// checks accept a passage's tube. Not owned. Whether or not given, the stretches of the route
    /// in cells the grid blocks (through a passage) and its sealed segments (route::Segment::
    /// sealed: tunnels, motorways) are fixed: no Hybrid A* piece and no smoothing there, the
    /// pieces next to one end or start on its axis.
    const collision::PassageSet* passages = nullptr;
    /// [cell_squares] how the local grids (slices, smoothing regions) measure obstacle distance:
    /// the ground rule, or centre to centre when the grid passed in is the optimistic one (the
    /// planner's first try, whose result is checked on the ground afterwards).
    search::CellDistance local_rule = search::CellDistance::cell_squares;
    double slice_offset_cells = 100;  ///< [100] initial d_x = d_y of a slice, in map cells (paper)
    double slice_min_offset_m = 8.0;  ///< [8] d_x, d_y never below this (close Q1, Q2)
    double slice_growth = 1.5;        ///< [1.5] factor when Hybrid A* exhausts a slice
    int max_regrowths = 1;            ///< [1] slice regrowths before the piece is extended
    /// [4 m] when Hybrid A* fails in every slice of a piece, both ends of the piece move this far
    /// along the path (doubling at each further failure) and it is tried again. 2..20 m.
    double extension_m = 4.0;
    /// [40 m] longer chains of merged corners are cut into pieces of at most this length, joined
    /// mid-segment. 0 = never cut. 20..100 m: shorter = faster searches, more joins.
    double max_piece_m = 40.0;
    int max_extensions = 5;  ///< [5] extensions of one piece before giving up
    /// [2] at extension levels below this, a Hybrid A* path longer than the shortest curve between
    /// the piece's end poses by more than max(detour_min_m, detour_fraction x the piece's length)
    /// counts as a failure (the piece is extended). 0 = take any path. 0..max_extensions. When the
    /// search minimised a non-uniform travel_cost, costs are compared instead: the path's travel
    /// cost against the curve's (on the slice's ground, obstacles ignored) plus that allowance x
    /// the curve's mean cost per metre, so a longer but faster path is kept.
    int detour_levels = 2;
    double detour_min_m = 2.0;     ///< [2 m] see detour_levels (1..10 m)
    double detour_fraction = 0.2;  ///< [0.2] see detour_levels (0.05..1)
    /// [25000] Hybrid A* expansions allowed for a piece at its first try, doubled at each
    /// extension (overrides hybrid.max_expansions; deterministic, unlike a time allowance).
    /// 5000..200000: lower = quicker extension of hard pieces.
    std::size_t piece_expansions = 25000;
    /// [0.1 m] a piece's first search keeps, as a hard clearance, the berth its stretch of path
    /// kept (up to hybrid.proximity_m) less this margin, when that exceeds the clearance by more
    /// than the margin; a short search (piece_expansions / 4), then the normal one. 0.05..0.5 m.
    double hard_berth_margin_m = 0.1;
    /// [4 s] wall-clock budget of all Hybrid A* searches of a route (a safety net: the
    /// expansion caps above normally end a search first); no search starts once it is used up.
    /// Planner::plan overrides it with what is left of the query's time limit when the stage
    /// starts (half of that for a trail route, whose fallback is the direct route), so the 4 s
    /// default only holds for direct calls of make_drivable. The stage uses at least
    /// min_time_limit_s.
    double time_limit_s = 4.0;
    /// [2 s] the stage's budget is max(time_limit_s, this): a global route found when the query's
    /// time limit is (nearly) used up — its leg searches ran long — still gets its corners solved,
    /// the expansion caps bounding the searches, instead of failing every piece at once with
    /// "time limit of the drivable stage reached". 0 = no floor. 0..10 s.
    double min_time_limit_s = 2.0;
    /// [2 s] wall-clock cap of one Hybrid A* search (hybrid.time_limit_s of each search is
    /// min(this, what is left of time_limit_s)); a search stopped by it fails the piece's try
    /// like the expansion cap. 0.5..10 s: lower = a hard piece is extended sooner; results
    /// depend on the machine's speed only when a search reaches this cap.
    double search_time_limit_s = 2.0;
    /// [60 m] smoothing works on chunks of about this length: presmooth cuts an off-road run into
    /// equal chunks of at most this length, the smoothing after the pieces ends a chunk at the
    /// first point at or past it. 20..150 m.
    double smooth_chunk_m = 60.0;
    double heading_tolerance_rad = 0.017;  ///< [1 deg] end bearings closer than this need no piece
};

/// What the drivable stage did, for the metrics. When the route after the optional smoothing
/// breaks the curvature bound and is assembled again without it, the stats are those of the
/// route returned: the smoothing counts leave that smoothing out (the times include it).
struct DrivableStats {
    /// pieces handed to Hybrid A* (a piece tried again after an extension counts again)
    int pieces = 0;
    int hybrid_pieces = 0;                         ///< solved pieces in the route
    double hybrid_length_m = 0.0;                  ///< total length of their Hybrid A* paths
    int regrowths = 0;                             ///< slice regrowths of all tries
    int extensions = 0;                            ///< pieces extended along the path after failing
    std::vector<std::pair<int, int>> slice_cells;  ///< width x height of each final slice
    int fillets = 0;                               ///< fillet arcs in the route
    int smoothed_stretches = 0;  ///< chunks replaced by their smoothed version (both smoothings)
    int smoothing_rejected = 0;  ///< chunks smoothed but not accepted
    double corner_s = 0.0;       ///< placing pieces and fillets (all rounds)
    double hybrid_s = 0.0;       ///< solving pieces (all rounds)
    double smoothing_s = 0.0;    ///< presmoothing, assembly and the smoothing after the pieces
};

struct DrivableResult {
    bool ok = false;
    std::string error;  ///< where and why, when not ok
    route::Route route;
    DrivableStats stats;
};

/// Makes `global` drivable for the vehicle. Headings are planning-frame angles (radians, CCW from
/// +x); when given, the route starts/ends with them. `grid` is the clearance grid of `map` for
/// vehicle.clearance_m(). A vehicle that turns on the spot (rho_min = 0) keeps the polyline: its
/// corners are stops to turn, and the route says so (segment kind offroad/trail unchanged).
DrivableResult make_drivable(const route::Route& global, const map::IntermediateMap& map,
                             const search::OccupancyGrid& grid,
                             std::optional<double> start_heading_rad,
                             std::optional<double> goal_heading_rad, const DrivableParams& params);

}  // namespace offroad::planner
