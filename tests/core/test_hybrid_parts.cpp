// The pieces of Hybrid A* one by one: MotionTable (primitives on their arcs, costs, bad inputs),
// FootprintChecker, AnalyticExpansion (curve choice, refused shots, berth, schedule), Heuristic
// (bounds against the true shortest curve on an empty grid) and the HybridParams caps.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

#include "offroad/collision/ground_rule.hpp"
#include "offroad/hybrid/analytic_expansion.hpp"
#include "offroad/hybrid/footprint_checker.hpp"
#include "offroad/hybrid/heuristic.hpp"
#include "offroad/hybrid/hybrid_astar.hpp"
#include "offroad/hybrid/motion_table.hpp"
#include "offroad/search/distance_transform.hpp"

namespace {

using namespace offroad;
using hybrid::HybridParams;
using kinematics::Pose2;

constexpr double kPi = std::numbers::pi;
constexpr double kRho = 4.330127018922194;  // the default bicycle: 2.5 m / tan(30 deg)

/// w x h cells of cell_m; cells whose centre is in one of the blocked rectangles (metres) are
/// blocked; distances centre to centre (exact), 1e9 where nothing is blocked.
local::LocalGrid grid_with(int w, int h, double cell_m,
                           const std::vector<std::array<double, 4>>& blocked = {}) {
    local::LocalGrid g;
    g.width = w;
    g.height = h;
    g.cell_m = cell_m;
    g.blocked.assign(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), 0);
    for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i) {
            const double x = (i + 0.5) * cell_m, y = (j + 0.5) * cell_m;
            for (const auto& r : blocked)
                if (x >= r[0] && x < r[2] && y >= r[1] && y < r[3])
                    g.blocked[static_cast<std::size_t>(j * w + i)] = 1;
        }
    const auto sq = search::squared_edt(g.blocked, w, h);
    g.distance_m.resize(sq.size());
    for (std::size_t k = 0; k < sq.size(); ++k)
        g.distance_m[k] = std::isinf(sq[k]) ? 1e9f : static_cast<float>(std::sqrt(sq[k]) * cell_m);
    return g;
}

TEST(HybridMotionTable, PrimitivesInExpansionOrderAndOnTheirArcs) {
    HybridParams p;
    const hybrid::MotionTable fwd(p, kRho, 0.75, false, 1.2);
    ASSERT_EQ(fwd.primitives().size(), 5u);
    const hybrid::MotionTable both(p, kRho, 0.75, true, 1.2);
    ASSERT_EQ(both.primitives().size(), 10u);
    for (std::size_t k = 0; k < 10; ++k) {
        const hybrid::Primitive& q = both.primitives()[k];
        EXPECT_EQ(q.dir, k < 5 ? 1 : -1) << k;  // forwards first
    }
    EXPECT_DOUBLE_EQ(both.primitives()[0].kappa, -1.0 / kRho);
    EXPECT_EQ(both.primitives()[2].kappa, 0.0);  // straight exactly
    EXPECT_DOUBLE_EQ(both.primitives()[4].kappa, 1.0 / kRho);
    EXPECT_DOUBLE_EQ(both.kappa_max(), 1.0 / kRho);

    // Every end pose lies on its arc: at the turning radius from the arc's centre, the heading
    // turned by kappa * s, and (straight) s ahead along the heading.
    const Pose2 from{3.0, -2.0, 0.7};
    for (const auto& q : both.primitives()) {
        const Pose2 e = both.end_pose(from, q);
        const double s = q.dir * both.step_m();
        EXPECT_NEAR(kinematics::wrap_angle(e.theta_rad - from.theta_rad - q.kappa * s), 0.0, 1e-12);
        if (q.kappa == 0.0) {
            EXPECT_NEAR(e.x_m, from.x_m + s * std::cos(from.theta_rad), 1e-12);
            EXPECT_NEAR(e.y_m, from.y_m + s * std::sin(from.theta_rad), 1e-12);
            continue;
        }
        const double r = 1.0 / q.kappa;  // signed: centre to the left for kappa > 0
        const double cx = from.x_m - r * std::sin(from.theta_rad);
        const double cy = from.y_m + r * std::cos(from.theta_rad);
        EXPECT_NEAR(std::hypot(e.x_m - cx, e.y_m - cy), std::abs(r), 1e-9);
        // The chord of an arc of length |s| at radius |r|.
        EXPECT_NEAR(std::hypot(e.x_m - from.x_m, e.y_m - from.y_m),
                    2.0 * std::abs(r) * std::sin(std::abs(s) / (2.0 * std::abs(r))), 1e-9);
    }
}

