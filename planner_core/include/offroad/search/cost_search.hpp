#pragma once
// cost_search: the cheapest 8-connected path on an OccupancyGrid under a terrain::TravelCost (the
// ground class of every cell and the grade between cell centres by the terrain's elevations) —
// A* with a coarse-to-fine lower bound (CostField), used for off-road legs when the cost is not
// uniform (JPS keeps the uniform case).
//
// The heuristic (the choice, and why): h(c) = max(octile(c, goal) x cell x m_min, H(block(c))).
// m_min is the least per-metre cost of any off-road class; H is a Dijkstra from the goal on the
// grid of blocks of B x B cells (CostField, B = 16 in the planner): a block's m is the least
// per-metre cost of the classes of its free cells (no free cell: the block is not a node), M(X)
// the least m over X and its 8 neighbours, a step from block X to an 8-neighbour costs
// B x cell x M(X), and the blocks within one block of the goal's cost 0. H is admissible: cut
// any path from c into pieces that each end when the path is first B cells (max-norm) from the
// piece's first cell p_j; every cell of a piece lies in the 3 x 3 blocks round block(p_j), so the
// piece costs at least B x cell x M(block(p_j)); consecutive blocks(p_j) are 8-neighbours, and the
// last one lies within one block of the goal's. Grade only slows (factor <= 1), so minima over
// classes bound it too. H is not consistent (it drops by up to B x cell x M at block borders), so
// the search reopens closed cells when it finds them cheaper: it stays optimal. The coarse
// Dijkstra is run to the start's block and on up to twice its value; blocks left unsettled get
// the last value settled (still a lower bound); blocks it cannot reach at all get none: no path
// passes them (pruned). H is kept in the workspace for the next search to the same goal.
// Measured (bench/cost_search_bench.cpp, offroad-cost-search-bench 20: 87 M cells at 0.5 m,
// forest/scrub/wetland blobs of 20-100 m, 1-3 km queries, on this 2-core machine while other
// builds ran, ~25 % of a core): every block size (8, 16, 32) and plain octile hit the default
// 10 s limit on most queries after 1.1-3.4 M expansions: optimal A* must expand the whole
// ellipse of cells with f < C*, and these bounds do not shrink it much on blob maps. Hence
// corridor_cost_search (below), the planner's default until guided_cost_search. Measured the same
// way (that map is 48 % blocked after inflation, a near-percolating maze; 20 queries; exact
// finished 9 within 10 s): radius 4: median 0.41 s, p95 0.93 s, no fallback, cost / exact
// median 1.145, max 1.35; radius 8: median 0.57 s, p95 1.21 s, ratio median 1.010, max 1.29; radius
// 2: 8 of 20 fell back to JPS. epsilon 1.2 made it slower (median 5.8 s: the inflated, inconsistent
// bound dives into dead ends and reopens), so epsilon stays 1. Uniform maps (no ground classes, no
// DEM) never use either: JPS keeps today's speed there. guided_cost_search (below, the planner's
// default since): on Swellendam (85 M cells at 0.5 m, DEM, synthetic land cover, 100 pairs:
// bench/terrain_bench.sh's landcover part, machine load ~5 on 2 cores): whole query median 0.54 s,
// p95 1.95 s (corridor_cost_search: 2.0 s, 10 s; with the galloping string pulling of
// planner/shortcut.cpp and a quiet machine since: 0.19 s, 0.45 s), expansions median 0.22 M (2.2
// M), 97 routed (91; none lost), ETA / corridor's median 0.946, max 1.25 (10 pairs above 1.01: the
// legs price trail and road cells as open ground, so paths of equal search cost differ in how much
// road they happen to follow). On the bench's near-percolating maze (48 % blocked) the narrow
// corridor rarely holds a path (blocks are joined whose free cells are not connected inside): 20
// queries, stages 0/13/7/0, median 0.48 s, p95 2.2 s.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "offroad/map/intermediate_map.hpp"
#include "offroad/search/grid_search.hpp"
#include "offroad/search/occupancy.hpp"
#include "offroad/terrain/travel_cost.hpp"

