// Tests for offroad/search: the occupancy bitmap (word scans, transpose), the exact and striped
// distance transforms against brute force, and A* / JPS against a dense Dijkstra written here.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <numbers>
#include <queue>
#include <random>
#include <string>
#include <vector>

#include "offroad/common/stats.hpp"
#include "offroad/map/intermediate_map.hpp"
#include "offroad/search/distance_transform.hpp"
#include "offroad/search/grid_search.hpp"
#include "offroad/search/occupancy.hpp"

namespace {

using offroad::map::CellClass;
using offroad::map::IntermediateMap;
using offroad::search::Cell;
using offroad::search::OccupancyGrid;
using offroad::search::SearchLimits;
using offroad::search::SearchResult;
using offroad::search::SearchStatus;
using offroad::search::SearchWorkspace;

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Random blocked cells with the given density, plus `rects` random rectangles.
std::vector<std::uint8_t> random_cells(int w, int h, double density, int rects, std::mt19937& rng) {
    std::vector<std::uint8_t> cells(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
    std::bernoulli_distribution blocked(density);
    for (auto& c : cells) c = blocked(rng) ? 1 : 0;
    for (int i = 0; i < rects; ++i) {
        const int rw = std::uniform_int_distribution<int>(1, std::max(1, w / 4))(rng);
        const int rh = std::uniform_int_distribution<int>(1, std::max(1, h / 4))(rng);
        const int x0 = std::uniform_int_distribution<int>(0, w - 1)(rng);
        const int y0 = std::uniform_int_distribution<int>(0, h - 1)(rng);
        for (int y = y0; y < std::min(h, y0 + rh); ++y)
            for (int x = x0; x < std::min(w, x0 + rw); ++x)
                cells[static_cast<std::size_t>(y) * static_cast<std::size_t>(w) +
                      static_cast<std::size_t>(x)] = 1;
    }
    return cells;
}

/// Reference single-source shortest paths: Dijkstra on dense arrays, 8-connected, no corner
/// cutting. Distances in cells; +inf where unreachable.
std::vector<double> dijkstra(const OccupancyGrid& g, Cell start) {
    const int w = g.width();
    const int h = g.height();
    std::vector<double> dist(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), kInf);
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> pq;
    const auto at = [w](int x, int y) {
        return static_cast<std::size_t>(y) * static_cast<std::size_t>(w) +
               static_cast<std::size_t>(x);
    };
    if (g.blocked(start.x, start.y)) return dist;
    dist[at(start.x, start.y)] = 0.0;
    pq.push({0.0, static_cast<int>(at(start.x, start.y))});
    while (!pq.empty()) {
        const auto [d, i] = pq.top();
        pq.pop();
        const int x = i % w;
        const int y = i / w;
        if (d > dist[at(x, y)]) continue;
        for (int dy = -1; dy <= 1; ++dy) {
            for (int dx = -1; dx <= 1; ++dx) {
                if (dx == 0 && dy == 0) continue;
                const int nx = x + dx;
                const int ny = y + dy;
                if (g.blocked(nx, ny)) continue;
                if (dx != 0 && dy != 0 && (g.blocked(x + dx, y) || g.blocked(x, y + dy))) continue;
                const double nd = d + (dx != 0 && dy != 0 ? std::numbers::sqrt2 : 1.0);
                if (nd < dist[at(nx, ny)] - 1e-12) {
                    dist[at(nx, ny)] = nd;
                    pq.push({nd, static_cast<int>(at(nx, ny))});
                }
            }
        }
    }
    return dist;
}

/// Checks that a found path runs from start to goal with legal steps and costs length_cells.
void expect_legal_path(const OccupancyGrid& g, const SearchResult& r, Cell start, Cell goal) {
    ASSERT_EQ(r.status, SearchStatus::found);
    ASSERT_FALSE(r.path.empty());
    EXPECT_EQ(r.path.front(), start);
    EXPECT_EQ(r.path.back(), goal);
    double len = 0.0;
    for (std::size_t i = 0; i < r.path.size(); ++i) {
        const Cell c = r.path[i];
        ASSERT_TRUE(g.free(c.x, c.y)) << "blocked path cell " << c.x << "," << c.y;
        if (i == 0) continue;
        const Cell p = r.path[i - 1];
        const int dx = c.x - p.x;
        const int dy = c.y - p.y;
        ASSERT_TRUE(std::abs(dx) <= 1 && std::abs(dy) <= 1 && (dx != 0 || dy != 0))
            << "not an 8-neighbour step at " << i;
        if (dx != 0 && dy != 0) {
            ASSERT_TRUE(g.free(p.x + dx, p.y) && g.free(p.x, p.y + dy))
                << "corner cut at " << p.x << "," << p.y << " -> " << c.x << "," << c.y;
            len += std::numbers::sqrt2;
        } else {
            len += 1.0;
        }
    }
    EXPECT_NEAR(len, r.length_cells, 1e-9);
}

Cell random_free_cell(const OccupancyGrid& g, std::mt19937& rng) {
    std::uniform_int_distribution<int> dx(0, g.width() - 1);
    std::uniform_int_distribution<int> dy(0, g.height() - 1);
    for (;;) {
        const Cell c{dx(rng), dy(rng)};
        if (g.free(c.x, c.y)) return c;
    }
}

/// Runs both searches from `start` to several goals and compares with Dijkstra.
void compare_with_dijkstra(const OccupancyGrid& g, std::mt19937& rng, int queries,
                           SearchWorkspace& ws, const std::string& what) {
    for (int q = 0; q < queries; ++q) {
        const Cell start = random_free_cell(g, rng);
        const std::vector<double> dist = dijkstra(g, start);
        for (int k = 0; k < 4; ++k) {
            const Cell goal = random_free_cell(g, rng);
            const double expected =
                dist[static_cast<std::size_t>(goal.y) * static_cast<std::size_t>(g.width()) +
                     static_cast<std::size_t>(goal.x)];
            const SearchResult a = offroad::search::astar(g, start, goal, ws);
            const SearchResult j = offroad::search::jps(g, start, goal, ws);
            SCOPED_TRACE(what + " start " + std::to_string(start.x) + "," +
                         std::to_string(start.y) + " goal " + std::to_string(goal.x) + "," +
                         std::to_string(goal.y));
            if (expected == kInf) {
                EXPECT_EQ(a.status, SearchStatus::no_path);
                EXPECT_EQ(j.status, SearchStatus::no_path);
                EXPECT_TRUE(a.path.empty());
                EXPECT_TRUE(j.path.empty());
                continue;
            }
            ASSERT_EQ(a.status, SearchStatus::found);
            ASSERT_EQ(j.status, SearchStatus::found);
            EXPECT_NEAR(a.length_cells, expected, 1e-9);
            EXPECT_NEAR(j.length_cells, expected, 1e-9);
            expect_legal_path(g, a, start, goal);
            expect_legal_path(g, j, start, goal);
        }
    }
}

// ---------------------------------------------------------------------------------------------
// OccupancyGrid

TEST(SearchOccupancy, Transpose64x64MatchesNaive) {
    std::mt19937_64 rng(7);
    std::array<std::uint64_t, 64> m{};
    for (auto& w : m) w = rng();
    const auto orig = m;
    offroad::search::transpose_64x64(m.data());
    for (int i = 0; i < 64; ++i)
        for (int j = 0; j < 64; ++j)
            ASSERT_EQ((m[static_cast<std::size_t>(j)] >> i) & 1U,
                      (orig[static_cast<std::size_t>(i)] >> j) & 1U)
                << i << "," << j;
}

TEST(SearchOccupancy, BitsScansAndTransposeAgreeWithCells) {
    std::mt19937 rng(11);
    for (const auto& [w, h] : std::vector<std::pair<int, int>>{{1, 1},
                                                               {1, 70},
                                                               {70, 1},
                                                               {63, 65},
                                                               {64, 64},
                                                               {65, 63},
                                                               {128, 3},
                                                               {130, 129},
                                                               {200, 77}}) {
        const auto cells = random_cells(w, h, 0.3, 2, rng);
        OccupancyGrid g = OccupancyGrid::from_cells(cells, w, h);
        ASSERT_EQ(g.width(), w);
        ASSERT_EQ(g.height(), h);
        const auto cell = [&](int x, int y) {
            if (x < 0 || y < 0 || x >= w || y >= h) return true;
            return cells[static_cast<std::size_t>(y) * static_cast<std::size_t>(w) +
                         static_cast<std::size_t>(x)] != 0;
        };
        std::size_t blocked = 0;
        for (int y = -1; y <= h; ++y) {
            for (int x = -1; x <= w; ++x) {
                ASSERT_EQ(g.blocked(x, y), cell(x, y)) << w << "x" << h << " at " << x << "," << y;
                ASSERT_EQ(g.free(x, y), !cell(x, y));
                if (g.contains(x, y) && cell(x, y)) ++blocked;
            }
        }
        EXPECT_EQ(g.blocked_count(), blocked);
        // Row words and column words hold the same bits; padding bits are set.
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < 64 * g.words_per_row(); ++x)
                ASSERT_EQ((g.row_words(y)[x >> 6] >> (x & 63)) & 1U,
                          x >= w ? 1U : (cell(x, y) ? 1U : 0U));
        for (int x = 0; x < w; ++x)
            for (int y = 0; y < 64 * g.words_per_column(); ++y)
                ASSERT_EQ((g.column_words(x)[y >> 6] >> (y & 63)) & 1U,
                          y >= h ? 1U : (cell(x, y) ? 1U : 0U));
        // Guard rows and columns, and anything farther out, are all blocked.
        for (const int y : {-3, -1, h, h + 2})
            for (int k = 0; k < g.words_per_row(); ++k)
                ASSERT_EQ(g.row_words(y)[k], ~std::uint64_t{0}) << y;
        for (const int x : {-3, -1, w, w + 2})
            for (int k = 0; k < g.words_per_column(); ++k)
                ASSERT_EQ(g.column_words(x)[k], ~std::uint64_t{0}) << x;
        // Word scans against walking cell by cell.
        for (int y = 0; y < h; ++y) {
            for (int x = 0; x < w; ++x) {
                int e = 1;
                while (!cell(x + e, y)) ++e;
                int wv = 1;
                while (!cell(x - wv, y)) ++wv;
                int n = 1;
                while (!cell(x, y - n)) ++n;
                int s = 1;
                while (!cell(x, y + s)) ++s;
                ASSERT_EQ(g.distance_to_blocked_east(x, y), e) << x << "," << y;
                ASSERT_EQ(g.distance_to_blocked_west(x, y), wv) << x << "," << y;
                ASSERT_EQ(g.distance_to_blocked_north(x, y), n) << x << "," << y;
                ASSERT_EQ(g.distance_to_blocked_south(x, y), s) << x << "," << y;
            }
        }
        // set_blocked keeps both copies in sync.
        const int x = w / 2;
        const int y = h / 2;
        g.set_blocked(x, y, true);
        EXPECT_TRUE(g.blocked(x, y));
        EXPECT_NE((g.column_words(x)[y >> 6] >> (y & 63)) & 1U, 0U);
        g.set_blocked(x, y, false);
        EXPECT_TRUE(g.free(x, y));
        EXPECT_EQ((g.column_words(x)[y >> 6] >> (y & 63)) & 1U, 0U);
        if (x + 1 < w) {
            g.set_blocked(x + 1, y, false);
            EXPECT_GE(g.distance_to_blocked_west(x + 1, y), 2);
        }
    }
}

