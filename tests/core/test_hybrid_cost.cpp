// Hybrid A* and the drivable stage under a travel cost (terrain::TravelCost): local grids keep the
// cell classes, a slow band is avoided when going round is cheaper and crossed when it is narrow,
// a uniform or absent cost gives today's length search point for point, steep cells block like
// obstacles, the detour refusal compares costs, and a corner in noisy ground cover is solved when
// the query's time is used up.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "offroad/common/stats.hpp"
#include "offroad/hybrid/cost_model.hpp"
#include "offroad/hybrid/hybrid_astar.hpp"
#include "offroad/local/local_grid.hpp"
#include "offroad/map/intermediate_map.hpp"
#include "offroad/planner/drivable.hpp"
#include "offroad/planner/drivable/chunk_smoothing.hpp"
#include "offroad/planner/drivable/solve_piece.hpp"
#include "offroad/route/metrics.hpp"
#include "offroad/search/occupancy.hpp"
#include "offroad/terrain/profile.hpp"
#include "offroad/terrain/terrain.hpp"
#include "offroad/terrain/travel_cost.hpp"

namespace {

namespace dv = offroad::planner::drivable;
using offroad::geo::XY;
using offroad::hybrid::HybridRequest;
using offroad::hybrid::HybridResult;
using offroad::hybrid::HybridStatus;
using offroad::kinematics::Pose2;
using offroad::local::LocalGrid;
using offroad::map::CellClass;
using offroad::map::IntermediateMap;
using offroad::terrain::Objective;
using offroad::terrain::TravelCost;
using offroad::terrain::VehicleProfile;

constexpr std::uint8_t code(CellClass c) {
    return static_cast<std::uint8_t>(c);
}

/// A map of open ground width_m x height_m at cell_m whose planning origin is its south-west
/// corner (so a local box of the whole map has local = planning coordinates).
IntermediateMap open_map(double width_m, double height_m, double cell_m = 0.5) {
    offroad::geo::GridSpec g;
    g.width = static_cast<int>(std::lround(width_m / cell_m));
    g.height = static_cast<int>(std::lround(height_m / cell_m));
    g.cell_size_m = cell_m;
    g.origin_x = 0.0;
    g.origin_y = height_m;
    IntermediateMap m(g);
    for (auto& c : m.mutable_cells()) c = code(CellClass::free);
    return m;
}

/// Sets the class of every cell whose centre lies in [x0, x1) x [y0, y1) (planning metres).
void paint(IntermediateMap& m, double x0, double y0, double x1, double y1, CellClass c) {
    const auto& g = m.grid();
    for (int row = 0; row < g.height; ++row)
        for (int col = 0; col < g.width; ++col) {
            const XY q = g.grid_to_planning(col + 0.5, row + 0.5);
            if (q.x >= x0 && q.x < x1 && q.y >= y0 && q.y < y1)
                m.mutable_cells()[m.index(col, row)] = code(c);
        }
}

LocalGrid whole(const IntermediateMap& m) {
    return offroad::local::cut_local_box(m, 0.0, 0.0, m.width() * m.cell_size_m(),
                                         m.height() * m.cell_size_m(), 0.0, true);
}

/// car4x4 with open ground at 20 km/h and forest at 5 km/h: a forest metre costs 4 open ones.
VehicleProfile slow_forest() {
    VehicleProfile p = offroad::terrain::default_profile();
    p.speed_kmh[static_cast<std::size_t>(CellClass::free)] = 20.0;
    p.speed_kmh[static_cast<std::size_t>(CellClass::forest)] = 5.0;
    return p;
}

/// Every ground class at 20 km/h: any off-road slice is uniform.
VehicleProfile even_ground() {
    VehicleProfile p = offroad::terrain::default_profile();
    for (int c = 0; c < offroad::map::kCellClassCount; ++c)
        if (offroad::map::ground_of(static_cast<CellClass>(c)))
            p.speed_kmh[static_cast<std::size_t>(c)] = 20.0;
    return p;
}

HybridRequest request(const LocalGrid& g, Pose2 s, Pose2 t, const TravelCost* cost) {
    HybridRequest r;
    r.grid = &g;
    r.start = s;
    r.goal = t;
    r.vehicle.reverse = false;  // default bicycle: rho 4.33 m, clearance 1.2 m
    r.clearance_m = r.vehicle.clearance_m();
    r.travel_cost = cost;
    return r;
}

offroad::hybrid::HybridParams params() {
    offroad::hybrid::HybridParams hp;
    hp.time_limit_s = 60.0;  // the expansion cap ends searches: deterministic on any machine
    return hp;
}

/// Arc length of the path inside cells of class c.
double length_in(const HybridResult& r, const LocalGrid& g, CellClass c) {
    double len = 0.0;
    for (std::size_t k = 1; k < r.path.size(); ++k) {
        const auto& a = r.path[k - 1];
        const auto& b = r.path[k];
        if (g.class_at(0.5 * (a.x_m + b.x_m), 0.5 * (a.y_m + b.y_m)) == c)
            len += std::hypot(b.x_m - a.x_m, b.y_m - a.y_m);
    }
    return len;
}

double max_offset(const HybridResult& r, double y_m) {
    double d = 0.0;
    for (const auto& p : r.path) d = std::max(d, std::abs(p.y_m - y_m));
    return d;
}

/// Cost of the straight line from (x0, y) to (x1, y) by the model.
double straight_cost(const offroad::hybrid::CostModel& m, double x0, double x1, double y) {
    return m.arc_cost({x0, y, 0.0}, 0.0, x1 - x0);
}

void expect_same_path(const HybridResult& a, const HybridResult& b) {
    ASSERT_EQ(a.status, b.status);
    ASSERT_EQ(a.path.size(), b.path.size());
    EXPECT_EQ(a.expansions, b.expansions);
    EXPECT_EQ(a.length_m, b.length_m);
    for (std::size_t k = 0; k < a.path.size(); ++k) {
        EXPECT_EQ(a.path[k].x_m, b.path[k].x_m) << k;
        EXPECT_EQ(a.path[k].y_m, b.path[k].y_m) << k;
        EXPECT_EQ(a.path[k].theta_rad, b.path[k].theta_rad) << k;
        EXPECT_EQ(a.path[k].curvature, b.path[k].curvature) << k;
        EXPECT_EQ(a.path[k].reverse, b.path[k].reverse) << k;
    }
}

/// 80 m x 60 m of open ground with a forest band from x = 34 m, band_m wide, y in [6, 54) m,
/// across the straight line y = 30 m from (10, 30) to (70, 30).
IntermediateMap band_map(double band_m) {
    IntermediateMap m = open_map(80.0, 60.0);
    paint(m, 34.0, 6.0, 34.0 + band_m, 54.0, CellClass::forest);
    return m;
}

}  // namespace