namespace offroad::search {

/// The class an off-road leg pays for on a cell: its ground (free = open ground, forest, ...);
/// trail and road cells are paid as open ground (the network is routed on its own graph).
constexpr map::CellClass leg_class(map::CellClass c) {
    return (c == map::CellClass::trail || c == map::CellClass::road) ? map::CellClass::free : c;
}

/// Per-block summary of a clearance grid and its map for the cost searches' coarse graphs: for
/// each block of block_cells x block_cells cells, the set of cell classes (bit per CellClass) of
/// its cells that are free in the grid (cost_search's admissible bound), the share of its free
/// cells on each leg class (guided_cost_search's representative cost), which neighbouring
/// blocks its free cells touch by a legal step (joined) and its regions — the connected parts of
/// its free cells — with their adjacency (guided_cost_search's graph): 14 bytes a block, 8
/// bytes a region plus 4 a neighbour, and 2 bytes a cell in blocks of more than one region.
/// Built once per grid (one pass over it), or updated from the field before an edit (updated:
/// the edited blocks recounted and relabelled, the adjacency found again); immutable. Valid for
/// the grid it was built from and, for cost_search's bound (not the adjacency nor the regions),
/// any grid whose free cells are a subset.
class CostField {
  public:
    /// Leg classes counted per block: open ground (free, trail, road), the 7 other ground
    /// classes and ford.
    static constexpr int kLegSlots = 9;
    /// The slot of a cell class (-1: a blocked class).
    static constexpr int leg_slot(map::CellClass c) {
        const map::CellClass l = leg_class(c);
        if (l == map::CellClass::ford) return 8;
        const int v = static_cast<int>(l);
        return v == 0 ? 0 : (v >= 8 && v <= 14 ? v - 7 : -1);
    }

    /// Throws std::invalid_argument when map and grid differ in size or block_cells is not in
    /// 2..64 (a block row of the region labelling is one 64-bit word).
    CostField(const OccupancyGrid& grid, const map::IntermediateMap& map, int block_cells = 8);
    /// The field CostField(grid, map, old.block_cells()) would give (with a new serial), from
    /// `old`, the field of old_grid on the map before its cells changed only inside the cell
    /// window [c0, c1) x [r0, r1): only the blocks that window or a difference between old_grid
    /// and grid touches are recounted (their links and their neighbours' too). Equal to the full
    /// build (tests check it on random edits). Throws std::invalid_argument on differing sizes.
    static CostField updated(const CostField& old, const OccupancyGrid& old_grid,
                             const OccupancyGrid& grid, const map::IntermediateMap& map, int c0,
                             int r0, int c1, int r1);

    const map::IntermediateMap& map() const { return *map_; }
    /// A number no other CostField of this process has (1, 2, ... in construction order): what
    /// a SearchWorkspace keys its memos of this field by, so a field built after an edit never
    /// meets the memo of an older one, even at the same address.
    std::uint64_t serial() const { return serial_; }
    int block_cells() const { return block_; }
    int blocks_x() const { return bx_; }
    int blocks_y() const { return by_; }
    /// Bit c set when a cell of class c in block (bx, by) is free in the grid.
    std::uint32_t classes(int bx, int by) const { return masks_[at(bx, by)]; }
    /// The share of block (bx, by)'s cells that are free and of leg slot `slot`, in 1/255 of
    /// the block's area (rounded up: a class present has at least 1).
    std::uint8_t share(int bx, int by, int slot) const {
        return shares_[at(bx, by) * kLegSlots + static_cast<std::size_t>(slot)];
    }
    /// Whether free cells of block (bx, by) and of its neighbour (bx + dx, by + dy) (dx, dy in
    /// -1..1, not both 0) are joined by a legal 8-connected step (no corner cutting). Every
    /// grid path between cells of the two blocks that crosses their common border or corner
    /// directly takes such a step, so the block graph connects every pair of blocks the grid
    /// connects (the converse may fail: a block's free cells need not be connected inside it).
    /// False when either block is off the grid.
    bool joined(int bx, int by, int dx, int dy) const;
    /// The union of every block's classes: the classes of the grid's free cells.
    std::uint32_t all_classes() const { return all_; }

