#include "offroad/trails/router.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <unordered_map>
#include <unordered_set>

#include <nanoflann.hpp>

#include "offroad/map/rasterize.hpp"

namespace offroad::trails {

using geo::XY;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kSqrt2 = 1.4142135623730951;

struct QueueItem {
    double g;
    std::uint32_t node;
    bool operator>(const QueueItem& o) const { return g != o.g ? g > o.g : node > o.node; }
};
using MinQueue = std::priority_queue<QueueItem, std::vector<QueueItem>, std::greater<>>;

/// Multi-source Dijkstra over a graph given by a neighbour callback; nodes are dense ids < n.
/// Returns the best (start, goal) choice by start cost + path + goal cost and the node path.
/// Not inlined: inlined into WavefrontRouter::Impl::fine_route, GCC 12 reports a false
/// -Wfree-nonheap-object on the parent vector.
template <class Neighbours>
[[gnu::noinline]] TrailPath multi_source(std::size_t n, const std::vector<std::uint32_t>& starts,
                                         const std::vector<double>& start_cost,
                                         const std::vector<std::uint32_t>& goals,
                                         const std::vector<double>& goal_cost,
                                         Neighbours&& neighbours,
                                         std::vector<std::uint32_t>& node_path) {
    TrailPath out;
    std::vector<double> g(n, kInf);
    std::vector<std::uint32_t> parent(n, UINT32_MAX);
    std::vector<std::int32_t> origin(n, -1);
    std::unordered_map<std::uint32_t, std::vector<std::size_t>> goal_of;
    for (std::size_t j = 0; j < goals.size(); ++j)
        if (goals[j] < n) goal_of[goals[j]].push_back(j);
    MinQueue open;
    for (std::size_t i = 0; i < starts.size(); ++i) {
        const std::uint32_t s = starts[i];
        if (s >= n || !(start_cost[i] < g[s])) continue;
        g[s] = start_cost[i];
        origin[s] = static_cast<std::int32_t>(i);
        open.push({g[s], s});
    }
    double best = kInf;
    std::uint32_t best_node = UINT32_MAX;
    std::size_t best_goal = 0;
    while (!open.empty()) {
        const QueueItem top = open.top();
        open.pop();
        if (top.g > g[top.node]) continue;
        if (top.g >= best) break;
        ++out.expanded;
        if (const auto it = goal_of.find(top.node); it != goal_of.end()) {
            for (const std::size_t j : it->second) {
                if (top.g + goal_cost[j] < best) {
                    best = top.g + goal_cost[j];
                    best_node = top.node;
                    best_goal = j;
                }
            }
        }
        neighbours(top.node, [&](std::uint32_t to, double w) {
            const double ng = top.g + w;
            if (ng < g[to]) {
                g[to] = ng;
                parent[to] = top.node;
                origin[to] = origin[top.node];
                open.push({ng, to});
            }
        });
    }
    if (best_node == UINT32_MAX) return out;
    out.found = true;
    out.total_cells = best;
    out.goal_choice = best_goal;
    out.start_choice = static_cast<std::size_t>(origin[best_node]);
    out.length_cells = g[best_node] - start_cost[out.start_choice];
    node_path.clear();
    for (std::uint32_t v = best_node; v != UINT32_MAX; v = parent[v]) node_path.push_back(v);
    std::reverse(node_path.begin(), node_path.end());
    return out;
}

}  // namespace

TrailPath route_on_graph(const TrailNetwork& network, const TrailQuery& q) {
    std::vector<std::uint32_t> nodes;
    TrailPath out = multi_source(
        network.node_count(), q.start_nodes, q.start_cost_cells, q.goal_nodes, q.goal_cost_cells,
        [&](std::uint32_t u, auto&& relax) {
            if (q.step_cost) {
                for (const Edge& e : network.neighbours(u)) relax(e.to, q.step_cost(u, e));
            } else {
                for (const Edge& e : network.neighbours(u)) relax(e.to, e.length_cells);
            }
        },
        nodes);
    if (!out.found) return out;
    for (const auto v : nodes) out.points.push_back(network.node(v));
    for (std::size_t k = 0; k + 1 < nodes.size(); ++k) {
        const auto n = network.neighbours(nodes[k]);
        const auto it =
            std::find_if(n.begin(), n.end(), [&](const Edge& e) { return e.to == nodes[k + 1]; });
        out.sealed_steps.push_back(it != n.end() && it->sealed ? 1 : 0);
    }
    // Exact polyline length (the float edge weights summed may differ in the last digits).
    out.length_cells = 0.0;
    for (std::size_t i = 1; i < out.points.size(); ++i)
        out.length_cells += std::hypot(out.points[i].x - out.points[i - 1].x,
                                       out.points[i].y - out.points[i - 1].y);
    return out;
}

