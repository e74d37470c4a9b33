// Tests for offroad/smoothing: the Voronoi field (corridor, single obstacle, brute force) and the
// smoother (staircase, clearance guard, random-map property, corridor centring, timing).

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <limits>
#include <numbers>
#include <queue>
#include <random>
#include <set>
#include <vector>

#include "offroad/local/local_grid.hpp"
#include "offroad/search/distance_transform.hpp"
#include "offroad/smoothing/smoother.hpp"
#include "offroad/smoothing/voronoi_field.hpp"

namespace {

using offroad::geo::XY;
using offroad::local::LocalGrid;
using offroad::smoothing::build_voronoi_field;
using offroad::smoothing::discrete_curvature;
using offroad::smoothing::path_clear;
using offroad::smoothing::smooth_path;
using offroad::smoothing::smoothing_cost;
using offroad::smoothing::SmoothInput;
using offroad::smoothing::SmootherParams;
using offroad::smoothing::SmoothResult;
using offroad::smoothing::VoronoiField;

constexpr double kInf = std::numeric_limits<double>::infinity();

std::size_t idx(const LocalGrid& g, int i, int j) {
    return static_cast<std::size_t>(j) * static_cast<std::size_t>(g.width) + static_cast<std::size_t>(i);
}

/// Fills distance_m from blocked like cut_local_grid does (1e9 when nothing is blocked).
void finish_grid(LocalGrid& g) {
    const auto sq = offroad::search::squared_edt(g.blocked, g.width, g.height);
    g.distance_m.resize(sq.size());
    for (std::size_t k = 0; k < sq.size(); ++k)
        g.distance_m[k] = std::isinf(sq[k]) ? 1e9f : static_cast<float>(std::sqrt(sq[k]) * g.cell_m);
}

LocalGrid empty_grid(int w, int h, double cell_m) {
    LocalGrid g;
    g.width = w;
    g.height = h;
    g.cell_m = cell_m;
    g.blocked.assign(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), 0);
    return g;
}

void block_rect(LocalGrid& g, int i0, int j0, int i1, int j1) {  // inclusive
    for (int j = std::max(0, j0); j <= std::min(g.height - 1, j1); ++j)
        for (int i = std::max(0, i0); i <= std::min(g.width - 1, i1); ++i) g.blocked[idx(g, i, j)] = 1;
}

double path_length(const std::vector<XY>& p) {
    double s = 0.0;
    for (std::size_t k = 1; k < p.size(); ++k) s += std::hypot(p[k].x - p[k - 1].x, p[k].y - p[k - 1].y);
    return s;
}

double max_abs_kappa(const std::vector<XY>& p) {
    double m = 0.0;
    for (std::size_t i = 1; i + 1 < p.size(); ++i) m = std::max(m, std::fabs(discrete_curvature(p, i)));
    return m;
}

double heading(const XY& a, const XY& b) { return std::atan2(b.y - a.y, b.x - a.x); }

/// Exact distance (metres) from a point to the nearest blocked cell centre.
double brute_distance(const LocalGrid& g, const std::vector<XY>& centres, const XY& q) {
    double best = kInf;
    for (const XY& c : centres) best = std::min(best, (c.x - q.x) * (c.x - q.x) + (c.y - q.y) * (c.y - q.y));
    (void)g;
    return std::sqrt(best);
}

std::vector<XY> blocked_centres(const LocalGrid& g) {
    std::vector<XY> c;
    for (int j = 0; j < g.height; ++j)
        for (int i = 0; i < g.width; ++i)
            if (g.blocked[idx(g, i, j)] != 0) c.push_back({(i + 0.5) * g.cell_m, (j + 0.5) * g.cell_m});
    return c;
}

/// Points every step_m along the polyline (plus the last vertex).
std::vector<XY> resample(const std::vector<XY>& p, double step_m) {
    std::vector<XY> out;
    double carry = 0.0;
    for (std::size_t k = 1; k < p.size(); ++k) {
        const double len = std::hypot(p[k].x - p[k - 1].x, p[k].y - p[k - 1].y);
        double s = carry;
        for (; s < len; s += step_m) {
            const double t = s / len;
            out.push_back({p[k - 1].x + t * (p[k].x - p[k - 1].x), p[k - 1].y + t * (p[k].y - p[k - 1].y)});
        }
        carry = s - len;
    }
    out.push_back(p.back());
    return out;
}