// The local grid keeps every cell's class; steep (15) and barrier (17) block like an obstacle,
// the ground classes 8..14 and ford (16) are free, and the class layer costs one byte per cell.
TEST(HybridCostLocalGrid, KeepsClassesSteepBlocksGroundCoverIsFree) {
    IntermediateMap m = open_map(static_cast<double>(offroad::map::kCellClassCount), 4.0, 0.5);
    for (int c = 0; c < offroad::map::kCellClassCount; ++c)
        paint(m, c, 0.0, c + 1.0, 4.0, static_cast<CellClass>(c));
    const LocalGrid g = whole(m);
    ASSERT_EQ(g.cls.size(), g.blocked.size());
    EXPECT_EQ(g.memory_bytes(), g.blocked.size() * 2 + g.distance_m.size() * sizeof(float));
    for (int c = 0; c < offroad::map::kCellClassCount; ++c) {
        const double x = c + 0.5;
        const double y = 2.0;  // inside the border ring
        EXPECT_EQ(g.class_at(x, y), static_cast<CellClass>(c)) << c;
        const bool blocked = !(c == 0 || c == 1 || c == 2 || (c >= 8 && c <= 14) || c == 16);
        EXPECT_EQ(g.blocked_at(x, y), blocked) << "class " << c;
    }
    EXPECT_TRUE(g.blocked_at(15.5, 2.0));  // steep
    EXPECT_EQ(g.class_at(-1.0, 2.0), CellClass::outside);
    // A hand-made grid without classes is open ground.
    LocalGrid bare;
    bare.width = 2;
    bare.height = 2;
    bare.blocked.assign(4, 0);
    EXPECT_EQ(bare.class_at(0.2, 0.2), CellClass::free);
}