TEST(HybridMotionTable, CostsFollowThePenalties) {
    HybridParams p;
    p.proximity_m = 2.0;
    const hybrid::MotionTable t(p, kRho, 1.0, true, 1.2);
    const hybrid::Primitive straight{0.0, 1}, left{1.0 / kRho, 1}, back{0.0, -1};
    EXPECT_DOUBLE_EQ(t.cost(straight, 0.0, 0, 10.0), 1.0);  // far from obstacles
    EXPECT_DOUBLE_EQ(t.cost(back, 0.0, 0, 10.0), p.reverse_penalty);
    EXPECT_DOUBLE_EQ(t.cost(left, 0.0, 0, 10.0), 1.0 + p.steer_penalty);  // from the start
    EXPECT_DOUBLE_EQ(t.cost(left, 0.0, 1, 10.0), 1.0 + p.steer_penalty + p.steer_change_penalty);
    EXPECT_DOUBLE_EQ(t.cost(back, 0.0, 1, 10.0), p.reverse_penalty + p.direction_switch_penalty);
    // Proximity: halfway between the clearance and proximity_m costs half a step more.
    EXPECT_DOUBLE_EQ(t.cost(straight, 0.0, 1, 1.6), 1.5);
    EXPECT_TRUE(t.uses_proximity());
    HybridParams off;
    const hybrid::MotionTable t0(off, kRho, 1.0, false, 1.2);
    EXPECT_FALSE(t0.uses_proximity());
    EXPECT_DOUBLE_EQ(t0.cost(straight, 0.0, 1, 0.0), 1.0);  // the distance is not read
}

TEST(HybridMotionTable, RejectsBadInputs) {
    HybridParams p;
    EXPECT_THROW(hybrid::MotionTable(p, 0.0, 1.0, false, 1.2), std::invalid_argument);
    EXPECT_THROW(hybrid::MotionTable(p, std::numeric_limits<double>::infinity(), 1.0, false, 1.2),
                 std::invalid_argument);
    EXPECT_THROW(hybrid::MotionTable(p, kRho, 0.0, false, 1.2), std::invalid_argument);
    p.steer_levels = 4;
    EXPECT_THROW(hybrid::MotionTable(p, kRho, 1.0, false, 1.2), std::invalid_argument);
}

TEST(HybridMotionTable, ResolutionDefaultsAndOverrides) {
    HybridParams p;
    const hybrid::Resolution fine = hybrid::resolve(p, 0.2, kRho);
    EXPECT_DOUBLE_EQ(fine.xy_m, 0.5);  // auto_xy_resolution_floor_m
    EXPECT_DOUBLE_EQ(fine.bin_rad, 2.0 * kPi / 72);
    EXPECT_DOUBLE_EQ(fine.step_m, 0.75);  // 1.5 closed-set cells > rho * bin
    const hybrid::Resolution coarse = hybrid::resolve(p, 2.0, kRho);
    EXPECT_DOUBLE_EQ(coarse.xy_m, 2.0);
    EXPECT_DOUBLE_EQ(coarse.step_m, 3.0);
    p.heading_bins = 16;  // a coarse bin: rho * bin decides
    EXPECT_DOUBLE_EQ(hybrid::resolve(p, 0.2, kRho).step_m, kRho * 2.0 * kPi / 16);
    p.xy_resolution_m = 0.3;
    p.step_m = 1.25;
    p.auto_step_cells = 9.0;  // unused when step_m is given
    const hybrid::Resolution set = hybrid::resolve(p, 0.2, kRho);
    EXPECT_DOUBLE_EQ(set.xy_m, 0.3);
    EXPECT_DOUBLE_EQ(set.step_m, 1.25);
}