// ---------------------------------------------------------------- Voronoi field

TEST(VoronoiField, CorridorCentreLine) {
    LocalGrid g = empty_grid(60, 13, 0.5);
    block_rect(g, 0, 0, 59, 0);
    block_rect(g, 0, 12, 59, 12);
    finish_grid(g);
    const VoronoiField f = build_voronoi_field(g, 1.0, 5.0);
    EXPECT_EQ(f.obstacle_count(), 2);
    for (int i = 0; i < 60; ++i) {
        // Rows 1..11 are free; the centre line is row 6 (3 m from both walls).
        EXPECT_LE(f.voronoi_distance_m(i, 6), 0.5 + 1e-6) << i;
        EXPECT_NEAR(f.cell_value(i, 6), 0.0, 1e-6) << i;
        // Ties at the centre row go to the lower wall, so rows 6 and 7 are both edge cells.
        for (int j = 1; j < 6; ++j) EXPECT_GT(f.cell_value(i, j), f.cell_value(i, j + 1)) << i << "," << j;
        for (int j = 11; j > 7; --j) EXPECT_GT(f.cell_value(i, j), f.cell_value(i, j - 1)) << i << "," << j;
        EXPECT_NEAR(f.voronoi_distance_m(i, 1), 2.5, 0.5 + 1e-6);
    }
    // Largest near the walls, interpolation between cell centres, gradient pointing to the walls.
    EXPECT_GT(f.value(10.0, 0.75), 0.4);
    EXPECT_LT(f.value(10.0, 3.25), 1e-6);
    EXPECT_LT(f.gradient(10.0, 1.6).y, 0.0);
    EXPECT_GT(f.gradient(10.0, 4.9).y, 0.0);
}

TEST(VoronoiField, SingleObstacleProfile) {
    LocalGrid g = empty_grid(41, 37, 0.5);
    block_rect(g, 18, 16, 21, 19);
    finish_grid(g);
    const double alpha = 1.3, dmax = 4.0;
    const VoronoiField f = build_voronoi_field(g, alpha, dmax);
    EXPECT_EQ(f.obstacle_count(), 1);
    for (int j = 0; j < g.height; ++j) {
        for (int i = 0; i < g.width; ++i) {
            EXPECT_FALSE(f.is_voronoi_edge(i, j));
            EXPECT_TRUE(std::isinf(f.voronoi_distance_m(i, j)));
            const double d = g.distance_m[idx(g, i, j)];
            const double expect = g.blocked[idx(g, i, j)] != 0 ? 1.0
                                  : d >= dmax                  ? 0.0
                                                               : alpha / (alpha + d) * ((d - dmax) / dmax) * ((d - dmax) / dmax);
            EXPECT_NEAR(f.cell_value(i, j), expect, 1e-6) << i << "," << j;
        }
    }
}

TEST(VoronoiField, EmptyGridIsZero) {
    LocalGrid g = empty_grid(10, 8, 0.5);
    finish_grid(g);
    const VoronoiField f = build_voronoi_field(g, 1.0, 5.0);
    EXPECT_EQ(f.obstacle_count(), 0);
    for (int j = 0; j < 8; ++j)
        for (int i = 0; i < 10; ++i) EXPECT_EQ(f.cell_value(i, j), 0.0f);
    EXPECT_THROW(build_voronoi_field(g, 0.0, 5.0), std::invalid_argument);
}

