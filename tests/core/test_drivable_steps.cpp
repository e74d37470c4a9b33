// The drivable stage's steps one by one (planner/drivable/*.hpp) on hand-made paths and small
// synthetic maps: the tagged path, the piece set (detect, merge, cut, size), the fillet planner,
// solve_piece (solved, and each failure with its reason), the smoothing of chunks, and the route
// assembly with its curvature fallback.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <numbers>
#include <optional>
#include <vector>

#include "offroad/collision/checker.hpp"
#include "offroad/common/stats.hpp"
#include "offroad/map/intermediate_map.hpp"
#include "offroad/planner/drivable.hpp"
#include "offroad/planner/drivable/assembly.hpp"
#include "offroad/planner/drivable/chunk_smoothing.hpp"
#include "offroad/planner/drivable/fillets.hpp"
#include "offroad/planner/drivable/pieces.hpp"
#include "offroad/planner/drivable/solve_piece.hpp"
#include "offroad/planner/drivable/tagged.hpp"
#include "offroad/route/metrics.hpp"
#include "offroad/search/occupancy.hpp"

namespace {

namespace dv = offroad::planner::drivable;
using offroad::geo::XY;
using offroad::map::CellClass;
using offroad::map::IntermediateMap;
using offroad::planner::DrivableParams;
using offroad::route::Route;
using offroad::route::SegmentKind;
using offroad::search::OccupancyGrid;
constexpr double kPi = std::numbers::pi;

/// A free map of width_m x height_m at cell_m, planning origin (0, height_m) at its north-west
/// corner, so planning (x, y) with 0 <= y <= height_m.
IntermediateMap open_map(double width_m, double height_m, double cell_m) {
    offroad::geo::GridSpec g;
    g.width = static_cast<int>(std::lround(width_m / cell_m));
    g.height = static_cast<int>(std::lround(height_m / cell_m));
    g.cell_size_m = cell_m;
    g.origin_x = 0.0;
    g.origin_y = height_m;
    IntermediateMap m(g);
    for (auto& c : m.mutable_cells()) c = static_cast<std::uint8_t>(CellClass::free);
    return m;
}

/// Makes every cell whose centre is within r_m of c an obstacle.
void post(IntermediateMap& m, const XY& c, double r_m) {
    const auto& g = m.grid();
    for (int row = 0; row < g.height; ++row)
        for (int col = 0; col < g.width; ++col) {
            const XY q = g.grid_to_planning(col + 0.5, row + 0.5);
            if (std::hypot(q.x - c.x, q.y - c.y) < r_m)
                m.mutable_cells()[m.index(col, row)] =
                    static_cast<std::uint8_t>(CellClass::obstacle);
        }
}

/// Makes every cell whose centre lies in [x0, x1] x [y0, y1] an obstacle.
void block_rect(IntermediateMap& m, double x0, double y0, double x1, double y1) {
    const auto& g = m.grid();
    for (int row = 0; row < g.height; ++row)
        for (int col = 0; col < g.width; ++col) {
            const XY q = g.grid_to_planning(col + 0.5, row + 0.5);
            if (q.x >= x0 && q.x <= x1 && q.y >= y0 && q.y <= y1)
                m.mutable_cells()[m.index(col, row)] =
                    static_cast<std::uint8_t>(CellClass::obstacle);
        }
}

dv::Tagged tagged(const std::vector<XY>& pts, SegmentKind k = SegmentKind::offroad) {
    dv::Tagged t;
    for (const auto& p : pts) t.push(p, k);
    t.finish();
    return t;
}

void expect_xy(const XY& a, const XY& b, double tol = 1e-9) {
    EXPECT_NEAR(a.x, b.x, tol);
    EXPECT_NEAR(a.y, b.y, tol);
}

// --- the tagged path ---------------------------------------------------------------------------

TEST(DrivableTagged, PointAndHeadingAtVerticesAndEnds) {
    const dv::Tagged t = tagged({{0, 0}, {10, 0}, {10, 5}});
    ASSERT_EQ(t.s.size(), 3u);
    EXPECT_DOUBLE_EQ(t.length(), 15.0);
    expect_xy(t.point_at(0.0), {0, 0});
    expect_xy(t.point_at(-3.0), {0, 0});  // clamped
    expect_xy(t.point_at(10.0), {10, 0});
    expect_xy(t.point_at(12.5), {10, 2.5});
    expect_xy(t.point_at(15.0), {10, 5});
    expect_xy(t.point_at(99.0), {10, 5});  // clamped
    EXPECT_EQ(t.segment_at(-1.0), 0u);
    EXPECT_EQ(t.segment_at(9.9), 0u);
    EXPECT_EQ(t.segment_at(10.0), 1u);  // at a vertex: the later segment
    EXPECT_EQ(t.segment_at(15.0), 1u);  // at the end: the last one
    EXPECT_DOUBLE_EQ(t.heading_at(0.0), 0.0);
    EXPECT_DOUBLE_EQ(t.heading_at(10.0 - 1e-9), 0.0);
    EXPECT_DOUBLE_EQ(t.heading_at(10.0), kPi / 2);
    EXPECT_DOUBLE_EQ(t.heading_at(15.0), kPi / 2);
    EXPECT_DOUBLE_EQ(t.heading_at(-1.0), 0.0);
}

TEST(DrivableTagged, RepeatedPointsAreJoinedAndKeepTheLaterKind) {
    Route r;
    r.segments.push_back({SegmentKind::offroad, {{0, 0}, {5, 0}}});
    r.segments.push_back({SegmentKind::trail, {{5, 0}, {5, 5}, {5, 5}}});
    const dv::Tagged t = dv::tagged_from_route(r);
    ASSERT_EQ(t.pts.size(), 3u);
    EXPECT_EQ(t.kind[0], SegmentKind::offroad);
    EXPECT_EQ(t.kind[1], SegmentKind::trail);  // the joint leaves on the trail
    EXPECT_DOUBLE_EQ(t.length(), 10.0);
}

// --- the piece set -----------------------------------------------------------------------------

TEST(DrivablePieces, MergeJoinsOverlappingAndTouchingPiecesOnly) {
    std::vector<dv::Piece> ps{dv::piece_of(12, 15), dv::piece_of(0, 5),   dv::piece_of(4, 8),
                              dv::piece_of(10, 12), dv::piece_of(20, 21), dv::piece_of(30, 31)};
    ps[2].level = 2;
    ps[2].infeasible = 1;
    ps[5].solved = true;
    ps[5].pts = {{0, 0}, {1, 0}};
    ps[1].solved = true;
    dv::merge_pieces(ps);
    ASSERT_EQ(ps.size(), 4u);
    EXPECT_DOUBLE_EQ(ps[0].r.a, 0.0);
    EXPECT_DOUBLE_EQ(ps[0].r.b, 8.0);
    EXPECT_EQ(ps[0].level, 2);
    EXPECT_EQ(ps[0].infeasible, 1);
    EXPECT_FALSE(ps[0].solved);  // merged: solved no more
    EXPECT_DOUBLE_EQ(ps[1].r.a, 10.0);
    EXPECT_DOUBLE_EQ(ps[1].r.b, 15.0);  // touching at 12
    EXPECT_DOUBLE_EQ(ps[2].r.a, 20.0);
    EXPECT_TRUE(ps[3].solved);  // alone: unchanged
    EXPECT_EQ(ps[3].pts.size(), 2u);
}

TEST(DrivablePieces, SplitLongCutsMidSegmentAndMovesCutsOffVertices) {
    const dv::Tagged t = tagged({{0, 0}, {50, 0}, {100, 0}});
    std::vector<dv::Piece> ps{dv::piece_of(0, 100)};
    dv::split_long(ps, t, 60.0);  // one cut at 50, a vertex: moved to its segment's middle
    ASSERT_EQ(ps.size(), 2u);
    EXPECT_NEAR(ps[0].r.b, 75.0 - 0.5e-6, 1e-12);
    EXPECT_NEAR(ps[1].r.a, 75.0 + 0.5e-6, 1e-12);
    EXPECT_DOUBLE_EQ(ps[1].r.b, 100.0);
    EXPECT_TRUE(ps[0].sized && ps[1].sized);

    std::vector<dv::Piece> three{dv::piece_of(0, 90)};
    dv::split_long(three, t, 40.0);  // cuts at 30 and 60, both mid-segment
    ASSERT_EQ(three.size(), 3u);
    EXPECT_NEAR(three[0].r.b, 30.0 - 0.5e-6, 1e-9);
    EXPECT_NEAR(three[2].r.a, 60.0 + 0.5e-6, 1e-9);
    dv::merge_pieces(three);
    EXPECT_EQ(three.size(), 3u);  // 1 um apart: not merged again

    std::vector<dv::Piece> kept{dv::piece_of(0, 90), dv::piece_of(0, 90), dv::piece_of(0, 90)};
    kept[0].level = 1;
    kept[1].solved = true;
    dv::split_long(kept, t, 40.0);
    EXPECT_EQ(kept.size(), 5u);  // only the third is cut
    std::vector<dv::Piece> never{dv::piece_of(0, 90)};
    dv::split_long(never, t, 0.0);
    EXPECT_EQ(never.size(), 1u);
}

TEST(DrivablePieces, SizePiecesGrowsAPieceTooShortForItsTurn) {
    const dv::Tagged t = tagged({{0, 0}, {50, 0}, {50, 50}});
    const dv::EndPoses ends{t, std::nullopt, std::nullopt};
    const offroad::kinematics::Vehicle v;
    const double rho = v.min_turning_radius_m();
    const auto excess = [&](const dv::Range& r) {
        return dv::shortest_curve_m(v, rho, ends.pose_at(r.a, false), ends.pose_at(r.b, true)) -
               (r.b - r.a);
    };
    std::vector<dv::Piece> ps{dv::piece_of(49, 51)};  // 1 m either side of a right angle
    EXPECT_GT(excess(ps[0].r), 10.0);                 // a loop
    EXPECT_TRUE(dv::size_pieces(ps, ends, v, rho));
    EXPECT_TRUE(ps[0].sized);
    EXPECT_LT(ps[0].r.a, 49.0);
    EXPECT_GT(ps[0].r.b, 51.0);
    EXPECT_LE(excess(ps[0].r), 0.5);
    EXPECT_FALSE(dv::size_pieces(ps, ends, v, rho));  // sized once

    std::vector<dv::Piece> extended{dv::piece_of(49, 51)};
    extended[0].level = 1;  // an extended piece keeps its range
    EXPECT_FALSE(dv::size_pieces(extended, ends, v, rho));
    EXPECT_DOUBLE_EQ(extended[0].r.a, 49.0);
}

TEST(DrivablePieces, DetectFindsSharpCornersAndEndBearings) {
    const double rho = offroad::kinematics::Vehicle{}.min_turning_radius_m();
    const dv::Tagged zig = tagged({{0, 0}, {30, 0}, {31, 3}, {60, 3}});
    const auto corners = dv::detect_pieces(zig, rho, std::nullopt, std::nullopt, 0.017);
    ASSERT_FALSE(corners.empty());
    EXPECT_LT(corners.front().r.a, 30.0);
    EXPECT_GT(corners.back().r.b, zig.s[2]);

    const dv::Tagged line = tagged({{0, 0}, {40, 0}});
    EXPECT_TRUE(dv::detect_pieces(line, rho, 0.01, -0.01, 0.017).empty());  // within tolerance
    const auto ends = dv::detect_pieces(line, rho, kPi / 2, kPi / 2, 0.017);
    ASSERT_EQ(ends.size(), 2u);
    const double len = rho * std::min(3.0, 1.0 + std::tan(kPi / 4));
    EXPECT_DOUBLE_EQ(ends[0].r.a, 0.0);
    EXPECT_DOUBLE_EQ(ends[0].r.b, len);
    EXPECT_DOUBLE_EQ(ends[1].r.a, 40.0 - len);
    EXPECT_DOUBLE_EQ(ends[1].r.b, 40.0);
}

// --- the fillet planner ------------------------------------------------------------------------

TEST(DrivableFillets, ArcHasTheTurningRadiusAndFits) {
    const IntermediateMap m = open_map(80, 80, 0.5);
    const OccupancyGrid grid = OccupancyGrid::from_map(m, 1.2);
    const offroad::collision::GridChecker checker(grid, m.grid());
    const double rho = offroad::kinematics::Vehicle{}.min_turning_radius_m();
    const dv::Tagged t = tagged({{10, 40}, {40, 40}, {40, 70}});
    std::vector<dv::Piece> pieces;
    const auto fillets = dv::make_fillets(t, rho, checker, pieces);
    EXPECT_TRUE(pieces.empty());
    ASSERT_EQ(fillets.size(), 1u);
    EXPECT_EQ(fillets[0].vertex, 1u);
    const auto c = offroad::kinematics::corner_at(t.pts[0], t.pts[1], t.pts[2], rho);
    const auto& arc = fillets[0].arc;
    ASSERT_GE(arc.size(), 3u);
    expect_xy(arc.front(), c.q1);
    expect_xy(arc.back(), c.q2);
    expect_xy(c.q1, {40 - rho, 40}, 1e-3);  // tangent length rho at a right angle (eps 1e-4)
    for (std::size_t k = 0; k < arc.size(); ++k) {
        EXPECT_NEAR(std::hypot(arc[k].x - c.centre.x, arc[k].y - c.centre.y), rho, 1e-3);
        if (k > 0) {
            EXPECT_LE(dv::dist_m(arc[k - 1], arc[k]), 0.25 + 1e-9);
        }
    }
}

TEST(DrivableFillets, CollidingOrCrampedFilletBecomesAPiece) {
    const double rho = offroad::kinematics::Vehicle{}.min_turning_radius_m();
    const dv::Tagged t = tagged({{10, 40}, {40, 40}, {40, 70}});
    const auto c = offroad::kinematics::corner_at(t.pts[0], t.pts[1], t.pts[2], rho);
    IntermediateMap m = open_map(80, 80, 0.5);
    post(m, {c.centre.x + rho * std::cos(-kPi / 4), c.centre.y + rho * std::sin(-kPi / 4)},
         0.3);  // on the arc's middle
    const OccupancyGrid grid = OccupancyGrid::from_map(m, 1.2);
    const offroad::collision::GridChecker checker(grid, m.grid());
    ASSERT_FALSE(checker.polyline_free(dv::fillet_arc(c, rho)));
    std::vector<dv::Piece> pieces;
    const auto fillets = dv::make_fillets(t, rho, checker, pieces);
    EXPECT_TRUE(fillets.empty());
    ASSERT_EQ(pieces.size(), 1u);
    EXPECT_NEAR(pieces[0].r.a, 30.0 - std::max(c.tangent_m, rho), 1e-9);
    EXPECT_NEAR(pieces[0].r.b, 30.0 + std::max(c.tangent_m, rho), 1e-9);

    // No room: the legs are shorter than the tangent length (the first one counts whole).
    const IntermediateMap free_map = open_map(80, 80, 0.5);
    const OccupancyGrid free_grid = OccupancyGrid::from_map(free_map, 1.2);
    const offroad::collision::GridChecker free_checker(free_grid, free_map.grid());
    const dv::Tagged cramped = tagged({{37, 40}, {40, 40}, {40, 70}});
    std::vector<dv::Piece> cramped_pieces;
    EXPECT_TRUE(dv::make_fillets(cramped, rho, free_checker, cramped_pieces).empty());
    ASSERT_EQ(cramped_pieces.size(), 1u);
    EXPECT_DOUBLE_EQ(cramped_pieces[0].r.a, 0.0);
}

// --- solve_piece -------------------------------------------------------------------------------

/// A straight path east across an open 60 x 40 m map whose start bearing is north: one piece.
struct SolveFixture {
    IntermediateMap map = open_map(60, 40, 0.5);
    OccupancyGrid grid = OccupancyGrid::from_map(map, 1.2);
    offroad::collision::GridChecker checker{grid, map.grid()};
    dv::Tagged t = tagged({{10, 20}, {50, 20}});
    dv::EndPoses ends{t, kPi / 2, std::nullopt};
    DrivableParams p;
    double rho = p.vehicle.min_turning_radius_m();
    offroad::common::Stopwatch budget;
    SolveFixture() { p.clearance_m = 1.2; }
    dv::PieceSearch search(const offroad::collision::GridChecker& g) const {
        return {t, ends, map, g, p, rho, 1.2, budget};
    }
    dv::Piece piece() const {
        auto ps = dv::detect_pieces(t, rho, kPi / 2, std::nullopt, p.heading_tolerance_rad);
        EXPECT_EQ(ps.size(), 1u);
        return ps.at(0);
    }
};

TEST(DrivableSolvePiece, SolvesAPieceOnASmallMap) {
    SolveFixture f;
    dv::Piece pc = f.piece();
    const auto o = dv::solve_piece(pc, f.search(f.checker));
    ASSERT_TRUE(o.solved()) << o.why;
    EXPECT_TRUE(o.why.empty());
    EXPECT_TRUE(pc.solved);
    ASSERT_GE(pc.pts.size(), 2u);
    EXPECT_EQ(pc.rev.size(), pc.pts.size());
    expect_xy(pc.pts.front(), f.t.point_at(pc.r.a), 0.0);
    expect_xy(pc.pts.back(), f.t.point_at(pc.r.b), 0.0);
    EXPECT_GT(pc.length_m, pc.r.b - pc.r.a);
    EXPECT_GT(pc.slice.first, 0);
    EXPECT_TRUE(f.checker.samples_free(pc.pts));
    // It starts heading north.
    EXPECT_NEAR(std::atan2(pc.pts[3].y - pc.pts[0].y, pc.pts[3].x - pc.pts[0].x), kPi / 2, 0.2);
}

TEST(DrivableSolvePiece, FailsWithTheRightReason) {
    SolveFixture f;
    {
        f.p.time_limit_s = 0.0;  // used up
        dv::Piece pc = f.piece();
        const auto o = dv::solve_piece(pc, f.search(f.checker));
        EXPECT_EQ(o.failure, dv::PieceFailure::time_limit);
        EXPECT_NE(o.why.find("time limit"), std::string::npos) << o.why;
        EXPECT_FALSE(pc.solved);
        f.p.time_limit_s = 4.0;
    }
    {
        // The map is open, but the clearance grid blocks everything 3.8 m north of the path,
        // where every turn from north to east at radius rho (4.33 m) must pass.
        IntermediateMap blocked = open_map(60, 40, 0.5);
        block_rect(blocked, 5, 25, 30, 30);
        const OccupancyGrid g = OccupancyGrid::from_map(blocked, 1.2);
        const offroad::collision::GridChecker other(g, blocked.grid());
        dv::Piece pc = f.piece();
        const auto o = dv::solve_piece(pc, f.search(other));
        EXPECT_EQ(o.failure, dv::PieceFailure::blocked) << o.why;
        EXPECT_EQ(o.regrowths, f.p.max_regrowths);  // tried again in a grown slice
        EXPECT_FALSE(pc.solved);
    }
}

// A start bearing against the path in a corridor too narrow for the Dubins U-turn (as in
// Drivable.BerthSurvivesRefusedDetours): Hybrid A*'s turn-around is far longer than the shortest
// curve, and is refused at level 0; a cancelled search says so.
TEST(DrivableSolvePiece, RefusesADetour) {
    IntermediateMap m = open_map(120, 60, 0.2);
    block_rect(m, 0, 0, 120, 22.9);
    block_rect(m, 0, 37.1, 120, 60);
    const OccupancyGrid grid = OccupancyGrid::from_map(m, 1.2);
    const offroad::collision::GridChecker checker(grid, m.grid());
    const dv::Tagged t = tagged({{20, 30}, {100, 30}});
    const dv::EndPoses ends{t, kPi, std::nullopt};
    DrivableParams p;
    const double rho = p.vehicle.min_turning_radius_m();
    const offroad::common::Stopwatch budget;
    const dv::PieceSearch s{t, ends, m, checker, p, rho, 1.2, budget};
    auto ps = dv::detect_pieces(t, rho, kPi, std::nullopt, p.heading_tolerance_rad);
    ASSERT_EQ(ps.size(), 1u);
    const auto o = dv::solve_piece(ps[0], s);
    EXPECT_EQ(o.failure, dv::PieceFailure::detour) << o.why;
    EXPECT_EQ(o.why, "detour");
    EXPECT_FALSE(ps[0].solved);
    // Cancelled: the search stops (it has to expand states here) and the slice is not regrown.
    std::atomic<bool> cancel{true};
    DrivableParams cancelled = p;
    cancelled.hybrid.cancel = &cancel;
    const dv::PieceSearch sc{t, ends, m, checker, cancelled, rho, 1.2, budget};
    dv::Piece copy = ps[0];
    const auto stopped = dv::solve_piece(copy, sc);
    EXPECT_EQ(stopped.failure, dv::PieceFailure::cancelled) << stopped.why;
    EXPECT_EQ(stopped.regrowths, 0);
    // Taken once the piece is at detour_levels.
    ps[0].level = p.detour_levels;
    const auto later = dv::solve_piece(ps[0], s);
    EXPECT_TRUE(later.solved()) << later.why;
}

TEST(DrivableSolvePiece, SearchFailureSaysWhy) {
    // A piece whose end lies in an obstacle of the map.
    IntermediateMap m = open_map(60, 40, 0.5);
    post(m, {30, 20}, 2.0);
    const OccupancyGrid grid = OccupancyGrid::from_map(open_map(60, 40, 0.5), 1.2);
    const offroad::collision::GridChecker checker(grid, m.grid());
    const dv::Tagged t = tagged({{10, 20}, {30, 20}});
    const dv::EndPoses ends{t, kPi / 2, std::nullopt};
    DrivableParams p;
    const offroad::common::Stopwatch budget;
    const dv::PieceSearch s{t, ends, m, checker, p, p.vehicle.min_turning_radius_m(), 1.2, budget};
    dv::Piece pc = dv::piece_of(0, 20);
    const auto o = dv::solve_piece(pc, s);
    EXPECT_EQ(o.failure, dv::PieceFailure::search);
    EXPECT_EQ(o.why.rfind("goal_blocked", 0), 0u) << o.why;
}

TEST(DrivableSolvePiece, ShortRunsTakeTheirNeighboursDirection) {
    const std::vector<XY> pts{{0, 0}, {1, 0}, {1.01, 0}, {2, 0}, {3, 0}};
    std::vector<bool> rev{false, true, false, false, false};
    dv::merge_short_runs(pts, rev);
    EXPECT_EQ(rev, (std::vector<bool>{false, false, false, false, false}));
    std::vector<bool> first{true, false, false, false, false};
    const std::vector<XY> q{{0, 0}, {0.02, 0}, {1, 0}, {2, 0}, {3, 0}};
    dv::merge_short_runs(q, first);
    EXPECT_EQ(first, (std::vector<bool>{false, false, false, false, false}));
    std::vector<bool> real{false, true, true, false, false};  // a 1 m reverse run stays
    dv::merge_short_runs(pts, real);
    EXPECT_TRUE(real[1]);
    const std::vector<XY> tiny{{0, 0}, {0.01, 0}};
    std::vector<bool> alone{true, false};
    dv::merge_short_runs(tiny, alone);
    EXPECT_TRUE(alone[0]);  // the whole path: kept
}

// A 3 cm overshoot of the end that backs onto it (demo pair 15 with --reverse: relabelled by
// merge_short_runs, it left a 178 degree turn-back inside a forward run, |kappa| 5.9 /m) and a
// 2 cm back-off at the start are cut off; a 1 m reverse run and a one-run path stay.
TEST(DrivableSolvePiece, ShortTurnBacksAtTheEndsAreCutOff) {
    const auto xs = [](const std::vector<XY>& v) {
        std::vector<double> out;
        for (const XY& p : v) out.push_back(p.x);
        return out;
    };
    std::vector<XY> pts{{0, 0}, {1, 0}, {2, 0}, {2.03, 0}, {2.0, 0}};
    std::vector<bool> rev{false, false, false, true, false};
    dv::drop_short_end_runs(pts, rev);
    EXPECT_EQ(xs(pts), (std::vector<double>{0, 1, 2, 2.0}));
    EXPECT_EQ(rev, (std::vector<bool>{false, false, false, false}));
    std::vector<XY> q{{0, 0}, {-0.02, 0}, {1, 0}, {2, 0}};
    std::vector<bool> first{true, false, false, false};
    dv::drop_short_end_runs(q, first);
    EXPECT_EQ(xs(q), (std::vector<double>{0, 1, 2}));
    EXPECT_EQ(first, (std::vector<bool>{false, false, false}));
    std::vector<XY> real{{0, 0}, {1, 0}, {2, 0}, {1, 0}};
    std::vector<bool> back{false, false, true, false};
    dv::drop_short_end_runs(real, back);
    EXPECT_EQ(real.size(), 4U);  // a 1 m reverse run is a manoeuvre
    std::vector<XY> one{{0, 0}, {0.01, 0}, {0.02, 0}};
    std::vector<bool> alone{true, true, false};
    dv::drop_short_end_runs(one, alone);
    EXPECT_EQ(one.size(), 3U);
}

TEST(DrivableSolvePiece, ExtensionDoublesAndStaysOnThePath) {
    dv::Piece pc = dv::piece_of(10, 20);
    dv::extend_piece(pc, false, 4.0, 100.0);
    EXPECT_EQ(pc.level, 1);
    EXPECT_EQ(pc.infeasible, 1);
    EXPECT_DOUBLE_EQ(pc.r.a, 6.0);
    EXPECT_DOUBLE_EQ(pc.r.b, 24.0);
    dv::extend_piece(pc, true, 4.0, 100.0);  // a refused detour: not infeasible
    EXPECT_EQ(pc.level, 2);
    EXPECT_EQ(pc.infeasible, 1);
    EXPECT_DOUBLE_EQ(pc.r.a, 0.0);  // 6 - 8, clamped
    EXPECT_DOUBLE_EQ(pc.r.b, 32.0);
}

// --- smoothing of chunks -----------------------------------------------------------------------

std::vector<XY> stairs() {
    std::vector<XY> s{{10.0, 20.0}};
    for (int i = 1; i <= 6; ++i) s.push_back({10.0 + 5.0 * i, 20.0 + 2.5 * (i % 2)});
    return s;
}

TEST(DrivableChunkSmoothing, OneSmootherWithTheCallersRule) {
    const IntermediateMap m = open_map(60, 40, 0.5);
    const OccupancyGrid grid = OccupancyGrid::from_map(m, 1.2);
    const offroad::collision::GridChecker checker(grid, m.grid());
    const double rho = offroad::kinematics::Vehicle{}.min_turning_radius_m();
    dv::ChunkSmoother sm(m, checker, rho, 1.2, {}, offroad::search::CellDistance::cell_squares);
    const auto chunk = stairs();
    const auto yes = sm.smooth(
        chunk, [](const dv::SmoothedChunk&) { return true; }, "test");
    ASSERT_TRUE(yes.has_value());
    expect_xy(yes->front(), chunk.front(), 0.0);
    expect_xy(yes->back(), chunk.back(), 0.0);
    EXPECT_GT(yes->size(), chunk.size());  // densified
    const auto no = sm.smooth(
        chunk, [](const dv::SmoothedChunk&) { return false; }, "test");
    EXPECT_FALSE(no.has_value());
    EXPECT_EQ(sm.smoothed(), 1);
    EXPECT_EQ(sm.rejected(), 1);

    // Accepted by the rule but not clear in the clearance grid: rejected.
    IntermediateMap walled = open_map(60, 40, 0.5);
    post(walled, {27, 21}, 1.0);
    const OccupancyGrid wg = OccupancyGrid::from_map(walled, 1.2);
    const offroad::collision::GridChecker wc(wg, walled.grid());
    dv::ChunkSmoother strict(m, wc, rho, 1.2, {}, offroad::search::CellDistance::cell_squares);
    EXPECT_FALSE(strict.smooth(
        chunk, [](const dv::SmoothedChunk&) { return true; }, "t"));
    EXPECT_EQ(strict.rejected(), 1);
}

TEST(DrivableChunkSmoothing, PresmoothReplacesOffroadRunsOnly) {
    const IntermediateMap m = open_map(120, 40, 0.5);
    const OccupancyGrid grid = OccupancyGrid::from_map(m, 1.2);
    const offroad::collision::GridChecker checker(grid, m.grid());
    const double rho = offroad::kinematics::Vehicle{}.min_turning_radius_m();
    dv::ChunkSmoother sm(m, checker, rho, 1.2, {}, offroad::search::CellDistance::cell_squares);
    dv::Tagged t;
    for (const auto& q : stairs()) t.push(q, SegmentKind::offroad);
    t.push(stairs().back(), SegmentKind::trail);  // the trail leaves the stairs' end
    t.push({80, 20}, SegmentKind::trail);
    t.push({100, 22.5}, SegmentKind::trail);
    t.push({110, 20}, SegmentKind::trail);
    t.finish();
    const dv::Tagged u = dv::presmooth(t, sm, nullptr, 60.0);
    ASSERT_EQ(sm.smoothed(), 1);
    expect_xy(u.pts.front(), t.pts.front(), 0.0);
    expect_xy(u.pts.back(), t.pts.back(), 0.0);
    std::size_t trail_points = 0;
    for (std::size_t i = 0; i + 1 < u.pts.size(); ++i) {
        EXPECT_NE(u.kind[i], SegmentKind::offroad);
        if (u.kind[i] == SegmentKind::trail) {
            ++trail_points;
            EXPECT_GE(u.pts[i].x, 40.0 - 1e-9);  // the trail kept as it was
        }
    }
    EXPECT_EQ(trail_points, 3u);
    EXPECT_EQ(u.s.size(), u.pts.size());  // finished
}

TEST(DrivableChunkSmoothing, BetweenPiecesKeepsHybridPointsAndShortLists) {
    const IntermediateMap m = open_map(120, 40, 0.5);
    const OccupancyGrid grid = OccupancyGrid::from_map(m, 1.2);
    const offroad::collision::GridChecker checker(grid, m.grid());
    const double rho = offroad::kinematics::Vehicle{}.min_turning_radius_m();
    dv::ChunkSmoother sm(m, checker, rho, 1.2, {}, offroad::search::CellDistance::cell_squares);
    const std::vector<dv::FlatPoint> three{{{0, 0}, SegmentKind::offroad, false},
                                           {{5, 2}, SegmentKind::offroad, false},
                                           {{10, 0}, SegmentKind::offroad, false}};
    const auto same = dv::smooth_between_pieces(three, sm, 60.0);
    ASSERT_EQ(same.size(), 3u);
    EXPECT_EQ(sm.smoothed() + sm.rejected(), 0);
    std::vector<dv::FlatPoint> flat;
    for (const auto& q : stairs()) flat.push_back({q, SegmentKind::offroad, false});
    flat.push_back({{45, 21}, SegmentKind::hybrid_astar, false});
    flat.push_back({{46, 22}, SegmentKind::hybrid_astar, false});
    flat.push_back({{47, 22}, SegmentKind::offroad, false});
    flat.push_back({{60, 22}, SegmentKind::offroad, false});
    const auto out = dv::smooth_between_pieces(flat, sm, 60.0);
    EXPECT_EQ(sm.smoothed() + sm.rejected(), 1);  // the stairs; the last stretch has 2 points
    std::size_t hybrid = 0;
    for (const auto& f : out) hybrid += f.kind == SegmentKind::hybrid_astar ? 1 : 0;
    EXPECT_EQ(hybrid, 2u);
    expect_xy(out[out.size() - 2].p, {47, 22}, 0.0);
    expect_xy(out.back().p, {60, 22}, 0.0);
}

// --- assembly ----------------------------------------------------------------------------------

TEST(DrivableAssembly, HandMadeSetInOrderWithKindsAndDirections) {
    dv::Tagged t;
    t.push({0, 0}, SegmentKind::offroad);
    t.push({20, 0}, SegmentKind::trail);
    t.push({20, 20}, SegmentKind::trail);
    t.push({40, 20}, SegmentKind::trail);
    t.finish();
    const std::vector<dv::Fillet> fillets{{1, {{18, 0}, {19.5, 0.5}, {20, 2}}}};
    dv::Piece pc = dv::piece_of(45, 55);  // on the last segment, from x 25 to 35
    pc.solved = true;
    pc.pts = {{25, 20}, {28, 21}, {28.005, 21}, {32, 21}, {35, 20}};
    pc.rev = {false, true, true, false, true};  // (the last flag leaves the piece: not used)
    const auto flat = dv::flatten(t, fillets, {pc});
    const std::vector<XY> want{{0, 0},   {18, 0},      {19.5, 0.5}, {20, 2},  {20, 20}, {25, 20},
                               {28, 21}, {28.005, 21}, {32, 21},    {35, 20}, {40, 20}};
    ASSERT_EQ(flat.size(), want.size());
    for (std::size_t i = 0; i < want.size(); ++i) expect_xy(flat[i].p, want[i], 0.0);
    EXPECT_EQ(flat[0].kind, SegmentKind::offroad);
    EXPECT_EQ(flat[1].kind, SegmentKind::offroad);  // the arc: the incoming segment's kind
    EXPECT_EQ(flat[3].kind, SegmentKind::trail);    // its end: the outgoing one's
    EXPECT_EQ(flat[4].kind, SegmentKind::trail);
    EXPECT_EQ(flat[5].kind, SegmentKind::hybrid_astar);
    EXPECT_TRUE(flat[6].reverse);
    EXPECT_EQ(flat[9].kind, SegmentKind::trail);  // after the piece: the path's kind, forwards
    EXPECT_FALSE(flat[9].reverse);

    auto kept = flat;
    dv::drop_close_points(kept);
    EXPECT_EQ(kept.size(), flat.size() - 1);  // 28.005 is 5 mm after 28 in the same direction
    const Route r = dv::to_segments(kept);
    ASSERT_EQ(r.segments.size(), 6u);  // offroad, trail, piece forwards, backwards, forwards, trail
    EXPECT_EQ(r.segments[0].kind, SegmentKind::offroad);
    EXPECT_EQ(r.segments[0].points_m.size(), 4u);
    EXPECT_EQ(r.segments[1].kind, SegmentKind::trail);
    for (const std::size_t k : {2u, 3u, 4u})
        EXPECT_EQ(r.segments[k].kind, SegmentKind::hybrid_astar);
    EXPECT_FALSE(r.segments[2].reverse);
    EXPECT_TRUE(r.segments[3].reverse);
    EXPECT_FALSE(r.segments[4].reverse);
    EXPECT_EQ(r.segments[5].kind, SegmentKind::trail);
    expect_xy(r.segments[5].points_m.back(), {40, 20}, 0.0);
    EXPECT_NEAR(r.length_m(),
                dv::dist_m({0, 0}, {18, 0}) + 2 * dv::dist_m({18, 0}, {19.5, 0.5}) + 18.0 + 5.0 +
                    dv::dist_m({25, 20}, {28, 21}) + 4.0 + dv::dist_m({32, 21}, {35, 20}) + 5.0,
                1e-9);
}

TEST(DrivableAssembly, DropClosePointsKeepsEndsAndDirectionChanges) {
    std::vector<dv::FlatPoint> f{
        {{0, 0}, SegmentKind::offroad, false},      {{0.01, 0}, SegmentKind::offroad, false},
        {{1, 0}, SegmentKind::hybrid_astar, false}, {{1.01, 0}, SegmentKind::hybrid_astar, true},
        {{2, 0}, SegmentKind::offroad, false},      {{2.99, 0}, SegmentKind::offroad, false},
        {{3, 0}, SegmentKind::offroad, false}};
    dv::drop_close_points(f);
    ASSERT_EQ(f.size(), 5u);
    expect_xy(f[1].p, {1, 0}, 0.0);
    EXPECT_TRUE(f[2].reverse);  // 1 cm on, but a change of direction
    expect_xy(f[3].p, {2, 0}, 0.0);
    expect_xy(f[4].p, {3, 0}, 0.0);  // 2.99 dropped before the exact end
    std::vector<dv::FlatPoint> two{{{0, 0}, SegmentKind::offroad, false},
                                   {{0.001, 0}, SegmentKind::offroad, false}};
    dv::drop_close_points(two);
    EXPECT_EQ(two.size(), 2u);
}

TEST(DrivableAssembly, CurvatureFallbackRebuildsWithoutSmoothing) {
    const IntermediateMap m = open_map(120, 40, 0.5);
    const OccupancyGrid grid = OccupancyGrid::from_map(m, 1.2);
    const offroad::collision::GridChecker checker(grid, m.grid());
    const double rho = offroad::kinematics::Vehicle{}.min_turning_radius_m();
    // A hand-made piece with a kink that no smoothing outside pieces removes.
    const dv::Tagged t = tagged({{10, 20}, {110, 20}});
    dv::Piece pc = dv::piece_of(40, 50);
    pc.solved = true;
    pc.pts = {{50, 20}, {55, 22}, {60, 20}};
    pc.rev = {false, false, false};
    const std::vector<dv::Piece> pieces{pc};
    const Route plain = dv::assemble_route(t, {}, pieces, nullptr, 60.0);
    EXPECT_FALSE(dv::curvature_within_bound(plain, rho));
    dv::ChunkSmoother sm(m, checker, rho, 1.2, {}, offroad::search::CellDistance::cell_squares);
    bool smoothed = true;
    const Route r = dv::assemble_checked(t, {}, pieces, &sm, 60.0, rho, smoothed);
    EXPECT_FALSE(smoothed);
    const auto got = r.polyline_m();
    const auto want = plain.polyline_m();
    ASSERT_EQ(got.size(), want.size());
    for (std::size_t i = 0; i < got.size(); ++i) expect_xy(got[i], want[i], 0.0);
    ASSERT_EQ(r.segments.size(), plain.segments.size());
    for (std::size_t i = 0; i < r.segments.size(); ++i)
        EXPECT_EQ(r.segments[i].kind, plain.segments[i].kind);

    // Within the bound, the smoothing is kept.
    dv::Piece gentle = dv::piece_of(40, 50);
    gentle.solved = true;
    gentle.pts = {{50, 20}, {55, 20}, {60, 20}};
    gentle.rev = {false, false, false};
    const Route ok = dv::assemble_checked(t, {}, {gentle}, &sm, 60.0, rho, smoothed);
    EXPECT_TRUE(smoothed);
    EXPECT_TRUE(dv::curvature_within_bound(ok, rho));
}

}  // namespace

