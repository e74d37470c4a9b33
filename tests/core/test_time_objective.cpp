// Time objective (issue 11): fast road detours are taken for time and not for length, a uniform
// map gives the same route under both objectives, slow ground bands are gone around when that is
// cheaper, cost_search is optimal (against a plain Dijkstra) and deterministic, cost-aware string
// pulling never raises a leg's cost, and routes keep clear of steep ground.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <queue>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "offroad/common/diagnostics.hpp"
#include "offroad/geo/raster.hpp"
#include "offroad/map/map_builder.hpp"
#include "offroad/planner/leg_search.hpp"
#include "offroad/planner/planner.hpp"
#include "offroad/planner/shortcut.hpp"
#include "offroad/search/components.hpp"
#include "offroad/search/cost_search.hpp"
#include "offroad/search/occupancy.hpp"
#include "offroad/terrain/profile.hpp"
#include "offroad/terrain/travel_cost.hpp"
#include "test_support.hpp"

namespace {

using offroad::geo::XY;
using offroad::map::CellClass;
using offroad::planner::Planner;
using offroad::planner::PlannerParams;
using offroad::planner::Pose;
using offroad::search::Cell;
using offroad::terrain::Objective;
using offroad::terrain::TravelCost;

/// A 400 x 400 m map at 1 m cells with lines (tags, points in metres from the top-left corner,
/// x east, y south) and rectangular buildings.
struct SynthMap {
    offroad::test::TempDir dir{"time_objective"};
    std::unique_ptr<offroad::geo::GeoRaster> raster;
    std::unique_ptr<offroad::map::MapBuilder> builder;

    using Line = std::pair<std::string, std::vector<std::array<double, 2>>>;
    explicit SynthMap(const std::vector<Line>& lines,
                      const std::vector<std::array<double, 4>>& buildings = {}) {
        offroad::test::RasterSpec spec;
        spec.width = 400;
        spec.height = 400;
        offroad::test::write_geotiff(dir.file("base.tif"), spec);
        const auto w = [](double x, double y) {
            return std::array<double, 2>{455000.0 + x, 6234000.0 - y};
        };
        std::vector<std::pair<std::string, std::string>> feats;
        for (const auto& [tags, pts] : lines) {
            std::vector<std::array<double, 2>> q;
            for (const auto& p : pts) q.push_back(w(p[0], p[1]));
            feats.emplace_back(
                tags, "{\"type\":\"LineString\",\"coordinates\":" + offroad::test::coords(q) + "}");
        }
        for (const auto& b : buildings) {
            const std::vector<std::array<double, 2>> q{w(b[0], b[1]), w(b[2], b[1]), w(b[2], b[3]),
                                                       w(b[0], b[3]), w(b[0], b[1])};
            feats.emplace_back(R"({"building":"yes"})", "{\"type\":\"Polygon\",\"coordinates\":[" +
                                                            offroad::test::coords(q) + "]}");
        }
        offroad::test::write_text(dir.file("f.geojson"), offroad::test::feature_collection(feats));
        raster = std::make_unique<offroad::geo::GeoRaster>(dir.file("base.tif"));
        builder = std::make_unique<offroad::map::MapBuilder>(*raster, 1.0);
        offroad::common::Diagnostics d;
        if (!feats.empty())
            builder->add_layer({dir.file("f.geojson"), std::nullopt, std::nullopt}, d);
        builder->build();
    }
    /// Paints cells of class c in [x0, x1) x [y0, y1) (metres = cells). Test only, before any
    /// Planner reads the map (the builder cannot paint ground classes on this branch yet).
    void paint(int x0, int y0, int x1, int y1, CellClass c) {
        auto& m = const_cast<offroad::map::IntermediateMap&>(builder->map());
        for (int y = y0; y < y1; ++y)
            for (int x = x0; x < x1; ++x)
                m.mutable_cells()[m.index(x, y)] = static_cast<std::uint8_t>(c);
    }
    Pose pose(double x, double y) const {
        return {builder->frame().grid().grid_to_planning(x, y), std::nullopt};
    }
    /// The route sampled every step_m: each sample's grid point.
    std::vector<XY> samples(const offroad::route::Route& r, double step_m = 0.25) const {
        std::vector<XY> out;
        const auto pts = r.polyline_m();
        const auto& g = builder->frame().grid();
        for (std::size_t i = 1; i < pts.size(); ++i) {
            const double len = std::hypot(pts[i].x - pts[i - 1].x, pts[i].y - pts[i - 1].y);
            const int n = std::max(1, static_cast<int>(std::ceil(len / step_m)));
            for (int k = 0; k < n; ++k) {
                const double t = static_cast<double>(k) / n;
                out.push_back(g.planning_to_grid(pts[i - 1].x + t * (pts[i].x - pts[i - 1].x),
                                                 pts[i - 1].y + t * (pts[i].y - pts[i - 1].y)));
            }
        }
        return out;
    }
    /// Travel time of a route by the profile's speeds (s), independent of the planner: every
    /// 0.25 m step at the speed of the class of the cell under its midpoint.
    double eta_s(const offroad::route::Route& r) const {
        const TravelCost cost(offroad::terrain::default_profile(), Objective::time, nullptr);
        const auto& m = builder->map();
        const auto pts = samples(r);
        double sum = 0.0;
        for (std::size_t i = 1; i < pts.size(); ++i) {
            const XY mid{0.5 * (pts[i].x + pts[i - 1].x), 0.5 * (pts[i].y + pts[i - 1].y)};
            const auto c = m.at(static_cast<int>(mid.x), static_cast<int>(mid.y));
            sum += std::hypot(pts[i].x - pts[i - 1].x, pts[i].y - pts[i - 1].y) * cost.per_m(c);
        }
        return sum;
    }
    int count_class(const offroad::route::Route& r, CellClass c) const {
        int n = 0;
        for (const auto& p : samples(r))
            n += builder->map().at(static_cast<int>(p.x), static_cast<int>(p.y)) == c ? 1 : 0;
        return n;
    }
};

PlannerParams global_params(Objective o) {
    PlannerParams p;
    p.objective = o;
    p.drivable = false;  // the global route: what the objective chooses
    return p;
}

// A road loop round the straight line: 480 m at 50 km/h (35 s) plus 20 m off-road beats 320 m
// off-road at 20 km/h (58 s), but by length (480 + 1.5 x 20 = 510) the straight line (1.5 x 320 =
// 480) wins.
TEST(TimeObjective, FastRoadDetourIsTakenForTimeNotForLength) {
    SynthMap t({{R"({"highway":"primary"})", {{50, 200}, {50, 110}, {350, 110}, {350, 200}}}});
    Planner planner(*t.builder);
    const Pose a = t.pose(40.5, 200.5);
    const Pose b = t.pose(360.5, 200.5);
    const auto fast = planner.plan(a, b, global_params(Objective::time));
    ASSERT_TRUE(fast.ok()) << fast.error;
    const auto shortest = planner.plan(a, b, global_params(Objective::length));
    ASSERT_TRUE(shortest.ok()) << shortest.error;
    EXPECT_TRUE(fast.used_trails);
    EXPECT_FALSE(shortest.used_trails);
    EXPECT_GT(fast.route.length_m(), 450.0);
    EXPECT_LT(shortest.route.length_m(), 330.0);
    const double eta_fast = t.eta_s(fast.route);
    const double eta_short = t.eta_s(shortest.route);
    std::printf("time objective: %.0f m, ETA %.1f s; length objective: %.0f m, ETA %.1f s\n",
                fast.route.length_m(), eta_fast, shortest.route.length_m(), eta_short);
    EXPECT_LT(eta_fast, 0.75 * eta_short);
    if (fast.report.eta_s > 0.0) {  // report_route measures the same within 2 %
        EXPECT_NEAR(fast.report.eta_s, eta_fast, 0.02 * eta_fast);
        EXPECT_LT(fast.report.eta_s, shortest.report.eta_s);
    }
}

// No trails, no ground classes: off-road cost is uniform, both objectives search the shortest
// path, and the routes are the same.
TEST(TimeObjective, UniformMapGivesTheSameRouteForBothObjectives) {
    SynthMap t({}, {{150, 150, 200, 260}, {240, 100, 260, 230}, {90, 220, 130, 240}});
    Planner planner(*t.builder);
    for (const auto& [a, b] :
         std::vector<std::pair<Pose, Pose>>{{t.pose(50.5, 200.5), t.pose(350.5, 180.5)},
                                            {t.pose(120.5, 300.5), t.pose(300.5, 60.5)}}) {
        const auto by_time = planner.plan(a, b, global_params(Objective::time));
        const auto by_length = planner.plan(a, b, global_params(Objective::length));
        ASSERT_TRUE(by_time.ok()) << by_time.error;
        ASSERT_TRUE(by_length.ok()) << by_length.error;
        EXPECT_LE(by_length.route.length_m(), by_time.route.length_m() + 1e-9);
        EXPECT_EQ(by_length.route.polyline_m().size(), by_time.route.polyline_m().size());
        EXPECT_NEAR(by_length.route.length_m(), by_time.route.length_m(), 1e-9);
        EXPECT_EQ(by_time.grid_length_m, by_length.grid_length_m);
    }
}

// A forest band (6 km/h against 20 on open ground) between start and goal with open ground round
// its south end: the time route goes round it (390 m, 70 s against 96 s straight through); the
// length objective goes straight through. A band spanning the whole map is crossed.
TEST(TimeObjective, GoesRoundASlowForestBandWhenCheaper) {
    SynthMap t({});
    t.paint(150, 0, 250, 300, CellClass::forest);
    Planner planner(*t.builder);
    const Pose a = t.pose(50.5, 200.5);
    const Pose b = t.pose(350.5, 200.5);
    const auto fast = planner.plan(a, b, global_params(Objective::time));
    ASSERT_TRUE(fast.ok()) << fast.error;
    const auto shortest = planner.plan(a, b, global_params(Objective::length));
    ASSERT_TRUE(shortest.ok()) << shortest.error;
    EXPECT_EQ(t.count_class(fast.route, CellClass::forest), 0);
    EXPECT_GT(t.count_class(shortest.route, CellClass::forest), 300);  // 100 m at 0.25 m
    EXPECT_LT(t.eta_s(fast.route), 0.8 * t.eta_s(shortest.route));
    std::printf("forest band: time route %.0f m (ETA %.1f s), length route %.0f m (ETA %.1f s)\n",
                fast.route.length_m(), t.eta_s(fast.route), shortest.route.length_m(),
                t.eta_s(shortest.route));

    SynthMap wide({});
    wide.paint(180, 0, 220, 400, CellClass::forest);  // no way round: crossed straight
    Planner p2(*wide.builder);
    const auto across = p2.plan(a, b, global_params(Objective::time));
    ASSERT_TRUE(across.ok()) << across.error;
    EXPECT_LT(across.route.length_m(), 305.0);
    EXPECT_GT(wide.count_class(across.route, CellClass::forest), 150);
    EXPECT_LT(wide.count_class(across.route, CellClass::forest), 170);  // 40 m, not along it
}

// --- cost_search against a plain Dijkstra ------------------------------------------------------

/// A small map whose cells are random ground classes (some blocked) and its occupancy grid.
struct RandomCostGrid {
    offroad::map::IntermediateMap map;
    offroad::search::OccupancyGrid grid{1, 1};