TEST(HybridFootprint, PrimitiveAndCurveChecksRefuseObstaclesAndExactClearance) {
    // A wall at x in [10, 11): cells at x centre 8.25 are 2.0 m from the wall's nearest centre
    // (10.25) at a cell of 0.5 m.
    const auto g = grid_with(60, 80, 0.5, {{10.0, 0.0, 11.0, 20.0}});
    const hybrid::FootprintChecker at(g, 2.0);
    EXPECT_FALSE(at.point_free(8.3, 5.0));  // exactly the clearance: too close
    EXPECT_TRUE(hybrid::FootprintChecker(g, 1.99).point_free(8.3, 5.0));
    EXPECT_FALSE(at.point_free(-0.1, 5.0));  // outside
    Pose2 end;
    EXPECT_TRUE(at.primitive_free({2.0, 5.0, 0.0}, 0.0, 3.0, end));
    EXPECT_DOUBLE_EQ(end.x_m, 5.0);
    EXPECT_FALSE(at.primitive_free({2.0, 5.0, 0.0}, 0.0, 7.0, end));  // reaches the wall's berth
    EXPECT_DOUBLE_EQ(end.x_m, 9.0);  // the end pose is reported anyway
    EXPECT_TRUE(at.primitive_free({7.5, 5.0, 0.0}, 0.0, -3.0, end));  // backwards, away
    EXPECT_DOUBLE_EQ(end.x_m, 4.5);
    EXPECT_FALSE(at.primitive_free({4.5, 5.0, 0.0}, 0.0, -5.0, end));  // backwards off the grid
    EXPECT_FALSE(at.primitive_free({5.0, 5.0, 0.0}, 1.0 / kRho, 4.0, end));  // arcs too
    EXPECT_TRUE(at.primitive_free({5.0, 5.0, 0.0}, 1.0 / kRho, 2.0, end));
    // A curve through the wall is refused, one beside it kept; a berth refuses what is close.
    const auto through = kinematics::dubins_shortest({2, 5, 0}, {20, 5, 0}, kRho);
    const auto beside = kinematics::dubins_shortest({2, 25, 0}, {20, 25, 0}, kRho);
    EXPECT_FALSE(at.curve_free(through, 0.0));
    EXPECT_TRUE(at.curve_free(beside, 0.0));   // 5.25 m from the wall's end centre
    EXPECT_FALSE(at.curve_free(beside, 6.0));  // but not 6 m
    kinematics::Curve invalid;
    EXPECT_FALSE(at.curve_free(invalid, 0.0));
}

