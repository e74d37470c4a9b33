// Dubins and Reeds–Shepp curves: lengths against OMPL, and the sampled paths' geometry.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/base/spaces/ReedsSheppStateSpace.h>

#include "offroad/kinematics/curves.hpp"

namespace {

using offroad::kinematics::Curve;
using offroad::kinematics::CurveFamily;
using offroad::kinematics::PathPoint;
using offroad::kinematics::Pose2;
using offroad::kinematics::wrap_angle;
namespace ob = ompl::base;

constexpr double kPi = std::numbers::pi;

/// OMPL distance between two SE(2) states allocated by the space itself (see the note on
/// Debian's assertion-enabled build in the task notes: never hand OMPL foreign states).
double ompl_distance(ob::StateSpace& space, const Pose2& a, const Pose2& b) {
    ob::State* sa = space.allocState();
    ob::State* sb = space.allocState();
    auto* ta = sa->as<ob::SE2StateSpace::StateType>();
    auto* tb = sb->as<ob::SE2StateSpace::StateType>();
    ta->setXY(a.x_m, a.y_m);
    ta->setYaw(a.theta_rad);
    tb->setXY(b.x_m, b.y_m);
    tb->setYaw(b.theta_rad);
    const double d = space.distance(sa, sb);
    space.freeState(sa);
    space.freeState(sb);
    return d;
}

/// Random pose pairs: distances 0..50 rho, all headings, plus degenerate cases.
std::vector<std::pair<Pose2, Pose2>> make_pairs(double rho, int n_random, unsigned seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> ang(-kPi, kPi);
    std::uniform_real_distribution<double> pos(-100.0, 100.0);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::vector<std::pair<Pose2, Pose2>> pairs;
    for (int i = 0; i < n_random; ++i) {
        const Pose2 a{pos(rng), pos(rng), ang(rng)};
        // Distance: a mix of near (0..4 rho, where CCC / CCCC words live) and far (up to 50 rho).
        const double d = (i % 3 == 0 ? 50.0 * unit(rng) : 4.0 * unit(rng)) * rho;
        const double dir = ang(rng);
        pairs.push_back({a, {a.x_m + d * std::cos(dir), a.y_m + d * std::sin(dir), ang(rng)}});
    }
    // Degenerate: same pose, same position other heading, collinear ahead / behind / reversed.
    for (const double th : {0.0, 0.3, -2.0, kPi, kPi / 2}) {
        const Pose2 a{1.5, -2.0, th};
        pairs.push_back({a, a});
        for (const double dth : {0.1, kPi / 2, kPi, -kPi / 2, 3.0, -1e-7, 1e-7})
            pairs.push_back({a, {a.x_m, a.y_m, a.theta_rad + dth}});
        for (const double d : {0.01, 0.5, 1.0, 2.0, 7.3, 40.0}) {
            const double c = std::cos(th) * d * rho, s = std::sin(th) * d * rho;
            pairs.push_back({a, {a.x_m + c, a.y_m + s, th}});        // straight ahead
            pairs.push_back({a, {a.x_m - c, a.y_m - s, th}});        // straight behind
            pairs.push_back({a, {a.x_m + c, a.y_m + s, th + kPi}});  // ahead, facing back
            pairs.push_back({a, {a.x_m - c, a.y_m - s, th + kPi}});
            pairs.push_back({a, {a.x_m - s, a.y_m + c, th}});        // beside
            pairs.push_back({a, {a.x_m - s, a.y_m + c, th + kPi}});  // beside, facing back (U-turn)
        }
    }
    return pairs;
}

double tol_for(double len) { return std::max(1e-6, 1e-6 * len); }

/// Checks a sampled curve: ends, spacing, curvature bound, headings tangent to the motion.
void check_samples(const Curve& c, const Pose2& a, const Pose2& b, double rho, double step) {
    ASSERT_TRUE(c.valid);
    const std::vector<PathPoint> pts = c.sample(step);
    ASSERT_FALSE(pts.empty());
    // Integrated end = goal (the last point is set to the goal exactly; this checks the segments).
    const Pose2 e = c.end_pose();
    EXPECT_NEAR(e.x_m, b.x_m, 1e-9 * std::max(1.0, c.length_m()));
    EXPECT_NEAR(e.y_m, b.y_m, 1e-9 * std::max(1.0, c.length_m()));
    EXPECT_NEAR(wrap_angle(e.theta_rad - b.theta_rad), 0.0, 1e-9);
    if (c.length_m() == 0.0) {
        ASSERT_EQ(pts.size(), 1u);
    } else {
        EXPECT_NEAR(pts.front().x_m, a.x_m, 1e-9);
        EXPECT_NEAR(pts.front().y_m, a.y_m, 1e-9);
        EXPECT_NEAR(wrap_angle(pts.front().theta_rad - a.theta_rad), 0.0, 1e-9);
    }
    EXPECT_NEAR(pts.back().x_m, b.x_m, 1e-9);
    EXPECT_NEAR(pts.back().y_m, b.y_m, 1e-9);
    EXPECT_NEAR(wrap_angle(pts.back().theta_rad - b.theta_rad), 0.0, 1e-9);
    double arc = 0.0;
    for (std::size_t i = 0; i < pts.size(); ++i) {
        const PathPoint& p = pts[i];
        EXPECT_LE(std::abs(p.curvature), 1.0 / rho + 1e-9);
        if (c.family == CurveFamily::dubins) {
            EXPECT_FALSE(p.reverse);
        }
        if (i == 0) continue;
        const PathPoint& q = pts[i - 1];
        const double dx = p.x_m - q.x_m, dy = p.y_m - q.y_m;
        const double chord = std::hypot(dx, dy);
        EXPECT_LE(chord, step + 1e-9);
        const double dth = wrap_angle(p.theta_rad - q.theta_rad);
        // Arc length of a constant-curvature piece from its chord and heading change.
        const double s = std::abs(dth) < 1e-12 ? chord : chord * std::abs(dth / 2) / std::sin(std::abs(dth / 2));
        arc += s;
        if (s > 1e-9) {
            EXPECT_LE(std::abs(dth) / s, 1.0 / rho + 1e-6);
            // Tangent: the chord direction is the mean heading (+ pi when reversing).
            const double mid = q.theta_rad + dth / 2 + (p.reverse ? kPi : 0.0);
            EXPECT_NEAR(wrap_angle(std::atan2(dy, dx) - mid), 0.0, 1e-6);
            // Curvature sign agrees with the heading change per signed arc length.
            EXPECT_NEAR(dth / (p.reverse ? -s : s), p.curvature, 1e-6);
        }
    }
    EXPECT_NEAR(arc, c.length_m(), 1e-6 * std::max(1.0, c.length_m()));
}

}  // namespace