    RandomCostGrid(int w, int h, unsigned seed) {
        offroad::geo::GridSpec spec;
        spec.width = w;
        spec.height = h;
        spec.cell_size_m = 0.5;
        map = offroad::map::IntermediateMap(spec);
        std::mt19937 rng(seed);
        const std::array<CellClass, 7> classes{
            CellClass::free,  CellClass::forest, CellClass::scrub,   CellClass::wetland,
            CellClass::grass, CellClass::trail,  CellClass::obstacle};
        std::discrete_distribution<int> pick({30, 15, 10, 8, 10, 5, 22});
        std::vector<std::uint8_t> blocked(static_cast<std::size_t>(w) * h);
        for (int y = 0; y < h; ++y) {
            for (int x = 0; x < w; ++x) {
                const CellClass c = classes[static_cast<std::size_t>(pick(rng))];
                map.mutable_cells()[map.index(x, y)] = static_cast<std::uint8_t>(c);
                blocked[map.index(x, y)] = offroad::map::is_traversable(c) ? 0 : 1;
            }
        }
        grid = offroad::search::OccupancyGrid::from_cells(blocked, w, h);
    }

    /// Plain Dijkstra with the same step costs (8-connected, no corner cutting), on the cells
    /// with allowed[y * w + x] != 0 only when `allowed` is given.
    double dijkstra(const TravelCost& cost, Cell s, Cell g,
                    const std::vector<char>* allowed = nullptr) const {
        const int w = map.width();
        std::vector<double> dist(static_cast<std::size_t>(w) * map.height(),
                                 std::numeric_limits<double>::infinity());
        using Item = std::pair<double, int>;
        std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
        dist[static_cast<std::size_t>(s.y * w + s.x)] = 0.0;
        open.push({0.0, s.y * w + s.x});
        while (!open.empty()) {
            const auto [d, k] = open.top();
            open.pop();
            if (d > dist[static_cast<std::size_t>(k)]) continue;
            const Cell c{k % w, k / w};
            if (c == g) return d;
            for (int dy = -1; dy <= 1; ++dy) {
                for (int dx = -1; dx <= 1; ++dx) {
                    const Cell n{c.x + dx, c.y + dy};
                    if ((dx == 0 && dy == 0) || grid.blocked(n.x, n.y)) continue;
                    if (allowed && (*allowed)[static_cast<std::size_t>(n.y * w + n.x)] == 0)
                        continue;
                    if (dx != 0 && dy != 0 &&
                        (grid.blocked(c.x + dx, c.y) || grid.blocked(c.x, c.y + dy)))
                        continue;
                    const double nd = d + offroad::search::step_cost(map, cost, c, n);
                    auto& slot = dist[static_cast<std::size_t>(n.y * w + n.x)];
                    if (nd < slot) {
                        slot = nd;
                        open.push({nd, n.y * w + n.x});
                    }
                }
            }
        }
        return std::numeric_limits<double>::infinity();
    }
};

Cell random_free(const RandomCostGrid& g, std::mt19937& rng) {
    std::uniform_int_distribution<int> x(0, g.map.width() - 1);
    std::uniform_int_distribution<int> y(0, g.map.height() - 1);
    for (;;) {
        const Cell c{x(rng), y(rng)};
        if (g.grid.free(c.x, c.y)) return c;
    }
}

/// Random elevations (metres, 1 m pixels) over a RandomCostGrid's planning extent (x from 0 east,
/// y from 0 south at 0.5 m cells): grades up to about 30 %.
offroad::terrain::Terrain random_dem(int w, int h, unsigned seed) {
    const int pw = w / 2 + 4;
    const int ph = h / 2 + 4;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> dz(-0.3F, 0.3F);
    std::vector<float> z(static_cast<std::size_t>(pw) * ph);
    for (int r = 0; r < ph; ++r)
        for (int c = 0; c < pw; ++c)
            z[static_cast<std::size_t>(r) * pw + c] =
                0.15F * static_cast<float>(c + r) + dz(rng);  // a slope plus noise
    return offroad::terrain::Terrain::from_elevation(std::move(z), pw, ph, -2.0, 2.0, 1.0);
}

/// For seeds 1..seeds: a random cost grid (60-87 x 50-72 cells), flat (odd seeds) or with
/// random_dem's grade (even seeds), its CostField (blocks of 4 or 8), and `queries` random pairs
/// of free cells from an rng seeded seed x rng_factor; calls
/// fn(seed, query, grid, cost, field, start, goal, Dijkstra's optimum).
template <class Fn>
void for_random_cost_queries(unsigned seeds, unsigned rng_factor, int queries, Fn&& fn) {
    for (unsigned seed = 1; seed <= seeds; ++seed) {
        const int w = 60 + static_cast<int>(seed % 4) * 9;
        const int h = 50 + static_cast<int>(seed % 3) * 11;
        const RandomCostGrid g(w, h, seed);
        const auto dem = random_dem(w, h, seed);
        const TravelCost cost(offroad::terrain::default_profile(), Objective::time,
                              seed % 2 == 0 ? &dem : nullptr);
        const offroad::search::CostField field(g.grid, g.map, 4 + static_cast<int>(seed % 2) * 4);
        std::mt19937 rng(seed * rng_factor);
        for (int q = 0; q < queries; ++q) {
            const Cell s = random_free(g, rng);
            const Cell t = random_free(g, rng);
            fn(seed, q, g, cost, field, s, t, g.dijkstra(cost, s, t));
        }
    }
}

TEST(TimeObjectiveCostSearch, EqualsPlainDijkstraOnRandomCostGrids) {
    offroad::search::SearchWorkspace ws;
    int found = 0;
    int none = 0;
    int graded = 0;
    for (unsigned seed = 1; seed <= 60; ++seed) {
        const int w = 48 + static_cast<int>(seed % 5) * 7;
        const int h = 40 + static_cast<int>(seed % 3) * 9;
        const RandomCostGrid g(w, h, seed);
        const auto dem = random_dem(w, h, seed);
        // Odd seeds on flat ground, even seeds with the DEM's grade (directional costs).
        const TravelCost cost(offroad::terrain::default_profile(), Objective::time,
                              seed % 2 == 0 ? &dem : nullptr);
        if (seed % 2 == 0) {
            const Cell a{1, 1};
            const Cell b{2, 2};
            if (offroad::search::step_cost(g.map, cost, a, b) !=
                offroad::search::step_cost(g.map, cost, b, a))
                ++graded;
        }
        const offroad::search::CostField field(g.grid, g.map, 2 + static_cast<int>(seed % 4) * 2);
        std::mt19937 rng(seed * 7919U);
        for (int q = 0; q < 6; ++q) {
            const Cell s = random_free(g, rng);
            const Cell t = random_free(g, rng);
            const auto r = offroad::search::cost_search(g.grid, field, cost, s, t, ws);
            const double want = g.dijkstra(cost, s, t);
            if (!std::isfinite(want)) {
                EXPECT_EQ(r.status, offroad::search::SearchStatus::no_path) << seed;
                ++none;
                continue;
            }
            ASSERT_EQ(r.status, offroad::search::SearchStatus::found) << "seed " << seed;
            ++found;
            EXPECT_NEAR(r.cost, want, 1e-9 * want) << "seed " << seed << " query " << q;
            EXPECT_NEAR(offroad::search::path_cost(g.map, cost, r.path), r.cost, 1e-9 * want);
            ASSERT_EQ(r.path.front(), s);
            ASSERT_EQ(r.path.back(), t);
            for (std::size_t i = 1; i < r.path.size(); ++i) {
                const int dx = r.path[i].x - r.path[i - 1].x;
                const int dy = r.path[i].y - r.path[i - 1].y;
                ASSERT_TRUE(std::abs(dx) <= 1 && std::abs(dy) <= 1 && (dx != 0 || dy != 0));
                ASSERT_TRUE(g.grid.free(r.path[i].x, r.path[i].y));
                if (dx != 0 && dy != 0) {
                    ASSERT_TRUE(g.grid.free(r.path[i - 1].x + dx, r.path[i - 1].y) &&
                                g.grid.free(r.path[i - 1].x, r.path[i - 1].y + dy));
                }
            }
        }
    }
    EXPECT_GT(found, 200);  // most random pairs are connected; some are not
    EXPECT_GT(graded, 0);   // the DEM makes costs directional
    std::printf("cost_search = Dijkstra on %d connected pairs, %d unconnected\n", found, none);
}

TEST(TimeObjectiveCostSearch, DeterministicAndBoundedByMaxCost) {
    const TravelCost cost(offroad::terrain::default_profile(), Objective::time, nullptr);
    const RandomCostGrid g(80, 70, 42);
    const offroad::search::CostField field(g.grid, g.map, 4);
    std::mt19937 rng(5);
    offroad::search::SearchWorkspace ws1;
    offroad::search::SearchWorkspace ws2;
    for (int q = 0; q < 20; ++q) {
        const Cell s = random_free(g, rng);
        const Cell t = random_free(g, rng);
        const auto r1 = offroad::search::cost_search(g.grid, field, cost, s, t, ws1);
        const auto r2 = offroad::search::cost_search(g.grid, field, cost, s, t, ws2);
        const auto r3 = offroad::search::cost_search(g.grid, field, cost, s, t, ws1);  // reused
        EXPECT_EQ(r1.status, r2.status);
        EXPECT_EQ(r1.path, r2.path);
        EXPECT_EQ(r1.path, r3.path);
        EXPECT_EQ(r1.cost, r3.cost);
        if (r1.status != offroad::search::SearchStatus::found || r1.cost == 0.0) continue;
        offroad::search::SearchLimits tight;
        tight.max_cost_cells = 0.99 * r1.cost;
        EXPECT_EQ(offroad::search::cost_search(g.grid, field, cost, s, t, ws1, tight).status,
                  offroad::search::SearchStatus::no_path);
        tight.max_cost_cells = 1.01 * r1.cost;
        EXPECT_EQ(offroad::search::cost_search(g.grid, field, cost, s, t, ws1, tight).cost,
                  r1.cost);
    }
    Cell blocked{0, 0};
    while (g.grid.free(blocked.x, blocked.y)) ++blocked.x;
    EXPECT_EQ(
        offroad::search::cost_search(g.grid, field, cost, blocked, random_free(g, rng), ws1).status,
        offroad::search::SearchStatus::start_blocked);
    EXPECT_THROW(offroad::search::CostField(offroad::search::OccupancyGrid(3, 3), g.map),
                 std::invalid_argument);
}

// --- corridor_cost_search ------------------------------------------------------------------------

/// Asserts that path is a legal 8-connected path from s to t on grid (free cells, no corner
/// cutting).
void expect_valid_path(const offroad::search::OccupancyGrid& grid, const std::vector<Cell>& path,
                       Cell s, Cell t) {
    ASSERT_FALSE(path.empty());
    ASSERT_EQ(path.front(), s);
    ASSERT_EQ(path.back(), t);
    for (std::size_t i = 1; i < path.size(); ++i) {
        const int dx = path[i].x - path[i - 1].x;
        const int dy = path[i].y - path[i - 1].y;
        ASSERT_TRUE(std::abs(dx) <= 1 && std::abs(dy) <= 1 && (dx != 0 || dy != 0)) << i;
        ASSERT_TRUE(grid.free(path[i].x, path[i].y)) << i;
        if (dx != 0 && dy != 0) {
            ASSERT_TRUE(grid.free(path[i - 1].x + dx, path[i - 1].y) &&
                        grid.free(path[i - 1].x, path[i - 1].y + dy))
                << i;
        }
    }
}

/// The cells of a corridor's blocks as a mask.
std::vector<char> corridor_mask(const RandomCostGrid& g, const offroad::search::CostField& field,
                                const std::vector<std::uint32_t>& blocks) {
    const int w = g.map.width();
    std::vector<char> mask(static_cast<std::size_t>(w) * g.map.height(), 0);
    const int b = field.block_cells();
    for (const auto k : blocks) {
        const int bx = static_cast<int>(k % static_cast<std::uint32_t>(field.blocks_x()));
        const int by = static_cast<int>(k / static_cast<std::uint32_t>(field.blocks_x()));
        for (int y = by * b; y < std::min(g.map.height(), (by + 1) * b); ++y)
            for (int x = bx * b; x < std::min(w, (bx + 1) * b); ++x)
                mask[static_cast<std::size_t>(y * w + x)] = 1;
    }
    return mask;
}

// On random cost grids: a valid path, priced right, never below the optimum; within epsilon of
// the cheapest path inside the corridor that found it (a Dijkstra on the corridor's cells);
// equal to the optimum when the corridor covers the grid and epsilon is 1; JPS's path (and a
// no_path exactly when Dijkstra finds none) when no corridor held one.
TEST(CorridorCostSearch, ValidAndWithinEpsilonOfTheCorridorOptimum) {
    offroad::search::SearchWorkspace ws;
    int in_corridor = 0;
    int fallbacks = 0;
    int worse = 0;
    for_random_cost_queries(
        40, 104729U, 5,
        [&](unsigned seed, int q, const RandomCostGrid& g, const TravelCost& cost,
            const offroad::search::CostField& field, Cell s, Cell t, double want) {
            for (const auto& [radius, eps] : {std::pair{1, 1.0}, std::pair{2, 1.2},
                                              std::pair{1000, 1.0}, std::pair{1000, 1.3}}) {
                offroad::search::CorridorOptions opt;
                opt.radius_blocks = radius;
                opt.epsilon = eps;
                const auto r =
                    offroad::search::corridor_cost_search(g.grid, field, cost, s, t, ws, {}, opt);
                const std::string where = "seed " + std::to_string(seed) + " query " +
                                          std::to_string(q) + " radius " + std::to_string(radius);
                if (!std::isfinite(want)) {
                    EXPECT_EQ(r.status, offroad::search::SearchStatus::no_path) << where;
                    continue;
                }
                ASSERT_EQ(r.status, offroad::search::SearchStatus::found) << where;
                expect_valid_path(g.grid, r.path, s, t);
                EXPECT_NEAR(offroad::search::path_cost(g.map, cost, r.path), r.cost, 1e-9 * want);
                EXPECT_GE(r.cost, want * (1.0 - 1e-9)) << where;
                worse += r.cost > want * (1.0 + 1e-9) ? 1 : 0;
                if (r.shortest_fallback) {
                    ++fallbacks;
                    EXPECT_EQ(r.corridor_radius_blocks, 0);
                    continue;
                }
                ++in_corridor;
                EXPECT_TRUE(r.corridor_radius_blocks == radius ||
                            r.corridor_radius_blocks == 2 * radius)
                    << where;
                const auto blocks = offroad::search::cost_corridor(g.grid, field, cost, s, t,
                                                                   r.corridor_radius_blocks, ws);
                const auto mask = corridor_mask(g, field, blocks);
                const double best_inside = g.dijkstra(cost, s, t, &mask);
                EXPECT_LE(r.cost, eps * best_inside * (1.0 + 1e-9)) << where;
                if (radius == 1000 && eps == 1.0) {
                    EXPECT_NEAR(r.cost, want, 1e-9 * want) << where;
                }
            }
        });
    EXPECT_GT(in_corridor, 300);
    EXPECT_GT(worse, 0);  // epsilon and narrow corridors do cost something on these grids
    std::printf("corridor: %d in a corridor, %d fallbacks, %d costlier than the optimum\n",
                in_corridor, fallbacks, worse);
}

/// Open ground with a one-cell wall across at x = 100 (every block keeps free cells, so the
/// coarse graph does not see it) and a 4-cell gap at rows gap_y..gap_y+3.
RandomCostGrid walled_grid(int gap_y) {
    RandomCostGrid g(200, 120, 1);
    std::vector<std::uint8_t> blocked(200 * 120, 0);
    for (int y = 0; y < 120; ++y) {
        for (int x = 0; x < 200; ++x) {
            const bool wall = x == 100 && (y < gap_y || y >= gap_y + 4);
            g.map.mutable_cells()[g.map.index(x, y)] =
                static_cast<std::uint8_t>(wall ? CellClass::obstacle : CellClass::free);
            blocked[static_cast<std::size_t>(y * 200 + x)] = wall ? 1 : 0;
        }
    }
    g.grid = offroad::search::OccupancyGrid::from_cells(blocked, 200, 120);
    return g;
}

// A gap the coarse graph does not see: the corridor (radius 2 blocks of 8 cells round the
// straight coarse path along rows 56-63) misses it; a gap 3-4 blocks off is found by the retry
// with twice the radius, one 7 blocks off only by the fallback to JPS's shortest path.
TEST(CorridorCostSearch, RetriesWiderThenFallsBackWhenTheCorridorIsCut) {
    const TravelCost cost(offroad::terrain::default_profile(), Objective::time, nullptr);
    const Cell s{20, 60};
    const Cell t{180, 60};
    offroad::search::CorridorOptions opt;
    opt.radius_blocks = 2;
    offroad::search::SearchWorkspace ws;
    for (const int gap_y : {30, 2, 58}) {
        const RandomCostGrid g = walled_grid(gap_y);
        const offroad::search::CostField field(g.grid, g.map, 8);
        const auto r =
            offroad::search::corridor_cost_search(g.grid, field, cost, s, t, ws, {}, opt);
        ASSERT_EQ(r.status, offroad::search::SearchStatus::found) << gap_y;
        expect_valid_path(g.grid, r.path, s, t);
        const double want = g.dijkstra(cost, s, t);
        EXPECT_GE(r.cost, want * (1.0 - 1e-9));
        EXPECT_NEAR(offroad::search::path_cost(g.map, cost, r.path), r.cost, 1e-9 * want);
        const bool through_gap = std::any_of(r.path.begin(), r.path.end(), [&](const Cell& c) {
            return c.x == 100 && c.y >= gap_y && c.y < gap_y + 4;
        });
        EXPECT_TRUE(through_gap) << gap_y;
        if (gap_y == 58) {  // in the corridor: no retry, optimal (uniform ground, epsilon 1)
            EXPECT_FALSE(r.shortest_fallback);
            EXPECT_EQ(r.corridor_radius_blocks, 2);
            EXPECT_NEAR(r.cost, want, 1e-9 * want);
        } else if (gap_y == 30) {  // blocks 3-4: inside radius 4 only
            EXPECT_FALSE(r.shortest_fallback);
            EXPECT_EQ(r.corridor_radius_blocks, 4);
            EXPECT_NEAR(r.cost, want, 1e-9 * want);
        } else {  // block 0: outside both corridors
            EXPECT_TRUE(r.shortest_fallback);
            EXPECT_EQ(r.corridor_radius_blocks, 0);
        }
        // The exact search agrees with Dijkstra whatever the corridor did.
        EXPECT_NEAR(offroad::search::cost_search(g.grid, field, cost, s, t, ws).cost, want,
                    1e-9 * want);
    }
    // A cost bound below the fallback's cost: no_path, not a costlier path.
    const RandomCostGrid g = walled_grid(2);
    const offroad::search::CostField field(g.grid, g.map, 8);
    offroad::search::SearchLimits tight;
    tight.max_cost_cells = 0.5 * g.dijkstra(cost, s, t);
    EXPECT_EQ(
        offroad::search::corridor_cost_search(g.grid, field, cost, s, t, ws, tight, opt).status,
        offroad::search::SearchStatus::no_path);
    opt.epsilon = 0.9;
    EXPECT_THROW(offroad::search::corridor_cost_search(g.grid, field, cost, s, t, ws, {}, opt),
                 std::invalid_argument);
}

// --- guided_cost_search -------------------------------------------------------------------------

/// A w x h map (0.5 m cells) whose cell classes come from cls(x, y); blocked where not traversable.
template <class F>
RandomCostGrid painted_grid(int w, int h, F cls) {
    RandomCostGrid g(w, h, 1);
    std::vector<std::uint8_t> blocked(static_cast<std::size_t>(w) * h, 0);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            const CellClass c = cls(x, y);
            g.map.mutable_cells()[g.map.index(x, y)] = static_cast<std::uint8_t>(c);
            blocked[static_cast<std::size_t>(y * w + x)] = offroad::map::is_traversable(c) ? 0 : 1;
        }
    }
    g.grid = offroad::search::OccupancyGrid::from_cells(blocked, w, h);
    return g;
}

