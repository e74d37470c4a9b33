// Drivable stage (issue 4) on hand-made intermediate maps: a sharp turn onto a narrow bridge that
// only a piece extended along the path can solve, long corner chains cut into pieces, and every
// result checked from its points alone, without the planner's own checks: the grid cell of a point
// every 5 cm, the curvature of every direction run resampled at 1 m here (turn / mean step, as
// the route is judged), exact ends.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <optional>
#include <vector>

#include "offroad/map/intermediate_map.hpp"
#include "offroad/planner/drivable.hpp"
#include "offroad/route/metrics.hpp"
#include "offroad/search/occupancy.hpp"
#include "test_support.hpp"

namespace {

using offroad::geo::XY;
using offroad::map::CellClass;
using offroad::map::IntermediateMap;
using offroad::planner::DrivableParams;
using offroad::planner::make_drivable;
using offroad::route::Route;
using offroad::route::SegmentKind;
using offroad::search::OccupancyGrid;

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

/// Sets every cell whose centre q (planning metres) has a class class_at(q) (a
/// std::optional<CellClass>; nullopt leaves the cell as it is).
template <class ClassAt>
void paint(IntermediateMap& m, ClassAt&& class_at) {
    const auto& g = m.grid();
    for (int r = 0; r < g.height; ++r)
        for (int c = 0; c < g.width; ++c)
            if (const std::optional<CellClass> cls = class_at(g.grid_to_planning(c + 0.5, r + 0.5)))
                m.mutable_cells()[m.index(c, r)] = static_cast<std::uint8_t>(*cls);
}

Route polyline(const std::vector<XY>& pts) {
    Route r;
    r.segments.push_back({SegmentKind::offroad, pts});
    return r;
}

/// The largest |curvature| of the route, computed here: each run of segments driven in one
/// direction resampled every 1 m of arc length (and at its end), the turn at each inner sample
/// divided by the mean of its two steps.
double max_curvature_at_1m(const Route& r) {
    std::vector<std::vector<XY>> runs;
    for (std::size_t k = 0; k < r.segments.size(); ++k) {
        const auto& seg = r.segments[k];
        if (runs.empty() || seg.reverse != r.segments[k - 1].reverse) runs.emplace_back();
        for (const XY& q : seg.points_m)
            if (runs.back().empty() || q.x != runs.back().back().x || q.y != runs.back().back().y)
                runs.back().push_back(q);
    }
    double kmax = 0.0;
    for (const auto& run : runs) {
        std::vector<XY> pts;
        double next = 0.0;  // arc length of the next sample
        double s0 = 0.0;    // arc length at the start of the current segment
        for (std::size_t i = 0; i + 1 < run.size(); ++i) {
            const double len = std::hypot(run[i + 1].x - run[i].x, run[i + 1].y - run[i].y);
            for (; next <= s0 + len; next += 1.0) {
                const double t = (next - s0) / len;
                pts.push_back({run[i].x + t * (run[i + 1].x - run[i].x),
                               run[i].y + t * (run[i + 1].y - run[i].y)});
            }
            s0 += len;
        }
        if (run.size() >= 2 && next - 1.0 < s0 - 1e-9) pts.push_back(run.back());
        for (std::size_t i = 1; i + 1 < pts.size(); ++i) {
            const double ax = pts[i].x - pts[i - 1].x, ay = pts[i].y - pts[i - 1].y;
            const double bx = pts[i + 1].x - pts[i].x, by = pts[i + 1].y - pts[i].y;
            const double la = std::hypot(ax, ay), lb = std::hypot(bx, by);
            if (la < 1e-9 || lb < 1e-9) continue;
            const double turn = std::abs(std::atan2(ax * by - ay * bx, ax * bx + ay * by));
            kmax = std::max(kmax, turn / (0.5 * (la + lb)));
        }
    }
    return kmax;
}

/// The guarantees of a drivable route, checked from its points alone.
void expect_drivable(const Route& r, const IntermediateMap& m, const OccupancyGrid& grid,
                     const XY& start, const XY& goal, double rho_m) {
    const auto pts = r.polyline_m();
    ASSERT_GE(pts.size(), 2u);
    EXPECT_NEAR(pts.front().x, start.x, 1e-6);
    EXPECT_NEAR(pts.front().y, start.y, 1e-6);
    EXPECT_NEAR(pts.back().x, goal.x, 1e-6);
    EXPECT_NEAR(pts.back().y, goal.y, 1e-6);
    const auto& g = m.grid();
    for (const auto& q : offroad::route::resample(pts, 0.05)) {
        const XY c = g.planning_to_grid(q.x, q.y);
        ASSERT_TRUE(grid.free(static_cast<int>(std::floor(c.x)), static_cast<int>(std::floor(c.y))))
            << "route point (" << q.x << ", " << q.y << ") in a blocked cell";
    }
    EXPECT_LE(max_curvature_at_1m(r), 1.15 / rho_m);
}

// A trail bridge 3.6 m wide across a 12 m river that runs north-west to south-east (at 0.2 m cells
// the ground rule keeps 1.2 m between the vehicle's cells and the water's, which leaves about a
// cell of play on the deck); the route comes north-west along the bank, 1.8 m from the water, and
// turns 90 degrees right onto the bridge at the bank. The corner's fillet cuts into the water's
// clearance: Hybrid A* swings away from the bank first and lines up with the bridge.
TEST(Drivable, SharpTurnOntoANarrowBridge) {
    IntermediateMap m = open_map(100.0, 80.0, 0.2);
    const double r2 = std::sqrt(2.0);
    const double u0 = 56.0;  // river axis: u = (x + y) / sqrt 2
    const double v0 = 0.0;   // bridge axis: v = (y - x) / sqrt 2 = 0
    paint(m, [&](const XY& q) -> std::optional<CellClass> {
        const double u = (q.x + q.y) / r2;
        const double v = (q.y - q.x) / r2;
        if (std::abs(u - u0) >= 6.0) return std::nullopt;
        return std::abs(v - v0) < 1.8 ? CellClass::trail : CellClass::water;
    });
    const OccupancyGrid grid = OccupancyGrid::from_map(m, 1.2);
    const XY corner{48.2 / r2, 48.2 / r2};  // u = 48.2: 1.8 m before the bank, on the bridge axis
    const XY start{corner.x + 20.0 / r2, corner.y - 20.0 / r2};  // along the bank
    const XY goal{corner.x + 30.0 / r2, corner.y + 30.0 / r2};   // across the bridge
    const Route global = polyline({start, corner, goal});
    DrivableParams p;
    p.clearance_m = 1.2;
    const double rho = p.vehicle.min_turning_radius_m();
    const auto res = make_drivable(global, m, grid, std::nullopt, std::nullopt, p);
    ASSERT_TRUE(res.ok) << res.error;
    EXPECT_GE(res.stats.hybrid_pieces, 1);
    expect_drivable(res.route, m, grid, start, goal, rho);
}

// A 90-degree corner whose fillet would hit a post inside it. Between the corner's tangent points
// the only curvature-bounded path is that fillet, so Hybrid A* fails on the piece however the
// slice grows; extended along the path, the piece leaves room to turn in earlier and to straighten
// out before it ends. Small slices (1.5 m around the piece) keep the search honest.
TEST(Drivable, FailedPieceIsExtendedAlongThePath) {
    IntermediateMap m = open_map(80.0, 80.0, 0.2);
    paint(m, [](const XY& q) -> std::optional<CellClass> {
        if (std::hypot(q.x - 38.2, q.y - 31.8) < 0.2) return CellClass::obstacle;  // a post
        return std::nullopt;
    });
    const OccupancyGrid grid = OccupancyGrid::from_map(m, 1.2);
    const XY start{10.0, 30.0};
    const XY goal{40.0, 70.0};
    const Route global = polyline({start, {40.0, 30.0}, goal});
    DrivableParams p;
    p.clearance_m = 1.2;
    p.slice_offset_cells = 0.0;
    p.slice_min_offset_m = 1.5;
    p.max_regrowths = 1;
    const double rho = p.vehicle.min_turning_radius_m();
    const auto res = make_drivable(global, m, grid, std::nullopt, std::nullopt, p);
    ASSERT_TRUE(res.ok) << res.error;
    EXPECT_GE(res.stats.extensions, 1);
    EXPECT_EQ(res.stats.hybrid_pieces, 1);
    expect_drivable(res.route, m, grid, start, goal, rho);

    DrivableParams fixed = p;
    fixed.max_extensions = 0;  // the paper's way: grow the slice, never the piece
    const auto no = make_drivable(global, m, grid, std::nullopt, std::nullopt, fixed);
    EXPECT_FALSE(no.ok);
    EXPECT_NE(no.error.find("no kinematically feasible path"), std::string::npos) << no.error;
}

// Two 45-degree corners 1.5 m apart in open ground: their circles do not fit, and the merged
// piece between their tangent points is too short for a 90-degree turn of radius rho, so a curve
// between its ends would loop round (~30 m). The piece is lengthened to where the turn fits: the
// drivable route is no longer than the polyline (it only cuts the corner), with no loop in it.
TEST(Drivable, ShortSharpPieceIsSizedToItsTurnNotLooped) {
    IntermediateMap m = open_map(80.0, 80.0, 0.2);
    const OccupancyGrid grid = OccupancyGrid::from_map(m, 1.2);
    const double d = 1.5 / std::numbers::sqrt2;
    const XY start{10.0, 30.0};
    const XY goal{40.0 + d, 70.0};
    const Route global = polyline({start, {40.0, 30.0}, {40.0 + d, 30.0 + d}, goal});
    DrivableParams p;
    p.clearance_m = 1.2;
    const double rho = p.vehicle.min_turning_radius_m();
    const auto res = make_drivable(global, m, grid, std::nullopt, std::nullopt, p);
    ASSERT_TRUE(res.ok) << res.error;
    EXPECT_EQ(res.stats.hybrid_pieces, 1);
    EXPECT_LE(res.route.length_m(), global.length_m());
    EXPECT_LE(res.stats.hybrid_length_m, 2.0 * rho + 2.0);  // a quarter circle and short straights
    expect_drivable(res.route, m, grid, start, goal, rho);
}

// A 150 m zig-zag in open ground: every corner is too sharp for the turning circle, so the
// pieces merge into one chain; it is cut into pieces of at most max_piece_m.
TEST(Drivable, LongCornerChainIsCutIntoPieces) {
    IntermediateMap m = open_map(200.0, 60.0, 0.5);
    const OccupancyGrid grid = OccupancyGrid::from_map(m, 1.2);
    std::vector<XY> zig;
    for (int i = 0; i <= 30; ++i) zig.push_back({20.0 + 5.0 * i, 30.0 + (i % 2 == 0 ? 2.0 : -2.0)});
    const Route global = polyline(zig);
    DrivableParams p;
    p.clearance_m = 1.2;
    const double rho = p.vehicle.min_turning_radius_m();
    const auto cut = make_drivable(global, m, grid, std::nullopt, std::nullopt, p);
    ASSERT_TRUE(cut.ok) << cut.error;
    EXPECT_GE(cut.stats.hybrid_pieces, 4);
    expect_drivable(cut.route, m, grid, zig.front(), zig.back(), rho);

    DrivableParams whole = p;
    whole.max_piece_m = 0.0;
    const auto one = make_drivable(global, m, grid, std::nullopt, std::nullopt, whole);
    ASSERT_TRUE(one.ok) << one.error;
    EXPECT_EQ(one.stats.hybrid_pieces, 1);
    expect_drivable(one.route, m, grid, zig.front(), zig.back(), rho);
}

// Start and goal bearings that differ from the path become pieces that end exactly with them.
TEST(Drivable, EndHeadingsAreMet) {
    IntermediateMap m = open_map(100.0, 60.0, 0.5);
    const OccupancyGrid grid = OccupancyGrid::from_map(m, 1.2);
    const XY start{20.0, 30.0};
    const XY goal{80.0, 30.0};
    DrivableParams p;
    p.clearance_m = 1.2;
    const double h0 = std::numbers::pi / 2;   // north, the path heads east
    const double h1 = -std::numbers::pi / 2;  // arrive heading south
    const auto res = make_drivable(polyline({start, goal}), m, grid, h0, h1, p);
    ASSERT_TRUE(res.ok) << res.error;
    expect_drivable(res.route, m, grid, start, goal, p.vehicle.min_turning_radius_m());
    // Direction over the first and last 0.2 m or more.
    const auto [s, e] = offroad::test::end_headings_rad(res.route.polyline_m());
    const auto diff = [](double x, double y) {
        return std::abs(std::remainder(x - y, 2 * std::numbers::pi));
    };
    EXPECT_LE(diff(s, h0), 5.0 * std::numbers::pi / 180.0);
    EXPECT_LE(diff(e, h1), 5.0 * std::numbers::pi / 180.0);
}

// A start bearing across a 13 m wide corridor whose centreline the path follows, 6.5 m from
// either wall: the manoeuvre that lines the vehicle up keeps the berth the path kept (up to the
// 2 m proximity distance). (Here the berth as a preference already keeps it; the hard first
// search matters in tighter spots, e.g. on map2.)
TEST(Drivable, EndManoeuvreKeepsTheBerthOfThePath) {
    IntermediateMap m = open_map(120.0, 60.0, 0.2);
    paint(m, [](const XY& q) -> std::optional<CellClass> {
        if (std::abs(q.y - 30.0) > 6.5) return CellClass::obstacle;  // the corridor's walls
        return std::nullopt;
    });
    const OccupancyGrid grid = OccupancyGrid::from_map(m, 1.2);
    const XY start{20.0, 30.0};
    const XY goal{100.0, 30.0};
    DrivableParams p;
    p.clearance_m = 1.2;
    p.hybrid.proximity_m = 2.0;
    const double rho = p.vehicle.min_turning_radius_m();
    const auto mod_of = [&](const DrivableParams& prm) {
        const auto res =
            make_drivable(polyline({start, goal}), m, grid, -std::numbers::pi / 2, 0.0, prm);
        EXPECT_TRUE(res.ok) << res.error;
        expect_drivable(res.route, m, grid, start, goal, rho);
        return offroad::route::measure(res.route, m, 0.2).mod_m;
    };
    EXPECT_GE(mod_of(p), 2.0 - p.hard_berth_margin_m - 0.2);  // within a cell of the berth
}

// A start bearing against the path (west, the path heads east) in a 14 m wide corridor: the
// turn-around's first Hybrid A* paths are refused as detours (longer than the Dubins curve by
// more than the allowance) and the piece is extended; a refused detour is no sign of a tight spot,
// so the extended piece still keeps the path's 2 m berth (it lost it, MOD 1.4 m, when every
// failure counted towards dropping the berth).
TEST(Drivable, BerthSurvivesRefusedDetours) {
    IntermediateMap m = open_map(120.0, 60.0, 0.2);
    paint(m, [](const XY& q) -> std::optional<CellClass> {
        if (std::abs(q.y - 30.0) > 7.0) return CellClass::obstacle;  // the corridor's walls
        return std::nullopt;
    });
    const OccupancyGrid grid = OccupancyGrid::from_map(m, 1.2);
    const XY start{20.0, 30.0};
    const XY goal{100.0, 30.0};
    DrivableParams p;
    p.clearance_m = 1.2;
    p.hybrid.proximity_m = 2.0;
    const auto res = make_drivable(polyline({start, goal}), m, grid, std::numbers::pi, 0.0, p);
    ASSERT_TRUE(res.ok) << res.error;
    expect_drivable(res.route, m, grid, start, goal, p.vehicle.min_turning_radius_m());
    EXPECT_GE(res.stats.extensions, 1);  // the detours were refused
    EXPECT_GE(offroad::route::measure(res.route, m, 0.2).mod_m, 1.9);
}

}  // namespace