// ---------------------------------------------------------------------------------------------

namespace {

/// Point cloud adaptor for nanoflann: coarse trail cell centres in full-resolution cells.
struct CoarseCloud {
    std::vector<XY> pts;
    std::size_t kdtree_get_point_count() const { return pts.size(); }
    double kdtree_get_pt(std::size_t i, std::size_t dim) const {
        return dim == 0 ? pts[i].x : pts[i].y;
    }
    template <class Box>
    bool kdtree_get_bbox(Box&) const {
        return false;
    }
};
using CoarseTree =
    nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, CoarseCloud>,
                                        CoarseCloud, 2>;

}  // namespace

struct WavefrontRouter::Impl {
    const TrailNetwork* network = nullptr;
    const search::OccupancyGrid* grid = nullptr;
    int df = 8;
    int width = 0;
    int cw = 0;  // coarse width
    // Full-resolution trail cells (sorted cell indices) and their local ids.
    std::vector<std::uint32_t> cells;
    std::unordered_map<std::uint32_t, std::uint32_t> cell_id;
    // Coarse trail cells.
    std::vector<std::uint32_t> coarse;  // coarse cell index cy * cw + cx
    std::unordered_map<std::uint32_t, std::uint32_t> coarse_id;
    CoarseCloud cloud;
    std::unique_ptr<CoarseTree> tree;

    std::uint32_t nearest_coarse(const XY& p) const {
        std::size_t index = 0;
        double dist2 = 0.0;
        nanoflann::KNNResultSet<double> result(1);
        result.init(&index, &dist2);
        const double query[2] = {p.x, p.y};
        tree->findNeighbors(result, query, nanoflann::SearchParams());
        return static_cast<std::uint32_t>(index);
    }

    /// Full-resolution cell index of a grid point.
    std::uint32_t cell_of(const XY& p) const {
        return static_cast<std::uint32_t>(std::floor(p.y)) * static_cast<std::uint32_t>(width) +
               static_cast<std::uint32_t>(std::floor(p.x));
    }
    TrailPath coarse_route(const TrailQuery& q, std::vector<std::uint32_t>& coarse_path) const;
    std::unordered_set<std::uint32_t> corridor_of(
        const std::vector<std::uint32_t>& coarse_path) const;
    TrailPath fine_route(std::uint32_t start, std::uint32_t goal,
                         const std::unordered_set<std::uint32_t>* corridor,
                         std::vector<std::uint32_t>& path) const;
};