TEST(HybridFootprint, SkippedSamplesGiveTheAnswerOfCheckingEverySample) {
    // The checks skip the samples a checked sample's distance proves free. On a 0.2 m grid with
    // random obstacles (the border not blocked, so curves also leave and re-enter the grid) they
    // must answer exactly as checking every sample collision::sample_step_m apart does.
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<std::array<double, 4>> rects;
    for (int k = 0; k < 40; ++k) {
        const double x = 60.0 * u(rng), y = 50.0 * u(rng);
        const double w = 0.2 + 4.0 * u(rng), h = 0.2 + 4.0 * u(rng);
        rects.push_back({x, y, x + w, y + h});
    }
    const auto g = grid_with(300, 250, 0.2, rects);
    const double clearance = 1.2;
    const hybrid::FootprintChecker checker(g, clearance);
    const double step = collision::sample_step_m(g.cell_m);
    const auto pose = [&] { return Pose2{60.0 * u(rng), 50.0 * u(rng), 2.0 * kPi * u(rng) - kPi}; };
    int free_prims = 0, blocked_prims = 0;
    for (int k = 0; k < 20000; ++k) {
        const Pose2 from = pose();
        const double kappa = (2.0 * u(rng) - 1.0) / kRho;
        const double s = 16.0 * u(rng) - 8.0;
        const int n = std::max(1, static_cast<int>(std::ceil(std::abs(s) / step - 1e-9)));
        bool every = true;
        for (int i = 1; i <= n && every; ++i) {
            const Pose2 q = kinematics::advance(from, kappa, s * i / n);
            every = checker.point_free(q.x_m, q.y_m);
        }
        Pose2 end;
        const bool fast = checker.primitive_free(from, kappa, s, end);
        ASSERT_EQ(fast, every) << "primitive " << k << " from (" << from.x_m << ", " << from.y_m
                               << ", " << from.theta_rad << ") kappa " << kappa << " s " << s;
        (every ? free_prims : blocked_prims) += 1;
    }
    int free_curves = 0, blocked_curves = 0;
    for (int k = 0; k < 4000; ++k) {
        const Pose2 a = pose(), b = pose();
        const auto c = k % 2 == 0 ? kinematics::dubins_shortest(a, b, kRho)
                                  : kinematics::reeds_shepp_shortest(a, b, kRho);
        const double berth = k % 3 == 0 ? 0.0 : (k % 3 == 1 ? 1.5 : 2.5);
        const bool every = c.visit(step, [&](const kinematics::PathPoint& p) {
            return checker.point_free(p.x_m, p.y_m) &&
                   (berth <= 0.0 || checker.distance_m(p.x_m, p.y_m) >= berth);
        });
        ASSERT_EQ(checker.curve_free(c, berth), every) << "curve " << k << " " << c.word();
        (every ? free_curves : blocked_curves) += 1;
    }
    // Both answers occur often enough for the comparison to mean something.
    EXPECT_GT(free_prims, 2000);
    EXPECT_GT(blocked_prims, 2000);
    EXPECT_GT(free_curves, 200);
    EXPECT_GT(blocked_curves, 200);
}

TEST(HybridAnalytic, ChoosesByTheSearchPenaltiesAndRefusesBlockedShots) {
    const auto open = grid_with(200, 200, 0.5);
    const hybrid::FootprintChecker checker(open, 1.2);
    HybridParams p;
    const Pose2 goal{50, 50, 0};
    const Pose2 ahead{45, 50, 0};  // the goal is 5 m ahead
    const Pose2 past{55, 50, 0};   // the goal is 5 m behind: reversing is the short way
    const hybrid::AnalyticExpansion fwd(p, checker, goal, kRho, false, 0.0);
    EXPECT_EQ(fwd.shortest(past).family, kinematics::CurveFamily::dubins);
    const hybrid::AnalyticExpansion rev(p, checker, goal, kRho, true, 0.0);
    const auto back = rev.shortest(past);
    EXPECT_EQ(back.family, kinematics::CurveFamily::reeds_shepp);
    EXPECT_NEAR(back.length_m(), 5.0, 1e-9);
    EXPECT_NEAR(rev.cost(back), 5.0 * p.reverse_penalty, 1e-9);
    // Reversing made dearer than the forward loop: the Dubins curve wins.
    HybridParams dear;
    dear.reverse_penalty = 20.0;
    const hybrid::AnalyticExpansion rev2(dear, checker, goal, kRho, true, 0.0);
    EXPECT_EQ(rev2.shortest(past).family, kinematics::CurveFamily::dubins);
    EXPECT_EQ(rev.shortest(ahead).family, kinematics::CurveFamily::dubins);  // a tie: Dubins
    EXPECT_TRUE(rev.shoot(ahead).has_value());
    kinematics::Curve invalid;
    EXPECT_EQ(rev.cost(invalid), std::numeric_limits<double>::infinity());

    // An obstacle across the straight shot: refused; the same shot on open ground: taken.
    const auto wall = grid_with(200, 200, 0.5, {{47.0, 45.0, 48.0, 55.0}});
    const hybrid::FootprintChecker wc(wall, 1.2);
    const hybrid::AnalyticExpansion blocked(p, wc, goal, kRho, false, 0.0);
    EXPECT_FALSE(blocked.shoot(ahead).has_value());
    const auto shot = fwd.shoot(ahead);
    ASSERT_TRUE(shot.has_value());
    EXPECT_NEAR(shot->end_pose().x_m, goal.x_m, 1e-9);
    EXPECT_NEAR(shot->length_m(), 5.0, 1e-9);
}