/// Brute force: component labels, all nearest labels per cell (ties kept as sets), the certain
/// and possible Voronoi edges, and exhaustive distances. The implementation breaks ties one way;
/// its edges must contain every certain edge and lie within the possible ones, its d_v must equal
/// the exhaustive distance to its own edges and lie between the two bounds, and V_f must follow.
TEST(VoronoiField, MatchesBruteForce) {
    std::mt19937 rng(7);
    for (int trial = 0; trial < 12; ++trial) {
        const int w = 20 + static_cast<int>(rng() % 15), h = 18 + static_cast<int>(rng() % 15);
        LocalGrid g = empty_grid(w, h, 0.5);
        const int blobs = 2 + static_cast<int>(rng() % 5);
        for (int b = 0; b < blobs; ++b) {
            const int i0 = static_cast<int>(rng() % static_cast<unsigned>(w));
            const int j0 = static_cast<int>(rng() % static_cast<unsigned>(h));
            block_rect(g, i0, j0, i0 + static_cast<int>(rng() % 4), j0 + static_cast<int>(rng() % 4));
        }
        for (int s = 0; s < 4; ++s)
            g.blocked[idx(g, static_cast<int>(rng() % static_cast<unsigned>(w)), static_cast<int>(rng() % static_cast<unsigned>(h)))] = 1;
        finish_grid(g);
        const double alpha = 1.0, dmax = 5.0;
        const VoronoiField f = build_voronoi_field(g, alpha, dmax);

        // Components (8-connected) by flood fill.
        const std::size_t n = g.blocked.size();
        std::vector<int> comp(n, 0);
        int count = 0;
        for (int j = 0; j < h; ++j)
            for (int i = 0; i < w; ++i) {
                if (g.blocked[idx(g, i, j)] == 0 || comp[idx(g, i, j)] != 0) continue;
                ++count;
                std::queue<std::pair<int, int>> q;
                q.push({i, j});
                comp[idx(g, i, j)] = count;
                while (!q.empty()) {
                    auto [ci, cj] = q.front();
                    q.pop();
                    for (int dj = -1; dj <= 1; ++dj)
                        for (int di = -1; di <= 1; ++di) {
                            const int ni = ci + di, nj = cj + dj;
                            if (ni < 0 || nj < 0 || ni >= w || nj >= h) continue;
                            if (g.blocked[idx(g, ni, nj)] == 0 || comp[idx(g, ni, nj)] != 0) continue;
                            comp[idx(g, ni, nj)] = count;
                            q.push({ni, nj});
                        }
                }
            }
        ASSERT_EQ(f.obstacle_count(), count);
        // Label maps must agree up to renaming.
        std::vector<int> rename(static_cast<std::size_t>(count) + 1, -1);
        for (std::size_t k = 0; k < n; ++k) {
            if (g.blocked[k] == 0) continue;
            const int i = static_cast<int>(k % static_cast<std::size_t>(w)), j = static_cast<int>(k / static_cast<std::size_t>(w));
            const int mine = f.nearest_obstacle(i, j);
            ASSERT_GE(mine, 1);
            if (rename[static_cast<std::size_t>(mine)] < 0) rename[static_cast<std::size_t>(mine)] = comp[k];
            ASSERT_EQ(rename[static_cast<std::size_t>(mine)], comp[k]);
        }
        // Nearest label sets.
        std::vector<std::set<int>> near(n);
        for (int j = 0; j < h; ++j)
            for (int i = 0; i < w; ++i) {
                long best = std::numeric_limits<long>::max();
                std::set<int> labels;
                for (int bj = 0; bj < h; ++bj)
                    for (int bi = 0; bi < w; ++bi) {
                        if (g.blocked[idx(g, bi, bj)] == 0) continue;
                        const long d2 = static_cast<long>(bi - i) * (bi - i) + static_cast<long>(bj - j) * (bj - j);
                        if (d2 < best) {
                            best = d2;
                            labels.clear();
                        }
                        if (d2 == best) labels.insert(comp[idx(g, bi, bj)]);
                    }
                near[idx(g, i, j)] = labels;
                EXPECT_EQ(labels.count(rename[static_cast<std::size_t>(f.nearest_obstacle(i, j))]), 1u) << i << "," << j;
            }
        std::vector<std::uint8_t> certain(n, 0), possible(n, 0);
        for (int j = 0; j < h; ++j)
            for (int i = 0; i < w; ++i) {
                if (g.blocked[idx(g, i, j)] != 0) continue;
                const auto& lp = near[idx(g, i, j)];
                const int nb[4][2] = {{i - 1, j}, {i + 1, j}, {i, j - 1}, {i, j + 1}};
                for (const auto& c : nb) {
                    if (c[0] < 0 || c[1] < 0 || c[0] >= w || c[1] >= h) continue;
                    const auto& ln = near[idx(g, c[0], c[1])];
                    if (lp.size() == 1 && ln.size() == 1 && *lp.begin() != *ln.begin()) certain[idx(g, i, j)] = 1;
                    for (int a : lp)
                        for (int b : ln)
                            if (a != b) possible[idx(g, i, j)] = 1;
                }
            }
        std::vector<std::uint8_t> mine(n, 0);
        for (int j = 0; j < h; ++j)
            for (int i = 0; i < w; ++i) {
                const std::size_t k = idx(g, i, j);
                mine[k] = f.is_voronoi_edge(i, j) ? 1 : 0;
                if (certain[k] != 0) {
                    EXPECT_TRUE(mine[k] != 0) << "missing edge " << i << "," << j;
                }
                if (mine[k] != 0) {
                    EXPECT_TRUE(possible[k] != 0) << "spurious edge " << i << "," << j;
                }
            }
        auto exhaustive = [&](const std::vector<std::uint8_t>& seeds, int i, int j) {
            double best = kInf;
            for (int bj = 0; bj < h; ++bj)
                for (int bi = 0; bi < w; ++bi)
                    if (seeds[idx(g, bi, bj)] != 0) best = std::min(best, std::hypot(bi - i, bj - j) * g.cell_m);
            return best;
        };
        for (int j = 0; j < h; ++j)
            for (int i = 0; i < w; ++i) {
                const double dv = f.voronoi_distance_m(i, j);
                const double own = exhaustive(mine, i, j);
                if (std::isinf(own)) {
                    EXPECT_TRUE(std::isinf(dv));
                } else {
                    EXPECT_NEAR(dv, own, 1e-5) << i << "," << j;
                }
                EXPECT_GE(dv + 1e-5, exhaustive(possible, i, j));
                EXPECT_LE(dv - 1e-5, exhaustive(certain, i, j));
                const double d = g.distance_m[idx(g, i, j)];
                double vf = 0.0;
                if (g.blocked[idx(g, i, j)] != 0) {
                    vf = 1.0;
                } else if (d < dmax) {
                    const double fac = std::isinf(own) ? 1.0 : own / (d + own);
                    vf = alpha / (alpha + d) * fac * (d - dmax) * (d - dmax) / (dmax * dmax);
                }
                EXPECT_NEAR(f.cell_value(i, j), vf, 1e-5) << i << "," << j;
            }
    }
}

