// Hybrid A* on hand-made LocalGrids: exact ends, clearance, curvature bound, gaps, dead ends.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <queue>
#include <random>
#include <vector>

#include "offroad/collision/checker.hpp"
#include "offroad/hybrid/holonomic.hpp"
#include "offroad/hybrid/hybrid_astar.hpp"
#include "offroad/search/distance_transform.hpp"

namespace {

using offroad::hybrid::HybridParams;
using offroad::hybrid::HybridRequest;
using offroad::hybrid::HybridResult;
using offroad::hybrid::HybridStatus;
using offroad::kinematics::PathPoint;
using offroad::kinematics::Pose2;
using offroad::kinematics::Vehicle;
using offroad::kinematics::wrap_angle;
using offroad::local::LocalGrid;

constexpr double kPi = std::numbers::pi;

/// A LocalGrid built by hand: blocked rectangles, a blocked one-cell frame, exact distances.
class TestGrid {
  public:
    TestGrid(int width, int height, double cell_m = 0.5) {
        g_.width = width;
        g_.height = height;
        g_.cell_m = cell_m;
        g_.blocked.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 0);
        for (int i = 0; i < width; ++i) set(i, 0, 1), set(i, height - 1, 1);
        for (int j = 0; j < height; ++j) set(0, j, 1), set(width - 1, j, 1);
    }
    /// Sets (value 1) or clears (value 0) every cell whose centre is in [x0, x1) x [y0, y1) metres.
    TestGrid& fill(double x0, double y0, double x1, double y1, std::uint8_t value = 1) {
        for (int j = 0; j < g_.height; ++j)
            for (int i = 0; i < g_.width; ++i) {
                const double x = (i + 0.5) * g_.cell_m, y = (j + 0.5) * g_.cell_m;
                if (x >= x0 && x < x1 && y >= y0 && y < y1) set(i, j, value);
            }
        return *this;
    }
    const LocalGrid& done() {
        const auto sq = offroad::search::squared_edt(g_.blocked, g_.width, g_.height);
        g_.distance_m.resize(sq.size());
        for (std::size_t k = 0; k < sq.size(); ++k)
            g_.distance_m[k] =
                std::isinf(sq[k]) ? 1e9f : static_cast<float>(std::sqrt(sq[k]) * g_.cell_m);
        return g_;
    }

  private:
    void set(int i, int j, std::uint8_t v) {
        g_.blocked[static_cast<std::size_t>(j) * static_cast<std::size_t>(g_.width) +
                   static_cast<std::size_t>(i)] = v;
    }
    LocalGrid g_;
};