WavefrontRouter::WavefrontRouter(const TrailNetwork& network, const search::OccupancyGrid& grid,
                                 int downsample)
    : impl_(std::make_unique<Impl>()) {
    auto& m = *impl_;
    m.network = &network;
    m.grid = &grid;
    m.df = std::clamp(downsample, 1, 64);
    m.width = grid.width();
    m.cw = (grid.width() + m.df - 1) / m.df;
    // Trail raster: cells the usable network passes through (free by construction).
    std::unordered_set<std::uint32_t> set;
    const map::CellWindow all{0, 0, grid.width(), grid.height()};
    // One level, both directions: sealed steps (tunnels, motorways) and nodes only on them are
    // left out, oneway is not known to the raster.
    for (std::uint32_t i = 0; i < network.node_count(); ++i) {
        if (!network.usable(i) || network.sealed(i)) continue;
        const XY& p = network.node(i);
        set.insert(static_cast<std::uint32_t>(std::floor(p.y)) *
                       static_cast<std::uint32_t>(m.width) +
                   static_cast<std::uint32_t>(std::floor(p.x)));
        for (const Edge& e : network.neighbours(i)) {
            if (e.sealed) continue;
            map::fill_supercover(p, network.node(e.to), all, [&](int r, int c0, int c1) {
                for (int c = c0; c < c1; ++c)
                    if (grid.free(c, r))
                        set.insert(static_cast<std::uint32_t>(r) *
                                       static_cast<std::uint32_t>(m.width) +
                                   static_cast<std::uint32_t>(c));
            });
        }
    }
    m.cells.assign(set.begin(), set.end());
    std::sort(m.cells.begin(), m.cells.end());
    m.cell_id.reserve(m.cells.size());
    for (std::uint32_t k = 0; k < m.cells.size(); ++k) m.cell_id.emplace(m.cells[k], k);
    // Downsampled trail raster.
    std::unordered_set<std::uint32_t> cset;
    for (const auto idx : m.cells) {
        const std::uint32_t x = idx % static_cast<std::uint32_t>(m.width);
        const std::uint32_t y = idx / static_cast<std::uint32_t>(m.width);
        cset.insert((y / static_cast<std::uint32_t>(m.df)) * static_cast<std::uint32_t>(m.cw) +
                    x / static_cast<std::uint32_t>(m.df));
    }
    m.coarse.assign(cset.begin(), cset.end());
    std::sort(m.coarse.begin(), m.coarse.end());
    for (std::uint32_t k = 0; k < m.coarse.size(); ++k) {
        m.coarse_id.emplace(m.coarse[k], k);
        const double cx = (m.coarse[k] % static_cast<std::uint32_t>(m.cw) + 0.5) * m.df;
        const double cy = (m.coarse[k] / static_cast<std::uint32_t>(m.cw) + 0.5) * m.df;
        m.cloud.pts.push_back({cx, cy});
    }
    m.tree =
        std::make_unique<CoarseTree>(2, m.cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10));
    m.tree->buildIndex();
}

WavefrontRouter::~WavefrontRouter() = default;

std::size_t WavefrontRouter::trail_cell_count() const {
    return impl_->cells.size();
}
std::size_t WavefrontRouter::coarse_cell_count() const {
    return impl_->coarse.size();
}
std::size_t WavefrontRouter::memory_bytes() const {
    const auto& m = *impl_;
    return m.cells.size() * 4 + m.cell_id.size() * 16 + m.coarse.size() * 4 +
           m.coarse_id.size() * 16 + m.cloud.pts.size() * sizeof(XY);
}

/// Wavefront (multi-source Dijkstra, 8-connected, steps d_f and d_f * sqrt 2) on the downsampled
/// trail raster from the coarse cells nearest every start candidate to those of every goal.
TrailPath WavefrontRouter::Impl::coarse_route(const TrailQuery& q,
                                              std::vector<std::uint32_t>& coarse_path) const {
    const auto cw64 = static_cast<std::int64_t>(cw);
    std::vector<std::uint32_t> cs;
    std::vector<std::uint32_t> cg;
    for (const auto n : q.start_nodes) cs.push_back(nearest_coarse(network->node(n)));
    for (const auto n : q.goal_nodes) cg.push_back(nearest_coarse(network->node(n)));
    const double dfd = df * q.wavefront_per_cell;
    return multi_source(
        coarse.size(), cs, q.start_cost_cells, cg, q.goal_cost_cells,
        [&](std::uint32_t u, auto&& relax) {
            const std::int64_t idx = coarse[u];
            const std::int64_t x = idx % cw64;
            const std::int64_t y = idx / cw64;
            for (int dy = -1; dy <= 1; ++dy) {
                for (int dx = -1; dx <= 1; ++dx) {
                    if (dx == 0 && dy == 0) continue;
                    if (x + dx < 0 || y + dy < 0 || x + dx >= cw64) continue;
                    const auto it =
                        coarse_id.find(static_cast<std::uint32_t>((y + dy) * cw64 + x + dx));
                    if (it == coarse_id.end()) continue;
                    relax(it->second, (dx != 0 && dy != 0) ? dfd * kSqrt2 : dfd);
                }
            }
        },
        coarse_path);
}

/// Coarse cell indices of the coarse path's cells and their 8 neighbours.
std::unordered_set<std::uint32_t> WavefrontRouter::Impl::corridor_of(
    const std::vector<std::uint32_t>& coarse_path) const {
    const auto cw64 = static_cast<std::int64_t>(cw);
    std::unordered_set<std::uint32_t> corridor;
    for (const auto c : coarse_path) {
        const std::int64_t idx = coarse[c];
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx)
                corridor.insert(
                    static_cast<std::uint32_t>((idx / cw64 + dy) * cw64 + idx % cw64 + dx));
    }
    return corridor;
}