TEST(Curves, DubinsLengthsMatchOmpl) {
    for (const double rho : {1.0, 4.33}) {
        ob::DubinsStateSpace space(rho);
        const auto pairs = make_pairs(rho, 4000, 11);
        double max_diff = 0.0;
        int n = 0;
        for (const auto& [a, b] : pairs) {
            // OMPL's Dubins treats a pose pair closer than 1e-6 (position / rho and heading) as
            // identical (length 0); the true forward-only answer for a tiny heading change is a
            // full loop. Those inputs are checked below against 2 pi rho instead.
            const double dpos = std::hypot(b.x_m - a.x_m, b.y_m - a.y_m) / rho;
            const double dth = std::abs(wrap_angle(b.theta_rad - a.theta_rad));
            if (dpos < 1e-6 && dth > 0.0 && dth < 1e-6) {
                EXPECT_NEAR(offroad::kinematics::dubins_length(a, b, rho), 2 * kPi * rho, 1e-5);
                continue;
            }
            const double ref = ompl_distance(space, a, b);
            const Curve c = offroad::kinematics::dubins_shortest(a, b, rho);
            ASSERT_TRUE(c.valid);
            EXPECT_NEAR(c.length_m(), ref, tol_for(ref))
                << "a=(" << a.x_m << "," << a.y_m << "," << a.theta_rad << ") b=(" << b.x_m << "," << b.y_m
                << "," << b.theta_rad << ") word " << c.word();
            EXPECT_NEAR(offroad::kinematics::dubins_length(a, b, rho), c.length_m(), 1e-9 * std::max(1.0, ref));
            max_diff = std::max(max_diff, std::abs(c.length_m() - ref));
            ++n;
        }
        std::printf("[ dubins rho %.2f ] %d pairs, max |length - OMPL| = %.3g m\n", rho, n, max_diff);
    }
}