// ---------------------------------------------------------------- smoother

TEST(Smooth, GradientMatchesFiniteDifferences) {
    LocalGrid g = empty_grid(80, 40, 0.5);
    block_rect(g, 30, 0, 34, 8);
    block_rect(g, 10, 30, 60, 33);
    finish_grid(g);
    const VoronoiField f = build_voronoi_field(g, 1.0, 5.0);
    std::vector<XY> p;
    for (int k = 0; k <= 50; ++k) p.push_back({2.1 + 0.5 * k + 0.05 * std::cos(k * 1.7), 9.1 + 0.6 * std::sin(k * 0.9)});
    const SmootherParams prm;
    const double kappa_max = 0.3;
    std::vector<XY> grad;
    const double J = offroad::smoothing::smoothing_cost_and_gradient(f, p, kappa_max, prm, grad);
    EXPECT_NEAR(J, smoothing_cost(f, p, kappa_max, prm), 1e-12);
    ASSERT_EQ(grad.size(), p.size());
    const double h = 1e-6;
    for (std::size_t i = 0; i < p.size(); ++i) {
        for (int axis = 0; axis < 2; ++axis) {
            auto q = p;
            (axis == 0 ? q[i].x : q[i].y) += h;
            const double jp = smoothing_cost(f, q, kappa_max, prm);
            (axis == 0 ? q[i].x : q[i].y) -= 2 * h;
            const double jm = smoothing_cost(f, q, kappa_max, prm);
            const double fd = (jp - jm) / (2 * h);
            const double an = axis == 0 ? grad[i].x : grad[i].y;
            EXPECT_NEAR(an, fd, 1e-5 * std::max(1.0, std::fabs(fd))) << i << " axis " << axis;
        }
    }
}