// The block adjacency joins blocks only where free cells touch by a legal step: a wall of blocked
// cells along a block border separates them (and the guided search says no_path at once when
// that cuts start from goal), a wall inside a block does not (the blocks' cells touch).
TEST(GuidedCostSearch, BlockAdjacencyDoesNotJoinBlocksSeparatedByAWall) {
    const auto wall_at = [](int wall_x) {
        return painted_grid(48, 24, [wall_x](int x, int) {
            return x == wall_x ? CellClass::obstacle : CellClass::free;
        });
    };
    const RandomCostGrid border = wall_at(16);  // first column of block 2 (blocks of 8)
    const offroad::search::CostField f(border.grid, border.map, 8);
    for (int by = 0; by < f.blocks_y(); ++by) {
        for (const int dy : {-1, 0, 1}) {
            EXPECT_FALSE(f.joined(1, by, 1, dy)) << by << " " << dy;
            EXPECT_FALSE(f.joined(2, by + dy, -1, -dy)) << by << " " << dy;  // symmetric
        }
        EXPECT_TRUE(f.joined(2, by, 1, 0));  // x = 17..23 touches block 3
        EXPECT_TRUE(f.joined(0, by, 1, 0));
    }
    EXPECT_TRUE(f.joined(1, 0, 0, 1));
    EXPECT_TRUE(f.joined(1, 0, -1, 1));
    EXPECT_FALSE(f.joined(0, 0, 0, -1));   // off the grid
    EXPECT_FALSE(f.joined(2, -1, -1, 1));  // a block off the grid (read out of bounds before)
    EXPECT_FALSE(f.joined(f.blocks_x(), 0, -1, 0));
    const TravelCost cost(offroad::terrain::default_profile(), Objective::time, nullptr);
    offroad::search::SearchWorkspace ws;
    EXPECT_TRUE(
        offroad::search::guided_block_path(border.grid, f, cost, {2, 10}, {40, 10}, ws).empty());
    const auto r = offroad::search::guided_cost_search(border.grid, f, cost, {2, 10}, {40, 10}, ws);
    EXPECT_EQ(r.status, offroad::search::SearchStatus::no_path);
    EXPECT_EQ(r.expanded, 0U);  // decided on the block graph

    const RandomCostGrid inside = wall_at(12);  // inside block 1: blocks 1 and 2 still touch
    const offroad::search::CostField g(inside.grid, inside.map, 8);
    EXPECT_TRUE(g.joined(1, 1, 1, 0));
    EXPECT_TRUE(g.joined(1, 1, 1, 1));
    EXPECT_EQ(
        offroad::search::guided_cost_search(inside.grid, g, cost, {2, 10}, {40, 10}, ws).status,
        offroad::search::SearchStatus::no_path);  // the fine search finds the wall
}