// The lazy holonomic heuristic: exactly the same values whatever order the cells are asked in,
// equal to a plain full Dijkstra, +infinity for blocked and unconnected cells, and a query near
// the goal settles only part of the grid.
TEST(HolonomicField, LazyValuesEqualAFullDijkstraInAnyQueryOrder) {
    TestGrid tg(60, 40, 0.5);
    tg.fill(10.0, 0.0, 11.0, 15.0).fill(20.0, 5.0, 21.0, 20.0).fill(4.0, 12.0, 12.0, 13.0);
    tg.fill(24.0, 14.0, 30.0, 15.0).fill(24.0, 14.0, 25.0, 20.0).fill(29.0, 14.0, 30.0, 20.0);
    tg.fill(24.0, 19.0, 30.0, 20.0);  // a closed box: its inside is not connected
    const LocalGrid& g = tg.done();
    const double clearance = 0.6;
    const int goal = 8 * g.width + 5;
    const auto n = static_cast<int>(g.distance_m.size());
    // Reference: a plain Dijkstra over the same free cells and steps.
    std::vector<double> ref(g.distance_m.size(), std::numeric_limits<double>::infinity());
    const auto free = [&](int k) {
        return offroad::collision::clears(
            static_cast<double>(g.distance_m[static_cast<std::size_t>(k)]), clearance);
    };
    std::priority_queue<std::pair<double, int>, std::vector<std::pair<double, int>>, std::greater<>>
        open;
    ref[static_cast<std::size_t>(goal)] = 0.0;
    open.push({0.0, goal});
    while (!open.empty()) {
        const auto [d, c] = open.top();
        open.pop();
        if (d > ref[static_cast<std::size_t>(c)]) continue;
        for (int dj = -1; dj <= 1; ++dj)
            for (int di = -1; di <= 1; ++di) {
                const int i = c % g.width + di;
                const int j = c / g.width + dj;
                if ((di == 0 && dj == 0) || i < 0 || j < 0 || i >= g.width || j >= g.height)
                    continue;
                const int k = j * g.width + i;
                if (!free(k)) continue;
                const double nd = d + g.cell_m * ((di != 0 && dj != 0) ? std::sqrt(2.0) : 1.0);
                if (nd < ref[static_cast<std::size_t>(k)]) {
                    ref[static_cast<std::size_t>(k)] = nd;
                    open.push({nd, k});
                }
            }
    }
    offroad::hybrid::HolonomicField near(g, clearance, goal);
    EXPECT_FLOAT_EQ(near.at(goal + 2), static_cast<float>(2 * g.cell_m));
    EXPECT_LT(near.settled(), static_cast<std::size_t>(n) / 10);  // lazy: only around the goal

    offroad::hybrid::HolonomicField in_order(g, clearance, goal);
    offroad::hybrid::HolonomicField shuffled(g, clearance, goal);
    std::vector<int> cells(static_cast<std::size_t>(n));
    for (int k = 0; k < n; ++k) cells[static_cast<std::size_t>(k)] = k;
    std::shuffle(cells.begin(), cells.end(), std::mt19937(7));
    std::vector<float> a(cells.size());
    for (const int k : cells) a[static_cast<std::size_t>(k)] = shuffled.at(k);
    int unreachable = 0;
    for (int k = 0; k < n; ++k) {
        const float v = in_order.at(k);
        ASSERT_EQ(v, a[static_cast<std::size_t>(k)]) << "cell " << k;  // bit for bit
        const double r = ref[static_cast<std::size_t>(k)];
        if (std::isinf(r)) {
            EXPECT_TRUE(std::isinf(v)) << "cell " << k;
            unreachable += free(k) ? 1 : 0;
        } else {
            EXPECT_NEAR(v, r, 1e-3) << "cell " << k;
        }
    }
    EXPECT_GT(unreachable, 0);  // the inside of the closed box
    EXPECT_TRUE(std::isinf(in_order.at(-1)));
    EXPECT_TRUE(std::isinf(in_order.at(n)));
}

Vehicle car(bool reverse) {
    Vehicle v;  // default bicycle: rho = 2.5 / tan(30 deg) = 4.33 m, clearance 1.2 m
    v.reverse = reverse;
    return v;
}

HybridRequest request(const LocalGrid& g, Pose2 s, Pose2 t, bool reverse) {
    HybridRequest r;
    r.grid = &g;
    r.start = s;
    r.goal = t;
    r.vehicle = car(reverse);
    r.clearance_m = r.vehicle.clearance_m();
    return r;
}