TEST(HybridAnalytic, BerthAndSchedule) {
    HybridParams p;
    EXPECT_EQ(hybrid::shot_berth_m(p, 1.2, 3.0), 0.0);  // no proximity preference
    p.proximity_m = 2.0;
    EXPECT_EQ(hybrid::shot_berth_m(p, 1.2, 1.0), 0.0);          // berth below the clearance: none
    EXPECT_NEAR(hybrid::shot_berth_m(p, 1.2, 3.0), 2.0, 1e-5);  // capped at proximity_m
    EXPECT_NEAR(hybrid::shot_berth_m(p, 1.2, 1.5), 1.5, 1e-5);
    EXPECT_LT(hybrid::shot_berth_m(p, 1.2, 1.5), 1.5);  // a curve at exactly 1.5 m passes

    const auto open = grid_with(20, 20, 0.5);
    const hybrid::FootprintChecker checker(open, 1.2);
    HybridParams q;  // analytic_every 10, ratio 2
    hybrid::AnalyticExpansion a(q, checker, {5, 5, 0}, kRho, false, 0.0);
    const auto expansions_until_due = [&](double h) {
        a.schedule(h);
        int n = 1;
        while (!a.due()) ++n;
        return n;
    };
    EXPECT_EQ(expansions_until_due(1000.0), 10);           // far: every analytic_every
    EXPECT_EQ(expansions_until_due(5.0 * 2.0 * kRho), 5);  // floor(h / (2 rho))
    EXPECT_EQ(expansions_until_due(1.0), 1);               // near: every expansion
    q.analytic_every = 3.0;
    EXPECT_EQ(expansions_until_due(1000.0), 3);
    q.analytic_expansion_ratio = 4.0;
    EXPECT_EQ(expansions_until_due(2.0 * 4.0 * kRho), 2);
}

TEST(HybridHeuristic, BoundsOnAnEmptyGridAndInfinityWhereUnreachable) {
    const double cell = 0.5;
    const auto open = grid_with(120, 120, cell);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> pos(5.0, 55.0), ang(-kPi, kPi);
    for (const bool reverse : {false, true}) {
        for (int trial = 0; trial < 200; ++trial) {
            const Pose2 goal{pos(rng), pos(rng), ang(rng)};
            const Pose2 p{pos(rng), pos(rng), ang(rng)};
            hybrid::Heuristic h(open, 1.2, goal, kRho, reverse);
            const double curve = reverse
                                     ? kinematics::reeds_shepp_shortest(p, goal, kRho).length_m()
                                     : kinematics::dubins_shortest(p, goal, kRho).length_m();
            const double v = h(p);
            // Never below the true shortest obstacle-free curve (the curve term)...
            EXPECT_GE(v, curve - 1e-9) << trial;
            // ...and above it only by the holonomic term's octile excess over the straight
            // line between the two cells' centres (at most 8.3 %).
            const double euclid_cells =
                std::hypot(p.x_m - goal.x_m, p.y_m - goal.y_m) + cell * std::sqrt(2.0);
            EXPECT_LE(v, std::max(curve, 1.0824 * euclid_cells) + 1e-6) << trial;
        }
    }
    // Along a grid axis, between cell centres, with the goal straight ahead: the holonomic term
    // is the straight line, so h is the true shortest curve length exactly.
    hybrid::Heuristic h(open, 1.2, {40.25, 20.25, 0.0}, kRho, false);
    EXPECT_DOUBLE_EQ(h({10.25, 20.25, 0.0}), 30.0);
    EXPECT_EQ(h({40.25, 20.25, 0.0}), 0.0);
    EXPECT_EQ(h({-1.0, 20.0, 0.0}), std::numeric_limits<double>::infinity());  // outside
    EXPECT_EQ(h.cell_of(-1.0, 20.0), -1);
    EXPECT_EQ(h.cell_of(0.6, 0.1), 1);

    // A closed box: its inside is not reachable from the goal outside it.
    const auto boxed = grid_with(
        120, 120, cell, {{20, 20, 40, 21}, {20, 39, 40, 40}, {20, 20, 21, 40}, {39, 20, 40, 40}});
    hybrid::Heuristic hb(boxed, 1.2, {10, 10, 0}, kRho, true);
    EXPECT_EQ(hb({30, 30, 0}), std::numeric_limits<double>::infinity());
    EXPECT_TRUE(std::isfinite(hb({50, 50, 0})));
}