// The coarse cost-to-go prices blocks by their ground: the coarse path and the search go round a
// slow wetland block where that is cheaper (and the found path is within 2 % of Dijkstra's).
TEST(GuidedCostSearch, GoesRoundASlowBlockWhereThatIsCheaper) {
    // 160 x 96 cells; wetland (4 km/h vs 20 on open ground) on x 48..111, y 24..71.
    const auto wet = [](int x, int y) { return x >= 48 && x < 112 && y >= 24 && y < 72; };
    const RandomCostGrid g = painted_grid(
        160, 96, [&](int x, int y) { return wet(x, y) ? CellClass::wetland : CellClass::free; });
    const offroad::search::CostField field(g.grid, g.map, 8);
    const TravelCost cost(offroad::terrain::default_profile(), Objective::time, nullptr);
    offroad::search::SearchWorkspace ws;
    const Cell s{10, 48};
    const Cell t{150, 48};
    const auto blocks = offroad::search::guided_block_path(g.grid, field, cost, s, t, ws);
    ASSERT_FALSE(blocks.empty());
    for (const auto k : blocks) {
        const int bx = static_cast<int>(k % static_cast<std::uint32_t>(field.blocks_x()));
        const int by = static_cast<int>(k / static_cast<std::uint32_t>(field.blocks_x()));
        EXPECT_FALSE(wet(bx * 8 + 4, by * 8 + 4)) << bx << " " << by;
    }
    const double want = g.dijkstra(cost, s, t);
    // At heuristic weight 1 within 2 % of the optimum (measured 1.6 %); at the default weight
    // (1.1: straighter for the goal, the planner's speed) within 5 % (measured 2.1 %).
    for (const double weight : {1.0, offroad::search::GuidedOptions{}.heuristic_weight}) {
        offroad::search::GuidedOptions opt;
        opt.heuristic_weight = weight;
        const auto r = offroad::search::guided_cost_search(g.grid, field, cost, s, t, ws, {}, opt);
        ASSERT_EQ(r.status, offroad::search::SearchStatus::found);
        expect_valid_path(g.grid, r.path, s, t);
        EXPECT_EQ(
            std::count_if(r.path.begin(), r.path.end(), [&](Cell c) { return wet(c.x, c.y); }), 0);
        EXPECT_GE(r.cost, want * (1.0 - 1e-9));
        EXPECT_LE(r.cost, want * (weight == 1.0 ? 1.02 : 1.05)) << weight;
        std::printf("weight %.2f: %.4f of the optimum\n", weight, r.cost / want);
        EXPECT_EQ(r.stage, 0);
    }
}