/// Everything a found path must satisfy, checked from the points alone.
void check_path(const HybridResult& res, const HybridRequest& req) {
    ASSERT_EQ(res.status, HybridStatus::found) << res.message;
    ASSERT_GE(res.path.size(), 2u);
    const double rho = req.vehicle.min_turning_radius_m();
    const LocalGrid& g = *req.grid;
    const PathPoint& a = res.path.front();
    const PathPoint& b = res.path.back();
    EXPECT_EQ(a.x_m, req.start.x_m);
    EXPECT_EQ(a.y_m, req.start.y_m);
    EXPECT_NEAR(wrap_angle(a.theta_rad - req.start.theta_rad), 0.0, 1e-12);
    EXPECT_EQ(b.x_m, req.goal.x_m);
    EXPECT_EQ(b.y_m, req.goal.y_m);
    EXPECT_NEAR(wrap_angle(b.theta_rad - req.goal.theta_rad), 0.0, 1e-12);
    double arc_total = 0.0;
    for (std::size_t i = 0; i < res.path.size(); ++i) {
        const PathPoint& p = res.path[i];
        EXPECT_GT(g.distance_at(p.x_m, p.y_m), req.clearance_m) << "point " << i;
        EXPECT_LE(std::abs(p.curvature), 1.0 / rho + 1e-9);
        if (!req.vehicle.reverse) {
            EXPECT_FALSE(p.reverse) << "point " << i;
        }
        if (i == 0) continue;
        const PathPoint& q = res.path[i - 1];
        const double dx = p.x_m - q.x_m, dy = p.y_m - q.y_m;
        const double chord = std::hypot(dx, dy);
        EXPECT_LE(chord, g.cell_m + 1e-9) << "point " << i;
        const double dth = wrap_angle(p.theta_rad - q.theta_rad);
        const double arc =
            std::abs(dth) < 1e-12 ? chord : chord * std::abs(dth / 2) / std::sin(std::abs(dth / 2));
        arc_total += arc;
        if (arc > 1e-9) {
            // Curvature measured from the samples: heading change per arc length.
            EXPECT_LE(std::abs(dth) / arc, 1.0 / rho + 1e-9) << "point " << i;
            const double mid = q.theta_rad + dth / 2 + (p.reverse ? kPi : 0.0);
            EXPECT_NEAR(wrap_angle(std::atan2(dy, dx) - mid), 0.0, 1e-6) << "point " << i;
        }
    }
    EXPECT_NEAR(arc_total, res.length_m, 1e-6 * std::max(1.0, res.length_m));
}

bool has_reverse(const HybridResult& r) {
    for (const auto& p : r.path) {
        if (p.reverse) return true;
    }
    return false;
}

void report(const char* name, const LocalGrid& g, const HybridResult& r) {
    std::printf(
        "[ hybrid ] %-22s %4d x %-4d cells  %-13s %7zu expansions %4zu shots  %8.2f ms  %6.1f m\n",
        name, g.width, g.height, std::string(offroad::hybrid::to_string(r.status)).c_str(),
        r.expansions, r.analytic_shots, r.seconds * 1e3, r.length_m);
}

/// 200 m x 100 m slice (400 x 200 cells at 0.5 m) with an L-shaped 10 m wide corridor.
TestGrid corner_grid() {
    TestGrid t(400, 200);
    t.fill(0, 0, 200, 100);
    t.fill(0, 20, 150, 30, 0);     // east-west leg
    t.fill(140, 20, 150, 100, 0);  // south-north leg
    return t;
}

}  // namespace

TEST(HybridAStar, UTurnOpenForwardOnly) {
    TestGrid t(400, 200);
    const LocalGrid& g = t.done();
    const auto req = request(g, {100, 50, 0}, {100, 53, kPi}, false);
    const HybridResult r = offroad::hybrid::hybrid_astar(req);
    report("u-turn open fwd", g, r);
    check_path(r, req);
}

TEST(HybridAStar, UTurnWithObstacleNeedsSearch) {
    // As above, but a block 8 m ahead cuts the direct Dubins loop: the search has to work, on an
    // open 400 x 200 slice (the Dijkstra heuristic runs over ~80k free cells).
    TestGrid t(400, 200);
    t.fill(108, 30, 120, 70);
    const LocalGrid& g = t.done();
    const auto req = request(g, {100, 50, 0}, {100, 53, kPi}, false);
    const HybridResult r = offroad::hybrid::hybrid_astar(req);
    report("u-turn + block fwd", g, r);
    check_path(r, req);
    EXPECT_GT(r.expansions, 0u);
}

TEST(HybridAStar, UTurnBetweenWallsForwardOnly) {
    // A 14 m wide road: a forward U-turn needs 2 rho + 2 clearance = 11.1 m.
    TestGrid t(400, 200);
    t.fill(0, 0, 200, 43).fill(0, 57, 200, 100);
    const LocalGrid& g = t.done();
    const auto req = request(g, {100, 46, 0}, {100, 53.5, kPi}, false);
    const HybridResult r = offroad::hybrid::hybrid_astar(req);
    report("u-turn road fwd", g, r);
    check_path(r, req);
}

