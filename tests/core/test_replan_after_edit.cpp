// Re-planning after an area edit (issue 27 point 5): one Planner plans, the map is edited (a
// keep-out wall added or removed), and the same Planner plans again to the same goal under
// non-uniform costs; every result must equal a fresh Planner's on the edited map, bit for bit.
// Repeated many times, so a memo keyed by a freed structure's address (a cost field rebuilt at
// the same address) would show; and with threads planning while the map is edited between
// rounds (run under the tsan preset too).

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <memory>
#include <ostream>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "offroad/common/diagnostics.hpp"
#include "offroad/geo/raster.hpp"
#include "offroad/map/map_builder.hpp"
#include "offroad/planner/planner.hpp"
#include "offroad/terrain/profile.hpp"
#include "test_support.hpp"

namespace {

using offroad::geo::XY;
using offroad::map::CellClass;
using offroad::map::FeatureClass;
using offroad::planner::Planner;
using offroad::planner::PlannerParams;
using offroad::planner::PlanResult;
using offroad::planner::Pose;

/// A 300 x 200 m map at 1 m cells with forest blocks (6 km/h against open ground's 20): the time
/// objective prices every leg through the cost field.
struct ForestMap {
    offroad::test::TempDir dir{"replan_after_edit"};
    std::unique_ptr<offroad::geo::GeoRaster> raster;
    std::unique_ptr<offroad::map::MapBuilder> builder;