// On random cost grids (with and without grade): a legal path, priced exactly by path_cost, never
// below the optimum, no_path exactly when Dijkstra finds none; the same result from a fresh and
// from a reused workspace.
TEST(GuidedCostSearch, ValidPricedByPathCostAndDeterministic) {
    offroad::search::SearchWorkspace ws;
    offroad::search::SearchWorkspace fresh_ws;
    int found = 0;
    double worst = 1.0;
    for_random_cost_queries(
        30, 7877U, 5,
        [&](unsigned seed, int q, const RandomCostGrid& g, const TravelCost& cost,
            const offroad::search::CostField& field, Cell s, Cell t, double want) {
            const auto r = offroad::search::guided_cost_search(g.grid, field, cost, s, t, ws);
            const auto r2 =
                offroad::search::guided_cost_search(g.grid, field, cost, s, t, fresh_ws);
            offroad::search::SearchWorkspace once;
            const auto r3 = offroad::search::guided_cost_search(g.grid, field, cost, s, t, once);
            const std::string where =
                "seed " + std::to_string(seed) + " query " + std::to_string(q);
            EXPECT_EQ(r.path, r2.path) << where;
            EXPECT_EQ(r.path, r3.path) << where;
            EXPECT_EQ(r.cost, r3.cost) << where;
            if (!std::isfinite(want)) {
                EXPECT_EQ(r.status, offroad::search::SearchStatus::no_path) << where;
                return;
            }
            ASSERT_EQ(r.status, offroad::search::SearchStatus::found) << where;
            ++found;
            expect_valid_path(g.grid, r.path, s, t);
            EXPECT_NEAR(offroad::search::path_cost(g.map, cost, r.path), r.cost, 1e-9 * want)
                << where;
            EXPECT_GE(r.cost, want * (1.0 - 1e-9)) << where;
            if (want > 0.0) worst = std::max(worst, r.cost / want);
        });
    EXPECT_GT(found, 100);
    std::printf("guided: %d paths, worst cost / optimum %.3f\n", found, worst);
    offroad::search::GuidedOptions bad;
    bad.blend = 1.5;
    const RandomCostGrid g(40, 40, 3);
    const offroad::search::CostField field(g.grid, g.map, 4);
    const TravelCost cost(offroad::terrain::default_profile(), Objective::time, nullptr);
    EXPECT_THROW(
        offroad::search::guided_cost_search(g.grid, field, cost, {0, 0}, {1, 1}, ws, {}, bad),
        std::invalid_argument);
    offroad::search::GuidedOptions narrow;
    narrow.straighten_window_steps = 3;
    EXPECT_THROW(
        offroad::search::guided_cost_search(g.grid, field, cost, {0, 0}, {1, 1}, ws, {}, narrow),
        std::invalid_argument);
}

// The straightening window is a knob (GuidedOptions::straighten_window_steps): any window gives a
// valid path priced exactly; over many queries the long window leaves fewer turns in all.
TEST(GuidedCostSearch, StraighteningWindowIsAKnobThatKeepsPathsValidAndExactlyPriced) {
    // Open ground with scattered 10 x 10 forest patches: the guided path staircases across the
    // open stretches, where straightening has room to work.
    const RandomCostGrid g = painted_grid(200, 200, [](int x, int y) {
        return (x / 10) % 4 == 1 && (y / 10) % 3 == 1 ? CellClass::forest : CellClass::free;
    });
    const offroad::search::CostField field(g.grid, g.map, 8);
    const TravelCost cost(offroad::terrain::default_profile(), Objective::time, nullptr);
    std::mt19937 rng(99);
    int compared = 0;
    std::array<int, 2> total_turns{};
    for (int q = 0; q < 20; ++q) {
        const Cell s = random_free(g, rng);
        const Cell t = random_free(g, rng);
        const auto turns = [](const std::vector<Cell>& p) {
            int n = 0;
            for (std::size_t i = 2; i < p.size(); ++i)
                n += (p[i].x - p[i - 1].x != p[i - 1].x - p[i - 2].x ||
                      p[i].y - p[i - 1].y != p[i - 1].y - p[i - 2].y)
                         ? 1
                         : 0;
            return n;
        };
        std::array<int, 2> n_turns{};
        for (const std::size_t window : {std::size_t{4}, std::size_t{1024}}) {
            offroad::search::SearchWorkspace ws;
            offroad::search::GuidedOptions o;
            o.straighten_window_steps = window;
            const auto r =
                offroad::search::guided_cost_search(g.grid, field, cost, s, t, ws, {}, o);
            if (r.status != offroad::search::SearchStatus::found) continue;
            expect_valid_path(g.grid, r.path, s, t);
            EXPECT_NEAR(offroad::search::path_cost(g.map, cost, r.path), r.cost, 1e-9 * r.cost);
            n_turns[window == 4 ? 0 : 1] = turns(r.path);
            if (window == 1024) {
                total_turns[0] += n_turns[0];
                total_turns[1] += n_turns[1];
                ++compared;
            }
        }
    }
    EXPECT_GT(compared, 10);
    EXPECT_LT(total_turns[1], total_turns[0]);
    std::printf("straightening window 4: %d turns, 1024: %d turns (%d queries)\n", total_turns[0],
                total_turns[1], compared);
}

// A one-cell gap far from the straight line: a wall inside block column 12 (blocks of 8) leaves
// every block of that column with free cells on both sides. The region graph splits those blocks
// into their two sides, joined only in the block of the gap, so the coarse path goes through the
// gap at row 2 and the narrow corridor (stage 0) holds it.
TEST(GuidedCostSearch, TheRegionGraphLeadsThroughAOneCellGapFarFromTheStraightLine) {
    const RandomCostGrid g = painted_grid(200, 120, [](int x, int y) {
        return x == 100 && y != 2 ? CellClass::obstacle : CellClass::free;
    });
    const offroad::search::CostField field(g.grid, g.map, 8);
    EXPECT_EQ(field.regions(12, 0), 1U);  // the gap's block: one region
    EXPECT_EQ(field.regions(12, 7), 2U);  // the wall's others: two
    EXPECT_NE(field.region_of(99, 60), field.region_of(101, 60));
    const TravelCost cost(offroad::terrain::default_profile(), Objective::time, nullptr);
    offroad::search::SearchWorkspace ws;
    const Cell s{20, 60};
    const Cell t{180, 60};
    const double want = g.dijkstra(cost, s, t);
    const auto r = offroad::search::guided_cost_search(g.grid, field, cost, s, t, ws);
    ASSERT_EQ(r.status, offroad::search::SearchStatus::found);
    expect_valid_path(g.grid, r.path, s, t);
    EXPECT_TRUE(std::any_of(r.path.begin(), r.path.end(),
                            [](const Cell& c) { return c.x == 100 && c.y == 2; }));
    EXPECT_NEAR(offroad::search::path_cost(g.map, cost, r.path), r.cost, 1e-9 * want);
    EXPECT_GE(r.cost, want * (1.0 - 1e-9));
    EXPECT_LE(r.cost, want * 1.05);
    EXPECT_EQ(r.stage, 0);
    EXPECT_FALSE(r.shortest_fallback);
}

