#pragma once
// LegSearcher: the search of one off-road leg on the planner's grids — the shortest 8-connected
// path at the required clearance (JPS or A*), the comfort path when it costs at most
// comfort_detour more — and its polyline, string-pulled and tightened. Also SearchBudget, the
// time one try's searches share, and the cell-path helpers the legs are built from.

#include <atomic>
#include <cstddef>
#include <vector>

#include "offroad/common/stats.hpp"
#include "offroad/geo/frame.hpp"
#include "offroad/planner/planner.hpp"
#include "offroad/search/components.hpp"
#include "offroad/search/cost_search.hpp"
#include "offroad/search/grid_search.hpp"
#include "offroad/search/occupancy.hpp"

namespace offroad::collision {
class PassageSet;
}

namespace offroad::planner {

/// The time one try's searches share: every search gets what is left of deadline_s on clock
/// (never less than zero) and the cancel flag. Not owned.
struct SearchBudget {
    const common::Stopwatch* clock = nullptr;
    double deadline_s = 0.0;
    const std::atomic<bool>* cancel = nullptr;

    /// Seconds left: max(0, deadline_s - clock's elapsed time).
    double left_s() const;
    search::SearchLimits limits() const;
};

/// How off-road legs are priced. Uniform (no field): the searcher's JPS/A* (shortest = cheapest)
/// and a leg costs per_cell x its length in cells. Otherwise (field and cost set):
/// guided_cost_search on the cost field with `options.guided`, whose last fallback is
/// corridor_cost_search (exact: the optimal cost_search with `options.exact`, too slow at
/// planning size), and string pulling takes only shortcuts that are not costlier.
struct LegPricing {
    /// Cost of one cell of length (uniform): the length objective's offroad factor, the time
    /// objective's cell x per_m(free).
    double per_cell = 1.0;
    const terrain::TravelCost* cost = nullptr;  ///< the query's cost (non-uniform)
    const search::CostField* field = nullptr;   ///< non-null: non-uniform, the cost searches
    /// The comfort grid's field and connected parts for the comfort re-search (see
    /// LegSearcher::search; null: none).
    const search::CostField* comfort_field = nullptr;
    const search::GridComponents* comfort_parts = nullptr;
    bool exact = false;                      ///< cost_search instead of the guided search
    search::CostSearchOptions options = {};  ///< the cost searches' knobs
};

/// An off-road search result and whether its path keeps the comfort clearance.
struct Leg {
    search::SearchResult r;
    /// The leg's cost in the objective's units (per_cell x length_cells, or cost_search's cost).
    double cost = 0.0;
    bool comfort = false;
    double optimum_cells = 0.0;  ///< length of the shortest path at the required clearance
    std::vector<search::Cell>
        plain_path;  ///< when comfort: the shortest path at the required clearance

    bool found() const { return r.status == search::SearchStatus::found; }
};

/// Searches off-road legs on one try's grids with the parameters' search method, comfort
/// clearance and string pulling. The grids, the workspace and the budget's clock must outlive it.
class LegSearcher {
  public:
    /// grid: at params.clearance_m; comfort: at params.comfort_clearance_m, or nullptr (off);
    /// cell_size_m: their cells' side; passages: grid's narrow passages, or nullptr (none): the
    /// searches then run on its search grid (a non-uniform pricing's field must be of that grid),
    /// the polylines take a passage's axis where a path goes through it, and string pulling stays
    /// on `grid` (so the axis is kept as it is). Throws std::invalid_argument when the grids differ
    /// in size, the cell size is not positive, the budget has no clock or the passages are of
    /// another grid.
    LegSearcher(const search::OccupancyGrid& grid, const search::OccupancyGrid* comfort,
                double cell_size_m, search::SearchWorkspace& workspace, const PlannerParams& params,
                SearchBudget budget, LegPricing pricing = {},
                const collision::PassageSet* passages = nullptr);