TEST(SearchOccupancy, MemoryIsTwoBitsPerCell) {
    const OccupancyGrid g(5150, 16900);
    const std::size_t rows = 81 * (16900 + 2) * 8;  // ceil(5150 / 64) words per row, 2 guard rows
    const std::size_t cols = 265 * (5150 + 2) * 8;  // ceil(16900 / 64) words per column, 2 guards
    EXPECT_EQ(g.memory_bytes(), rows + cols + 265 * 8);
    EXPECT_LT(g.memory_bytes(), 22u * 1024 * 1024);
    EXPECT_EQ(g.blocked_count(), 0u);
    EXPECT_THROW(OccupancyGrid(-1, 3), std::length_error);
    EXPECT_THROW(OccupancyGrid(70000, 70000), std::length_error);
}

// ---------------------------------------------------------------------------------------------
// Distance transforms

TEST(SearchEdt, OneDimensionalMatchesBruteForce) {
    std::mt19937 rng(3);
    for (int trial = 0; trial < 200; ++trial) {
        const int n = std::uniform_int_distribution<int>(1, 40)(rng);
        std::vector<double> f(static_cast<std::size_t>(n));
        for (auto& v : f)
            v = std::bernoulli_distribution(0.3)(rng)
                    ? kInf
                    : std::uniform_int_distribution<int>(0, 30)(rng);
        std::vector<double> out(f.size());
        offroad::search::squared_edt_1d(f, out);
        for (int q = 0; q < n; ++q) {
            double best = kInf;
            for (int p = 0; p < n; ++p)
                if (f[static_cast<std::size_t>(p)] < kInf)
                    best = std::min(best, (q - p) * (q - p) + f[static_cast<std::size_t>(p)]);
            ASSERT_EQ(out[static_cast<std::size_t>(q)], best) << "trial " << trial << " q " << q;
        }
    }
}