// Uniform when no grade applies and the slice's traversable classes cost the same per metre
// (network cells as open ground for the corner search, at their speed for the true cost).
TEST(HybridCostModel, UniformOnlyWhereTheSlicesGroundCostsTheSame) {
    const TravelCost slow(slow_forest(), Objective::time, nullptr);
    const TravelCost even(even_ground(), Objective::time, nullptr);
    const TravelCost length(slow_forest(), Objective::length, nullptr);
    const IntermediateMap plain = open_map(20.0, 20.0);
    IntermediateMap forest = plain;
    paint(forest, 5.0, 5.0, 10.0, 10.0, CellClass::forest);
    IntermediateMap trail = plain;
    paint(trail, 0.0, 9.0, 20.0, 11.0, CellClass::trail);
    const LocalGrid gp = whole(plain), gf = whole(forest), gt = whole(trail);
    EXPECT_FALSE(slow.uniform_offroad());                    // map-wide it is not...
    EXPECT_FALSE(offroad::hybrid::cost_applies(gp, &slow));  // ...but this slice is open ground
    EXPECT_TRUE(offroad::hybrid::cost_applies(gf, &slow));
    EXPECT_FALSE(offroad::hybrid::cost_applies(gf, &even));
    EXPECT_FALSE(offroad::hybrid::cost_applies(gf, &length));  // off-road all costs the factor
    // The corner search prices trail and road cells as open ground (NetworkPricing::as_open):
    // a trail across open ground leaves the slice uniform, searched by length as before...
    EXPECT_FALSE(offroad::hybrid::cost_applies(gt, &length));
    EXPECT_FALSE(offroad::hybrid::cost_applies(gt, &slow));
    // ...while the true cost (at_speed, the default) sees the trail: 1 vs 1.5, 30 vs 20 km/h.
    EXPECT_FALSE(offroad::hybrid::CostModel(gt, length).uniform());
    EXPECT_FALSE(offroad::hybrid::CostModel(gt, slow).uniform());
    EXPECT_TRUE(
        offroad::hybrid::CostModel(gt, slow, offroad::hybrid::NetworkPricing::as_open).uniform());
    EXPECT_FALSE(offroad::hybrid::cost_applies(gf, nullptr));
    const offroad::hybrid::CostModel model(gf, slow);
    EXPECT_DOUBLE_EQ(model.min_per_m(), 3.6 / 20.0);
    // On one class an arc costs per_m x its length exactly (chords corrected to the arc).
    EXPECT_NEAR(model.arc_cost({12.0, 15.0, 0.3}, 1.0 / 4.33, 2.0), 2.0 * 3.6 / 20.0, 1e-12);
    EXPECT_NEAR(straight_cost(model, 2.0, 12.0, 7.5), 5.0 * 0.18 + 5.0 * 0.72, 0.72 * 0.25 + 1e-9);
}