TEST(HybridAStar, ThreePointTurnInNarrowRoad) {
    // A 10 m road: the free band (7.6 m) is narrower than a forward U-turn (2 rho = 8.7 m), so it
    // has to back up at least once.
    TestGrid t(400, 200);
    t.fill(0, 0, 200, 45).fill(0, 55, 200, 100);
    const LocalGrid& g = t.done();
    const auto req = request(g, {100, 47.5, 0}, {100, 52.5, kPi}, true);
    const HybridResult r = offroad::hybrid::hybrid_astar(req);
    report("3-point turn rev", g, r);
    check_path(r, req);
    EXPECT_TRUE(has_reverse(r));
}

TEST(HybridAStar, Corner90) {
    TestGrid t = corner_grid();
    const LocalGrid& g = t.done();
    for (const bool rev : {false, true}) {
        const auto req = request(g, {120, 25, 0}, {145, 55, kPi / 2}, rev);
        const HybridResult r = offroad::hybrid::hybrid_astar(req);
        report(rev ? "corner 90 rev" : "corner 90 fwd", g, r);
        check_path(r, req);
    }
}

TEST(HybridAStar, NarrowGap) {
    // A wall across x = 50..51 m with a gap centred on y = 30.
    for (const double gap : {4.0, 2.0}) {
        TestGrid t(200, 120);
        t.fill(50, 0, 51, 30 - gap / 2).fill(50, 30 + gap / 2, 51, 60);
        const LocalGrid& g = t.done();
        // Start and goal south of the gap: the direct curve hits the wall, the search must find it.
        const auto req = request(g, {20, 12, 0}, {80, 15, 0}, false);
        const HybridResult r = offroad::hybrid::hybrid_astar(req);
        report(gap > 3 ? "gap 4 m (2c+1.6)" : "gap 2 m (< 2c)", g, r);
        if (gap > 2 * req.clearance_m) {
            check_path(r, req);
            bool through = false;
            for (const auto& p : r.path)
                if (p.x_m >= 50 && p.x_m < 51) {
                    EXPECT_GT(p.y_m, 30 - gap / 2);
                    EXPECT_LT(p.y_m, 30 + gap / 2);
                    through = true;
                }
            EXPECT_TRUE(through);
        } else {
            EXPECT_TRUE(r.status == HybridStatus::no_path || r.status == HybridStatus::limit)
                << r.message;
            EXPECT_TRUE(r.path.empty());
        }
    }
}

TEST(HybridAStar, DeadEndNarrowCorridor) {
    // A 4 m corridor (free band for the 1.2 m disc: 2 m) closed at x = 60 m: no room to turn.
    TestGrid t(160, 60);
    t.fill(0, 0, 80, 30).fill(2, 13, 60, 17, 0);
    const LocalGrid& g = t.done();
    // Goal behind the start, same heading: reversing backs straight up.
    const auto rev = request(g, {50, 15.25, 0}, {20, 15.25, 0}, true);
    const HybridResult r1 = offroad::hybrid::hybrid_astar(rev);
    report("dead end narrow rev", g, r1);
    check_path(r1, rev);
    EXPECT_TRUE(has_reverse(r1));
    // Forward only it would have to turn around twice: impossible here, fails cleanly.
    const auto fwd = request(g, {50, 15.25, 0}, {20, 15.25, 0}, false);
    const HybridResult r2 = offroad::hybrid::hybrid_astar(fwd);
    report("dead end narrow fwd", g, r2);
    EXPECT_TRUE(r2.status == HybridStatus::no_path || r2.status == HybridStatus::limit)
        << r2.message;
    EXPECT_TRUE(r2.path.empty());
}

TEST(HybridAStar, DeadEndWideCorridorTurnsAround) {
    // A 20 m wide dead end: forward only, the goal behind the start facing back: it turns around.
    TestGrid t(200, 80);
    t.fill(0, 0, 100, 40).fill(2, 10, 70, 30, 0);
    const LocalGrid& g = t.done();
    const auto fwd = request(g, {55, 16, 0}, {25, 20, kPi}, false);
    const HybridResult r = offroad::hybrid::hybrid_astar(fwd);
    report("dead end wide fwd", g, r);
    check_path(r, fwd);
    EXPECT_FALSE(has_reverse(r));
    // With reverse allowed a Reeds–Shepp / reversing solution is fine too.
    const auto rev = request(g, {55, 16, 0}, {25, 20, kPi}, true);
    const HybridResult r2 = offroad::hybrid::hybrid_astar(rev);
    report("dead end wide rev", g, r2);
    check_path(r2, rev);
}