TEST(Curves, ReedsSheppLengthsMatchOmpl) {
    for (const double rho : {1.0, 4.33}) {
        ob::ReedsSheppStateSpace space(rho);
        const auto pairs = make_pairs(rho, 4000, 12);
        double max_diff = 0.0;
        int n = 0;
        int shorter_than_ompl = 0;
        for (const auto& [a, b] : pairs) {
            const double ref = ompl_distance(space, a, b);
            const Curve c = offroad::kinematics::reeds_shepp_shortest(a, b, rho);
            ASSERT_TRUE(c.valid);
            if (c.length_m() < ref - tol_for(ref)) {
                // OMPL's sign tolerances (RS_ZERO) reject some words whose first or last arc is a
                // rounding residue, e.g. straight behind by 0.01 rho: OMPL 0.024, the S- word 0.01.
                // Accept a shorter curve only when it provably reaches the goal.
                const Pose2 e = c.end_pose();
                EXPECT_NEAR(e.x_m, b.x_m, 1e-9);
                EXPECT_NEAR(e.y_m, b.y_m, 1e-9);
                EXPECT_NEAR(wrap_angle(e.theta_rad - b.theta_rad), 0.0, 1e-9);
                EXPECT_GE(c.length_m(), std::hypot(b.x_m - a.x_m, b.y_m - a.y_m) - 1e-9);
                ++shorter_than_ompl;
                ++n;
                continue;
            }
            EXPECT_NEAR(c.length_m(), ref, tol_for(ref))
                << "a=(" << a.x_m << "," << a.y_m << "," << a.theta_rad << ") b=(" << b.x_m << "," << b.y_m
                << "," << b.theta_rad << ") word " << c.word();
            EXPECT_NEAR(offroad::kinematics::reeds_shepp_length(a, b, rho), c.length_m(), 1e-9 * std::max(1.0, ref));
            max_diff = std::max(max_diff, std::abs(c.length_m() - ref));
            ++n;
        }
        std::printf("[ reeds-shepp rho %.2f ] %d pairs, max |length - OMPL| = %.3g m; %d shorter than OMPL\n", rho,
                    n, max_diff, shorter_than_ompl);
        EXPECT_LE(shorter_than_ompl, 5);
    }
}

TEST(Curves, SampledPathsAreConsistent) {
    const double rho = 4.33;
    const auto pairs = make_pairs(rho, 600, 13);
    for (const auto& [a, b] : pairs) {
        for (const double step : {0.25, 1.0}) {
            SCOPED_TRACE(testing::Message() << "a=(" << a.x_m << "," << a.y_m << "," << a.theta_rad << ") b=("
                                            << b.x_m << "," << b.y_m << "," << b.theta_rad << ") step " << step);
            check_samples(offroad::kinematics::dubins_shortest(a, b, rho), a, b, rho, step);
            check_samples(offroad::kinematics::reeds_shepp_shortest(a, b, rho), a, b, rho, step);
        }
    }
}

TEST(Curves, ReedsSheppNeverLongerThanDubinsAndUsesReverse) {
    const double rho = 2.0;
    const auto pairs = make_pairs(rho, 1000, 14);
    for (const auto& [a, b] : pairs)
        EXPECT_LE(offroad::kinematics::reeds_shepp_length(a, b, rho),
                  offroad::kinematics::dubins_length(a, b, rho) + 1e-9);
    // Straight behind: Reeds–Shepp backs up (one reverse straight), Dubins needs a loop.
    const Pose2 a{0, 0, 0};
    const Pose2 b{-5, 0, 0};
    const Curve rs = offroad::kinematics::reeds_shepp_shortest(a, b, rho);
    EXPECT_NEAR(rs.length_m(), 5.0, 1e-9);
    EXPECT_EQ(rs.word(), "S-");
    const auto pts = rs.sample(0.5);
    for (const auto& p : pts) EXPECT_TRUE(p.reverse);
    EXPECT_GT(offroad::kinematics::dubins_length(a, b, rho), 5.0 + 2 * kPi * rho - 1e-6);
}

TEST(Curves, DegenerateInputs) {
    const Pose2 a{3, 4, 1};
    const Curve same = offroad::kinematics::dubins_shortest(a, a, 2.0);
    ASSERT_TRUE(same.valid);
    EXPECT_EQ(same.length_m(), 0.0);
    EXPECT_EQ(same.sample(0.1).size(), 1u);
    EXPECT_EQ(offroad::kinematics::reeds_shepp_shortest(a, a, 2.0).length_m(), 0.0);
    // Turn on the spot (same position, heading + pi): Dubins needs a full loop-ish word.
    const Curve spin = offroad::kinematics::reeds_shepp_shortest(a, {3, 4, 1 + kPi}, 1.0);
    ASSERT_TRUE(spin.valid);
    EXPECT_GT(spin.length_m(), 0.0);
    EXPECT_FALSE(offroad::kinematics::dubins_shortest(a, a, 0.0).valid);
    EXPECT_FALSE(offroad::kinematics::dubins_shortest(a, {NAN, 0, 0}, 1.0).valid);
    EXPECT_TRUE(offroad::kinematics::dubins_shortest(a, a, 0.0).sample(1.0).empty());
    EXPECT_THROW((void)same.sample(0.0), std::invalid_argument);
    EXPECT_TRUE(std::isinf(offroad::kinematics::reeds_shepp_length(a, a, 0.0)));
}

TEST(Curves, WrapAngle) {
    EXPECT_DOUBLE_EQ(wrap_angle(kPi), kPi);
    EXPECT_DOUBLE_EQ(wrap_angle(-kPi), kPi);
    EXPECT_NEAR(wrap_angle(3 * kPi), kPi, 1e-12);
    EXPECT_NEAR(wrap_angle(-0.5 - 4 * kPi), -0.5, 1e-12);
    EXPECT_DOUBLE_EQ(wrap_angle(0.25), 0.25);
}