TEST(Smooth, StaircaseInOpenSpace) {
    LocalGrid g = empty_grid(120, 80, 0.5);
    block_rect(g, 110, 70, 119, 79);  // something far away so distances are finite
    finish_grid(g);
    const VoronoiField f = build_voronoi_field(g, 1.0, 5.0);
    std::vector<XY> p{{2.0, 5.0}, {5.0, 5.0}};
    for (int s = 0; s < 15; ++s) {
        p.push_back({p.back().x + 1.0, p.back().y});
        p.push_back({p.back().x, p.back().y + 1.0});
    }
    p.push_back({p.back().x + 3.0, p.back().y});
    SmoothInput in;
    in.points_m = p;
    in.kappa_max = 0.5;
    in.clearance_m = 1.0;
    ASSERT_TRUE(path_clear(g, p, in.clearance_m));
    const SmoothResult r = smooth_path(f, g, in);
    ASSERT_GE(r.points_m.size(), 4u);
    EXPECT_LT(r.cost_after, r.cost_before);
    EXPECT_LT(path_length(r.points_m), path_length(p) - 1.0);
    EXPECT_EQ(r.points_m.front().x, p.front().x);
    EXPECT_EQ(r.points_m.front().y, p.front().y);
    EXPECT_EQ(r.points_m.back().x, p.back().x);
    EXPECT_EQ(r.points_m.back().y, p.back().y);
    EXPECT_NEAR(heading(r.points_m[0], r.points_m[1]), 0.0, 1e-12);
    const std::size_t n = r.points_m.size();
    EXPECT_NEAR(heading(r.points_m[n - 2], r.points_m[n - 1]), 0.0, 1e-12);
    EXPECT_LT(r.max_abs_curvature, 0.5 * std::numbers::pi / 0.5);  // input corners: (π/2) / 0.5 m
    EXPECT_TRUE(r.feasible) << "max |k| " << r.max_abs_curvature << " clearance " << r.min_clearance_m;
    EXPECT_LE(r.max_abs_curvature, in.kappa_max + 1e-6);
    std::printf("staircase: %zu points, J %.4f -> %.4f, length %.2f -> %.2f, max|k| %.3f, %d iterations\n", n,
                r.cost_before, r.cost_after, path_length(p), path_length(r.points_m), r.max_abs_curvature,
                r.iterations);
}

TEST(Smooth, PathHuggingAnObstacleStaysClear) {
    LocalGrid g = empty_grid(200, 50, 0.5);
    block_rect(g, 30, 0, 60, 20);  // block x 15..30.5 m, y 0..10.5 m (top centres at 10.25)
    finish_grid(g);
    const VoronoiField f = build_voronoi_field(g, 1.0, 5.0);
    const double clearance = 1.0;
    // A path just above the block (cell centres 1.5 m above the top face centres), with kinks.
    std::vector<XY> p{{2.0, 12.25}, {14.0, 12.25}, {15.0, 11.75}, {32.0, 11.75}, {45.0, 11.75},
                      {46.0, 12.25}, {60.0, 11.75}, {75.0, 11.75}, {78.0, 14.0}, {90.0, 14.0}};
    ASSERT_TRUE(path_clear(g, p, clearance));
    SmoothInput in;
    in.points_m = p;
    in.kappa_max = 0.4;
    in.clearance_m = clearance;
    const SmoothResult r = smooth_path(f, g, in);
    double mind = 0.0;
    EXPECT_TRUE(path_clear(g, r.points_m, clearance, &mind)) << mind;  // the guard keeps every step clear
    EXPECT_GT(r.min_clearance_m, clearance);
    EXPECT_LT(r.cost_after, r.cost_before);
    const auto centres = blocked_centres(g);
    const double hd = 0.5 * g.cell_m * std::numbers::sqrt2;
    for (const XY& q : resample(r.points_m, 0.1)) EXPECT_GT(brute_distance(g, centres, q), clearance - hd - 1e-9);
    // Pushed away from the block where the path was closest.
    double y_near = 0.0;
    for (const XY& q : r.points_m)
        if (std::fabs(q.x - 22.0) < 0.3) y_near = q.y;
    EXPECT_GT(y_near, 11.75);
}