// A wide slow band: going round (about 19 m longer) is cheaper than 12 m of forest at 4x.
TEST(HybridCost, GoesRoundAWideSlowBand) {
    const IntermediateMap m = band_map(12.0);
    const LocalGrid g = whole(m);
    const TravelCost cost(slow_forest(), Objective::time, nullptr);
    const HybridResult by_length =
        offroad::hybrid::hybrid_astar(request(g, {10, 30, 0}, {70, 30, 0}, nullptr), params());
    const HybridResult by_cost =
        offroad::hybrid::hybrid_astar(request(g, {10, 30, 0}, {70, 30, 0}, &cost), params());
    ASSERT_EQ(by_length.status, HybridStatus::found) << by_length.message;
    ASSERT_EQ(by_cost.status, HybridStatus::found) << by_cost.message;
    EXPECT_FALSE(by_length.cost_aware);
    EXPECT_TRUE(by_cost.cost_aware);
    const offroad::hybrid::CostModel model(g, cost);
    std::printf(
        "[ cost ] wide band: length %.1f m cost %.2f s (%zu exp, %.3f s); straight %.2f s\n",
        by_cost.length_m, by_cost.travel_cost, by_cost.expansions, by_cost.seconds,
        straight_cost(model, 10.0, 70.0, 30.0));
    EXPECT_LT(max_offset(by_length, 30.0), 0.5);  // the length search goes straight through
    EXPECT_GT(max_offset(by_cost, 30.0), 20.0);   // the cost search goes round the band
    EXPECT_LT(length_in(by_cost, g, CellClass::forest), 2.0);  // at most a band corner clipped
    EXPECT_GT(by_cost.length_m, by_length.length_m + 12.0);
    EXPECT_NEAR(by_cost.travel_cost, model.path_cost(by_cost.path), 1e-9);
    EXPECT_LT(by_cost.travel_cost, model.path_cost(by_length.path));
    EXPECT_LT(by_cost.travel_cost, straight_cost(model, 10.0, 70.0, 30.0));
}

// A narrow band (1 m of forest costs 3 m of open ground extra): straight through it.
TEST(HybridCost, CrossesANarrowSlowBand) {
    const IntermediateMap m = band_map(1.0);
    const LocalGrid g = whole(m);
    const TravelCost cost(slow_forest(), Objective::time, nullptr);
    const HybridResult r =
        offroad::hybrid::hybrid_astar(request(g, {10, 30, 0}, {70, 30, 0}, &cost), params());
    ASSERT_EQ(r.status, HybridStatus::found) << r.message;
    EXPECT_TRUE(r.cost_aware);
    EXPECT_LT(max_offset(r, 30.0), 0.5);
    EXPECT_NEAR(length_in(r, g, CellClass::forest), 1.0, 0.3);
    EXPECT_NEAR(r.length_m, 60.0, 1e-6);
}

// With no travel cost, or one that is uniform on the slice, the search is today's length search:
// the same path point for point, the same expansions.
TEST(HybridCost, NullOrUniformCostGivesTodaysPathPointForPoint) {
    IntermediateMap m = open_map(80.0, 60.0);
    paint(m, 38.0, 0.0, 40.0, 44.0, CellClass::obstacle);  // a wall with a gap at its north end
    paint(m, 20.0, 40.0, 30.0, 55.0, CellClass::forest);
    const LocalGrid g = whole(m);
    const IntermediateMap plain_map = [] {
        IntermediateMap p = open_map(80.0, 60.0);
        paint(p, 38.0, 0.0, 40.0, 44.0, CellClass::obstacle);
        return p;
    }();
    const LocalGrid plain = whole(plain_map);
    const TravelCost even(even_ground(), Objective::time, nullptr);
    const TravelCost length(slow_forest(), Objective::length, nullptr);
    const TravelCost car(offroad::terrain::default_profile(), Objective::time, nullptr);
    const Pose2 s{10, 20, 0}, t{70, 20, 0};
    const HybridResult today = offroad::hybrid::hybrid_astar(request(g, s, t, nullptr), params());
    ASSERT_EQ(today.status, HybridStatus::found) << today.message;
    EXPECT_GT(today.expansions, 100u);  // a real search, not one shot
    for (const TravelCost* c : {&even, &length}) {
        const HybridResult r = offroad::hybrid::hybrid_astar(request(g, s, t, c), params());
        EXPECT_FALSE(r.cost_aware);
        expect_same_path(today, r);
    }
    const HybridResult plain_today =
        offroad::hybrid::hybrid_astar(request(plain, s, t, nullptr), params());
    const HybridResult plain_car =
        offroad::hybrid::hybrid_astar(request(plain, s, t, &car), params());
    EXPECT_FALSE(plain_car.cost_aware);
    expect_same_path(plain_today, plain_car);
    // Negative: the non-uniform cost on the forest slice is a different search.
    const HybridResult costed = offroad::hybrid::hybrid_astar(request(g, s, t, &car), params());
    ASSERT_EQ(costed.status, HybridStatus::found) << costed.message;
    EXPECT_TRUE(costed.cost_aware);
    EXPECT_NE(costed.expansions, today.expansions);
}