TEST(HybridAStar, StartOrGoalBlocked) {
    TestGrid t(100, 100);
    t.fill(20, 20, 30, 30);
    const LocalGrid& g = t.done();
    EXPECT_EQ(offroad::hybrid::hybrid_astar(request(g, {25, 25, 0}, {40, 40, 0}, false)).status,
              HybridStatus::start_blocked);
    // Within the clearance of the obstacle (0.8 m from it) counts as blocked too.
    EXPECT_EQ(offroad::hybrid::hybrid_astar(request(g, {30.8, 25, 0}, {40, 40, 0}, false)).status,
              HybridStatus::start_blocked);
    EXPECT_EQ(offroad::hybrid::hybrid_astar(request(g, {40, 40, 0}, {25, 25, 0}, true)).status,
              HybridStatus::goal_blocked);
    EXPECT_EQ(offroad::hybrid::hybrid_astar(request(g, {40, 40, 0}, {-5, 25, 0}, true)).status,
              HybridStatus::goal_blocked);
}

TEST(HybridAStar, Deterministic) {
    TestGrid t = corner_grid();
    const LocalGrid& g = t.done();
    const auto req = request(g, {120, 25, 0}, {145, 55, kPi / 2}, true);
    const HybridResult a = offroad::hybrid::hybrid_astar(req);
    const HybridResult b = offroad::hybrid::hybrid_astar(req);
    ASSERT_EQ(a.status, HybridStatus::found);
    ASSERT_EQ(a.path.size(), b.path.size());
    EXPECT_EQ(a.expansions, b.expansions);
    for (std::size_t i = 0; i < a.path.size(); ++i) {
        EXPECT_EQ(a.path[i].x_m, b.path[i].x_m);
        EXPECT_EQ(a.path[i].y_m, b.path[i].y_m);
        EXPECT_EQ(a.path[i].theta_rad, b.path[i].theta_rad);
        EXPECT_EQ(a.path[i].curvature, b.path[i].curvature);
        EXPECT_EQ(a.path[i].reverse, b.path[i].reverse);
    }
}

TEST(HybridAStar, LimitsCancelAndBadInput) {
    TestGrid t = corner_grid();
    const LocalGrid& g = t.done();
    const auto req = request(g, {20, 25, 0}, {145, 90, kPi / 2}, false);
    HybridParams p;
    p.max_expansions = 20;
    EXPECT_EQ(offroad::hybrid::hybrid_astar(req, p).status, HybridStatus::limit);
    std::atomic<bool> cancel{true};
    HybridParams pc;
    pc.cancel = &cancel;
    EXPECT_EQ(offroad::hybrid::hybrid_astar(req, pc).status, HybridStatus::cancelled);
    // A vehicle that turns on the spot is the caller's business.
    auto spot = req;
    spot.vehicle.model = offroad::kinematics::VehicleModel::differential;
    spot.vehicle.min_radius_m = 0.0;
    const HybridResult r = offroad::hybrid::hybrid_astar(spot);
    EXPECT_EQ(r.status, HybridStatus::no_path);
    EXPECT_NE(r.message.find("turning radius"), std::string::npos);
    HybridParams bad;
    bad.steer_levels = 4;
    EXPECT_THROW((void)offroad::hybrid::hybrid_astar(req, bad), std::invalid_argument);
    auto nogrid = req;
    nogrid.grid = nullptr;
    EXPECT_THROW((void)offroad::hybrid::hybrid_astar(nogrid), std::invalid_argument);
    // Start == goal: the one-point path.
    const HybridResult same =
        offroad::hybrid::hybrid_astar(request(g, {20, 25, 0}, {20, 25, 0}, false));
    EXPECT_EQ(same.status, HybridStatus::found);
    EXPECT_EQ(same.path.size(), 1u);
}