// The fallbacks, where the field's regions join what the searched grid does not: a field built
// on the open grid (a superset of the walled grid's free cells, as a comfort grid's search uses
// the clearance grid's field) has one region per block, so the coarse path runs straight along
// row 60 and neither guided corridor (radius 2, 4) holds the gap at row 2; corridor_cost_search
// (stage 2) finds it with its radius 8, or JPS (stage 3) when that is narrowed to radius 2 (4).
TEST(GuidedCostSearch, FallsBackThroughAGapTheFieldOfALargerGridMisses) {
    const RandomCostGrid g = painted_grid(200, 120, [](int x, int y) {
        return x == 100 && y != 2 ? CellClass::obstacle : CellClass::free;
    });
    const RandomCostGrid open = painted_grid(200, 120, [](int, int) { return CellClass::free; });
    const offroad::search::CostField field(open.grid, g.map, 8);
    const TravelCost cost(offroad::terrain::default_profile(), Objective::time, nullptr);
    offroad::search::SearchWorkspace ws;
    const Cell s{20, 60};
    const Cell t{180, 60};
    const double want = g.dijkstra(cost, s, t);
    for (const int fallback_radius : {4, 2}) {
        offroad::search::GuidedOptions opt;
        opt.fallback.radius_blocks = fallback_radius;
        const auto r = offroad::search::guided_cost_search(g.grid, field, cost, s, t, ws, {}, opt);
        ASSERT_EQ(r.status, offroad::search::SearchStatus::found) << fallback_radius;
        expect_valid_path(g.grid, r.path, s, t);
        EXPECT_TRUE(std::any_of(r.path.begin(), r.path.end(),
                                [](const Cell& c) { return c.x == 100 && c.y == 2; }));
        EXPECT_NEAR(offroad::search::path_cost(g.map, cost, r.path), r.cost, 1e-9 * want);
        EXPECT_GE(r.cost, want * (1.0 - 1e-9));
        EXPECT_EQ(r.stage, fallback_radius == 4 ? 2 : 3);
        EXPECT_EQ(r.shortest_fallback, fallback_radius == 2);
    }
}

// String pulling under a non-uniform cost: a path that skirts a forest block is not pulled
// through it (the shortcut would cost more), while plain string pulling does cut through.
TEST(TimeObjectiveCostSearch, CostAwareStringPullingNeverRaisesTheCost) {
    offroad::geo::GridSpec spec;
    spec.width = 60;
    spec.height = 60;
    offroad::map::IntermediateMap m(spec);
    std::fill(m.mutable_cells().begin(), m.mutable_cells().end(), std::uint8_t{0});  // open
    for (int y = 10; y < 50; ++y)
        for (int x = 20; x < 40; ++x) m.mutable_cells()[m.index(x, y)] = 8;  // forest
    const auto grid = offroad::search::OccupancyGrid(60, 60);
    const TravelCost cost(offroad::terrain::default_profile(), Objective::time, nullptr);
    const offroad::planner::SegmentCost seg = [&](const XY& a, const XY& b) {
        return offroad::search::segment_cost(m, cost, a, b);
    };
    const std::vector<XY> around{{10.5, 30.5}, {20.5, 55.5}, {40.5, 55.5}, {50.5, 30.5}};
    const auto total = [&](const std::vector<XY>& pts) {
        double s = 0.0;
        for (std::size_t i = 1; i < pts.size(); ++i) s += seg(pts[i - 1], pts[i]);
        return s;
    };
    const auto plain = offroad::planner::shortcut_path(around, grid);
    EXPECT_EQ(plain.size(), 2U);  // cuts straight through the forest
    EXPECT_GT(total(plain), total(around));
    const auto pulled = offroad::planner::shortcut_path(around, grid, seg);
    EXPECT_LE(total(pulled), total(around) * (1.0 + 1e-9));
    EXPECT_GT(pulled.size(), 2U);
    const auto tight = offroad::planner::tighten_path(pulled, grid, seg, 4, 0.5);
    EXPECT_LE(total(tight), total(pulled) * (1.0 + 1e-9));
    // Plain tightening cuts the corners into the forest; cost-aware tightening does not.
    EXPECT_GT(total(offroad::planner::tighten_path(around, grid, 4, 0.5)), total(around));
    EXPECT_LE(total(offroad::planner::tighten_path(around, grid, seg, 4, 0.5)),
              total(around) * (1.0 + 1e-9));
}

// --- steep ground ----------------------------------------------------------------------------

/// Random hills (Gaussians) as a DEM over SynthMap's extent, 2 m pixels, in its planning CRS.
std::shared_ptr<const offroad::terrain::Terrain> random_hills(unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> pos(0.0, 200.0);
    std::uniform_real_distribution<double> height(5.0, 40.0);
    std::uniform_real_distribution<double> sigma(5.0, 20.0);
    std::vector<std::array<double, 4>> hills;
    for (int i = 0; i < 8; ++i) hills.push_back({pos(rng), pos(rng), height(rng), sigma(rng)});
    std::vector<float> z(202 * 202, 0.0F);
    for (int r = 0; r < 202; ++r)
        for (int c = 0; c < 202; ++c)
            for (const auto& [x, y, a, sg] : hills)
                z[static_cast<std::size_t>(r) * 202 + c] += static_cast<float>(
                    a * std::exp(-((c - x) * (c - x) + (r - y) * (r - y)) / (2 * sg * sg)));
    return std::make_shared<const offroad::terrain::Terrain>(
        offroad::terrain::Terrain::from_elevation(std::move(z), 202, 202, 455000.0 - 2.0,
                                                  6234000.0 + 2.0, 2.0));
}

// Property: on random hills (MapBuilder::set_terrain paints the cells steeper than 20 degrees
// steep), every route (time objective: cost_search with the grade) keeps its samples every 0.25 m
// farther than the clearance from every steep cell's slope sample (its centre: the ground rule's
// measure for steep ground), and the terrain under every sample is at most 20 + 1 degrees.
TEST(TimeObjectiveSlope, RandomHillsRoutesKeepClearOfSteepGround) {
    int routed = 0;
    int steep_maps = 0;
    for (unsigned seed = 1; seed <= 8; ++seed) {
        SynthMap t({});
        const auto hills = random_hills(seed);
        t.builder->set_terrain(hills, 20.0);
        const auto& m = t.builder->map();
        steep_maps += m.count_classes()[static_cast<std::size_t>(CellClass::steep)] > 500 ? 1 : 0;
        Planner planner(*t.builder);
        std::mt19937 rng(seed);
        std::uniform_real_distribution<double> pos(10.0, 390.0);
        for (int q = 0; q < 4; ++q) {
            PlannerParams p = global_params(Objective::time);
            p.drivable = (q % 2) == 1;
            const auto r = planner.plan(t.pose(pos(rng), pos(rng)), t.pose(pos(rng), pos(rng)), p);
            if (!r.ok()) continue;
            ++routed;
            const double c = p.clearance_m - 0.05;
            const int reach = static_cast<int>(std::ceil(c)) + 1;
            for (const XY& s : t.samples(r.route)) {
                const auto slope = hills->slope_deg(m.grid().grid_to_planning(s.x, s.y));
                ASSERT_TRUE(slope.has_value());
                ASSERT_LE(*slope, 21.0)
                    << "seed " << seed << " query " << q << " at " << s.x << ", " << s.y;
                const int sx = static_cast<int>(std::floor(s.x));
                const int sy = static_cast<int>(std::floor(s.y));
                for (int y = std::max(0, sy - reach); y <= std::min(399, sy + reach); ++y) {
                    for (int x = std::max(0, sx - reach); x <= std::min(399, sx + reach); ++x) {
                        if (m.at(x, y) != CellClass::steep) continue;
                        ASSERT_GT(std::hypot(x + 0.5 - s.x, y + 0.5 - s.y), c)
                            << "seed " << seed << " query " << q << " at " << s.x << ", " << s.y;
                    }
                }
            }
        }
    }
    EXPECT_GE(steep_maps, 4);  // the hills do make steep ground
    EXPECT_GT(routed, 10);
}

}  // namespace