namespace {

// The optional smoothing passes (before the pieces, and between them after) keep the guarantees:
// a grid-like staircase path past a wall, smoothed both ways, stays clear and within the
// curvature bound.
TEST(Drivable, OptionalSmoothingKeepsTheGuarantees) {
    IntermediateMap m = open_map(120.0, 60.0, 0.5);
    paint(m, [](const XY& q) -> std::optional<CellClass> {
        if (q.x >= 55.0 && q.x < 60.0 && q.y < 35.0) return CellClass::obstacle;  // a wall
        return std::nullopt;
    });
    const OccupancyGrid grid = OccupancyGrid::from_map(m, 1.2);
    std::vector<XY> stairs{{10.0, 20.0}};
    for (int i = 1; i <= 8; ++i) stairs.push_back({10.0 + 5.0 * i, 20.0 + 2.5 * i});
    stairs.push_back({70.0, 40.0});
    stairs.push_back({110.0, 40.0});
    for (const bool pre : {false, true}) {
        for (const bool post : {false, true}) {
            DrivableParams p;
            p.clearance_m = 1.2;
            p.presmooth = pre;
            p.smooth = post;
            const auto res =
                make_drivable(polyline(stairs), m, grid, std::nullopt, std::nullopt, p);
            ASSERT_TRUE(res.ok) << res.error << " presmooth " << pre << " smooth " << post;
            expect_drivable(res.route, m, grid, stairs.front(), stairs.back(),
                            p.vehicle.min_turning_radius_m());
        }
    }
}

}  // namespace