    /// Regions: the connected parts of each block's free cells (4-connected, which is the same
    /// as joined by legal 8-connected steps: a diagonal step needs both corner cells free),
    /// numbered 0 .. region_count() - 1 block by block in row-major block order. Two regions
    /// of neighbouring blocks (8-neighbours) are adjacent when a legal step joins a cell of one
    /// to a cell of the other. So a chain of adjacent regions always holds a grid path between
    /// any cell of its first and any cell of its last region (guided_cost_search's corridor
    /// relies on it), and the region graph joins exactly the cells the grid joins.
    std::uint32_t region_count() const { return static_cast<std::uint32_t>(region_block_.size()); }
    /// The regions of block (bx, by) are first_region .. first_region + regions - 1.
    std::uint32_t first_region(int bx, int by) const { return region_first_[at(bx, by)]; }
    std::uint32_t regions(int bx, int by) const {
        return region_first_[at(bx, by) + 1] - region_first_[at(bx, by)];
    }
    /// The region of cell (x, y), a cell free in the grid the field was built from (of another
    /// cell: kNoRegion, or its block's only region when the block has one).
    std::uint32_t region_of(int x, int y) const;
    static constexpr std::uint32_t kNoRegion = 0xFFFFFFFFU;
    /// The block (index bx + by x blocks_x) of region r.
    std::uint32_t region_block(std::uint32_t r) const { return region_block_[r]; }
    /// The regions adjacent to r (each once, ascending).
    const std::uint32_t* adjacent_begin(std::uint32_t r) const {
        return adjacent_.data() + adjacent_first_[r];
    }
    const std::uint32_t* adjacent_end(std::uint32_t r) const {
        return adjacent_.data() + adjacent_first_[r + 1];
    }
    /// Beside each adjacent region (same order), where its block lies from r's: (dy + 1) x 3 +
    /// dx + 1 for the block offset (dx, dy).
    const std::uint8_t* adjacent_dirs(std::uint32_t r) const {
        return adjacent_dir_.data() + adjacent_first_[r];
    }

    std::size_t memory_bytes() const {
        return masks_.size() * sizeof(std::uint32_t) + shares_.size() + links_.size() +
               (region_first_.size() + label_at_.size() + region_block_.size() +
                adjacent_first_.size() + adjacent_.size()) *
                   sizeof(std::uint32_t) +
               labels_.size() * sizeof(std::uint16_t) + adjacent_dir_.size();
    }

  private:
    std::size_t at(int bx, int by) const {
        return static_cast<std::size_t>(by) * static_cast<std::size_t>(bx_) +
               static_cast<std::size_t>(bx);
    }
    /// Recounts the classes and shares of blocks [bx0, bx1) x [by0, by1).
    void fill_blocks(const OccupancyGrid& grid, int bx0, int by0, int bx1, int by1);
    /// Recomputes the link bits of blocks [bx0, bx1) x [by0, by1).
    void build_links(const OccupancyGrid& grid, int bx0, int by0, int bx1, int by1);
    /// Labels the regions of every block (keeping the labels of blocks outside [bx0, bx1) x
    /// [by0, by1) from the field's current ones), then numbers them and finds their adjacency.
    void build_regions(const OccupancyGrid& grid, int bx0, int by0, int bx1, int by1);
    /// Finds the regions' adjacency (the labels and numbering made).
    void build_adjacency(const OccupancyGrid& grid);
    /// The local region of cell (x, y) in its block (kBlockedLabel: not free).
    std::uint16_t local_label(int x, int y) const;
    static constexpr std::uint16_t kBlockedLabel = 0xFFFF;

  public:
    /// Same blocks, classes, shares, links and regions (the serial and the map aside).
    bool same_blocks(const CostField& o) const;