/// 8-connected BFS over cells with distance_m > clearance, no corner cutting; cell-centre path.
std::vector<XY> grid_path(const LocalGrid& g, double clearance, int si, int sj, int gi, int gj) {
    const auto ok = [&](int i, int j) {
        return i >= 0 && j >= 0 && i < g.width && j < g.height && g.distance_m[idx(g, i, j)] > clearance;
    };
    if (!ok(si, sj) || !ok(gi, gj)) return {};
    std::vector<int> parent(g.blocked.size(), -1);
    std::queue<int> q;
    parent[idx(g, si, sj)] = static_cast<int>(idx(g, si, sj));
    q.push(static_cast<int>(idx(g, si, sj)));
    while (!q.empty()) {
        const int c = q.front();
        q.pop();
        const int ci = c % g.width, cj = c / g.width;
        if (ci == gi && cj == gj) break;
        for (int dj = -1; dj <= 1; ++dj)
            for (int di = -1; di <= 1; ++di) {
                if (di == 0 && dj == 0) continue;
                const int ni = ci + di, nj = cj + dj;
                if (!ok(ni, nj) || (di != 0 && dj != 0 && (!ok(ci + di, cj) || !ok(ci, cj + dj)))) continue;
                if (parent[idx(g, ni, nj)] >= 0) continue;
                parent[idx(g, ni, nj)] = c;
                q.push(static_cast<int>(idx(g, ni, nj)));
            }
    }
    if (parent[idx(g, gi, gj)] < 0) return {};
    std::vector<XY> path;
    for (int c = static_cast<int>(idx(g, gi, gj));; c = parent[static_cast<std::size_t>(c)]) {
        path.push_back({(c % g.width + 0.5) * g.cell_m, (c / g.width + 0.5) * g.cell_m});
        if (parent[static_cast<std::size_t>(c)] == c) break;
    }
    std::reverse(path.begin(), path.end());
    return path;
}

TEST(Smooth, RandomMapsNeverCollide) {
    std::mt19937 rng(2024);
    int feasible = 0, total = 0;
    for (int trial = 0; trial < 25; ++trial) {
        LocalGrid g = empty_grid(90, 70, 0.5);
        const int rects = 8 + static_cast<int>(rng() % 10);
        for (int r = 0; r < rects; ++r) {
            const int i0 = static_cast<int>(rng() % 90), j0 = static_cast<int>(rng() % 70);
            block_rect(g, i0, j0, i0 + 1 + static_cast<int>(rng() % 8), j0 + 1 + static_cast<int>(rng() % 8));
        }
        finish_grid(g);
        const double clearance = 0.5 + 0.25 * static_cast<double>(rng() % 4);
        const std::vector<XY> p = grid_path(g, clearance, 3, 3 + static_cast<int>(rng() % 60), 86,
                                            3 + static_cast<int>(rng() % 60));
        if (p.size() < 3 || !path_clear(g, p, clearance)) continue;
        const VoronoiField f = build_voronoi_field(g, 1.0, 5.0);
        SmoothInput in;
        in.points_m = p;
        in.kappa_max = (trial % 5 == 0) ? kInf : 0.3 + 0.1 * static_cast<double>(rng() % 5);
        in.clearance_m = clearance;
        const SmoothResult r = smooth_path(f, g, in);
        ++total;
        EXPECT_LE(r.cost_after, r.cost_before);
        EXPECT_EQ(r.points_m.front().x, p.front().x);
        EXPECT_EQ(r.points_m.back().y, p.back().y);
        // The guard keeps the path clear even when the curvature limit is missed.
        EXPECT_TRUE(path_clear(g, r.points_m, clearance)) << trial;
        if (!r.feasible) continue;
        ++feasible;
        // Tolerance: the clearance is checked on cells (centre-to-centre distances), and a point
        // is at most half a cell diagonal from the centre of a cell containing it.
        const double hd = 0.5 * g.cell_m * std::numbers::sqrt2;
        const auto centres = blocked_centres(g);
        for (const XY& q : resample(r.points_m, 0.1))
            ASSERT_GT(brute_distance(g, centres, q), clearance - hd - 1e-9) << trial;
        // Curvature on the result's own vertices (a 0.1 m resample concentrates each vertex's turn
        // on 0.1 m and is not a curvature estimate).
        EXPECT_LE(max_abs_kappa(r.points_m), in.kappa_max + 1e-6);
    }
    std::printf("random maps: %d smoothed, %d feasible\n", total, feasible);
    EXPECT_GE(total, 10);
    EXPECT_GE(feasible, total / 3);
}