    /// The cheapest path from a to b on the (search) grid (uniform: the shortest); then, with a
    /// comfort grid, a path at the comfort clearance (escaping from a's and b's obstacle vicinity
    /// on the grid), taken when it costs at most comfort_detour more. A path through a passage
    /// that does not go through it end to end (PassageSet::polyline_through) is not found.
    Leg search(const search::Cell& a, const search::Cell& b);
    /// The leg as a polyline from exactly `from` to exactly `to` (grid coordinates, inside the
    /// path's first and last cells): its turning points, string-pulled and tightened when
    /// shortcut_legs (non-uniform: only shortcuts not costlier by search::segment_cost). A comfort
    /// leg is pulled on the comfort grid and kept when, as a polyline, it is at most
    /// comfort_detour longer (non-uniform: costlier) than the plain path's.
    std::vector<geo::XY> polyline(const Leg& leg, const geo::XY& from, const geo::XY& to) const;
    /// Expansions of every search so far.
    std::size_t expanded() const { return expanded_; }
    /// Non-uniform searches whose corridors held no path, so that JPS's shortest path was taken
    /// (CostSearchResult::shortest_fallback).
    std::size_t shortest_fallbacks() const { return fallbacks_; }
    /// Cells an escape from an end to the comfort grid may go (0 without a comfort grid).
    int escape_radius() const { return escape_radius_; }

  private:
    /// One search on g: the search grid on pricing's field, or the comfort grid (comfort) on
    /// `comfort_field` — the comfort grid's own (a guaranteed corridor), or null: the search
    /// grid's with the guided search's fallback stages off (its regions may join what the
    /// comfort grid does not: the fallbacks would search the same ground again for a path the
    /// bound then mostly refuses).
    search::SearchResult run(const search::OccupancyGrid& g, const search::Cell& a,
                             const search::Cell& b, const search::SearchLimits& l, double& cost,
                             bool comfort = false,
                             const search::CostField* comfort_field = nullptr);
    /// The comfort re-search from a to b under l (see search).
    search::SearchResult comfort_search(const search::Cell& a, const search::Cell& b,
                                        const search::SearchLimits& l, double& cost);
    /// The guided search's options; on_search_field: a comfort search on the search grid's
    /// field, whose coarse graph is then read on the search grid (the field's own).
    search::GuidedOptions guided(bool fallback_stages, bool on_search_field) const {
        search::GuidedOptions o = pricing_.options.guided;
        o.fallback_stages = o.fallback_stages && fallback_stages;
        if (on_search_field) o.field_grid = &grid_;
        return o;
    }
    bool uniform() const { return pricing_.field == nullptr; }
    double polyline_cost(const std::vector<geo::XY>& pts) const;
    std::vector<geo::XY> pull(const std::vector<search::Cell>& path, const search::OccupancyGrid& g,
                              const geo::XY& from, const geo::XY& to) const;

    const search::OccupancyGrid& grid_;  ///< the searches' (the passages' search grid)
    const search::OccupancyGrid& pull_;  ///< string pulling's: the clearance grid
    const search::OccupancyGrid* comfort_;
    const collision::PassageSet* passages_;
    search::SearchWorkspace& workspace_;
    SearchMethod method_;
    double comfort_detour_;
    bool shortcut_;
    int tighten_passes_;
    SearchBudget budget_;
    LegPricing pricing_;
    int escape_radius_ = 0;
    std::size_t expanded_ = 0;
    std::size_t fallbacks_ = 0;
};

/// The cell containing grid point g.
search::Cell cell_of(const geo::XY& g);
/// Octile length of a cell path (1 per straight step, sqrt 2 per diagonal one).
double path_cells(const std::vector<search::Cell>& path);
/// Shortest 8-connected path (no corner cutting) in `grid` from `from` to the nearest cell that
/// is free in `target`, within `radius` cells of it; {from} when it is free there already, empty
/// when `from` is blocked in `grid` or there is none in reach.
std::vector<search::Cell> escape_path(const search::OccupancyGrid& grid,
                                      const search::OccupancyGrid& target, const search::Cell& from,
                                      int radius);
/// A cell path as a polyline from exactly `from` (inside the path's first cell) to exactly `to`
/// (inside its last cell) through the path's turning points (cell centres); with passages, a
/// stretch through one is its axis (PassageSet::polyline_through; throws std::logic_error for a
/// path that does not go through it end to end, which LegSearcher::search never returns).
std::vector<geo::XY> leg_polyline(const std::vector<search::Cell>& path, const geo::XY& from,
                                  const geo::XY& to,
                                  const collision::PassageSet* passages = nullptr);

}  // namespace offroad::planner
