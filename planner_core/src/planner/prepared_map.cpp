#include "offroad/planner/prepared_map.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>
#include <optional>
#include <utility>

#include "offroad/common/error.hpp"
#include "offroad/planner/stages.hpp"

namespace offroad::planner {

namespace {

/// One structure built on demand: by the first call that needs it, outside the lock; the calls
/// that need it meanwhile wait for that build.
template <class T>
struct Lazy {
    std::shared_ptr<const T> value;
    bool building = false;
};

bool same_network(const trails::NetworkParams& a, const trails::NetworkParams& b) {
    return a.include_roads == b.include_roads && a.point_spacing_m == b.point_spacing_m &&
           a.junction_snap_m == b.junction_snap_m;
}

/// Slot's value, built now by make() with the lock released when it has none (lock held on
/// entry and on return). While another call builds it, waits, polling cancel every 20 ms
/// (common::Cancelled when set). A failed build (an exception) leaves the slot empty for the
/// next call and rethrows.
template <class T, class Make>
std::shared_ptr<const T> obtain(std::unique_lock<std::mutex>& lock, std::condition_variable& built,
                                Lazy<T>& slot, const std::atomic<bool>* cancel, Make&& make) {
    while (slot.building) {
        if (cancel != nullptr && cancel->load()) throw common::Cancelled();
        built.wait_for(lock, std::chrono::milliseconds(20));
    }
    if (slot.value) return slot.value;
    slot.building = true;
    lock.unlock();
    std::shared_ptr<const T> v;
    try {
        v = make();
    } catch (...) {
        lock.lock();
        slot.building = false;
        built.notify_all();
        throw;
    }
    lock.lock();
    slot.value = v;
    slot.building = false;
    built.notify_all();
    return v;
}

/// The grid with steep ground passable (PreparedTry::steep_free_parts): a cell is free when it
/// is free in grid, steep, or traversable with a steep cell within reach cells (max-norm).
search::OccupancyGrid steep_free_grid(const search::OccupancyGrid& grid,
                                      const map::IntermediateMap& m, int reach) {
    const int w = m.width();
    const int h = m.height();
    std::vector<std::uint8_t> blocked(static_cast<std::size_t>(w) * h, 1);
    // Steep cells within reach: per row, the columns within reach of a steep cell (a running
    // count), then per column over the rows within reach (counts added and removed row by row).
    const auto steep_near_in_row = [&](int y, std::vector<std::uint8_t>& out) {
        const auto steep = [&](int x) { return m.at(x, y) == map::CellClass::steep ? 1 : 0; };
        int n = 0;  // steep cells in [x - reach, x + reach]
        for (int x = 0; x < std::min(reach, w); ++x) n += steep(x);
        for (int x = 0; x < w; ++x) {
            if (x + reach < w) n += steep(x + reach);
            out[static_cast<std::size_t>(x)] = n > 0 ? 1 : 0;
            if (x - reach >= 0) n -= steep(x - reach);
        }
    };
    std::vector<std::vector<std::uint8_t>> rows(static_cast<std::size_t>(2 * reach + 1),
                                                std::vector<std::uint8_t>(w, 0));
    std::vector<int> count(static_cast<std::size_t>(w), 0);
    const auto ring = [&](int y) -> std::vector<std::uint8_t>& {
        return rows[static_cast<std::size_t>(((y % (2 * reach + 1)) + (2 * reach + 1)) %
                                             (2 * reach + 1))];
    };
    for (int y = 0; y < std::min(reach, h); ++y) {  // rows 0 .. reach - 1 enter first
        steep_near_in_row(y, ring(y));
        for (int x = 0; x < w; ++x) count[static_cast<std::size_t>(x)] += ring(y)[x];
    }
    for (int y = 0; y < h; ++y) {
        const int enter = y + reach;
        if (enter < h) {
            steep_near_in_row(enter, ring(enter));
            for (int x = 0; x < w; ++x) count[static_cast<std::size_t>(x)] += ring(enter)[x];
        }
        std::uint8_t* row = blocked.data() + static_cast<std::size_t>(y) * w;
        for (int x = 0; x < w; ++x) {
            const auto cls = m.at(x, y);
            const bool near = count[static_cast<std::size_t>(x)] > 0;
            if (grid.free(x, y) || cls == map::CellClass::steep ||
                (near && map::is_traversable(cls)))
                row[x] = 0;
        }
        const int leave = y - reach;
        if (leave >= 0)
            for (int x = 0; x < w; ++x) count[static_cast<std::size_t>(x)] -= ring(leave)[x];
    }
    return search::OccupancyGrid::from_cells(blocked, w, h);
}

/// Times f() into times under key k (of the ground rule's keys when ground).
template <class F>
auto timed(common::StageTimes* times, TimeKey k, bool ground, F&& f) {
    const common::Stopwatch sw;
    auto v = f();
    if (times != nullptr) times->add(time_key(k, ground), sw.elapsed_s());
    return v;
}

/// Drops the least recently used entries beyond `keep` (queries still holding them keep theirs).
template <class Entry>
void evict_beyond(std::vector<std::shared_ptr<Entry>>& entries, std::size_t keep) {
    while (entries.size() > keep) {
        const auto oldest =
            std::min_element(entries.begin(), entries.end(),
                             [](const std::shared_ptr<Entry>& x, const std::shared_ptr<Entry>& y) {
                                 return x->used < y->used;
                             });
        entries.erase(oldest);
    }
}

}  // namespace

/// The grid of one clearance, its narrow passages and its cost field (of one block size). An
/// entry made for a generation that only an area edit separates from the previous one keeps the
/// previous generation's structures (`from`) until its own are made from them (grid_update,
/// cost_field_update) instead of being built.
struct PreparedMap::GridEntry {
    double clearance_m = -1.0;
    struct Previous {
        map::CellWindow changed;  ///< the map cells that may differ since
        std::shared_ptr<const search::OccupancyGrid> grid;
        /// Per field role (field_entry: 0, 1): the grid the field was built on (the search grid,
        /// aliasing its PassageSet; or the entry's own grid) and the field.
        std::array<std::shared_ptr<const search::OccupancyGrid>, 2> field_grid;
        std::array<std::shared_ptr<const search::CostField>, 2> field;
    } from;
    Lazy<search::OccupancyGrid> grid;
    Lazy<collision::PassageSet> passages;    ///< of a query's search grid (not of comfort grids)
    Lazy<search::GridComponents> parts;      ///< of passages' search grid
    Lazy<search::GridComponents> own_parts;  ///< of grid itself (as a comfort grid)
    /// PreparedTry::steep_free_parts of grid, built on first use.
    struct OnceParts {
        std::once_flag once;
        std::shared_ptr<const search::GridComponents> value;
        std::atomic<bool> ready{false};  ///< value is set (memory_bytes reads it only then)
    };
    std::shared_ptr<OnceParts> steep_free = std::make_shared<OnceParts>();
    /// The cost fields per role (field_entry: 0, 1): of passages' search grid (a query's search
    /// grid) and of the grid itself (as a comfort grid); each with its block side (0: none yet).
    std::array<int, 2> field_block_cells{0, 0};
    std::array<std::shared_ptr<Lazy<search::CostField>>, 2> field;
    std::uint64_t used = 0;  ///< the tick when last handed out (least recently used goes)
};

/// One trail network at one clearance with its wavefront raster (of one downsampling factor).
struct PreparedMap::NetworkEntry {
    double clearance_m = -1.0;
    trails::NetworkParams params;
    std::shared_ptr<const search::OccupancyGrid> grid;  ///< the one it was built on, kept alive
    Lazy<trails::TrailNetwork> network;
    /// The previous generation's network (same ways, only the grid changed since): the new one
    /// reuses its noded lines (trail_network_update) instead of noding them again.
    std::shared_ptr<const trails::TrailNetwork> from;
    int downsample = 0;
    std::shared_ptr<Lazy<trails::WavefrontRouter>> wavefront;
    std::uint64_t used = 0;
};

PreparedMap::PreparedMap(const map::MapBuilder& builder, search::CellDistance rule, bool ground)
    : builder_(builder), rule_(rule), ground_(ground) {}
PreparedMap::~PreparedMap() = default;

void PreparedMap::sync_generation() {
    const std::uint64_t now = builder_.revision();
    if (generation_ == now) return;
    std::optional<map::CellWindow> changed;
    if (generation_ != UINT64_MAX) changed = builder_.changed_since(generation_);
    std::vector<std::shared_ptr<GridEntry>> next;
    if (changed) {  // only area edits since: the next grids and fields are updated from these
        for (const auto& e : grids_) {
            if (!e->grid.value) continue;  // never built (or still building): nothing to reuse
            auto n = std::make_shared<GridEntry>();
            n->clearance_m = e->clearance_m;
            n->used = e->used;
            n->from.changed = *changed;  // e's built structures are all of generation_
            n->from.grid = e->grid.value;
            if (e->field[0] && e->field[0]->value && e->passages.value) {
                n->from.field[0] = e->field[0]->value;
                n->from.field_grid[0] = std::shared_ptr<const search::OccupancyGrid>(
                    e->passages.value, &e->passages.value->search_grid());
            }
            if (e->field[1] && e->field[1]->value) {
                n->from.field[1] = e->field[1]->value;
                n->from.field_grid[1] = e->grid.value;
            }
            next.push_back(std::move(n));
        }
    }
    grids_ = std::move(next);  // builds still running keep their entries until they end
    std::vector<std::shared_ptr<NetworkEntry>> next_networks;
    // The same ways (whatever else changed): the networks' noded lines hold.
    if (generation_ != UINT64_MAX && builder_.features_serial() == features_serial_) {
        for (const auto& e : networks_) {
            if (!e->network.value) continue;
            auto n = std::make_shared<NetworkEntry>();
            n->clearance_m = e->clearance_m;
            n->params = e->params;
            n->from = e->network.value;
            n->used = e->used;
            next_networks.push_back(std::move(n));
        }
    }
    networks_ = std::move(next_networks);
    features_serial_ = builder_.features_serial();
    idle_.clear();  // no workspace (nor its memo) outlives its generation
    generation_ = now;
}

std::shared_ptr<PreparedMap::GridEntry> PreparedMap::grid_entry(std::unique_lock<std::mutex>& lock,
                                                                double clearance_m,
                                                                common::StageTimes* times,
                                                                const std::atomic<bool>* cancel,
                                                                bool comfort) {
    std::shared_ptr<GridEntry> e;
    for (const auto& g : grids_)
        if (g->clearance_m == clearance_m) e = g;
    if (!e) {
        e = std::make_shared<GridEntry>();
        e->clearance_m = clearance_m;
        grids_.push_back(e);
    }
    e->used = ++tick_;
    const auto from = e->from.grid;
    const map::CellWindow w = e->from.changed;
    obtain(lock, built_, e->grid, cancel, [&] {
        if (from)  // the previous generation's grid with the edited window recomputed
            return timed(times, TimeKey::grid_update, ground_, [&] {
                return std::make_shared<const search::OccupancyGrid>(search::OccupancyGrid::updated(
                    *from, builder_.map(), w.c0, w.r0, w.c1, w.r1, clearance_m, cancel, rule_));
            });
        return timed(
            times, comfort ? TimeKey::comfort_grid : TimeKey::clearance_grid, ground_, [&] {
                return std::make_shared<const search::OccupancyGrid>(
                    search::OccupancyGrid::from_map(builder_.map(), clearance_m, cancel, rule_));
            });
    });
    e->from.grid.reset();  // made: the old grid is not needed any more
    return e;
}

std::shared_ptr<const search::CostField> PreparedMap::field_entry(
    std::unique_lock<std::mutex>& lock, GridEntry& e, int role,
    const std::shared_ptr<const search::OccupancyGrid>& grid, int block_cells,
    common::StageTimes* times, const std::atomic<bool>* cancel) {
    const auto i = static_cast<std::size_t>(role);
    if (!e.field[i] || e.field_block_cells[i] != block_cells) {
        e.field[i] = std::make_shared<Lazy<search::CostField>>();
        e.field_block_cells[i] = block_cells;
    }
    const auto slot = e.field[i];  // kept while built, whatever replaces it meanwhile
    const auto old_field = e.from.field[i];
    const auto old_grid = e.from.field_grid[i];
    const map::CellWindow w = e.from.changed;
    const bool update = old_field && old_grid && old_field->block_cells() == block_cells;
    auto out = obtain(lock, built_, *slot, cancel, [&] {
        if (update)  // the previous field with the edited blocks recounted
            return timed(times, TimeKey::cost_field_update, ground_, [&] {
                return std::make_shared<const search::CostField>(search::CostField::updated(
                    *old_field, *old_grid, *grid, builder_.map(), w.c0, w.r0, w.c1, w.r1));
            });
        return timed(times, TimeKey::cost_field, ground_, [&] {
            return std::make_shared<const search::CostField>(*grid, builder_.map(), block_cells);
        });
    });
    e.from.field_grid[i].reset();
    e.from.field[i].reset();
    return out;
}

std::shared_ptr<PreparedMap::NetworkEntry> PreparedMap::network_entry(
    std::unique_lock<std::mutex>& lock, const GridEntry& grid, const PrepareRequest& r,
    common::StageTimes* times) {
    std::shared_ptr<NetworkEntry> n;
    for (const auto& e : networks_)
        if (e->clearance_m == r.clearance_m && same_network(e->params, r.network)) n = e;
    if (!n) {
        n = std::make_shared<NetworkEntry>();
        n->clearance_m = r.clearance_m;
        n->params = r.network;
        networks_.push_back(n);
    }
    if (!n->grid) n->grid = grid.grid.value;  // (an entry carried over from the last generation)
    n->used = ++tick_;
    const auto passages = grid.passages.value;
    const auto from = n->from;
    obtain(lock, built_, n->network, nullptr, [&] {
        if (from)
            return timed(times, TimeKey::trail_network_update, ground_, [&] {
                return std::make_shared<const trails::TrailNetwork>(*from, *n->grid,
                                                                    passages.get());
            });
        return timed(times, TimeKey::trail_network, ground_, [&] {
            return std::make_shared<const trails::TrailNetwork>(builder_, *n->grid, r.network,
                                                                passages.get());
        });
    });
    n->from.reset();
    if (r.wavefront_downsample > 0) {
        if (!n->wavefront || n->downsample != r.wavefront_downsample) {
            n->wavefront = std::make_shared<Lazy<trails::WavefrontRouter>>();
            n->downsample = r.wavefront_downsample;
        }
        const auto slot = n->wavefront;  // kept while built, whatever replaces it meanwhile
        obtain(lock, built_, *slot, nullptr, [&] {
            return timed(times, TimeKey::wavefront_raster, ground_, [&] {
                return std::make_shared<const trails::WavefrontRouter>(*n->network.value, *n->grid,
                                                                       r.wavefront_downsample);
            });
        });
    }
    return n;
}

PreparedTry PreparedMap::acquire(const PrepareRequest& r, common::StageTimes* times,
                                 const std::atomic<bool>* cancel) {
    std::unique_lock lock(mutex_);
    sync_generation();
    PreparedTry out;
    out.generation = generation_;
    const auto main = grid_entry(lock, r.clearance_m, times, cancel, false);
    out.grid = main->grid.value;
    if (!r.grid_only) {
        out.passages = obtain(lock, built_, main->passages, cancel, [&] {
            return timed(times, TimeKey::passages, ground_, [&] {
                return collision::PassageSet::find(builder_, out.grid, r.clearance_m, cancel);
            });
        });
        {
            const auto passages = out.passages;
            out.parts = obtain(lock, built_, main->parts, cancel, [&] {
                return timed(times, TimeKey::grid_parts, ground_, [&] {
                    return std::make_shared<const search::GridComponents>(passages->search_grid());
                });
            });
        }
        {
            const auto once = main->steep_free;
            const auto grid = out.grid;
            const map::IntermediateMap* m = &builder_.map();
            const int reach = static_cast<int>(std::ceil(r.clearance_m / m->cell_size_m())) + 1;
            out.steep_free_parts = [once, grid, m, reach] {
                std::call_once(once->once, [&] {
                    once->value = std::make_shared<const search::GridComponents>(
                        steep_free_grid(*grid, *m, reach));
                    once->ready.store(true, std::memory_order_release);
                });
                return once->value;
            };
        }
        if (r.comfort_clearance_m > r.clearance_m) {
            const auto comfort = grid_entry(lock, r.comfort_clearance_m, times, cancel, true);
            out.comfort = comfort->grid.value;
            if (r.cost_field) {
                out.comfort_field = field_entry(lock, *comfort, 1, out.comfort,
                                                r.comfort_field_block_cells, times, cancel);
                const auto grid = out.comfort;
                out.comfort_parts = obtain(lock, built_, comfort->own_parts, cancel, [&] {
                    return timed(times, TimeKey::grid_parts, ground_, [&] {
                        return std::make_shared<const search::GridComponents>(*grid);
                    });
                });
            }
        }
        if (r.cost_field)
            out.field = field_entry(lock, *main, 0,
                                    std::shared_ptr<const search::OccupancyGrid>(
                                        out.passages, &out.passages->search_grid()),
                                    r.field_block_cells, times, cancel);
        if (r.trails) {
            const auto n = network_entry(lock, *main, r, times);
            out.network = n->network.value;
            out.network_grid = n->grid;
            if (r.wavefront_downsample > 0) out.wavefront = n->wavefront->value;
        }
    }
    evict();
    return out;
}

void PreparedMap::evict() {
    evict_beyond(grids_, kCachedGrids);
    evict_beyond(networks_, kCachedNetworks);
}

std::size_t PreparedMap::memory_bytes() const {
    const std::lock_guard lock(mutex_);
    std::size_t b = 0;
    for (const auto& ws : idle_) b += ws->memory_bytes();
    for (const auto& e : grids_) {
        if (e->grid.value) b += e->grid.value->memory_bytes();
        if (e->passages.value) b += e->passages.value->memory_bytes();
        if (e->parts.value) b += e->parts.value->memory_bytes();
        if (e->own_parts.value) b += e->own_parts.value->memory_bytes();
        if (e->steep_free->ready.load(std::memory_order_acquire))
            b += e->steep_free->value->memory_bytes();
        for (const auto& f : e->field)
            if (f && f->value) b += f->value->memory_bytes();
        // The previous generation's, kept until this one's are made from them.
        if (e->from.grid) b += e->from.grid->memory_bytes();
        // The grids the old fields were built on, when not from.grid (field_grid[0]: its
        // PassageSet's search grid; the rest of that set is not counted).
        for (const auto& g : e->from.field_grid)
            if (g && g != e->from.grid) b += g->memory_bytes();
        for (const auto& f : e->from.field)
            if (f) b += f->memory_bytes();
    }
    for (const auto& e : networks_) {
        if (e->network.value) b += e->network.value->memory_bytes();
        if (e->wavefront && e->wavefront->value) b += e->wavefront->value->memory_bytes();
        if (e->from) b += e->from->memory_bytes();
    }
    return b;
}

PreparedMap::Lease::Lease(PreparedMap& owner, std::uint64_t generation)
    : owner_(owner), generation_(generation) {
    const std::lock_guard lock(owner_.mutex_);
    if (generation_ == owner_.generation_ && !owner_.idle_.empty()) {
        ws_ = std::move(owner_.idle_.back());
        owner_.idle_.pop_back();
    }
    if (!ws_) ws_ = std::make_unique<search::SearchWorkspace>();
}

PreparedMap::Lease::~Lease() {
    const std::lock_guard lock(owner_.mutex_);
    if (generation_ == owner_.generation_) owner_.idle_.push_back(std::move(ws_));
}

}  // namespace offroad::planner