// A wall of steep cells (ground over the slope limit) with a gap: the path keeps the clearance
// from every steep cell and goes through the gap, with and without a travel cost.
TEST(HybridCost, SteepWallIsNeverCrossed) {
    IntermediateMap m = open_map(80.0, 60.0);
    paint(m, 39.0, 0.0, 41.0, 40.0, CellClass::steep);
    paint(m, 39.0, 48.0, 41.0, 60.0, CellClass::steep);
    paint(m, 10.0, 25.0, 30.0, 35.0, CellClass::forest);  // cost is not uniform
    const LocalGrid g = whole(m);
    const TravelCost cost(slow_forest(), Objective::time, nullptr);
    for (const TravelCost* c : {static_cast<const TravelCost*>(nullptr), &cost}) {
        const auto req = request(g, {10, 20, 0}, {70, 20, 0}, c);
        const HybridResult r = offroad::hybrid::hybrid_astar(req, params());
        ASSERT_EQ(r.status, HybridStatus::found) << r.message;
        EXPECT_EQ(r.cost_aware, c != nullptr);
        bool through_gap = false;
        for (const auto& p : r.path) {
            EXPECT_NE(g.class_at(p.x_m, p.y_m), CellClass::steep);
            EXPECT_GT(g.distance_at(p.x_m, p.y_m), req.clearance_m);
            if (p.x_m > 39.0 && p.x_m < 41.0) through_gap = through_gap || p.y_m > 40.0;
        }
        EXPECT_TRUE(through_gap);
    }
    // Negative: closed wall, no path.
    paint(m, 39.0, 40.0, 41.0, 48.0, CellClass::steep);
    const LocalGrid closed = whole(m);
    const HybridResult r =
        offroad::hybrid::hybrid_astar(request(closed, {10, 20, 0}, {70, 20, 0}, &cost), params());
    EXPECT_EQ(r.status, HybridStatus::no_path);
}

// A cone hill 6 m high and 15 m in radius centred on the straight line between two poses: the
// straight line climbs and descends it at 40 % (car4x4: critical grade 36 %, so the slowest
// factors), round its foot the ground is level. The time search goes round (lower grades); the
// length search goes straight over it.
TEST(HybridCost, PrefersTheLowerGradeLine) {
    const IntermediateMap m = open_map(80.0, 60.0);
    const LocalGrid g = whole(m);
    const int w = 80, h = 60;  // 1 m pixels over the map
    std::vector<float> z(static_cast<std::size_t>(w * h));
    const auto hill = [](double x, double y) {
        return 6.0 * std::max(0.0, 1.0 - std::hypot(x - 40.0, y - 30.0) / 15.0);
    };
    for (int r = 0; r < h; ++r)
        for (int c = 0; c < w; ++c)
            z[static_cast<std::size_t>(r * w + c)] =
                static_cast<float>(hill(c + 0.5, h - (r + 0.5)));
    const auto terrain =
        offroad::terrain::Terrain::from_elevation(std::move(z), w, h, 0.0, 60.0, 1.0);
    ASSERT_TRUE(terrain.elevation_m({40.0, 30.0}).has_value());
    const TravelCost cost(even_ground(), Objective::time, &terrain);
    const HybridResult by_length =
        offroad::hybrid::hybrid_astar(request(g, {10, 30, 0}, {70, 30, 0}, nullptr), params());
    const HybridResult by_cost =
        offroad::hybrid::hybrid_astar(request(g, {10, 30, 0}, {70, 30, 0}, &cost), params());
    ASSERT_EQ(by_cost.status, HybridStatus::found) << by_cost.message;
    EXPECT_TRUE(by_cost.cost_aware);  // even ground, but the grade makes it non-uniform
    EXPECT_LT(max_offset(by_length, 30.0), 0.5);
    double top = 0.0;
    for (const auto& p : by_cost.path) top = std::max(top, hill(p.x_m, p.y_m));
    std::printf("[ cost ] hill: length %.1f m cost %.2f s (%zu exp), highest point %.2f m\n",
                by_cost.length_m, by_cost.travel_cost, by_cost.expansions, top);
    EXPECT_LT(top, 3.0);  // skirts the hill below half its 6 m height
    const offroad::hybrid::CostModel model(g, cost);
    EXPECT_LT(by_cost.travel_cost, model.path_cost(by_length.path));
}