TEST(SearchEdt, SquaredEdtMatchesBruteForce) {
    std::mt19937 rng(5);
    for (int trial = 0; trial < 60; ++trial) {
        const int w = std::uniform_int_distribution<int>(1, 40)(rng);
        const int h = std::uniform_int_distribution<int>(1, 40)(rng);
        const double density = std::uniform_real_distribution<double>(0.0, 0.3)(rng);
        const auto cells = random_cells(w, h, density, trial % 3, rng);
        const std::vector<float> d = offroad::search::squared_edt(cells, w, h);
        ASSERT_EQ(d.size(), cells.size());
        for (int y = 0; y < h; ++y) {
            for (int x = 0; x < w; ++x) {
                long long best = -1;
                for (int oy = 0; oy < h; ++oy)
                    for (int ox = 0; ox < w; ++ox)
                        if (cells[static_cast<std::size_t>(oy * w + ox)] != 0) {
                            const long long d2 = static_cast<long long>(ox - x) * (ox - x) +
                                                 static_cast<long long>(oy - y) * (oy - y);
                            if (best < 0 || d2 < best) best = d2;
                        }
                const float got = d[static_cast<std::size_t>(y * w + x)];
                if (best < 0) {
                    ASSERT_EQ(got, offroad::search::kNoObstacle);
                } else {
                    ASSERT_EQ(got, static_cast<float>(best))
                        << "trial " << trial << " at " << x << "," << y;
                }
            }
        }
    }
    EXPECT_TRUE(offroad::search::squared_edt({}, 0, 0).empty());
    EXPECT_THROW(offroad::search::squared_edt({0, 1}, 3, 1), std::invalid_argument);
}