namespace {

// --- the stage -----------------------------------------------------------------------------------

// A smoother whose points lie 3 m apart keeps its own curvature bound at that spacing, but the
// route judged at 1 m steps turns too sharply at its vertices: the smoothing after the pieces is
// then dropped, and the route is exactly the one of the stage without that smoothing (what the
// stage returned when it re-ran itself without smoothing).
TEST(DrivableStage, CurvatureFallbackGivesTheRouteWithoutSmoothing) {
    const IntermediateMap m = open_map(140, 60, 0.5);
    const OccupancyGrid grid = OccupancyGrid::from_map(m, 1.2);
    const offroad::collision::GridChecker checker(grid, m.grid());
    std::vector<XY> gentle{{10, 30}};
    for (int i = 1; i <= 8; ++i) gentle.push_back({10.0 + 14.0 * i, 30.0 + 2.0 * (i % 2)});
    DrivableParams p;
    p.clearance_m = 1.2;
    p.smoother.spacing_m = 3.0;
    p.smoother.w_curvature = 50.0;  // (so that the smoother meets its bound at that spacing)
    p.smoother.max_iterations = 2000;
    const double rho = p.vehicle.min_turning_radius_m();

    // The steps: no pieces, every vertex a fillet; the smoothing replaces a chunk, and the
    // result breaks the bound.
    const dv::Tagged t = tagged(gentle);
    std::vector<dv::Piece> pieces =
        dv::detect_pieces(t, rho, std::nullopt, std::nullopt, p.heading_tolerance_rad);
    ASSERT_TRUE(pieces.empty());
    const auto fillets = dv::make_fillets(t, rho, checker, pieces);
    ASSERT_TRUE(pieces.empty());
    ASSERT_EQ(fillets.size(), gentle.size() - 2);
    dv::ChunkSmoother sm(m, checker, rho, 1.2, p.smoother, p.local_rule);
    const Route smoothed = dv::assemble_route(t, fillets, pieces, &sm, p.smooth_chunk_m);
    ASSERT_GE(sm.smoothed(), 1);
    ASSERT_FALSE(dv::curvature_within_bound(smoothed, rho));

    // The stage.
    const Route global{{{SegmentKind::offroad, gentle}}};
    p.smooth = true;
    const auto with =
        offroad::planner::make_drivable(global, m, grid, std::nullopt, std::nullopt, p);
    p.smooth = false;
    const auto without =
        offroad::planner::make_drivable(global, m, grid, std::nullopt, std::nullopt, p);
    ASSERT_TRUE(with.ok && without.ok) << with.error << without.error;
    ASSERT_EQ(with.route.segments.size(), without.route.segments.size());
    for (std::size_t i = 0; i < with.route.segments.size(); ++i) {
        EXPECT_EQ(with.route.segments[i].kind, without.route.segments[i].kind);
        EXPECT_NE(with.route.segments[i].kind, SegmentKind::smoothed);
        const auto& a = with.route.segments[i].points_m;
        const auto& b = without.route.segments[i].points_m;
        ASSERT_EQ(a.size(), b.size());
        for (std::size_t k = 0; k < a.size(); ++k) expect_xy(a[k], b[k], 0.0);
    }
    EXPECT_EQ(with.stats.smoothed_stretches, without.stats.smoothed_stretches);
    EXPECT_EQ(with.stats.smoothing_rejected, without.stats.smoothing_rejected);
    EXPECT_EQ(with.stats.fillets, without.stats.fillets);
    EXPECT_EQ(with.stats.pieces, without.stats.pieces);
}

}  // namespace
