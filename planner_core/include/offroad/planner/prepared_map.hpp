#pragma once
// PreparedMap: the per-map structures the Planner plans on — occupancy grids of one clearance
// rule, their narrow passages and cost fields, trail networks, wavefront rasters — built on demand
// from one MapBuilder, keyed by the map's generation (MapBuilder::revision()) and the inputs each
// depends on, never by addresses; with the pool of search workspaces of that generation.

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <vector>

#include "offroad/collision/passages.hpp"
#include "offroad/common/stats.hpp"
#include "offroad/map/map_builder.hpp"
#include "offroad/search/components.hpp"
#include "offroad/search/cost_search.hpp"
#include "offroad/search/grid_search.hpp"
#include "offroad/search/occupancy.hpp"
#include "offroad/trails/network.hpp"
#include "offroad/trails/router.hpp"

namespace offroad::planner {

/// What one try needs built: the inputs its structures depend on.
struct PrepareRequest {
    double clearance_m = 0.0;          ///< the search grid's clearance
    double comfort_clearance_m = 0.0;  ///< a comfort grid when above clearance_m
    bool grid_only = false;            ///< the clearance grid alone (the ground check's)
    bool cost_field = false;           ///< the search grid's CostField (non-uniform cost)
    int field_block_cells = 8;         ///< its block side, cells
    /// The comfort grid's CostField's block side, cells (coarser: its field only serves the
    /// comfort re-search where the search grid's field misses, and a finer one costs memory).
    int comfort_field_block_cells = 16;
    bool trails = false;  ///< the trail network at clearance_m
    trails::NetworkParams network;
    int wavefront_downsample = 0;  ///< > 0: also its wavefront raster of this factor
};

/// What one try plans on: shared, read-only structures of one generation, kept alive for the try
/// by these pointers whatever the PreparedMap evicts or rebuilds meanwhile.
struct PreparedTry {
    std::uint64_t generation = 0;  ///< the map's generation they were built from
    std::shared_ptr<const search::OccupancyGrid> grid;
    std::shared_ptr<const collision::PassageSet> passages;  ///< of grid
    /// The connected parts of passages' search grid (not with grid_only).
    std::shared_ptr<const search::GridComponents> parts;
    /// The connected parts of grid with steep ground passable (free, steep, or traversable with
    /// a steep cell within the clearance + 1 cell: blocked, maybe, only by the steep ground's
    /// clearance), built on the first call (concurrent calls wait) and kept with the grid: what
    /// tells "only the slope separates them" without a flood fill. Not with grid_only.
    std::function<std::shared_ptr<const search::GridComponents>()> steep_free_parts;
    std::shared_ptr<const search::OccupancyGrid> comfort;  ///< null: comfort clearance off
    std::shared_ptr<const search::CostField> field;        ///< null: not requested
    /// The comfort grid's CostField (with field and comfort; null otherwise): its regions are
    /// the comfort grid's, so a comfort search's coarse path is one that grid holds.
    std::shared_ptr<const search::CostField> comfort_field;
    /// The connected parts of the comfort grid (with comfort_field).
    std::shared_ptr<const search::GridComponents> comfort_parts;
    std::shared_ptr<const trails::TrailNetwork> network;  ///< null: without trails
    std::shared_ptr<const trails::WavefrontRouter> wavefront;
    /// The grid network and wavefront were built on (an equal one of grid's clearance; kept
    /// alive with them).
    std::shared_ptr<const search::OccupancyGrid> network_grid;
};

/// The structures of one clearance rule on one MapBuilder's map. Thread-safe: acquire,
/// lease and memory_bytes may be called from several threads at once. A look-up holds the
/// internal lock only to find or reserve an entry; the build itself runs outside it (a call that
/// needs an entry another call is building waits for that build; calls that need built entries
/// do not wait). Every entry is of one generation: when the builder's revision has changed, the
/// next acquire replaces every entry and drops every idle workspace of the old one (so no
/// workspace memo outlives the generation it was made for). Where only area edits separate the
/// two generations (MapBuilder::changed_since), the new grids and cost fields are made from the
/// old ones with only the edited window recomputed (OccupancyGrid::updated, CostField::updated);
/// while the ways are the same (MapBuilder::features_serial), a new network re-checks the old
/// one's noded lines on the new grid; passages and wavefront rasters are built again. Old
/// structures are never changed (copy-on-write): queries holding them keep a consistent set.
/// The MapBuilder must not change while a call runs.
class PreparedMap {
  public:
    /// ground: the ground rule's structures (timings under the "ground_..." keys).
    PreparedMap(const map::MapBuilder& builder, search::CellDistance rule, bool ground);
    ~PreparedMap();
    PreparedMap(const PreparedMap&) = delete;
    PreparedMap& operator=(const PreparedMap&) = delete;

