// Corner detection (eq. 3), merging into pieces, the slice rectangle of Fig. 10, and
// line-of-sight shortcutting.

#include <cmath>

#include <gtest/gtest.h>

#include "offroad/kinematics/corners.hpp"
#include "offroad/kinematics/vehicle.hpp"
#include "offroad/planner/shortcut.hpp"

namespace {

using offroad::geo::XY;
using namespace offroad::kinematics;

double dist_to_line(const XY& p, const XY& a, const XY& b) {
    const double dx = b.x - a.x;
    const double dy = b.y - a.y;
    return std::abs(dx * (p.y - a.y) - dy * (p.x - a.x)) / std::hypot(dx, dy);
}

TEST(Vehicle, DefaultsGiveThePapersTurningRadiusAndClearance) {
    const Vehicle v;
    EXPECT_NEAR(v.min_turning_radius_m(), 2.5 / std::tan(M_PI / 6), 1e-12);
    EXPECT_NEAR(v.min_turning_radius_m(), 4.33, 0.005);
    EXPECT_DOUBLE_EQ(v.clearance_m(), 1.2);
    Vehicle d;
    d.model = VehicleModel::differential;
    EXPECT_TRUE(d.turns_on_spot());
    d.min_radius_m = 2.0;
    EXPECT_DOUBLE_EQ(d.max_curvature(), 0.5);
}

TEST(Corners, TangentCircleOfEquationThree) {
    const double rho = 4.33;
    for (const double deg : {30.0, 60.0, 90.0, 120.0, 150.0, 175.0}) {
        const double alpha = deg * M_PI / 180.0;
        const XY q{10.0, 5.0};
        const XY p{q.x - 20.0, q.y};                                            // leg to the west
        const XY r{q.x + 20.0 * std::cos(M_PI - alpha), q.y + 20.0 * std::sin(M_PI - alpha)};
        const Corner c = corner_at(p, q, r, rho, 0.0);
        EXPECT_NEAR(c.alpha_rad, alpha, 1e-12) << deg;
        EXPECT_NEAR(c.s_m, rho / std::sin(alpha / 2), 1e-9);
        EXPECT_NEAR(c.tangent_m, rho / std::tan(alpha / 2), 1e-9);
        // The centre is rho from both legs, and Q1, Q2 are its feet on them.
        EXPECT_NEAR(dist_to_line(c.centre, q, p), rho, 1e-9);
        EXPECT_NEAR(dist_to_line(c.centre, q, r), rho, 1e-9);
        EXPECT_NEAR(std::hypot(c.q1.x - c.centre.x, c.q1.y - c.centre.y), rho, 1e-9);
        EXPECT_NEAR(std::hypot(c.q2.x - c.centre.x, c.q2.y - c.centre.y), rho, 1e-9);
        EXPECT_NEAR(dist_to_line(c.q1, q, p), 0.0, 1e-9);
    }
    // The paper's epsilon keeps a reversal finite.
    const Corner u = corner_at({0, 0}, {10, 0}, {0, 0}, rho);
    EXPECT_TRUE(std::isfinite(u.s_m));
    EXPECT_NEAR(u.s_m, rho / 1e-4, 1.0);
}

TEST(Corners, FlagsExactlyTheCornersWhoseCircleDoesNotFit) {
    const double rho = 4.33;
    // A right angle with 10 m legs ending the path: t = 4.33 <= 10, fits.
    EXPECT_TRUE(detect_corners({{0, 0}, {10, 0}, {10, 10}}, rho).empty());
    // With 4 m legs it does not.
    EXPECT_EQ(detect_corners({{0, 0}, {4, 0}, {4, 4}}, rho).size(), 1u);
    // Zig-zag of 135 deg turns: t = 4.33 tan(22.5 deg) = 1.794 m; shared legs offer half.
    auto zigzag = [](double leg) {
        std::vector<XY> pts{{0, 0}};
        for (int i = 0; i < 8; ++i) {
            const XY& last = pts.back();
            pts.push_back(i % 2 == 0 ? XY{last.x + leg, last.y} : XY{last.x + leg / std::sqrt(2.0), last.y + leg / std::sqrt(2.0)});
        }
        return pts;
    };
    EXPECT_EQ(detect_corners(zigzag(3.5), rho).size(), 7u);  // 1.75 < 1.794: none fits
    EXPECT_TRUE(detect_corners(zigzag(3.6), rho).empty());   // 1.8 > 1.794: all fit
    // Straight runs are not corners.
    EXPECT_TRUE(detect_corners({{0, 0}, {1, 0}, {2, 0}, {3, 0}}, rho).empty());
}

TEST(Corners, OverlappingPiecesMerge) {
    const double rho = 4.33;
    // Two sharp corners 3 m apart: one piece; two sharp corners 40 m apart: two pieces.
    const std::vector<XY> close{{0, 0}, {20, 0}, {20, 3}, {40, 3}};
    const auto a = corner_pieces(close, rho);
    ASSERT_EQ(a.size(), 1u);
    EXPECT_EQ(a[0].corners.size(), 2u);
    // Q1 of the first corner, with the paper's eps = 1e-4 in s = rho / (sin(alpha/2) + eps).
    EXPECT_NEAR(a[0].start.x, 20.0 - rho / (std::sin(M_PI / 4) + 1e-4) * std::cos(M_PI / 4), 1e-9);
    EXPECT_NEAR(a[0].start_heading_rad, 0.0, 1e-12);
    EXPECT_NEAR(a[0].end_heading_rad, 0.0, 1e-12);
    const std::vector<XY> apart{{0, 0}, {20, 0}, {20, 3}, {60, 3}, {60, 6}, {80, 6}};
    EXPECT_EQ(corner_pieces(apart, rho).size(), 2u);
}

TEST(Slice, CornersFollowThePapersFormulas) {
    const XY s{10, 20};
    const XY t{40, 60};  // |t - s| = 50, u = (0.6, 0.8), v = (-0.8, 0.6)
    const Slice sl = slice_for(s, t, 5.0, 2.0, 0.0);
    const XY u{0.6, 0.8};
    const XY v{-0.8, 0.6};
    const std::array<XY, 4> expect = {XY{s.x + v.x * 2 - u.x * 5, s.y + v.y * 2 - u.y * 5},
                                      XY{s.x - v.x * 2 - u.x * 5, s.y - v.y * 2 - u.y * 5},
                                      XY{t.x - v.x * 2 + u.x * 5, t.y - v.y * 2 + u.y * 5},
                                      XY{t.x + v.x * 2 + u.x * 5, t.y + v.y * 2 + u.y * 5}};
    for (int k = 0; k < 4; ++k) {
        EXPECT_NEAR(sl.corners[k].x, expect[k].x, 1e-12) << k;
        EXPECT_NEAR(sl.corners[k].y, expect[k].y, 1e-12) << k;
    }
    EXPECT_NEAR(sl.length_m, 60.0, 1e-12);
    EXPECT_NEAR(sl.width_m, 4.0, 1e-12);
    EXPECT_NEAR(sl.axis_rad, std::atan2(0.8, 0.6), 1e-12);
    // Close points: the fallback direction is used.
    const Slice tiny = slice_for(s, s, 5.0, 2.0, M_PI / 2);
    EXPECT_NEAR(tiny.axis_rad, M_PI / 2, 1e-12);
    EXPECT_NEAR(tiny.corners[1].x, s.x + 2.0, 1e-12);
}

TEST(Shortcut, StringPullingKeepsEndsAndAvoidsBlockedCells) {
    offroad::search::OccupancyGrid grid(40, 40);
    for (int y = 0; y < 30; ++y) grid.set_blocked(20, y);  // a wall with a gap at the bottom
    // A staircase path around the wall's end.
    std::vector<XY> path;
    for (int x = 2; x <= 19; ++x) path.push_back({x + 0.5, 2.5 + (x - 2) * 1.6});
    path.push_back({19.5, 31.5});
    path.push_back({21.5, 31.5});
    for (int y = 30; y >= 5; --y) path.push_back({21.5 + (30 - y) * 0.5, y + 0.5});
    const auto s = offroad::planner::shortcut_path(path, grid);
    EXPECT_LT(s.size(), path.size() / 4);
    EXPECT_DOUBLE_EQ(s.front().x, path.front().x);
    EXPECT_DOUBLE_EQ(s.back().y, path.back().y);
    for (std::size_t i = 0; i + 1 < s.size(); ++i) EXPECT_TRUE(offroad::planner::line_of_sight(grid, s[i], s[i + 1]));
    EXPECT_FALSE(offroad::planner::line_of_sight(grid, {10.5, 10.5}, {30.5, 10.5}));
}

// A detour over a 10 x 20-cell block that string pulling cannot shorten (its corners do not see
// each other past the block): tightening pulls it onto the block's top corners, the taut string
// (45.52 cells), never lengthening it and never touching a blocked cell.
TEST(Shortcut, TighteningPullsADetourTautOverTheObstacle) {
    offroad::search::OccupancyGrid grid(50, 50);
    for (int y = 10; y < 30; ++y)
        for (int x = 20; x < 30; ++x) grid.set_blocked(x, y);
    const std::vector<XY> detour{{5.5, 20.5}, {15.5, 35.5}, {35.5, 35.5}, {45.5, 20.5}};
    const auto length = [](const std::vector<XY>& p) {
        double l = 0.0;
        for (std::size_t i = 1; i < p.size(); ++i) l += std::hypot(p[i].x - p[i - 1].x, p[i].y - p[i - 1].y);
        return l;
    };
    const auto pulled = offroad::planner::shortcut_path(detour, grid);
    EXPECT_NEAR(length(pulled), length(detour), 1e-9);  // nothing to shortcut
    const double taut = std::hypot(14.5, 9.5) + 10.0 + std::hypot(15.5, 9.5);
    double previous = length(detour);
    for (int passes = 1; passes <= 6; ++passes) {
        const auto t = offroad::planner::tighten_path(detour, grid, passes, 0.05);
        ASSERT_GE(t.size(), 2u);
        EXPECT_DOUBLE_EQ(t.front().x, 5.5);
        EXPECT_DOUBLE_EQ(t.back().x, 45.5);
        for (std::size_t i = 0; i + 1 < t.size(); ++i)
            EXPECT_TRUE(offroad::planner::line_of_sight(grid, t[i], t[i + 1])) << "segment " << i;
        EXPECT_LE(length(t), previous + 1e-9);
        EXPECT_GE(length(t), taut - 1e-6);
        previous = length(t);
    }
    EXPECT_LT(previous, 1.01 * taut);
}

}  // namespace