TEST(Smooth, NarrowCorridorPulledToCentre) {
    LocalGrid g = empty_grid(84, 16, 0.5);
    block_rect(g, 0, 0, 83, 1);
    block_rect(g, 0, 14, 83, 15);
    finish_grid(g);
    const VoronoiField f = build_voronoi_field(g, 1.0, 5.0);
    // Free rows 2..13; the centre line is y = 4.0 m. The path runs at y = 2.25 m.
    std::vector<XY> p{{1.0, 2.25}, {41.0, 2.25}};
    SmoothInput in;
    in.points_m = p;
    in.kappa_max = 0.5;
    in.clearance_m = 0.6;
    in.fix_start_heading = false;
    in.fix_end_heading = false;
    const SmoothResult r = smooth_path(f, g, in);
    EXPECT_TRUE(r.feasible);
    EXPECT_LT(r.cost_after, r.cost_before);
    double mid_y = 0.0;
    for (const XY& q : r.points_m)
        if (std::fabs(q.x - 21.0) < 0.26) mid_y = q.y;
    std::printf("corridor: middle y %.3f (centre 4.0, start 2.25), %d iterations\n", mid_y, r.iterations);
    EXPECT_GT(mid_y, 3.5);
    EXPECT_LT(mid_y, 4.5);
}

double thread_cpu_ms() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
}

TEST(Smooth, Timing600Points) {
    LocalGrid g = empty_grid(700, 100, 0.5);
    std::mt19937 rng(5);
    for (int r = 0; r < 60; ++r) {
        const int i0 = static_cast<int>(rng() % 700), j0 = static_cast<int>(rng() % 100);
        if (std::abs(j0 - 50) < 14) continue;  // keep a band for the path
        block_rect(g, i0, j0, i0 + static_cast<int>(rng() % 6), j0 + static_cast<int>(rng() % 6));
    }
    finish_grid(g);
    const auto t0 = std::chrono::steady_clock::now();
    const VoronoiField f = build_voronoi_field(g, 1.0, 5.0);
    const auto t1 = std::chrono::steady_clock::now();
    const double cpu0 = thread_cpu_ms();
    // 300 m staircase-ish path at y ~ 25 m, vertices every 2 m (densified to 600+ points).
    std::vector<XY> p{{20.0, 25.0}, {22.0, 25.0}};
    for (int k = 2; k <= 150; ++k)
        p.push_back({20.0 + 2.0 * k, 25.0 + ((k / 3) % 2 == 0 ? 0.0 : 1.0) + 1.5 * std::sin(k * 0.1)});
    SmoothInput in;
    in.points_m = p;
    in.kappa_max = 0.25;
    in.clearance_m = 1.0;
    ASSERT_TRUE(path_clear(g, p, in.clearance_m));
    const SmoothResult r = smooth_path(f, g, in);
    const double cpu_ms = thread_cpu_ms() - cpu0;
    const auto t2 = std::chrono::steady_clock::now();
    const double field_ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
    const double smooth_ms = std::chrono::duration<double, std::milli>(t2 - t1).count();
    std::printf("timing: field %.2f ms, smoothing %zu points %.2f ms wall, %.2f ms CPU (%d iterations), J %.3f -> %.3f, feasible %d, max|k| %.3f\n",
                field_ms, r.points_m.size(), smooth_ms, cpu_ms, r.iterations, r.cost_before, r.cost_after,
                static_cast<int>(r.feasible), r.max_abs_curvature);
    EXPECT_GE(r.points_m.size(), 600u);
    EXPECT_LT(r.cost_after, r.cost_before);
    // Speed is reported above, not asserted: timings belong to benchmarks, not unit tests.
}

}  // namespace