hybrid::HybridRequest corner_request(const local::LocalGrid& g) {
    hybrid::HybridRequest r;
    r.grid = &g;
    r.start = {5.0, 5.0, 0.0};
    r.goal = {5.0, 40.0, kPi};
    r.vehicle.reverse = false;
    return r;
}

TEST(HybridParamsCaps, LimitsAreParametersAndBadValuesAreRejected) {
    // A wall between start and goal: the first shot fails, the search has to expand.
    const auto g = grid_with(100, 100, 0.5, {{0.0, 20.0, 40.0, 22.0}});
    const auto req = corner_request(g);
    const hybrid::HybridResult full = hybrid::hybrid_astar(req);
    ASSERT_EQ(full.status, hybrid::HybridStatus::found) << full.message;
    ASSERT_GT(full.expansions, 2u);

    HybridParams clock;  // a time limit already passed, looked at after every expansion
    clock.time_limit_s = 0.0;
    clock.limit_check_every = 1;
    const auto timed = hybrid::hybrid_astar(req, clock);
    EXPECT_EQ(timed.status, hybrid::HybridStatus::limit);
    EXPECT_EQ(timed.expansions, 1u);
    EXPECT_NE(timed.message.find("time limit"), std::string::npos);
    clock.limit_check_every = 1u << 30;  // never looked at: the search runs to the end
    EXPECT_EQ(hybrid::hybrid_astar(req, clock).status, hybrid::HybridStatus::found);

    HybridParams shots;  // fewer shots with a larger analytic_every
    shots.analytic_every = 1000.0;
    shots.analytic_expansion_ratio = 1e-3;
    const auto rare = hybrid::hybrid_astar(req, shots);
    EXPECT_EQ(rare.status, hybrid::HybridStatus::found);
    shots.analytic_every = 1.0;
    const auto often = hybrid::hybrid_astar(req, shots);
    ASSERT_EQ(often.status, hybrid::HybridStatus::found);
    EXPECT_EQ(often.analytic_shots, often.expansions + 1);  // every expansion, and the start
    EXPECT_LT(rare.analytic_shots, often.analytic_shots);

    HybridParams spacing;  // denser output points
    spacing.path_spacing_m = 0.1;
    const auto dense = hybrid::hybrid_astar(req, spacing);
    ASSERT_EQ(dense.status, hybrid::HybridStatus::found);
    EXPECT_GT(dense.path.size(), full.path.size());
    EXPECT_NEAR(dense.length_m, full.length_m, 1e-9);

    const auto rejects = [&](auto set) {
        HybridParams bad;
        set(bad);
        EXPECT_THROW((void)hybrid::hybrid_astar(req, bad), std::invalid_argument);
    };
    rejects([](HybridParams& b) { b.analytic_every = 0.0; });
    rejects([](HybridParams& b) { b.analytic_expansion_ratio = -1.0; });
    rejects([](HybridParams& b) { b.limit_check_every = 0; });
    rejects([](HybridParams& b) { b.path_spacing_m = 0.0; });
    rejects([](HybridParams& b) { b.auto_step_cells = 0.0; });
    rejects([](HybridParams& b) { b.xy_resolution_m = -0.5; });
    rejects([](HybridParams& b) { b.auto_xy_resolution_floor_m = std::nan(""); });
    rejects([](HybridParams& b) { b.heading_bins = 4; });
}

}  // namespace