/// Brute-force inflation: within radius of an obstacle (or of the outside, when it counts).
std::vector<std::uint8_t> brute_inflate(const std::vector<std::uint8_t>& cells, int w, int h,
                                        double radius, bool border) {
    const long long limit = offroad::search::max_inflated_squared_distance(radius);
    std::vector<std::uint8_t> out(cells.size(), 0);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            long long best = std::numeric_limits<long long>::max();
            if (border) {
                const long long e = std::min({x + 1, w - x, y + 1, h - y});
                best = e * e;
            }
            for (int oy = 0; oy < h; ++oy)
                for (int ox = 0; ox < w; ++ox)
                    if (cells[static_cast<std::size_t>(oy * w + ox)] != 0)
                        best = std::min(best, static_cast<long long>(ox - x) * (ox - x) +
                                                  static_cast<long long>(oy - y) * (oy - y));
            out[static_cast<std::size_t>(y * w + x)] = best <= limit ? 1 : 0;
        }
    }
    return out;
}

std::vector<std::uint8_t> striped_inflate(const std::vector<std::uint8_t>& cells, int w, int h,
                                          double radius, bool border, int stripe) {
    offroad::search::InflateParams p;
    p.width = w;
    p.height = h;
    p.radius_cells = radius;
    p.border_is_obstacle = border;
    p.stripe_rows = stripe;
    std::vector<std::uint8_t> out(cells.size(), 7);
    int next_row = 0;
    offroad::search::inflate_obstacles(
        p,
        [&](int y, std::span<std::uint8_t> row) {
            EXPECT_TRUE(y >= 0 && y < h);
            std::copy_n(cells.begin() + static_cast<std::ptrdiff_t>(y) * w, w, row.begin());
        },
        [&](int y, std::span<const std::uint8_t> row) {
            EXPECT_EQ(y, next_row++);  // each row once, in order
            std::copy(row.begin(), row.end(), out.begin() + static_cast<std::ptrdiff_t>(y) * w);
        });
    EXPECT_EQ(next_row, h);
    return out;
}

TEST(SearchEdt, StripedInflationMatchesBruteForce) {
    std::mt19937 rng(9);
    for (int trial = 0; trial < 250; ++trial) {
        const int w = std::uniform_int_distribution<int>(1, 45)(rng);
        const int h = std::uniform_int_distribution<int>(1, 60)(rng);
        const double density = std::uniform_real_distribution<double>(0.0, 0.08)(rng);
        const auto cells = random_cells(w, h, density, trial % 2, rng);
        // Integer radii and square roots of integers hit the "equal counts as inside" edge.
        double radius = 0.0;
        switch (trial % 4) {
            case 0:
                radius = std::uniform_real_distribution<double>(0.0, 9.0)(rng);
                break;
            case 1:
                radius = std::uniform_int_distribution<int>(0, 8)(rng);
                break;
            case 2:
                radius = std::sqrt(std::uniform_int_distribution<int>(1, 60)(rng));
                break;
            default:
                radius = std::uniform_real_distribution<double>(0.0, 2.5)(rng);
                break;
        }
        const bool border = trial % 5 != 0;
        const int stripe = std::uniform_int_distribution<int>(1, 12)(rng);
        SCOPED_TRACE("trial " + std::to_string(trial) + ": " + std::to_string(w) + "x" +
                     std::to_string(h) + " radius " + std::to_string(radius) + " stripe " +
                     std::to_string(stripe) + (border ? " border" : ""));
        const auto expected = brute_inflate(cells, w, h, radius, border);
        EXPECT_EQ(striped_inflate(cells, w, h, radius, border, stripe), expected);
        EXPECT_EQ(striped_inflate(cells, w, h, radius, border, 256), expected);
    }
}

TEST(SearchEdt, SingleObstacleAcrossStripeEdges) {
    // One obstacle on each side of every stripe boundary: the halo must carry it over.
    const int w = 23;
    const int h = 40;
    for (const int stripe : {1, 2, 3, 5, 8}) {
        for (const int oy : {0, 4, 5, 7, 8, 9, 20, 39}) {
            std::vector<std::uint8_t> cells(static_cast<std::size_t>(w * h), 0);
            cells[static_cast<std::size_t>(oy * w + 11)] = 1;
            for (const double r : {1.0, 2.4, 3.0, 4.5}) {
                EXPECT_EQ(striped_inflate(cells, w, h, r, false, stripe),
                          brute_inflate(cells, w, h, r, false))
                    << "stripe " << stripe << " obstacle row " << oy << " radius " << r;
            }
        }
    }
}

TEST(SearchEdt, RejectsBadParameters) {
    offroad::search::InflateParams p;
    p.width = 3;
    p.height = 3;
    p.radius_cells = -1.0;
    const auto noop_read = [](int, std::span<std::uint8_t>) {};
    const auto noop_write = [](int, std::span<const std::uint8_t>) {};
    EXPECT_THROW(offroad::search::inflate_obstacles(p, noop_read, noop_write),
                 std::invalid_argument);
    p.radius_cells = 1.0;
    p.stripe_rows = 0;
    EXPECT_THROW(offroad::search::inflate_obstacles(p, noop_read, noop_write),
                 std::invalid_argument);
    EXPECT_EQ(offroad::search::max_inflated_squared_distance(2.0), 4);
    EXPECT_EQ(offroad::search::max_inflated_squared_distance(1.2 / 0.5), 5);
    EXPECT_EQ(offroad::search::max_inflated_squared_distance(0.0), 0);
    EXPECT_EQ(offroad::search::max_inflated_squared_distance(-0.1), -1);
}