// CostField's regions against a brute-force reading of random grids: each block's free cells
// carry the same region exactly when a 4-connected path inside the block joins them, and two
// regions are adjacent exactly when a legal step (no corner cutting) joins cells of theirs.
TEST(CostFieldRegions, MatchABruteForceReadingOfRandomGrids) {
    for (const unsigned seed : {1U, 2U, 3U}) {
        std::mt19937 rng(seed);
        const int w = 61;
        const int h = 47;
        std::bernoulli_distribution wall(seed == 3 ? 0.5 : 0.3);
        std::vector<CellClass> cls(static_cast<std::size_t>(w * h));
        for (auto& c : cls) c = wall(rng) ? CellClass::obstacle : CellClass::free;
        const RandomCostGrid g = painted_grid(
            w, h, [&](int x, int y) { return cls[static_cast<std::size_t>(y * w + x)]; });
        const int b = 8;
        const offroad::search::CostField f(g.grid, g.map, b);
        // Connectivity inside each block by a flood fill of its own.
        std::vector<int> comp(static_cast<std::size_t>(w * h), -1);
        int next = 0;
        for (int y = 0; y < h; ++y) {
            for (int x = 0; x < w; ++x) {
                if (!g.grid.free(x, y) || comp[static_cast<std::size_t>(y * w + x)] >= 0) continue;
                std::vector<Cell> stack{{x, y}};
                comp[static_cast<std::size_t>(y * w + x)] = next;
                while (!stack.empty()) {
                    const Cell c = stack.back();
                    stack.pop_back();
                    for (const auto& [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
                        const int nx = c.x + dx;
                        const int ny = c.y + dy;
                        if (!g.grid.free(nx, ny) || nx / b != x / b || ny / b != y / b) continue;
                        auto& k = comp[static_cast<std::size_t>(ny * w + nx)];
                        if (k >= 0) continue;
                        k = next;
                        stack.push_back({nx, ny});
                    }
                }
                ++next;
            }
        }
        EXPECT_EQ(f.region_count(), static_cast<std::uint32_t>(next)) << seed;
        std::map<std::uint32_t, int> region_to_comp;
        std::set<std::pair<std::uint32_t, std::uint32_t>> want;
        for (int y = 0; y < h; ++y) {
            for (int x = 0; x < w; ++x) {
                if (!g.grid.free(x, y)) continue;
                const std::uint32_t r = f.region_of(x, y);
                ASSERT_LT(r, f.region_count());
                EXPECT_EQ(f.region_block(r),
                          static_cast<std::uint32_t>((y / b) * f.blocks_x() + x / b));
                const auto [it, fresh] =
                    region_to_comp.emplace(r, comp[static_cast<std::size_t>(y * w + x)]);
                EXPECT_EQ(it->second, comp[static_cast<std::size_t>(y * w + x)]) << x << " " << y;
                for (int dy = -1; dy <= 1; ++dy) {
                    for (int dx = -1; dx <= 1; ++dx) {
                        const int nx = x + dx;
                        const int ny = y + dy;
                        if ((dx == 0 && dy == 0) || !g.grid.free(nx, ny)) continue;
                        if (dx != 0 && dy != 0 &&
                            (!g.grid.free(x + dx, y) || !g.grid.free(x, y + dy)))
                            continue;
                        if (nx / b == x / b && ny / b == y / b) continue;
                        want.insert({r, f.region_of(nx, ny)});
                    }
                }
            }
        }
        EXPECT_EQ(region_to_comp.size(), static_cast<std::size_t>(next));  // one region a part
        std::set<std::pair<std::uint32_t, std::uint32_t>> got;
        for (std::uint32_t r = 0; r < f.region_count(); ++r)
            for (auto it = f.adjacent_begin(r); it != f.adjacent_end(r); ++it) got.insert({r, *it});
        EXPECT_EQ(got, want) << seed;
        EXPECT_GT(want.size(), 20U);
        // A cell not free in the grid of a block with several regions has none.
        for (int y = 0; y < h; ++y) {
            for (int x = 0; x < w; ++x) {
                if (!g.grid.free(x, y) && f.regions(x / b, y / b) != 1) {
                    EXPECT_EQ(f.region_of(x, y), offroad::search::CostField::kNoRegion);
                }
            }
        }
    }
}

// The comfort re-search of a leg under a non-uniform cost: a wall at x = 200 with a one-cell gap
// on the straight line (open at the required clearance, closed at the comfort clearance) and a
// wide gap 80 cells aside (open at both). The plain path takes the narrow gap; the comfort path
// must go round by the wide one, which the corridors round the search grid's coarse path (rows
// 100 +- 64) do not reach: with the comfort grid's own field it is found, without it not; and
// when the comfort grid has no gap at all its parts say so before any search.
TEST(LegSearcherComfort, TheComfortGridsOwnFieldFindsABerthTheSearchGridsCorridorMisses) {
    const auto paint = [](bool narrow, bool wide) {
        return painted_grid(400, 200, [=](int x, int y) {
            const bool gap = (narrow && y == 100) || (wide && y >= 10 && y <= 30);
            return x == 200 && !gap ? CellClass::obstacle : CellClass::free;
        });
    };
    const RandomCostGrid g = paint(true, true);
    const RandomCostGrid comfort = paint(false, true);
    const RandomCostGrid sealed = paint(false, false);
    const TravelCost cost(offroad::terrain::default_profile(), Objective::time, nullptr);
    const offroad::search::CostField field(g.grid, g.map, 16);
    const offroad::search::CostField comfort_field(comfort.grid, g.map, 16);
    const offroad::search::GridComponents comfort_parts(comfort.grid);
    const offroad::search::GridComponents sealed_parts(sealed.grid);
    offroad::common::Stopwatch clock;
    offroad::search::SearchWorkspace ws;
    offroad::planner::PlannerParams params;
    params.clearance_m = 1.0;
    params.comfort_clearance_m = 1.5;
    params.comfort_detour = 0.5;
    const offroad::planner::SearchBudget budget{&clock, 10.0, nullptr};
    offroad::planner::LegPricing pricing;
    pricing.cost = &cost;
    pricing.field = &field;
    const Cell a{100, 100};
    const Cell b{300, 100};
    const auto through_wide = [](const std::vector<Cell>& path) {
        return std::any_of(path.begin(), path.end(),
                           [](const Cell& c) { return c.x == 200 && c.y >= 10 && c.y <= 30; });
    };
    {  // without the comfort grid's field: the corridors miss the wide gap
        offroad::planner::LegSearcher s(g.grid, &comfort.grid, 0.5, ws, params, budget, pricing);
        const auto leg = s.search(a, b);
        ASSERT_TRUE(leg.found());
        EXPECT_FALSE(leg.comfort);
        EXPECT_FALSE(through_wide(leg.r.path));
    }
    pricing.comfort_field = &comfort_field;
    pricing.comfort_parts = &comfort_parts;
    {
        offroad::planner::LegSearcher s(g.grid, &comfort.grid, 0.5, ws, params, budget, pricing);
        const auto leg = s.search(a, b);
        ASSERT_TRUE(leg.found());
        EXPECT_TRUE(leg.comfort);
        EXPECT_TRUE(through_wide(leg.r.path));
        for (const auto& c : leg.r.path)
            EXPECT_TRUE(comfort.grid.free(c.x, c.y)) << c.x << " " << c.y;
        EXPECT_LE(leg.cost, 1.5 * offroad::search::path_cost(g.map, cost, leg.plain_path) + 1e-9);
        EXPECT_FALSE(through_wide(leg.plain_path));
    }
    {  // the comfort grid sealed: no comfort search at all (the plain search's expansions only)
        pricing.comfort_field = nullptr;
        pricing.comfort_parts = &sealed_parts;
        offroad::planner::LegSearcher s(g.grid, &sealed.grid, 0.5, ws, params, budget, pricing);
        const auto leg = s.search(a, b);
        ASSERT_TRUE(leg.found());
        EXPECT_FALSE(leg.comfort);
        offroad::planner::LegSearcher plain(g.grid, nullptr, 0.5, ws, params, budget, pricing);
        ASSERT_TRUE(plain.search(a, b).found());
        EXPECT_EQ(s.expanded(), plain.expanded());
    }
}

// The guide's coarse steps carry the grade between block centres when the grade steers the
// search: a 6 m hill (sigma 10 m) astride the straight line between the ends. Priced by ground
// speed alone the coarse path runs over the hilltop's block; with the grade it goes round, and
// the guided search's path costs within 5 % of the exact optimum under that grade.
TEST(GuidedCostSearch, TheGuideGoesRoundAHillWhenTheGradeSteers) {
    const int w = 240;
    const int h = 120;
    const RandomCostGrid g = painted_grid(w, h, [](int, int) { return CellClass::free; });
    const int pw = w / 2 + 4;
    const int ph = h / 2 + 4;
    std::vector<float> z(static_cast<std::size_t>(pw) * ph);
    for (int r = 0; r < ph; ++r) {
        for (int c = 0; c < pw; ++c) {
            const double x = c - 2.0 + 0.5 - 60.0;  // pixel centre from the hilltop, metres
            const double y = r - 2.0 + 0.5 - 30.0;
            z[static_cast<std::size_t>(r) * pw + c] =
                static_cast<float>(6.0 * std::exp(-(x * x + y * y) / (2.0 * 100.0)));
        }
    }
    const auto dem =
        offroad::terrain::Terrain::from_elevation(std::move(z), pw, ph, -2.0, 2.0, 1.0);
    const TravelCost flat(offroad::terrain::default_profile(), Objective::time, nullptr);
    const TravelCost hilly(offroad::terrain::default_profile(), Objective::time, &dem);
    const offroad::search::CostField field(g.grid, g.map, 8);
    offroad::search::SearchWorkspace ws;
    const Cell s{10, 60};
    const Cell t{230, 60};
    const std::uint32_t top = static_cast<std::uint32_t>((60 / 8) * field.blocks_x() + 120 / 8);
    const auto on_top = [&](const std::vector<std::uint32_t>& blocks) {
        return std::find(blocks.begin(), blocks.end(), top) != blocks.end();
    };
    EXPECT_TRUE(on_top(offroad::search::guided_block_path(g.grid, field, flat, s, t, ws)));
    EXPECT_FALSE(on_top(offroad::search::guided_block_path(g.grid, field, hilly, s, t, ws)));
    const auto r = offroad::search::guided_cost_search(g.grid, field, hilly, s, t, ws);
    ASSERT_EQ(r.status, offroad::search::SearchStatus::found);
    const double want = g.dijkstra(hilly, s, t);
    EXPECT_GE(r.cost, want * (1.0 - 1e-9));
    EXPECT_LE(r.cost, want * 1.05);
    std::vector<Cell> straight;
    for (int x = s.x; x <= t.x; ++x) straight.push_back({x, 60});
    EXPECT_LT(r.cost, offroad::search::path_cost(g.map, hilly, straight));
}

// A fast track through slow blocks: open ground two cells wide through forest, off the straight
// line. A block the track crosses is mostly forest (a mean of its classes would hide the track);
// its crossing rate along the track is open ground's, so the coarse path follows the track and
// the search finds the route along it, within 3 % of Dijkstra's (straight through the forest
// costs about 1.6 times as much).
TEST(GuidedCostSearch, TheGuideFollowsAFastTrackThroughForestBlocks) {
    const auto track = [](int x, int y) {
        const bool north_south = (x >= 20 && x < 22) || (x >= 378 && x < 380);
        return (north_south && y >= 100 && y <= 200) || (y >= 100 && y < 102 && x >= 20 && x < 380);
    };
    const RandomCostGrid g = painted_grid(
        400, 300, [&](int x, int y) { return track(x, y) ? CellClass::free : CellClass::forest; });
    const int b = offroad::search::CostSearchOptions{}.block_cells;
    const offroad::search::CostField field(g.grid, g.map, b);
    const TravelCost cost(offroad::terrain::default_profile(), Objective::time, nullptr);
    offroad::search::SearchWorkspace ws;
    const Cell s{20, 200};
    const Cell t{379, 200};
    std::vector<Cell> straight;
    for (int x = s.x; x <= t.x; ++x) straight.push_back({x, 200});
    const double want = g.dijkstra(cost, s, t);
    ASSERT_LT(want, 0.7 * offroad::search::path_cost(g.map, cost, straight));  // the track wins
    const auto blocks = offroad::search::guided_block_path(g.grid, field, cost, s, t, ws);
    ASSERT_FALSE(blocks.empty());
    int on_track_row = 0;  // blocks of the coarse path in the track's row of blocks
    for (const auto k : blocks)
        on_track_row +=
            static_cast<int>(k / static_cast<std::uint32_t>(field.blocks_x())) == 100 / b;
    EXPECT_GE(on_track_row, (378 - 22) / b);  // the coarse path runs along the track's blocks
    const auto r = offroad::search::guided_cost_search(g.grid, field, cost, s, t, ws);
    ASSERT_EQ(r.status, offroad::search::SearchStatus::found);
    expect_valid_path(g.grid, r.path, s, t);
    EXPECT_GE(r.cost, want * (1.0 - 1e-9));
    EXPECT_LE(r.cost, want * 1.03);
}

/// A 2000 x 2000 cell map (0.5 m cells) laid out like a mapped landscape: open ground with
/// random patches of forest, scrub, grass and wetland (rectangles and discs of 20-300 cells),
/// random open-ground tracks two cells wide through them and small buildings (blocked).
RandomCostGrid patchwork_grid(unsigned seed) {
    constexpr int n = 2000;
    std::mt19937 rng(seed);
    std::vector<std::uint8_t> cls(static_cast<std::size_t>(n) * n,
                                  static_cast<std::uint8_t>(CellClass::free));
    const auto put = [&](int x, int y, CellClass c) {
        if (x >= 0 && y >= 0 && x < n && y < n)
            cls[static_cast<std::size_t>(y) * n + static_cast<std::size_t>(x)] =
                static_cast<std::uint8_t>(c);
    };
    const std::array<CellClass, 4> ground{CellClass::forest, CellClass::scrub, CellClass::grass,
                                          CellClass::wetland};
    std::uniform_int_distribution<int> pos(0, n - 1);
    std::uniform_int_distribution<int> size(20, 300);
    std::uniform_int_distribution<int> kind(0, 3);
    for (int i = 0; i < 260; ++i) {
        const int cx = pos(rng);
        const int cy = pos(rng);
        const int a = size(rng);
        const int b = size(rng);
        const CellClass c = ground[static_cast<std::size_t>(kind(rng))];
        const bool disc = i % 2 == 0;
        for (int y = cy - b / 2; y < cy + b / 2; ++y)
            for (int x = cx - a / 2; x < cx + a / 2; ++x)
                if (!disc || std::hypot((x - cx) / (0.5 * a), (y - cy) / (0.5 * b)) <= 1.0)
                    put(x, y, c);
    }
    for (int i = 0; i < 24; ++i) {  // tracks: straight runs between random points
        const double x0 = pos(rng);
        const double y0 = pos(rng);
        const double x1 = pos(rng);
        const double y1 = pos(rng);
        const int steps = static_cast<int>(std::hypot(x1 - x0, y1 - y0)) + 1;
        for (int k = 0; k <= steps; ++k) {
            const int x = static_cast<int>(x0 + (x1 - x0) * k / steps);
            const int y = static_cast<int>(y0 + (y1 - y0) * k / steps);
            for (int d = 0; d < 2; ++d) {
                put(x + d, y, CellClass::free);
                put(x, y + d, CellClass::free);
            }
        }
    }
    std::uniform_int_distribution<int> house(6, 24);
    for (int i = 0; i < 400; ++i) {
        const int x0 = pos(rng);
        const int y0 = pos(rng);
        const int a = house(rng);
        const int b = house(rng);
        for (int y = y0; y < y0 + b; ++y)
            for (int x = x0; x < x0 + a; ++x) put(x, y, CellClass::obstacle);
    }
    return painted_grid(n, n, [&](int x, int y) {
        return static_cast<CellClass>(
            cls[static_cast<std::size_t>(y) * n + static_cast<std::size_t>(x)]);
    });
}

/// Smooth hills (metres, 1 m pixels) over a w x h cell map at 0.5 m cells: a sum of six random
/// bumps 60-250 m across and up to 25 m high — grades up to about 25 %, smooth at the scale of a
/// block, as a DEM is (SRTM's 30 m pixels, interpolated).
offroad::terrain::Terrain hills_dem(int w, int h, unsigned seed) {
    const int pw = w / 2 + 4;
    const int ph = h / 2 + 4;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> px(0.0, pw);
    std::uniform_real_distribution<double> py(0.0, ph);
    std::uniform_real_distribution<double> radius(30.0, 125.0);
    std::uniform_real_distribution<double> height(-25.0, 25.0);
    std::vector<std::array<double, 4>> bumps(6);
    for (auto& b : bumps) b = {px(rng), py(rng), radius(rng), height(rng)};
    std::vector<float> z(static_cast<std::size_t>(pw) * ph);
    for (int r = 0; r < ph; ++r) {
        for (int c = 0; c < pw; ++c) {
            double v = 100.0;
            for (const auto& [bx, by, rad, top] : bumps)
                v += top * std::exp(-((c - bx) * (c - bx) + (r - by) * (r - by)) / (rad * rad));
            z[static_cast<std::size_t>(r) * pw + c] = static_cast<float>(v);
        }
    }
    return offroad::terrain::Terrain::from_elevation(std::move(z), pw, ph, -2.0, 2.0, 1.0);
}

// The bound of the guided search (issue 28): on 2000 x 2000 cell patchwork maps, flat and with
// hills_dem's grade, the guided search's cost (default options, the planner's block size) is within
// 1 % of the exact optimum (cost_search, equal to a plain Dijkstra by the test above) at the median
// and within 3 % at worst, over pairs 300 to 2000 cells apart.
TEST(GuidedCostSearch, WithinOnePercentMedianAndThreeWorstOfTheOptimumOnLargeMaps) {
    std::vector<double> ratios;
    for (unsigned seed = 1; seed <= 4; ++seed) {
        const RandomCostGrid g = patchwork_grid(seed);
        const auto dem = hills_dem(2000, 2000, seed);
        const TravelCost cost(offroad::terrain::default_profile(), Objective::time,
                              seed % 2 == 0 ? &dem : nullptr);
        const offroad::search::CostField field(g.grid, g.map,
                                               offroad::search::CostSearchOptions{}.block_cells);
        offroad::search::SearchWorkspace ws;
        std::mt19937 rng(seed * 7919U);
        int pairs = 0;
        while (pairs < 4) {
            const Cell s = random_free(g, rng);
            const Cell t = random_free(g, rng);
            if (std::hypot(s.x - t.x, s.y - t.y) < 300.0) continue;
            const auto exact = offroad::search::cost_search(g.grid, field, cost, s, t, ws);
            if (exact.status != offroad::search::SearchStatus::found) continue;
            const auto r = offroad::search::guided_cost_search(g.grid, field, cost, s, t, ws);
            ASSERT_EQ(r.status, offroad::search::SearchStatus::found);
            expect_valid_path(g.grid, r.path, s, t);
            EXPECT_GE(r.cost, exact.cost * (1.0 - 1e-9));
            ratios.push_back(r.cost / exact.cost);
            std::printf("seed %u pair %d: guided/exact %.4f (%zu / %zu expansions)\n", seed, pairs,
                        ratios.back(), r.expanded, exact.expanded);
            ++pairs;
        }
    }
    std::sort(ratios.begin(), ratios.end());
    const double median = 0.5 * (ratios[ratios.size() / 2 - 1] + ratios[ratios.size() / 2]);
    std::printf("guided/exact over %zu pairs: median %.4f, worst %.4f\n", ratios.size(), median,
                ratios.back());
    EXPECT_LE(median, 1.01);
    EXPECT_LE(ratios.back(), 1.03);
}