    ForestMap() {
        offroad::test::RasterSpec spec;
        spec.width = 300;
        spec.height = 200;
        offroad::test::write_geotiff(dir.file("base.tif"), spec);
        std::vector<std::pair<std::string, std::string>> feats;
        for (int bx = 0; bx < 6; ++bx)
            for (int by = 0; by < 4; ++by) {
                if ((bx + by) % 2 != 0) continue;
                const double x0 = 20.0 + bx * 45.0;
                const double y0 = 10.0 + by * 45.0;
                const std::vector<std::array<double, 2>> q{
                    w(x0, y0), w(x0 + 30, y0), w(x0 + 30, y0 + 30), w(x0, y0 + 30), w(x0, y0)};
                feats.emplace_back(
                    R"({"landuse":"forest"})",
                    "{\"type\":\"Polygon\",\"coordinates\":[" + offroad::test::coords(q) + "]}");
            }
        offroad::test::write_text(dir.file("f.geojson"), offroad::test::feature_collection(feats));
        raster = std::make_unique<offroad::geo::GeoRaster>(dir.file("base.tif"));
        builder = std::make_unique<offroad::map::MapBuilder>(*raster, 1.0);
        offroad::common::Diagnostics d;
        builder->add_layer({dir.file("f.geojson"), std::nullopt, std::nullopt}, d);
        builder->build();
    }
    static std::array<double, 2> w(double x, double y) { return {455000.0 + x, 6234000.0 - y}; }
    Pose pose(double x, double y) const {
        return {builder->frame().grid().grid_to_planning(x, y), std::nullopt};
    }
    /// A keep-out wall across the map at x in [x0, x0 + 8] m, with a gap of gap_m at gap_y (no
    /// gap when gap_m is 0), in planning metres.
    std::vector<offroad::geo::Ring> wall(double x0, double gap_y, double gap_m) const {
        const auto& g = builder->frame().grid();
        const auto ring = [&](double ya, double yb) {
            return offroad::geo::Ring{g.grid_to_planning(x0, ya), g.grid_to_planning(x0 + 8, ya),
                                      g.grid_to_planning(x0 + 8, yb), g.grid_to_planning(x0, yb)};
        };
        if (gap_m <= 0.0) return {ring(-5.0, 205.0)};
        return {ring(-5.0, gap_y - gap_m / 2.0), ring(gap_y + gap_m / 2.0, 205.0)};
    }
};

/// What must be identical: status, error text, every route point bit for bit, the ETA.
struct Outcome {
    offroad::planner::PlanStatus status;
    std::string error;
    std::vector<XY> points;
    double eta_s;
    bool operator==(const Outcome& o) const {
        return status == o.status && error == o.error && eta_s == o.eta_s &&
               points.size() == o.points.size() &&
               std::equal(points.begin(), points.end(), o.points.begin(),
                          [](const XY& a, const XY& b) { return a.x == b.x && a.y == b.y; });
    }
};
void PrintTo(const Outcome& o, std::ostream* os) {
    *os << "status " << static_cast<int>(o.status) << ", " << o.points.size() << " points, ETA "
        << o.eta_s << " s" << (o.error.empty() ? "" : ", error: ") << o.error;
}
Outcome outcome(const PlanResult& r) {
    return {r.status, r.error, r.route.polyline_m(), r.report.eta_s};
}

PlannerParams params() {
    PlannerParams p;
    p.objective = offroad::terrain::Objective::time;
    p.drivable = false;  // the global route: where the cost search's memos matter
    p.time_limit_s = 120.0;
    return p;
}

/// Whether a plan recorded stage time `key`.
bool timed(const PlanResult& r, const std::string& key) {
    for (const auto& [k, s] : r.times.stages())
        if (k == key) return true;
    return false;
}

TEST(ReplanAfterEdit, SamePlannerEqualsAFreshOneAfterEveryEdit) {
    ForestMap m;
    Planner planner(*m.builder);
    const Pose start = m.pose(10.0, 100.0);
    const Pose goal = m.pose(290.0, 100.0);
    std::mt19937 rng(27);
    std::uniform_real_distribution<double> gap_y(20.0, 180.0);
    int found = 0;
    int refused = 0;
    for (int round = 0; round < 30; ++round) {
        // Closed wall, a wall with a gap somewhere, no wall: the reachability and the costs
        // the memo was made for change every time, the goal never does.
        const double gap = round % 3 == 0 ? 0.0 : 12.0;
        const auto id =
            m.builder->add_user_area(FeatureClass::restricted, m.wall(146.0, gap_y(rng), gap));
        for (int k = 0; k < 2; ++k) {
            const PlanResult r = planner.plan(start, goal, params());
            if (round > 0 && k == 0) {  // after an edit: the window update, not a full build
                EXPECT_TRUE(timed(r, "grid_update")) << "round " << round;
                EXPECT_TRUE(timed(r, "cost_field_update")) << "round " << round;
                EXPECT_FALSE(timed(r, "clearance_grid")) << "round " << round;
                EXPECT_FALSE(timed(r, "cost_field")) << "round " << round;
            }
            if (k == 1) {
                EXPECT_FALSE(timed(r, "grid_update"));  // nothing new to build
            }
            const Outcome again = outcome(r);
            const Outcome fresh = outcome(Planner(*m.builder).plan(start, goal, params()));
            ASSERT_EQ(again, fresh) << "round " << round << " with the wall, plan " << k << ": "
                                    << again.error << " / " << fresh.error;
            (again.status == offroad::planner::PlanStatus::ok ? found : refused) += 1;
        }
        ASSERT_TRUE(m.builder->remove_user_area(id));
        const PlanResult r = planner.plan(start, goal, params());
        EXPECT_TRUE(timed(r, "grid_update")) << "round " << round;
        const Outcome again = outcome(r);
        const Outcome fresh = outcome(Planner(*m.builder).plan(start, goal, params()));
        ASSERT_EQ(again, fresh) << "round " << round << " without the wall: " << again.error
                                << " / " << fresh.error;
        ASSERT_EQ(again.status, offroad::planner::PlanStatus::ok) << again.error;
        ++found;
    }
    EXPECT_EQ(refused, 20);  // the 10 closed walls, planned twice each
    EXPECT_EQ(found, 70);
}

TEST(ReplanAfterEdit, ThreadsPlanningBetweenEditsEqualAFreshPlanner) {
    ForestMap m;
    Planner planner(*m.builder);
    const std::array<Pose, 3> starts{m.pose(10.0, 100.0), m.pose(10.0, 20.0), m.pose(60.0, 180.0)};
    const Pose goal = m.pose(290.0, 100.0);
    std::mt19937 rng(2727);
    std::uniform_real_distribution<double> gap_y(20.0, 180.0);
    std::vector<offroad::map::UserAreaId> walls;
    for (int round = 0; round < 6; ++round) {
        // The edit happens between rounds (the builder is not for edits while planners read it);
        // in each round three threads plan from different starts to the one goal at once.
        if (round % 2 == 0 || walls.empty()) {
            walls.push_back(m.builder->add_user_area(
                FeatureClass::restricted, m.wall(100.0 + 20.0 * round, gap_y(rng), 12.0)));
        } else {
            ASSERT_TRUE(m.builder->remove_user_area(walls.front()));
            walls.erase(walls.begin());
        }
        std::array<Outcome, 3> got;
        std::vector<std::thread> pool;
        for (std::size_t t = 0; t < starts.size(); ++t)
            pool.emplace_back(
                [&, t] { got[t] = outcome(planner.plan(starts[t], goal, params())); });
        for (auto& th : pool) th.join();
        for (std::size_t t = 0; t < starts.size(); ++t) {
            const Outcome fresh = outcome(Planner(*m.builder).plan(starts[t], goal, params()));
            EXPECT_EQ(got[t], fresh) << "round " << round << " thread " << t << ": " << got[t].error
                                     << " / " << fresh.error;
        }
    }
}

TEST(ReplanAfterEdit, TheBuildersUpdateLogGivesTheCellsEditedSinceAGeneration) {
    ForestMap m;
    auto& b = *m.builder;
    const auto full = b.map().full_window();
    const auto same = [](const offroad::map::CellWindow& x, const offroad::map::CellWindow& y) {
        return x.c0 == y.c0 && x.r0 == y.r0 && x.c1 == y.c1 && x.r1 == y.r1;
    };
    const std::uint64_t g0 = b.revision();
    ASSERT_TRUE(b.changed_since(g0).has_value());
    EXPECT_TRUE(b.changed_since(g0)->empty());
    EXPECT_FALSE(b.changed_since(g0 - 1).has_value());  // before the build: every cell
    EXPECT_FALSE(b.changed_since(g0 + 1).has_value());  // a generation still to come
    const auto id = b.add_user_area(FeatureClass::restricted, m.wall(100.0, 50.0, 0.0));
    const auto w1 = b.last_update_window().intersect(full);
    const std::uint64_t g1 = b.revision();
    ASSERT_TRUE(b.changed_since(g0).has_value());
    EXPECT_TRUE(same(*b.changed_since(g0), w1));
    ASSERT_TRUE(b.remove_user_area(id));
    const auto w2 = b.last_update_window().intersect(full);
    b.add_user_area(FeatureClass::passable, m.wall(200.0, 50.0, 0.0));
    const auto w3 = b.last_update_window().intersect(full);
    EXPECT_TRUE(same(*b.changed_since(g0), w1.unite(w2).unite(w3)));
    EXPECT_TRUE(same(*b.changed_since(g1), w2.unite(w3)));
    EXPECT_FALSE(same(w1, w3));
    // A build changes every cell: nothing before it is a window.
    b.build();
    EXPECT_FALSE(b.changed_since(g1).has_value());
    EXPECT_TRUE(b.changed_since(b.revision())->empty());
    // The log keeps the last kUpdateLogSize windows.
    const std::uint64_t g2 = b.revision();
    for (std::size_t i = 0; i < offroad::map::MapBuilder::kUpdateLogSize; ++i)
        b.add_user_area(FeatureClass::restricted, m.wall(10.0 + i, 50.0, 0.0));
    EXPECT_TRUE(b.changed_since(g2).has_value());
    b.add_user_area(FeatureClass::restricted, m.wall(250.0, 50.0, 0.0));
    EXPECT_FALSE(b.changed_since(g2).has_value());
    EXPECT_TRUE(b.changed_since(g2 + 1).has_value());
}

}  // namespace