// solve_piece: a path round a wide slow band is about 19 m longer than the straight curve, which
// the length rule refuses as a detour (allowance 12 m); the cost rule keeps it (it is faster).
TEST(HybridCost, DetourRefusalComparesCostsUnderANonUniformCost) {
    const IntermediateMap m = band_map(12.0);
    const auto grid =
        offroad::search::OccupancyGrid::from_map(m, offroad::kinematics::Vehicle{}.clearance_m());
    const offroad::collision::GridChecker checker(grid, m.grid());
    dv::Tagged t;
    t.push({10, 30}, offroad::route::SegmentKind::offroad);
    t.push({70, 30}, offroad::route::SegmentKind::offroad);
    t.finish();
    const dv::EndPoses ends{t, std::nullopt, std::nullopt};
    const TravelCost cost(slow_forest(), Objective::time, nullptr);
    offroad::planner::DrivableParams p;
    p.vehicle.reverse = false;
    p.search_time_limit_s = 60.0;
    p.time_limit_s = 60.0;
    p.piece_expansions = 200000;
    p.travel_cost = &cost;
    const offroad::common::Stopwatch budget;
    const double rho = p.vehicle.min_turning_radius_m();
    const dv::PieceSearch search{t, ends, m, checker, p, rho, p.vehicle.clearance_m(), budget};
    dv::Piece pc = dv::piece_of(0.0, 60.0);
    const dv::PieceOutcome o = dv::solve_piece(pc, search);
    ASSERT_TRUE(o.solved()) << o.why;
    EXPECT_GT(pc.length_m, 60.0 + 12.0);  // the length rule would refuse it
    double off = 0.0;
    for (const XY& q : pc.pts) off = std::max(off, std::abs(q.y - 30.0));
    EXPECT_GT(off, 20.0);
    // Negative: a loop round an obstacle wall is still refused under the cost rule (the curve
    // through the wall, costed at its ground's rate, is far cheaper), and kept when detours are
    // allowed.
    IntermediateMap walled = band_map(0.0);
    paint(walled, 38.0, 6.0, 40.0, 60.0, CellClass::obstacle);
    paint(walled, 60.0, 50.0, 70.0, 55.0, CellClass::forest);  // not uniform
    const auto wgrid = offroad::search::OccupancyGrid::from_map(walled, p.vehicle.clearance_m());
    const offroad::collision::GridChecker wchecker(wgrid, walled.grid());
    const dv::PieceSearch wsearch{t,     ends, walled, wchecker, p, rho, p.vehicle.clearance_m(),
                                  budget};
    dv::Piece loop = dv::piece_of(0.0, 60.0);
    EXPECT_EQ(dv::solve_piece(loop, wsearch).failure, dv::PieceFailure::detour);
    offroad::planner::DrivableParams any = p;
    any.detour_levels = 0;
    const dv::PieceSearch asearch{t,     ends, walled, wchecker, any, rho, p.vehicle.clearance_m(),
                                  budget};
    dv::Piece taken = dv::piece_of(0.0, 60.0);
    ASSERT_TRUE(dv::solve_piece(taken, asearch).solved());
    EXPECT_GT(taken.length_m, 60.0 + 12.0);
}