/// Dijkstra on full-resolution trail cells (8-connected, no corner cutting past blocked cells)
/// from trail cell id start to goal; with a corridor, only through cells whose coarse cell is in
/// it.
TrailPath WavefrontRouter::Impl::fine_route(std::uint32_t start, std::uint32_t goal,
                                            const std::unordered_set<std::uint32_t>* corridor,
                                            std::vector<std::uint32_t>& path) const {
    const auto cw64 = static_cast<std::int64_t>(cw);
    const auto w = static_cast<std::int64_t>(width);
    const std::vector<std::uint32_t> starts{start};
    const std::vector<std::uint32_t> goals{goal};
    const std::vector<double> no_cost{0.0};
    return multi_source(
        cells.size(), starts, no_cost, goals, no_cost,
        [&](std::uint32_t u, auto&& relax) {
            const std::int64_t idx = cells[u];
            const std::int64_t x = idx % w;
            const std::int64_t y = idx / w;
            for (int dy = -1; dy <= 1; ++dy) {
                for (int dx = -1; dx <= 1; ++dx) {
                    if (dx == 0 && dy == 0) continue;
                    const std::int64_t nx = x + dx;
                    const std::int64_t ny = y + dy;
                    if (nx < 0 || ny < 0 || nx >= w) continue;
                    // No corner cutting.
                    if (dx != 0 && dy != 0 &&
                        (grid->blocked(static_cast<int>(nx), static_cast<int>(y)) ||
                         grid->blocked(static_cast<int>(x), static_cast<int>(ny))))
                        continue;
                    const auto nidx = static_cast<std::uint32_t>(ny * w + nx);
                    const auto it = cell_id.find(nidx);
                    if (it == cell_id.end()) continue;
                    if (corridor != nullptr) {
                        const auto cidx = static_cast<std::uint32_t>((ny / df) * cw64 + nx / df);
                        if (!corridor->count(cidx)) continue;
                    }
                    relax(it->second, (dx != 0 && dy != 0) ? kSqrt2 : 1.0);
                }
            }
        },
        path);
}

TrailPath WavefrontRouter::route(const TrailQuery& q) const {
    const auto& m = *impl_;
    TrailPath out;
    if (m.coarse.empty()) return out;
    // 1. Wavefront on the downsampled trail raster from every start candidate.
    std::vector<std::uint32_t> coarse_path;
    const TrailPath coarse = m.coarse_route(q, coarse_path);
    if (!coarse.found) return out;
    out.expanded = coarse.expanded;
    out.start_choice = coarse.start_choice;
    out.goal_choice = coarse.goal_choice;

    // 2. Full-resolution path on trail cells, first inside the corridor of the coarse path.
    const std::unordered_set<std::uint32_t> corridor = m.corridor_of(coarse_path);
    const XY& sp = m.network->node(q.start_nodes[out.start_choice]);
    const XY& gp = m.network->node(q.goal_nodes[out.goal_choice]);
    const auto s_it = m.cell_id.find(m.cell_of(sp));
    const auto g_it = m.cell_id.find(m.cell_of(gp));
    if (s_it == m.cell_id.end() || g_it == m.cell_id.end()) return out;
    std::vector<std::uint32_t> path;
    TrailPath r = m.fine_route(s_it->second, g_it->second, &corridor, path);
    out.expanded += r.expanded;
    if (!r.found) {
        path.clear();
        r = m.fine_route(s_it->second, g_it->second, nullptr, path);
        out.expanded += r.expanded;
    }
    if (!r.found) return out;

    // 3. The route: start candidate, the trail cells' centres, goal candidate.
    out.found = true;
    out.points.push_back(sp);
    for (const auto k : path) {
        const std::uint32_t idx = m.cells[k];
        out.points.push_back({idx % static_cast<std::uint32_t>(m.width) + 0.5,
                              idx / static_cast<std::uint32_t>(m.width) + 0.5});
    }
    out.points.push_back(gp);
    out.length_cells = 0.0;
    for (std::size_t i = 1; i < out.points.size(); ++i)
        out.length_cells += std::hypot(out.points[i].x - out.points[i - 1].x,
                                       out.points[i].y - out.points[i - 1].y);
    out.total_cells = q.start_cost_cells[out.start_choice] +
                      out.length_cells * q.wavefront_per_cell + q.goal_cost_cells[out.goal_choice];
    return out;
}

}  // namespace offroad::trails