/// A small intermediate map with random classes; `blocked_share` of the cells not traversable.
IntermediateMap random_map(int w, int h, double cell_size_m, double blocked_share,
                           std::mt19937& rng) {
    offroad::geo::GridSpec spec;
    spec.width = w;
    spec.height = h;
    spec.cell_size_m = cell_size_m;
    IntermediateMap m(spec);
    std::bernoulli_distribution blocked(blocked_share);
    std::uniform_int_distribution<int> free_class(0, 2);     // free, trail, road
    std::uniform_int_distribution<int> blocked_class(3, 7);  // obstacle .. outside
    for (auto& c : m.mutable_cells())
        c = static_cast<std::uint8_t>(blocked(rng) ? blocked_class(rng) : free_class(rng));
    return m;
}

TEST(SearchEdt, FromMapMatchesDefinition) {
    using offroad::search::CellDistance;
    std::mt19937 rng(13);
    for (int trial = 0; trial < 40; ++trial) {
        const int w = std::uniform_int_distribution<int>(1, 50)(rng);
        const int h = std::uniform_int_distribution<int>(1, 50)(rng);
        const double cell = trial % 2 == 0 ? 0.5 : 0.3;
        const IntermediateMap m = random_map(w, h, cell, 0.04, rng);
        for (const CellDistance rule : {CellDistance::cell_squares, CellDistance::centres}) {
            for (const double clearance : {0.0, 0.5, 1.0, 1.2, 2.0}) {
                const OccupancyGrid g = OccupancyGrid::from_map(m, clearance, nullptr, rule);
                // Definition in metres: traversable, and farther than clearance from every
                // non-traversable cell and every cell outside the map — measured between the
                // nearest points of the two cell squares (the ground rule), or between centres.
                for (int y = 0; y < h; ++y) {
                    for (int x = 0; x < w; ++x) {
                        bool is_free = m.traversable(x, y);
                        for (int oy = -1; oy <= h && is_free; ++oy) {
                            for (int ox = -1; ox <= w && is_free; ++ox) {
                                const bool obstacle = !m.contains(ox, oy) || !m.traversable(ox, oy);
                                if (!obstacle) continue;
                                const int dx = std::abs(ox - x);
                                const int dy = std::abs(oy - y);
                                const double d =
                                    rule == CellDistance::centres
                                        ? std::hypot(dx, dy) * cell
                                        : std::hypot(std::max(dx - 1, 0), std::max(dy - 1, 0)) *
                                              cell;
                                if (d <= clearance * (1 + 1e-9)) is_free = false;
                            }
                        }
                        ASSERT_EQ(g.free(x, y), is_free)
                            << "trial " << trial << " clearance " << clearance << " rule "
                            << static_cast<int>(rule) << " at " << x << "," << y;
                    }
                }
            }
        }
    }
}