// make_drivable with a travel cost uniform on every slice gives today's route point for point.
TEST(HybridCost, DrivableRouteWithUniformCostIsTodays) {
    IntermediateMap m = open_map(80.0, 60.0);
    paint(m, 30.0, 34.0, 34.0, 38.0, CellClass::obstacle);
    paint(m, 50.0, 10.0, 60.0, 20.0, CellClass::forest);
    const auto grid =
        offroad::search::OccupancyGrid::from_map(m, offroad::kinematics::Vehicle{}.clearance_m());
    offroad::route::Route global;
    offroad::route::Segment seg;
    seg.kind = offroad::route::SegmentKind::offroad;
    seg.points_m = {{10, 30}, {40, 30}, {14, 35}, {14, 50}};  // a hairpin: a Hybrid A* piece
    global.segments.push_back(seg);
    offroad::planner::DrivableParams p;
    p.time_limit_s = 60.0;
    p.search_time_limit_s = 60.0;
    const auto today = offroad::planner::make_drivable(global, m, grid, 0.0, std::nullopt, p);
    ASSERT_TRUE(today.ok) << today.error;
    EXPECT_GE(today.stats.hybrid_pieces, 1);
    const TravelCost even(even_ground(), Objective::time, nullptr);
    p.travel_cost = &even;
    const auto same = offroad::planner::make_drivable(global, m, grid, 0.0, std::nullopt, p);
    ASSERT_TRUE(same.ok) << same.error;
    ASSERT_EQ(today.route.segments.size(), same.route.segments.size());
    for (std::size_t k = 0; k < today.route.segments.size(); ++k) {
        const auto& a = today.route.segments[k];
        const auto& b = same.route.segments[k];
        EXPECT_EQ(a.kind, b.kind);
        ASSERT_EQ(a.points_m.size(), b.points_m.size());
        for (std::size_t i = 0; i < a.points_m.size(); ++i) {
            EXPECT_EQ(a.points_m[i].x, b.points_m[i].x);
            EXPECT_EQ(a.points_m[i].y, b.points_m[i].y);
        }
    }
}

// Smoothing under a non-uniform travel cost: a bent 1 m trail (30 km/h) through open ground
// (20 km/h); the smoother straightens the bend off the trail, which is shorter but slower, so the
// chunk is refused with the cost and accepted without it.
TEST(HybridCost, SmoothingIsRefusedWhenItMakesTheChunkDearer) {
    IntermediateMap m = open_map(60.0, 40.0);
    const std::vector<XY> chunk{{5, 20}, {20, 20}, {30, 23}, {40, 20}, {55, 20}};
    const auto& gs = m.grid();
    for (int row = 0; row < gs.height; ++row)
        for (int col = 0; col < gs.width; ++col) {
            const XY q = gs.grid_to_planning(col + 0.5, row + 0.5);
            for (std::size_t k = 1; k < chunk.size(); ++k) {
                const XY a = chunk[k - 1], b = chunk[k];
                const double t =
                    std::clamp(((q.x - a.x) * (b.x - a.x) + (q.y - a.y) * (b.y - a.y)) /
                                   ((b.x - a.x) * (b.x - a.x) + (b.y - a.y) * (b.y - a.y)),
                               0.0, 1.0);
                if (std::hypot(q.x - a.x - t * (b.x - a.x), q.y - a.y - t * (b.y - a.y)) < 0.5)
                    m.mutable_cells()[m.index(col, row)] = code(CellClass::trail);
            }
        }
    const auto grid = offroad::search::OccupancyGrid::from_map(m, 1.2);
    const offroad::collision::GridChecker checker(grid, m.grid());
    const TravelCost cost(offroad::terrain::default_profile(), Objective::time, nullptr);
    const double rho = offroad::kinematics::Vehicle{}.min_turning_radius_m();
    const auto clear = [](const dv::SmoothedChunk& sc) { return sc.clear; };
    const auto rule = offroad::search::CellDistance::cell_squares;
    dv::ChunkSmoother plain(m, checker, rho, 1.2, {}, rule);
    dv::ChunkSmoother costed(m, checker, rho, 1.2, {}, rule, &cost);
    const auto sc = dv::smooth_chunk(m, chunk, rho, 1.2, {}, rule, &cost);
    ASSERT_TRUE(sc.costed);
    EXPECT_GT(sc.cost_after, sc.cost_before);
    EXPECT_TRUE(plain.smooth(chunk, clear, "test").has_value());
    EXPECT_FALSE(costed.smooth(chunk, clear, "test").has_value());
    EXPECT_EQ(costed.rejected(), 1);
    // On open ground only (uniform), the cost changes nothing.
    const IntermediateMap open = open_map(60.0, 40.0);
    const auto og = offroad::search::OccupancyGrid::from_map(open, 1.2);
    const offroad::collision::GridChecker oc(og, open.grid());
    EXPECT_FALSE(dv::smooth_chunk(open, chunk, rho, 1.2, {}, rule, &cost).costed);
    dv::ChunkSmoother open_costed(open, oc, rho, 1.2, {}, rule, &cost);
    EXPECT_TRUE(open_costed.smooth(chunk, clear, "test").has_value());
}