    /// The structures of request r at the builder's current generation, from the cache or built
    /// now (each build's time added to times under its TimeKey). cancel: polled by the grid and
    /// passage builds; when set, throws common::Cancelled (nothing half-built is kept).
    PreparedTry acquire(const PrepareRequest& r, common::StageTimes* times,
                        const std::atomic<bool>* cancel);

    /// A search workspace for one try on structures of `generation`, from the idle pool or new;
    /// back to the pool when the lease ends unless the generation has changed meanwhile.
    class Lease {
      public:
        Lease(PreparedMap& owner, std::uint64_t generation);
        ~Lease();
        Lease(const Lease&) = delete;
        Lease& operator=(const Lease&) = delete;
        search::SearchWorkspace& get() { return *ws_; }

      private:
        PreparedMap& owner_;
        std::uint64_t generation_;
        std::unique_ptr<search::SearchWorkspace> ws_;
    };

    search::CellDistance rule() const { return rule_; }
    /// Bytes of the cached structures (with the previous generation's that new ones are still
    /// to be made from) and the idle workspaces.
    std::size_t memory_bytes() const;

    /// How many grids (clearance and comfort) and trail networks are kept; beyond that the least
    /// recently used is dropped (queries holding one keep theirs).
    static constexpr std::size_t kCachedGrids = 6;
    static constexpr std::size_t kCachedNetworks = 3;

  private:
    struct GridEntry;
    struct NetworkEntry;
    /// Drops everything of an older generation (lock held).
    void sync_generation();
    std::shared_ptr<GridEntry> grid_entry(std::unique_lock<std::mutex>& lock, double clearance_m,
                                          common::StageTimes* times,
                                          const std::atomic<bool>* cancel, bool comfort);
    /// The CostField of entry e in a role (0: of its passages' search grid `grid`, 1: of its
    /// own grid `grid`, as a comfort grid): built, or updated from the previous generation's.
    std::shared_ptr<const search::CostField> field_entry(
        std::unique_lock<std::mutex>& lock, GridEntry& e, int role,
        const std::shared_ptr<const search::OccupancyGrid>& grid, int block_cells,
        common::StageTimes* times, const std::atomic<bool>* cancel);
    std::shared_ptr<NetworkEntry> network_entry(std::unique_lock<std::mutex>& lock,
                                                const GridEntry& grid, const PrepareRequest& r,
                                                common::StageTimes* times);
    void evict();

    const map::MapBuilder& builder_;
    const search::CellDistance rule_;
    const bool ground_;
    mutable std::mutex mutex_;       ///< guards everything below
    std::condition_variable built_;  ///< notified whenever a build ends (or fails)
    std::uint64_t generation_ = UINT64_MAX;
    std::uint64_t features_serial_ = 0;  ///< the builder's features_serial() at generation_
    std::uint64_t tick_ = 0;
    std::vector<std::shared_ptr<GridEntry>> grids_;
    std::vector<std::shared_ptr<NetworkEntry>> networks_;
    std::vector<std::unique_ptr<search::SearchWorkspace>> idle_;
};

}  // namespace offroad::planner