TEST(SearchEdt, FromMapClearanceZeroIsTraversability) {
    std::mt19937 rng(17);
    const IntermediateMap m = random_map(300, 170, 0.5, 0.3, rng);
    // Centre to centre: clearance 0 is plain traversability.
    const OccupancyGrid g =
        OccupancyGrid::from_map(m, 0.0, nullptr, offroad::search::CellDistance::centres);
    for (int y = 0; y < m.height(); ++y)
        for (int x = 0; x < m.width(); ++x) ASSERT_EQ(g.free(x, y), m.traversable(x, y));
    // By the ground rule a cell that touches a blocked one (or the border) has no clearance.
    const OccupancyGrid ground = OccupancyGrid::from_map(m, 0.0);
    for (int y = 0; y < m.height(); ++y)
        for (int x = 0; x < m.width(); ++x) {
            bool touches = false;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx)
                    touches =
                        touches || !m.contains(x + dx, y + dy) || !m.traversable(x + dx, y + dy);
            ASSERT_EQ(ground.free(x, y), !touches) << x << "," << y;
        }
    EXPECT_THROW(OccupancyGrid::from_map(m, -1.0), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------
// Searches

TEST(SearchStatuses, EndpointsAndTrivialCases) {
    auto cells = std::vector<std::uint8_t>(20 * 10, 0);
    for (int y = 0; y < 10; ++y) cells[static_cast<std::size_t>(y * 20 + 10)] = 1;  // a full wall
    cells[static_cast<std::size_t>(3 * 20 + 3)] = 1;
    const OccupancyGrid g = OccupancyGrid::from_cells(cells, 20, 10);
    using Fn = SearchResult (*)(const OccupancyGrid&, Cell, Cell, const SearchLimits&);
    for (const Fn search :
         {static_cast<Fn>(offroad::search::astar), static_cast<Fn>(offroad::search::jps)}) {
        EXPECT_EQ(search(g, {3, 3}, {5, 5}, {}).status, SearchStatus::start_blocked);
        EXPECT_EQ(search(g, {5, 5}, {3, 3}, {}).status, SearchStatus::goal_blocked);
        EXPECT_EQ(search(g, {3, 3}, {3, 3}, {}).status, SearchStatus::start_blocked);
        EXPECT_EQ(search(g, {-1, 0}, {5, 5}, {}).status, SearchStatus::start_blocked);
        EXPECT_EQ(search(g, {5, 5}, {20, 0}, {}).status, SearchStatus::goal_blocked);
        const SearchResult none = search(g, {0, 0}, {19, 9}, {});
        EXPECT_EQ(none.status, SearchStatus::no_path);
        EXPECT_TRUE(none.path.empty());
        EXPECT_EQ(none.length_cells, 0.0);
        const SearchResult same = search(g, {4, 4}, {4, 4}, {});
        EXPECT_EQ(same.status, SearchStatus::found);
        EXPECT_EQ(same.length_cells, 0.0);
        ASSERT_EQ(same.path.size(), 1u);
        EXPECT_EQ(same.path[0], (Cell{4, 4}));
        const SearchResult one = search(g, {4, 4}, {5, 5}, {});
        EXPECT_EQ(one.status, SearchStatus::found);
        EXPECT_NEAR(one.length_cells, std::numbers::sqrt2, 1e-12);
        EXPECT_EQ(one.path.size(), 2u);
    }
    EXPECT_EQ(offroad::search::to_string(SearchStatus::goal_blocked), "goal_blocked");
    EXPECT_NEAR(offroad::search::octile_distance({0, 0}, {3, 7}), 4 + 3 * std::numbers::sqrt2,
                1e-12);
}

TEST(SearchStatuses, NoCornerCutting) {
    // . @      The only way from (0,0) to (1,1) would cut the corners of both blocked cells.
    // @ .
    const OccupancyGrid g = OccupancyGrid::from_cells(std::vector<std::uint8_t>{0, 1, 1, 0}, 2, 2);
    EXPECT_EQ(offroad::search::astar(g, {0, 0}, {1, 1}).status, SearchStatus::no_path);
    EXPECT_EQ(offroad::search::jps(g, {0, 0}, {1, 1}).status, SearchStatus::no_path);
    // One blocked corner is enough to forbid the diagonal: the path goes around (length 2).
    const OccupancyGrid h = OccupancyGrid::from_cells(std::vector<std::uint8_t>{0, 1, 0, 0}, 2, 2);
    EXPECT_NEAR(offroad::search::astar(h, {0, 0}, {1, 1}).length_cells, 2.0, 1e-12);
    EXPECT_NEAR(offroad::search::jps(h, {0, 0}, {1, 1}).length_cells, 2.0, 1e-12);
}

TEST(SearchStatuses, CancelAndTimeLimit) {
    std::mt19937 rng(19);
    // A serpentine of walls with pillars: long detours, many expansions for both searches.
    const int w = 300;
    const int h = 300;
    std::vector<std::uint8_t> cells(static_cast<std::size_t>(w * h), 0);
    for (int y = 2; y < h; y += 4)
        for (int x = 0; x < w; ++x)
            if ((y / 4) % 2 == 0 ? x < w - 1 : x > 0)
                cells[static_cast<std::size_t>(y * w + x)] = 1;
    for (std::size_t i = 0; i < cells.size(); ++i)  // pillars in the corridors' middle rows
        if ((i / w) % 4 == 0 && std::bernoulli_distribution(0.2)(rng)) cells[i] = 1;
    const OccupancyGrid g = OccupancyGrid::from_cells(cells, w, h);
    const Cell start{0, 0};
    const Cell goal = [&] {
        for (int x = 0; x < w; ++x)
            if (g.free(x, h - 1)) return Cell{x, h - 1};
        return Cell{0, 0};
    }();
    const SearchResult full = offroad::search::jps(g, start, goal);
    ASSERT_EQ(full.status, SearchStatus::found);
    ASSERT_GT(full.expanded, 1000u);
    std::atomic<bool> cancel{true};
    SearchLimits cancelled;
    cancelled.cancel = &cancel;
    EXPECT_EQ(offroad::search::astar(g, start, goal, cancelled).status, SearchStatus::cancelled);
    EXPECT_EQ(offroad::search::jps(g, start, goal, cancelled).status, SearchStatus::cancelled);
    SearchLimits no_time;
    no_time.time_limit_s = 0.0;
    const SearchResult a = offroad::search::astar(g, start, goal, no_time);
    EXPECT_EQ(a.status, SearchStatus::time_limit);
    EXPECT_TRUE(a.path.empty());
    EXPECT_EQ(offroad::search::jps(g, start, goal, no_time).status, SearchStatus::time_limit);
    cancel = false;
    const SearchResult ok = offroad::search::astar(g, start, goal, cancelled);
    EXPECT_EQ(ok.status, SearchStatus::found);
    EXPECT_NEAR(ok.length_cells, full.length_cells, 1e-9);
}

TEST(SearchRandomGrids, AstarAndJpsMatchDijkstra) {
    std::mt19937 rng(23);
    SearchWorkspace ws;
    int grids = 0;
    for (const double density : {0.0, 0.05, 0.15, 0.25, 0.35, 0.42}) {
        for (int trial = 0; trial < 16; ++trial) {
            const int w = std::uniform_int_distribution<int>(1, trial < 12 ? 60 : 200)(rng);
            const int h = std::uniform_int_distribution<int>(1, trial < 12 ? 60 : 200)(rng);
            const auto cells = random_cells(w, h, density, trial % 3, rng);
            if (std::count(cells.begin(), cells.end(), 0) == 0) continue;
            const OccupancyGrid g = OccupancyGrid::from_cells(cells, w, h);
            compare_with_dijkstra(g, rng, 3, ws,
                                  std::to_string(w) + "x" + std::to_string(h) + " density " +
                                      std::to_string(density));
            ++grids;
        }
    }
    EXPECT_GT(grids, 80);
}

TEST(SearchRandomGrids, StructuredGridsMatchDijkstra) {
    // Rooms, corridors and single-cell gaps exercise forced neighbours and diagonal pruning.
    std::mt19937 rng(29);
    SearchWorkspace ws;
    for (int trial = 0; trial < 12; ++trial) {
        const int w = std::uniform_int_distribution<int>(20, 130)(rng);
        const int h = std::uniform_int_distribution<int>(20, 130)(rng);
        std::vector<std::uint8_t> cells(static_cast<std::size_t>(w * h), 0);
        const int step = std::uniform_int_distribution<int>(3, 9)(rng);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                if ((x % step == 0 || y % step == 0) && std::bernoulli_distribution(0.8)(rng))
                    cells[static_cast<std::size_t>(y * w + x)] = 1;
        const OccupancyGrid g = OccupancyGrid::from_cells(cells, w, h);
        compare_with_dijkstra(g, rng, 3, ws, "rooms " + std::to_string(trial));
    }
}

TEST(SearchRandomGrids, ClearanceGridsMatchDijkstra) {
    std::mt19937 rng(31);
    SearchWorkspace ws;
    for (int trial = 0; trial < 10; ++trial) {
        const int w = std::uniform_int_distribution<int>(30, 160)(rng);
        const int h = std::uniform_int_distribution<int>(30, 160)(rng);
        const IntermediateMap m = random_map(w, h, 0.5, 0.02, rng);
        for (const double clearance : {0.0, 0.6, 1.2}) {
            const OccupancyGrid g = OccupancyGrid::from_map(m, clearance);
            if (g.blocked_count() == g.cell_count()) continue;
            compare_with_dijkstra(
                g, rng, 2, ws,
                "map " + std::to_string(trial) + " clearance " + std::to_string(clearance));
        }
    }
}

TEST(SearchRandomGrids, WorkspaceReuseAndFreshWorkspaceAgree) {
    std::mt19937 rng(37);
    const auto cells = random_cells(120, 90, 0.3, 2, rng);
    const OccupancyGrid g = OccupancyGrid::from_cells(cells, 120, 90);
    SearchWorkspace ws;
    for (int q = 0; q < 30; ++q) {
        const Cell s = random_free_cell(g, rng);
        const Cell t = random_free_cell(g, rng);
        const SearchResult a1 = offroad::search::astar(g, s, t, ws);
        const SearchResult a2 = offroad::search::astar(g, s, t);
        const SearchResult j1 = offroad::search::jps(g, s, t, ws);
        const SearchResult j2 = offroad::search::jps(g, s, t);
        EXPECT_EQ(a1.status, a2.status);
        EXPECT_EQ(a1.expanded, a2.expanded);  // deterministic
        EXPECT_EQ(j1.expanded, j2.expanded);
        ASSERT_EQ(a1.path.size(), a2.path.size());
        for (std::size_t i = 0; i < a1.path.size(); ++i) EXPECT_EQ(a1.path[i], a2.path[i]);
        ASSERT_EQ(j1.path.size(), j2.path.size());
        for (std::size_t i = 0; i < j1.path.size(); ++i) EXPECT_EQ(j1.path[i], j2.path[i]);
    }
    EXPECT_GT(ws.memory_bytes(), 0u);
}

TEST(SearchLargeGrid, HashedStateMatchesDense) {
    // Above the dense limit the searches use the hash table; same lengths as on a small copy.
    std::mt19937 rng(41);
    const int w = 2100;
    const int h = 2100;  // 4.4 M cells: hashed
    OccupancyGrid big(w, h);
    const auto cells = random_cells(150, 150, 0.3, 3, rng);
    const OccupancyGrid small = OccupancyGrid::from_cells(cells, 150, 150);
    for (int y = 0; y < 150; ++y)
        for (int x = 0; x < 150; ++x)
            if (small.blocked(x, y)) big.set_blocked(x, y);
    for (int y = 0; y < 151; ++y) big.set_blocked(150, y);  // wall it off like the small border
    for (int x = 0; x < 151; ++x) big.set_blocked(x, 150);
    SearchWorkspace ws;
    for (int q = 0; q < 20; ++q) {
        const Cell s = random_free_cell(small, rng);
        const Cell t = random_free_cell(small, rng);
        const SearchResult ds = offroad::search::astar(small, s, t, ws);
        const SearchResult ha = offroad::search::astar(big, s, t, ws);
        const SearchResult hj = offroad::search::jps(big, s, t, ws);
        ASSERT_EQ(ds.status, ha.status);
        ASSERT_EQ(ds.status, hj.status);
        if (ds.status != SearchStatus::found) continue;
        EXPECT_NEAR(ha.length_cells, ds.length_cells, 1e-9);
        EXPECT_NEAR(hj.length_cells, ds.length_cells, 1e-9);
        EXPECT_EQ(ha.expanded, ds.expanded);
        expect_legal_path(big, ha, s, t);
        expect_legal_path(big, hj, s, t);
    }
}

/// Whether the cells of a monotone path from a to b are all free and its diagonal steps legal:
/// diagonal first (first_diagonal) or straight first.
bool monotone_path_free(const OccupancyGrid& g, Cell a, Cell b, bool diagonal_first) {
    const int sx = (b.x > a.x) - (b.x < a.x);
    const int sy = (b.y > a.y) - (b.y < a.y);
    const int dx = std::abs(b.x - a.x);
    const int dy = std::abs(b.y - a.y);
    const int diag = std::min(dx, dy);
    const int straight = std::max(dx, dy) - diag;
    const int ox = dx > dy ? sx : 0;
    const int oy = dx > dy ? 0 : sy;
    Cell c = a;
    const auto step_diag = [&] {
        if (g.blocked(c.x + sx, c.y) || g.blocked(c.x, c.y + sy) || g.blocked(c.x + sx, c.y + sy))
            return false;
        c = {c.x + sx, c.y + sy};
        return true;
    };
    const auto step_straight = [&] {
        if (g.blocked(c.x + ox, c.y + oy)) return false;
        c = {c.x + ox, c.y + oy};
        return true;
    };
    for (int i = 0; i < (diagonal_first ? diag : straight); ++i)
        if (!(diagonal_first ? step_diag() : step_straight())) return false;
    for (int i = 0; i < (diagonal_first ? straight : diag); ++i)
        if (!(diagonal_first ? step_straight() : step_diag())) return false;
    return c == b;
}

TEST(SearchLargeGrid, JpsOnHugeOpenMap) {
    // 5000 x 16000 = 80 M cells (the size class of a planning map), free but for a few hundred
    // random rectangles. JPS state lives in the hash table, so memory stays small.
    std::mt19937 rng(43);
    const int w = 5000;
    const int h = 16000;
    OccupancyGrid g(w, h);
    for (int i = 0; i < 300; ++i) {
        const int rw = std::uniform_int_distribution<int>(5, 300)(rng);
        const int rh = std::uniform_int_distribution<int>(5, 300)(rng);
        const int x0 = std::uniform_int_distribution<int>(0, w - rw)(rng);
        const int y0 = std::uniform_int_distribution<int>(0, h - rh)(rng);
        for (int y = y0; y < y0 + rh; ++y)
            for (int x = x0; x < x0 + rw; ++x) g.set_blocked(x, y);
    }
    SearchWorkspace ws;
    int octile_checked = 0;
    int astar_checked = 0;
    offroad::common::Stopwatch sw;
    for (int q = 0; q < 40 && (octile_checked < 4 || astar_checked < 4); ++q) {
        const Cell s = random_free_cell(g, rng);
        Cell t{};
        const bool near = q % 2 == 1;
        if (near) {  // within ~600 cells: A* is quick enough there to compare
            std::uniform_int_distribution<int> off(-600, 600);
            t = {std::clamp(s.x + off(rng), 0, w - 1), std::clamp(s.y + off(rng), 0, h - 1)};
            if (g.blocked(t.x, t.y)) continue;
        } else {
            t = random_free_cell(g, rng);
        }
        const SearchResult j = offroad::search::jps(g, s, t, ws);
        SCOPED_TRACE("query " + std::to_string(q) + " " + std::to_string(s.x) + "," +
                     std::to_string(s.y) + " -> " + std::to_string(t.x) + "," +
                     std::to_string(t.y));
        ASSERT_EQ(j.status, SearchStatus::found);
        expect_legal_path(g, j, s, t);
        EXPECT_GE(j.length_cells, offroad::search::octile_distance(s, t) - 1e-9);
        if (monotone_path_free(g, s, t, true) || monotone_path_free(g, s, t, false)) {
            EXPECT_NEAR(j.length_cells, offroad::search::octile_distance(s, t), 1e-6);
            ++octile_checked;
        }
        if (near && astar_checked < 4) {
            const SearchResult a = offroad::search::astar(g, s, t, ws);
            ASSERT_EQ(a.status, SearchStatus::found);
            EXPECT_NEAR(j.length_cells, a.length_cells, 1e-6);
            expect_legal_path(g, a, s, t);
            ++astar_checked;
        }
    }
    EXPECT_GE(octile_checked, 2);
    EXPECT_GE(astar_checked, 4);
    EXPECT_LT(ws.memory_bytes(), 400u * 1024 * 1024);
    std::printf("huge open map: %d octile and %d A* comparisons in %.2f s, workspace %.1f MB\n",
                octile_checked, astar_checked, sw.elapsed_s(),
                static_cast<double>(ws.memory_bytes()) / (1024.0 * 1024.0));
}

}  // namespace