// The planner hands the drivable stage what is left of the query's time limit, nothing when the
// leg searches used it up (Swellendam with land cover: direct legs of 10-28 s against a 10 s
// limit left every corner failing at once with "time limit of the drivable stage reached"). A
// corner in noisy ground cover (forest, scrub, grass, open at random per 2.5 m pixel, as the
// synthetic land cover is) with time_limit_s = 0: the stage still solves it within its floor
// (min_time_limit_s); without the floor it fails the corner without searching.
TEST(HybridCost, CornerInNoisyGroundIsSolvedWhenTheQueryTimeIsUsedUp) {
    IntermediateMap m = open_map(70.0, 70.0);
    std::mt19937 rng(11);  // the engine's sequence is fixed by the standard
    const CellClass mix[] = {CellClass::forest, CellClass::scrub, CellClass::grass,
                             CellClass::free};
    for (double y = 0.0; y < 70.0; y += 2.5)
        for (double x = 0.0; x < 70.0; x += 2.5) paint(m, x, y, x + 2.5, y + 2.5, mix[rng() % 4]);
    const auto grid =
        offroad::search::OccupancyGrid::from_map(m, offroad::kinematics::Vehicle{}.clearance_m());
    offroad::route::Route global;
    offroad::route::Segment seg;
    seg.kind = offroad::route::SegmentKind::offroad;
    seg.points_m = {{10, 20}, {45, 20}, {20, 35}, {20, 60}};  // a hairpin: a Hybrid A* piece
    global.segments.push_back(seg);
    const TravelCost cost(offroad::terrain::default_profile(), Objective::time, nullptr);
    offroad::planner::DrivableParams p;
    p.travel_cost = &cost;
    p.time_limit_s = 0.0;  // what Planner::plan passes when the global stage used up the limit
    const auto late = offroad::planner::make_drivable(global, m, grid, 0.0, std::nullopt, p);
    ASSERT_TRUE(late.ok) << late.error;
    EXPECT_GE(late.stats.hybrid_pieces, 1);
    EXPECT_EQ(late.stats.pieces, late.stats.hybrid_pieces);  // solved at the first try
    const auto pts = late.route.polyline_m();
    ASSERT_GE(pts.size(), 2u);
    EXPECT_EQ(pts.front().x, 10.0);
    EXPECT_EQ(pts.front().y, 20.0);
    EXPECT_EQ(pts.back().x, 20.0);
    EXPECT_EQ(pts.back().y, 60.0);
    const offroad::collision::GridChecker checker(grid, m.grid());
    EXPECT_TRUE(checker.samples_free(pts));
    double kmax = 0.0;
    for (const double k : offroad::route::route_curvatures(late.route))
        kmax = std::max(kmax, std::abs(k));
    EXPECT_LE(kmax, 1.15 / p.vehicle.min_turning_radius_m());
    // The same with time to spare: the floor changes nothing but the budget.
    p.time_limit_s = 60.0;
    const auto early = offroad::planner::make_drivable(global, m, grid, 0.0, std::nullopt, p);
    ASSERT_TRUE(early.ok) << early.error;
    EXPECT_EQ(early.route.polyline_m().size(), pts.size());
    EXPECT_EQ(early.route.length_m(), late.route.length_m());
    // No floor: the piece fails at once, as every corner of those pairs did.
    p.time_limit_s = 0.0;
    p.min_time_limit_s = 0.0;
    const auto none = offroad::planner::make_drivable(global, m, grid, 0.0, std::nullopt, p);
    EXPECT_FALSE(none.ok);
    EXPECT_NE(none.error.find("time limit of the drivable stage reached"), std::string::npos)
        << none.error;
}
