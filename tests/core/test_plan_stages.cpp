// The pieces of Planner::plan on their own (issue 10): the stage and time-key names, the one source
// of defaults, and LegSearcher (grid search of one leg, comfort path, string pulling) with the
// helpers it is built from — including the inputs they must reject.

#include <atomic>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "offroad/common/stats.hpp"
#include "offroad/planner/defaults.hpp"
#include "offroad/planner/leg_search.hpp"
#include "offroad/planner/shortcut.hpp"
#include "offroad/planner/stages.hpp"
#include "offroad/route/route.hpp"
#include "offroad/search/occupancy.hpp"

namespace {

using offroad::geo::XY;
using offroad::planner::LegSearcher;
using offroad::planner::PlannerParams;
using offroad::planner::PlanStage;
using offroad::planner::SearchBudget;
using offroad::planner::TimeKey;
using offroad::search::Cell;
using offroad::search::OccupancyGrid;

// --- stage and time-key names ------------------------------------------------------------------

TEST(PlannerStages, EveryStageNameRoundTripsAndOthersAreRejected) {
    std::set<std::string> names;
    for (int i = 0; i < offroad::planner::kPlanStageCount; ++i) {
        const auto s = static_cast<PlanStage>(i);
        const std::string name(to_string(s));
        EXPECT_NE(name, "?");
        EXPECT_TRUE(names.insert(name).second) << name << " twice";
        const auto back = offroad::planner::parse_plan_stage(name);
        ASSERT_TRUE(back.has_value()) << name;
        EXPECT_EQ(*back, s);
    }
    // The order one try reports them in; ground_replan begins the second try.
    EXPECT_EQ(to_string(PlanStage::prepare), "prepare");
    EXPECT_EQ(to_string(PlanStage::drivable), "drivable");
    EXPECT_EQ(offroad::planner::kTryStageCount, 6);
    EXPECT_EQ(static_cast<int>(PlanStage::ground_replan), offroad::planner::kTryStageCount);
    for (const char* bad : {"", "Prepare", "ground_", "prepare ", "total", "hybrid_astar"})
        EXPECT_FALSE(offroad::planner::parse_plan_stage(bad).has_value()) << "'" << bad << "'";
}

TEST(PlannerStages, TimeKeysAreDistinctAndOnlyOneOffBuildsHaveAGroundKey) {
    std::set<std::string> keys;
    for (int i = 0; i < offroad::planner::kTimeKeyCount; ++i) {
        const auto k = static_cast<TimeKey>(i);
        const std::string key = offroad::planner::time_key(k);
        EXPECT_EQ(key, std::string(to_string(k)));
        EXPECT_TRUE(keys.insert(key).second) << key << " twice";
        if (offroad::planner::is_one_off(k)) {
            EXPECT_EQ(offroad::planner::time_key(k, true), "ground_" + key);
        } else {
            EXPECT_THROW(offroad::planner::time_key(k, true), std::invalid_argument) << key;
        }
    }
    EXPECT_FALSE(keys.contains("prepare"));  // the prepare stage is timed as its one-off builds
    EXPECT_EQ(offroad::planner::time_key(TimeKey::clearance_grid, true), "ground_clearance_grid");
    EXPECT_EQ(to_string(TimeKey::total), "total");
}

// --- one source of defaults --------------------------------------------------------------------

TEST(PlannerDefaults, LibraryCliAndAppStartFromTheSameParameters) {
    const PlannerParams fresh;
    const PlannerParams& d = offroad::planner::default_params();
    EXPECT_TRUE(d.drivable);  // the library's default is the CLI's and the app's
    EXPECT_EQ(d.drivable, fresh.drivable);
    EXPECT_EQ(d.time_limit_s, fresh.time_limit_s);
    EXPECT_EQ(d.clearance_m, d.drivable_params.vehicle.clearance_m());
    EXPECT_EQ(d.clearance_m, 1.2);
    EXPECT_FALSE(d.drivable_params.smooth);
    // The app's one deliberate difference: smoothing between the Hybrid A* pieces.
    const PlannerParams& app = offroad::planner::app_default_params();
    EXPECT_TRUE(app.drivable_params.smooth);
    EXPECT_EQ(app.drivable, d.drivable);
    EXPECT_EQ(app.clearance_m, d.clearance_m);
    EXPECT_EQ(app.comfort_clearance_m, d.comfort_clearance_m);
    EXPECT_EQ(app.comfort_detour, d.comfort_detour);
    EXPECT_EQ(app.offroad_cost_factor, d.offroad_cost_factor);
    EXPECT_EQ(app.time_limit_s, d.time_limit_s);
    EXPECT_EQ(app.use_trails, d.use_trails);
    EXPECT_EQ(app.search, d.search);
    EXPECT_EQ(app.trail_method, d.trail_method);
    EXPECT_EQ(app.drivable_params.presmooth, d.drivable_params.presmooth);
    EXPECT_EQ(app.drivable_params.vehicle.wheelbase_m, d.drivable_params.vehicle.wheelbase_m);
    EXPECT_EQ(app.drivable_params.smoother.w_obstacle, d.drivable_params.smoother.w_obstacle);
}

TEST(PlannerDefaults, SteeringAngleInDegreesConvertsBackExactly) {
    const double rad = offroad::kinematics::Vehicle{}.max_steer_rad;
    const double deg = offroad::planner::steer_deg(rad);
    EXPECT_EQ(deg, 30.0);
    EXPECT_EQ(deg * M_PI / 180.0, rad);              // the CLI's conversion
    EXPECT_EQ(deg * std::numbers::pi / 180.0, rad);  // the app's
    EXPECT_EQ(offroad::planner::format_default(10.0), "10");
    EXPECT_EQ(offroad::planner::format_default(1.5), "1.5");
    EXPECT_EQ(offroad::planner::format_default(0.1), "0.1");
    EXPECT_EQ(offroad::planner::to_string(offroad::planner::SearchMethod::astar), "astar");
    EXPECT_EQ(offroad::planner::trail_method_name(offroad::trails::TrailMethod::wavefront),
              "wavefront");
}

// --- LegSearcher -------------------------------------------------------------------------------

OccupancyGrid grid_of(int w, int h, const std::vector<Cell>& blocked) {
    std::vector<std::uint8_t> cells(static_cast<std::size_t>(w) * h, 0);
    for (const auto& c : blocked) cells[static_cast<std::size_t>(c.y) * w + c.x] = 1;
    return OccupancyGrid::from_cells(cells, w, h);
}

/// A 60 x 40 grid with a wall at x = 30 (y 0..29): legs from the left to the right go round it
/// at y >= 30.
std::vector<Cell> wall() {
    std::vector<Cell> out;
    for (int y = 0; y < 30; ++y) out.push_back({30, y});
    return out;
}

/// The wall with every cell within `r` cells of it blocked too (a comfort grid).
std::vector<Cell> thick_wall(int r) {
    std::vector<Cell> out;
    for (int y = 0; y < 30 + r; ++y)
        for (int x = 30 - r; x <= 30 + r; ++x) out.push_back({x, y});
    return out;
}

bool clear(const std::vector<XY>& pts, const OccupancyGrid& g) {
    for (std::size_t i = 1; i < pts.size(); ++i)
        if (!offroad::planner::line_of_sight(g, pts[i - 1], pts[i])) return false;
    return true;
}

struct LegFixture : ::testing::Test {
    offroad::common::Stopwatch clock;
    offroad::search::SearchWorkspace ws;
    PlannerParams params;
    SearchBudget budget{&clock, 10.0, nullptr};
};

TEST_F(LegFixture, StraightLegOnAnOpenGridIsOneSegmentBetweenTheExactEnds) {
    const auto g = grid_of(50, 20, {});
    LegSearcher s(g, nullptr, 1.0, ws, params, budget);
    const auto leg = s.search({5, 5}, {45, 5});
    ASSERT_TRUE(leg.found());
    EXPECT_FALSE(leg.comfort);
    EXPECT_DOUBLE_EQ(leg.r.length_cells, 40.0);
    EXPECT_DOUBLE_EQ(leg.optimum_cells, 40.0);
    EXPECT_GT(s.expanded(), 0u);
    const auto pts = s.polyline(leg, {5.2, 5.7}, {45.9, 5.1});
    ASSERT_EQ(pts.size(), 2u);
    EXPECT_EQ(pts.front().x, 5.2);
    EXPECT_EQ(pts.front().y, 5.7);
    EXPECT_EQ(pts.back().x, 45.9);
    EXPECT_EQ(pts.back().y, 5.1);
}

TEST_F(LegFixture, LegRoundAWallIsPulledTautAndStaysClear) {
    const auto g = grid_of(60, 40, wall());
    LegSearcher s(g, nullptr, 1.0, ws, params, budget);
    const auto leg = s.search({10, 10}, {50, 10});
    ASSERT_TRUE(leg.found());
    const XY from{10.5, 10.5};
    const XY to{50.5, 10.5};
    const auto pulled = s.polyline(leg, from, to);
    const auto raw = offroad::planner::leg_polyline(leg.r.path, from, to);
    EXPECT_TRUE(clear(pulled, g));
    // Tighter than the cell path's turning points (56.9 against 57.7 cells), and still clear.
    EXPECT_LT(offroad::route::polyline_length(pulled), offroad::route::polyline_length(raw) - 0.5);
    // Round the wall's end (x 30, y 30): at least the two straight lines to that corner.
    EXPECT_GE(offroad::route::polyline_length(pulled), 2.0 * std::hypot(20.0, 19.5) - 1.0);
    // Without string pulling the polyline is the path's turning points.
    params.shortcut_legs = false;
    LegSearcher plain(g, nullptr, 1.0, ws, params, budget);
    const auto unpulled = plain.polyline(plain.search({10, 10}, {50, 10}), from, to);
    EXPECT_EQ(unpulled.size(), raw.size());
}

TEST_F(LegFixture, ComfortPathIsTakenOnlyWithinTheDetour) {
    const auto g = grid_of(60, 40, wall());
    const auto comfort = grid_of(60, 40, thick_wall(3));
    params.clearance_m = 1.0;
    params.comfort_clearance_m = 2.0;
    params.comfort_detour = 0.5;
    LegSearcher roomy(g, &comfort, 1.0, ws, params, budget);
    EXPECT_EQ(roomy.escape_radius(), 6);  // ceil(2 x (2 - 1) / 1) + 4
    const auto leg = roomy.search({10, 10}, {50, 10});
    ASSERT_TRUE(leg.found());
    EXPECT_TRUE(leg.comfort);
    EXPECT_FALSE(leg.plain_path.empty());
    EXPECT_GT(leg.r.length_cells, leg.optimum_cells);               // the berth costs length ...
    EXPECT_LE(leg.r.length_cells, 1.5 * leg.optimum_cells + 1e-9);  // ... within the detour
    for (const auto& c : leg.r.path) EXPECT_TRUE(g.free(c.x, c.y));
    const auto pts = roomy.polyline(leg, {10.5, 10.5}, {50.5, 10.5});
    EXPECT_TRUE(clear(pts, g));
    // No detour allowed: the shortest path at the required clearance.
    params.comfort_detour = 0.0;
    LegSearcher tight(g, &comfort, 1.0, ws, params, budget);
    const auto short_leg = tight.search({10, 10}, {50, 10});
    ASSERT_TRUE(short_leg.found());
    EXPECT_FALSE(short_leg.comfort);
    EXPECT_DOUBLE_EQ(short_leg.r.length_cells, leg.optimum_cells);
}

TEST_F(LegFixture, BlockedEndsAndUnreachableGoalsAreNotFound) {
    const auto g = grid_of(60, 40, wall());
    LegSearcher s(g, nullptr, 1.0, ws, params, budget);
    EXPECT_FALSE(s.search({30, 5}, {50, 10}).found());  // start on the wall
    EXPECT_FALSE(s.search({10, 10}, {30, 5}).found());  // goal on the wall
    std::vector<Cell> box;                              // a closed ring round (50, 10)
    for (int d = -2; d <= 2; ++d) {
        box.push_back({48, 10 + d});
        box.push_back({52, 10 + d});
        box.push_back({50 + d, 8});
        box.push_back({50 + d, 12});
    }
    const auto boxed = grid_of(60, 40, box);
    LegSearcher b(boxed, nullptr, 1.0, ws, params, budget);
    EXPECT_EQ(b.search({10, 10}, {50, 10}).r.status, offroad::search::SearchStatus::no_path);
}

TEST_F(LegFixture, RejectsMismatchedGridsAMissingClockAndABadCellSize) {
    const auto g = grid_of(60, 40, {});
    const auto small = grid_of(30, 40, {});
    EXPECT_THROW(LegSearcher(g, &small, 1.0, ws, params, budget), std::invalid_argument);
    EXPECT_THROW(LegSearcher(g, nullptr, 0.0, ws, params, budget), std::invalid_argument);
    EXPECT_THROW(LegSearcher(g, nullptr, -1.0, ws, params, budget), std::invalid_argument);
    EXPECT_THROW(LegSearcher(g, nullptr, 1.0, ws, params, SearchBudget{}), std::invalid_argument);
}

TEST_F(LegFixture, BudgetGivesWhatIsLeftNeverLessThanZeroAndTheCancelFlag) {
    const std::atomic<bool> cancel{false};
    const SearchBudget spent{&clock, -5.0, &cancel};
    EXPECT_EQ(spent.left_s(), 0.0);
    EXPECT_EQ(spent.limits().time_limit_s, 0.0);
    EXPECT_EQ(spent.limits().cancel, &cancel);
    const SearchBudget fresh{&clock, 100.0, nullptr};
    EXPECT_GT(fresh.left_s(), 99.0);
    EXPECT_LE(fresh.left_s(), 100.0);
}

TEST(LegHelpers, EscapePathReachesTheNearestComfortCellOrNothing) {
    const auto g = grid_of(60, 40, wall());
    const auto comfort = grid_of(60, 40, thick_wall(3));
    // Already comfortable: the cell itself.
    const auto here = offroad::planner::escape_path(g, comfort, {10, 10}, 6);
    ASSERT_EQ(here.size(), 1u);
    EXPECT_EQ(here[0].x, 10);
    // Next to the wall (x 29): three steps west to x 26, the nearest comfort cell.
    const auto out = offroad::planner::escape_path(g, comfort, {29, 10}, 6);
    ASSERT_FALSE(out.empty());
    EXPECT_EQ(out.front().x, 29);
    EXPECT_TRUE(comfort.free(out.back().x, out.back().y));
    for (std::size_t i = 0; i + 1 < out.size(); ++i)
        EXPECT_TRUE(comfort.blocked(out[i].x, out[i].y));
    EXPECT_DOUBLE_EQ(offroad::planner::path_cells(out), 3.0);
    for (std::size_t i = 1; i < out.size(); ++i) {
        EXPECT_LE(std::abs(out[i].x - out[i - 1].x), 1);
        EXPECT_LE(std::abs(out[i].y - out[i - 1].y), 1);
    }
    // Blocked in the grid, or no comfort cell within the radius: nothing.
    EXPECT_TRUE(offroad::planner::escape_path(g, comfort, {30, 10}, 6).empty());
    EXPECT_TRUE(offroad::planner::escape_path(g, comfort, {29, 10}, 2).empty());
}

TEST(LegHelpers, CellPathsGiveTheirTurningPointsAndOctileLength) {
    const std::vector<Cell> path{{0, 0}, {1, 0}, {2, 0}, {3, 1}, {4, 2}, {4, 3}};
    EXPECT_DOUBLE_EQ(offroad::planner::path_cells(path), 3.0 + 2.0 * std::numbers::sqrt2);
    const auto pts = offroad::planner::leg_polyline(path, {0.1, 0.2}, {4.9, 3.9});
    // The exact ends and the turning points between: (2, 0) and (4, 2) at cell centres.
    ASSERT_EQ(pts.size(), 4u);
    EXPECT_EQ(pts[0].x, 0.1);
    EXPECT_EQ(pts[1].x, 2.5);
    EXPECT_EQ(pts[1].y, 0.5);
    EXPECT_EQ(pts[2].x, 4.5);
    EXPECT_EQ(pts[2].y, 2.5);
    EXPECT_EQ(pts[3].y, 3.9);
    EXPECT_EQ(offroad::planner::cell_of({3.99, -0.5}).x, 3);
    EXPECT_EQ(offroad::planner::cell_of({3.99, -0.5}).y, -1);
}

}  // namespace