  private:
    const map::IntermediateMap* map_;
    int block_ = 16;
    int bx_ = 0;
    int by_ = 0;
    std::vector<std::uint32_t> masks_;
    std::vector<std::uint8_t> shares_;  ///< kLegSlots per block
    /// Per block: bit 0 joined east, 1 south, 2 south-east, 3 south-west (the other four are the
    /// neighbours' bits).
    std::vector<std::uint8_t> links_;
    std::uint32_t all_ = 0;
    std::uint64_t serial_ = 0;
    /// Per block and one more: the first region of the block (the last entry: the count).
    std::vector<std::uint32_t> region_first_;
    /// Per block: the offset of its block_cells^2 local labels in labels_, or kNoLabels when it
    /// has at most one region (its free cells are all region first_region).
    std::vector<std::uint32_t> label_at_;
    std::vector<std::uint16_t> labels_;
    std::vector<std::uint32_t> region_block_;    ///< per region
    std::vector<std::uint32_t> adjacent_first_;  ///< per region and one more: into adjacent_
    std::vector<std::uint32_t> adjacent_;
    std::vector<std::uint8_t> adjacent_dir_;  ///< beside adjacent_
    int shift_ = -1;  ///< log2(block_) when block_ is a power of two, else -1
    static constexpr std::uint32_t kNoLabels = 0xFFFFFFFFU;
};

/// Outcome of cost_search: SearchResult (path, its octile length in cells, expansions) and the
/// path's cost in TravelCost units (seconds for the time objective).
struct CostSearchResult : SearchResult {
    double cost = 0.0;
    /// corridor_cost_search: the corridor's radius in blocks of the search that found the path
    /// (0: exact search, or the fallback).
    int corridor_radius_blocks = 0;
    /// corridor_cost_search: no corridor held a path, so the path (if any) is JPS's shortest one,
    /// priced by step_cost: valid, not the cheapest.
    bool shortest_fallback = false;
    /// guided_cost_search: which stage found the path (or gave up last): 0 the guided search in
    /// the narrow corridor, 1 in the wider one, 2 corridor_cost_search (3: its JPS fallback);
    /// corridor_cost_search: its corridor attempt (0, 1) that ended the search.
    int stage = 0;
};

/// How corridor_cost_search bounds its work (see there).
struct CorridorOptions {
    int radius_blocks = 4;  ///< blocks (max-norm) round the coarse path; doubled once on failure
    /// The heuristic's inflation (>= 1): the path costs at most epsilon x the corridor's optimum.
    double epsilon = 1.0;
    /// The coarse Dijkstra stops once every block with H <= (1 + coarse_margin) x H(start's
    /// block) is settled (blocks beyond get the last value: still a lower bound).
    double coarse_margin = 0.25;
};

/// Cost of the 8-connected step from cell a to its neighbour b: half the step's length on each
/// cell's leg_class at its per-metre cost, divided by the grade factor of the rise between the
/// cell centres (time objective with a terrain; no factor where an elevation is unknown).
double step_cost(const map::IntermediateMap& map, const terrain::TravelCost& cost, Cell a, Cell b);
/// Sum of step_cost along a cell path (consecutive cells 8-neighbours).
double path_cost(const map::IntermediateMap& map, const terrain::TravelCost& cost,
                 const std::vector<Cell>& path);
/// Cost of the straight segment a-b (grid coordinates) sampled in steps of at most half a cell:
/// each step TravelCost::step on the leg_class of the cell under its midpoint. Used to compare a
/// shortcut with the stretch it replaces.
double segment_cost(const map::IntermediateMap& map, const terrain::TravelCost& cost,
                    const geo::XY& a, const geo::XY& b);

/// How cost_search bounds its coarse heuristic's work (see there).
struct ExactOptions {
    /// [1.0] 0..10: the coarse Dijkstra settles every block with H <= (1 + coarse_margin) x
    /// H(start's block) before the A* starts (blocks beyond get the last value: a lower bound).
    double coarse_margin = 1.0;
};

/// A* from start to goal on grid's free cells (8-connected, no corner cutting) minimising
/// step_cost, with the heuristic above from `field` (built from this grid or one whose free cells
/// include this grid's). Optimal (admissible heuristic, closed cells reopened) and deterministic
/// (ties in f go to the larger g, then to the lower cell index). Statuses as astar's;
/// limits.max_cost_cells bounds the *cost* (TravelCost units): no path costing more is wanted.
/// The workspace keeps its tables and the last goal's coarse heuristic for the next call.
CostSearchResult cost_search(const OccupancyGrid& grid, const CostField& field,
                             const terrain::TravelCost& cost, Cell start, Cell goal,
                             SearchWorkspace& workspace, const SearchLimits& limits = {},
                             const ExactOptions& options = {});

/// Coarse-to-fine search of a cheap path, for planning-size maps where cost_search is too slow:
/// (1) the coarse Dijkstra of cost_search's heuristic, from the goal, bounded by
/// options.coarse_margin; descending its H from the start's block gives the coarse optimal block
/// path; (2) A* like cost_search's (same heuristic times options.epsilon, closed cells reopened)
/// on the cells of the corridor only: the blocks within radius_blocks (max-norm) of the coarse
/// path; (3) when the corridor holds no path (a gap the blocks do not see), once more with twice
/// the radius, then JPS's shortest path priced by step_cost (shortest_fallback set).
/// Bound: a path found in a corridor costs at most epsilon x the cheapest path inside that
/// corridor; against the cheapest path anywhere there is no proven bound (it may leave the
/// corridor) — bench/cost_search_bench.cpp measures the ratio. Deterministic; statuses and
/// limits as cost_search (max_cost_cells bounds the cost, also of the fallback's path).
CostSearchResult corridor_cost_search(const OccupancyGrid& grid, const CostField& field,
                                      const terrain::TravelCost& cost, Cell start, Cell goal,
                                      SearchWorkspace& workspace, const SearchLimits& limits = {},
                                      const CorridorOptions& options = {});

/// How guided_cost_search bounds its work (see there).
struct GuidedOptions {
    int radius_blocks = 2;  ///< blocks (max-norm) round the coarse path; doubled once on failure
    /// The coarse A* stops once every region with key (H + the bound from the start) <= (1 +
    /// coarse_margin) x H(start's region) is settled (an open region's H is its tentative one,
    /// an unseen region's a lower bound from the last key settled). [0.05] 0..1: the same
    /// costs at 0.02, 0.05, 0.1 and 0.25 on the patchwork maps and the bench pairs; the coarse
    /// A* settles the ellipse round the coarse path, so less is faster.
    double coarse_margin = 0.05;
    /// [1.1] 0.5..2: weight of the coarse cost-to-go in the heuristic (> 0); below 1 the
    /// search expands more and follows the coarse estimate less blindly, above 1 it goes
    /// straighter for the goal. Measured with the crossing rates and blocks of 8 (the test
    /// GuidedCostSearch.WithinOnePercent…): 1.0 and 1.1 give the same costs within 0.3 %,
    /// 1.1 with 3 to 10 times fewer fine expansions.
    double heuristic_weight = 1.1;
    /// Where a block has no crossing along an axis (its free cells do not span it), its rate
    /// there is its representative per-metre cost: its cheapest free class's plus blend x (the
    /// area-weighted mean over its free cells' classes minus that), blend in [0, 1].
    double blend = 1.0;
    /// [256] 4..4096: straightening replaces stretches of the found path of up to this many
    /// steps (halved down to 4 where a stretch does not take it) by the canonical octile path
    /// between their ends, where that is legal and not costlier (fewer turns for string pulling).
    std::size_t straighten_window_steps = 256;
    CorridorOptions fallback = {};  ///< stage 2: corridor_cost_search's options
    /// [true] false: no stages 2 and 3 — no_path when neither guided corridor holds a path.
    /// The planner's comfort re-search uses it: it searches a grid with fewer free cells than
    /// the field's (whose regions may join what that grid does not), and a failed comfort
    /// search only keeps the path at the required clearance.
    bool fallback_stages = true;
    /// [null] The grid the field was built from, when the grid searched is another one with
    /// fewer free cells (the planner's comfort re-search on the search grid's field): the
    /// coarse graph's crossing rates are then read on it, so both searches share one coarse
    /// graph and its A* (null: read on the grid searched). A view; it must outlive the call.
    const OccupancyGrid* field_grid = nullptr;
};

/// Every knob of the cost searches in one place, each with its default: the block size of the
/// CostField the planner builds and the options of the three searches (guided.fallback is the
/// corridor search's). LegPricing carries one; the planner runs guided_cost_search with it.
struct CostSearchOptions {
    /// [8] 2..64: the side of a CostField block in cells (the coarse graphs' node; the planner
    /// builds its fields at this default, cached with the clearance grid). Measured (issue 28,
    /// guided search against the exact optimum on 2000 x 2000 cell patchwork maps, the test
    /// GuidedCostSearch.WithinOnePercent…): blocks of 8 median 0.3 %, worst 2.5 %; of 10 and
    /// 12 median 0.9 %, worst 4.7 and 6.4 %; of 16 median 1.7 %, worst 5.6 % (a block's
    /// crossing rates misprice a track that clips it, the more so the larger the block).
    int block_cells = 8;
    ExactOptions exact;    ///< cost_search (LegPricing::exact)
    GuidedOptions guided;  ///< guided_cost_search, the default for legs
};

/// Hierarchical search of a cheap path for planning-size maps (the planner's default for
/// non-uniform legs): (1) an A* from the goal's region towards the start's on the graph of the
/// CostField's regions (the connected parts of each block's free cells; two regions of
/// neighbouring blocks are joined when a legal step joins their cells), a coarse step costing the
/// distance between the block centres times the mean of the two blocks' crossing rates along it
/// (per metre, the cheapest way across the block's cells free in the grid east-west or
/// north-south, a diagonal step the lesser; GuidedOptions::blend where none; and the grade
/// between the centres), its bound the distance to the start's block times the least class cost
/// of any block (consistent: the cost-to-go of every settled region is its exact coarse
/// distance), settling the start's region and then every region whose key is up to (1 +
/// coarse_margin) x the start's cost-to-go (the ellipse round the coarse path, where a Dijkstra
/// settled the whole disc), gives a cost-to-go H per region and, descending it, the coarse path;
/// (2) A* on the cells of the blocks within radius_blocks of the coarse path's blocks,
/// heuristic max(octile x cell x m_min, heuristic_weight x H interpolated bilinearly between
/// the centres of the cell's block and of the neighbouring blocks' regions adjacent to the
/// cell's), closed cells not reopened; (3) when that corridor holds no path, once more with
/// twice the radius; (4) then corridor_cost_search with options.fallback (its own wider retry
/// and JPS fallback), unless options.fallback_stages is off. On the grid the field was built
/// from, the coarse path's regions form a chain of adjacent connected parts, so the corridor
/// always holds a path and stage 0 finds one (unless limits.max_cost_cells prunes it): the
/// later stages serve a grid with fewer free cells than the field's (where the regions may join
/// what that grid does not). The region graph joins exactly the cells the grid joins, so a
/// start whose region it cannot join to the goal's is no_path at once.
/// Guaranteed: a found path is a legal 8-connected path of cells free in the grid, its cost is
/// exactly path_cost of its cells, the result is deterministic, and no_path is only returned when
/// no path exists or every stage's path would exceed limits.max_cost_cells (pruned on the
/// admissible octile bound, never on H) — or, with fallback_stages off, when neither corridor
/// holds one. Not guaranteed: optimality — H is an estimate, not a bound, and cells are not
/// reopened; bench/cost_search_bench.cpp measures the loss against the exact optimum.
CostSearchResult guided_cost_search(const OccupancyGrid& grid, const CostField& field,
                                    const terrain::TravelCost& cost, Cell start, Cell goal,
                                    SearchWorkspace& workspace, const SearchLimits& limits = {},
                                    const GuidedOptions& options = {});

/// The blocks of guided_cost_search's coarse path from start's region to goal's (indices bx +
/// by x blocks_x); empty when the region graph does not join them (or start/goal are not free).
/// For tests and diagnostics.
std::vector<std::uint32_t> guided_block_path(const OccupancyGrid& grid, const CostField& field,
                                             const terrain::TravelCost& cost, Cell start, Cell goal,
                                             SearchWorkspace& workspace,
                                             const GuidedOptions& options = {});

/// The blocks (index bx + by x blocks_x) of corridor_cost_search's corridor of the given
/// radius for start and goal, in the order they were added; empty when the coarse graph does not
/// connect them (or start/goal are not free). For tests and diagnostics.
std::vector<std::uint32_t> cost_corridor(const OccupancyGrid& grid, const CostField& field,
                                         const terrain::TravelCost& cost, Cell start, Cell goal,
                                         int radius_blocks, SearchWorkspace& workspace,
                                         double coarse_margin = 0.25);

}  // namespace offroad::search
