// Narrow passages (issue 25): a track bridge over a 10 m river and gaps in a wall, found on the
// clearance grids of both rules, measured on the true geometry, opened in the search grid so
// that JPS crosses them, and the way through (polyline_through) checked against the vectors.

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "offroad/collision/ground_check.hpp"
#include "offroad/collision/ground_rule.hpp"
#include "offroad/collision/passages.hpp"
#include "offroad/common/diagnostics.hpp"
#include "offroad/geo/raster.hpp"
#include "offroad/map/map_builder.hpp"
#include "offroad/search/grid_search.hpp"
#include "offroad/search/occupancy.hpp"
#include "test_support.hpp"

namespace {

using offroad::collision::PassageKind;
using offroad::collision::PassageSet;
using offroad::geo::XY;
using offroad::search::CellDistance;
using offroad::search::OccupancyGrid;

// The synthetic raster: 200 x 200 px of 1 m in UTM 34S; world (x, y) = (X0 + u, Y0 - v).
constexpr double X0 = 455000.0;
constexpr double Y0 = 6234000.0;
constexpr double kClearance = 1.2;

std::string world_coords(const std::vector<XY>& uv, bool close) {
    std::vector<std::array<double, 2>> pts;
    for (const auto& p : uv) pts.push_back({X0 + p.x, Y0 - p.y});
    if (close) pts.push_back(pts.front());
    return offroad::test::coords(pts);
}
std::string polygon(const std::vector<XY>& uv) {
    return R"({"type":"Polygon","coordinates":[)" + world_coords(uv, true) + "]}";
}
std::string line(const std::vector<XY>& uv) {
    return R"({"type":"LineString","coordinates":)" + world_coords(uv, false) + "}";
}

/// A built map of the 200 m raster with the given features at cell_m.
struct Map {
    offroad::test::TempDir dir{"passages"};
    std::unique_ptr<offroad::geo::GeoRaster> raster;
    std::unique_ptr<offroad::map::MapBuilder> builder;
    Map(const std::vector<std::pair<std::string, std::string>>& features, double cell_m) {
        offroad::test::write_geotiff(dir.file("base.tif"), {});
        raster = std::make_unique<offroad::geo::GeoRaster>(dir.file("base.tif"));
        offroad::test::write_text(dir.file("f.geojson"),
                                  offroad::test::feature_collection(features));
        builder = std::make_unique<offroad::map::MapBuilder>(*raster, cell_m);
        offroad::common::Diagnostics d;
        builder->add_layer({dir.file("f.geojson"), std::nullopt, std::nullopt}, d);
        builder->build();
    }
    /// Grid point of raster metres (u, v).
    XY grid(double u, double v) const {
        return builder->frame().grid().planning_to_grid(X0 + u, Y0 - v);
    }
    offroad::search::Cell cell(double u, double v) const {
        const XY g = grid(u, v);
        return {static_cast<int>(std::floor(g.x)), static_cast<int>(std::floor(g.y))};
    }
};

/// A river of 10 m (v 95..105) crossed at u = 100 by a track bridge of width W at angle A (deg
/// from the v axis), 40 m long.
std::vector<std::pair<std::string, std::string>> river_and_bridge(double width_m,
                                                                  double angle_deg) {
    const double a = angle_deg * M_PI / 180.0;
    const XY p0{100.0 - 20.0 * std::sin(a), 100.0 - 20.0 * std::cos(a)};
    const XY p1{100.0 + 20.0 * std::sin(a), 100.0 + 20.0 * std::cos(a)};
    char w[32];
    std::snprintf(w, sizeof w, "%g", width_m);
    return {{R"({"natural":"water"})", polygon({{0, 95}, {200, 95}, {200, 105}, {0, 105}})},
            {std::string(R"({"highway":"track","bridge":"yes","width":")") + w + R"("})",
             line({p0, p1})}};
}

/// The passages of a set, one line each (failure messages).
std::string describe(const PassageSet& set) {
    std::string out;
    for (const auto& p : set.passages()) {
        char buf[256];
        std::snprintf(buf, sizeof buf,
                      "\n  %s: axis (%.1f, %.1f) -> (%.1f, %.1f), %zu points, width %.3f m, %s%s",
                      std::string(to_string(p.kind)).c_str(), p.axis.front().x, p.axis.front().y,
                      p.axis.back().x, p.axis.back().y, p.axis.size(), p.width_m(),
                      p.passable ? "passable" : "too narrow", p.opened ? ", opened" : "");
        out += buf;
    }
    return out;
}

/// The grids round the passages: '#' blocked, '.' free, 'o' an opened chain cell, 'x' free on
/// the grid but closed in the search grid, 'A'/'B' the ends (failure messages).
std::string picture(const PassageSet& set) {
    std::string out;
    for (const auto& p : set.passages()) {
        int x0 = 1 << 30, y0 = 1 << 30, x1 = -x0, y1 = -y0;
        for (const auto& q : p.axis) {
            x0 = std::min(x0, static_cast<int>(q.x) - 6);
            y0 = std::min(y0, static_cast<int>(q.y) - 6);
            x1 = std::max(x1, static_cast<int>(q.x) + 6);
            y1 = std::max(y1, static_cast<int>(q.y) + 6);
        }
        out += "\n";
        for (int y = y0; y <= y1; ++y) {
            out += "\n  ";
            for (int x = x0; x <= x1; ++x) {
                const bool base = set.grid().free(x, y);
                const bool srch = set.search_grid().free(x, y);
                char c = base ? (srch ? '.' : 'x') : (srch ? 'o' : '#');
                if (set.chain_of(x, y) >= 0) c = 'o';
                if (x == p.end_a.x && y == p.end_a.y) c = 'A';
                if (x == p.end_b.x && y == p.end_b.y) c = 'B';
                out += c;
            }
        }
    }
    return out;
}

/// Every point of the polyline (grid coordinates), every 5 cm, keeps clearance - 0.09 m from
/// the true geometry (BlockingArea) and lies in a free cell of `base` or a passage's tube.
void expect_clear_on_the_ground(const Map& m, const PassageSet& set, const std::vector<XY>& pts,
                                const std::string& what) {
    const double cell = m.builder->map().cell_size_m();
    XY lo{1e18, 1e18}, hi{-1e18, -1e18};
    for (const auto& p : pts) {
        lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
        hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
    }
    const offroad::collision::BlockingArea area(*m.builder, lo, hi, 4.0 / cell);
    double least = 1e9;
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
        const double len = std::hypot(pts[i + 1].x - pts[i].x, pts[i + 1].y - pts[i].y) * cell;
        const int n = std::max(1, static_cast<int>(std::ceil(len / 0.05)));
        for (int k = 0; k <= n; ++k) {
            const XY q{pts[i].x + (pts[i + 1].x - pts[i].x) * k / n,
                       pts[i].y + (pts[i + 1].y - pts[i].y) * k / n};
            const bool free = set.grid().free(static_cast<int>(std::floor(q.x)),
                                              static_cast<int>(std::floor(q.y)));
            ASSERT_TRUE(free || set.covers(q)) << what << ": point " << q.x << " " << q.y;
            least = std::min(least, area.distance_m(q, 3.0));
        }
    }
    EXPECT_GE(least, kClearance - 0.09) << what;
}

TEST(Passages, A3mTrackBridgeOverA10mRiverIsOpenedAndCrossedAtAnyAngleAndCellSize) {
    for (const double cell_m : {0.5, 0.6, 1.0}) {
        for (const double angle : {0.0, 17.0, 45.0, 70.0}) {
            const std::string what =
                "cell " + std::to_string(cell_m) + " angle " + std::to_string(angle);
            const Map m(river_and_bridge(3.0, angle), cell_m);
            for (const auto rule : {CellDistance::centres, CellDistance::cell_squares}) {
                const std::string w2 =
                    what + (rule == CellDistance::centres ? " centres" : " squares");
                auto grid = std::make_shared<const OccupancyGrid>(
                    OccupancyGrid::from_map(m.builder->map(), kClearance, nullptr, rule));
                const auto north = m.cell(100.0, 80.0);
                const auto south = m.cell(100.0, 120.0);
                ASSERT_TRUE(grid->free(north.x, north.y)) << w2;
                ASSERT_TRUE(grid->free(south.x, south.y)) << w2;
                // The grid alone cannot prove the 3 m deck (the river has no other crossing).
                EXPECT_NE(offroad::search::jps(*grid, north, south).status,
                          offroad::search::SearchStatus::found)
                    << w2;
                const auto set = PassageSet::find(*m.builder, grid, kClearance);
                ASSERT_EQ(set->passages().size(), 1U) << w2 << describe(*set);
                const auto& p = set->passages().front();
                EXPECT_EQ(p.kind, PassageKind::bridge);
                EXPECT_TRUE(p.passable) << w2 << ": " << p.min_clearance_m;
                EXPECT_TRUE(p.opened) << w2;
                EXPECT_NEAR(p.min_clearance_m, 1.5, 0.03) << w2;
                EXPECT_NEAR(p.width_m(), 3.0, 0.06) << w2;
                EXPECT_TRUE(grid->free(p.end_a.x, p.end_a.y));
                EXPECT_TRUE(grid->free(p.end_b.x, p.end_b.y));
                const auto r = offroad::search::jps(set->search_grid(), north, south);
                ASSERT_EQ(r.status, offroad::search::SearchStatus::found)
                    << w2 << describe(*set) << picture(*set);
                const auto pts =
                    set->polyline_through(r.path, m.grid(100.0, 80.0), m.grid(100.0, 120.0));
                ASSERT_TRUE(pts.has_value()) << w2;
                expect_clear_on_the_ground(m, *set, *pts, w2);
            }
        }
    }
}

TEST(Passages, A2point3mBridgeIsFoundNarrowAndNotOpened) {
    const Map m(river_and_bridge(2.3, 0.0), 0.6);
    auto grid = std::make_shared<const OccupancyGrid>(
        OccupancyGrid::from_map(m.builder->map(), kClearance, nullptr, CellDistance::centres));
    const auto set = PassageSet::find(*m.builder, grid, kClearance);
    ASSERT_EQ(set->passages().size(), 1U);
    const auto& p = set->passages().front();
    EXPECT_FALSE(p.passable);
    EXPECT_FALSE(p.opened);
    EXPECT_NEAR(p.width_m(), 2.3, 0.06);
    EXPECT_FALSE(set->any_opened());
    EXPECT_NE(offroad::search::jps(set->search_grid(), m.cell(100, 80), m.cell(100, 120)).status,
              offroad::search::SearchStatus::found);
}

/// A wall (barrier=wall, 0.5 m wide) along v = 100 with a gap of free width G (between the
/// buffered ends) centred on u = 100, the wall turned by A degrees about (100, 100).
std::vector<std::pair<std::string, std::string>> wall_with_gap(double gap_m, double angle_deg) {
    const double a = angle_deg * M_PI / 180.0;
    const auto at = [&](double s) { return XY{100.0 + s * std::cos(a), 100.0 + s * std::sin(a)}; };
    const double half_end = gap_m / 2.0 + 0.25;  // line ends: the buffer's half width further
    // Beyond the map at both ends (clipped 100 m outside it): the gap is the only way through.
    return {{R"({"barrier":"wall"})", line({at(-300.0), at(-half_end)})},
            {R"({"barrier":"wall"})", line({at(half_end), at(300.0)})}};
}

TEST(Passages, GapsInAWallAreFoundOnTheTrueGeometryAtSeveralAngles) {
    for (const double gap : {2.3, 2.5, 3.0, 4.0}) {
        for (const double angle : {0.0, 30.0, 45.0, 80.0}) {
            const std::string what =
                "gap " + std::to_string(gap) + " angle " + std::to_string(angle);
            const Map m(wall_with_gap(gap, angle), 0.6);
            const double a = angle * M_PI / 180.0;
            const auto side = [&](double d) {  // d metres off the wall, through the gap
                return m.cell(100.0 - d * std::sin(a), 100.0 + d * std::cos(a));
            };
            for (const auto rule : {CellDistance::centres, CellDistance::cell_squares}) {
                const std::string w2 =
                    what + (rule == CellDistance::centres ? " centres" : " squares");
                auto grid = std::make_shared<const OccupancyGrid>(
                    OccupancyGrid::from_map(m.builder->map(), kClearance, nullptr, rule));
                const auto set = PassageSet::find(*m.builder, grid, kClearance);
                // A path must cross the wall: the wall runs off the map's two sides nearly.
                const auto a_cell = side(-15.0);
                const auto b_cell = side(15.0);
                const bool grid_alone = offroad::search::jps(*grid, a_cell, b_cell).status ==
                                        offroad::search::SearchStatus::found;
                const auto r = offroad::search::jps(set->search_grid(), a_cell, b_cell);
                if (gap < 2.32) {
                    // Too narrow for the vehicle: never crossed, and the passage says how wide.
                    EXPECT_NE(r.status, offroad::search::SearchStatus::found) << w2;
                    EXPECT_FALSE(grid_alone) << w2;
                    bool named = false;
                    for (const auto& p : set->passages())
                        named = named || (p.kind == PassageKind::gap && !p.passable &&
                                          std::abs(p.width_m() - gap) < 0.06);
                    EXPECT_TRUE(named) << w2;
                    continue;
                }
                ASSERT_EQ(r.status, offroad::search::SearchStatus::found)
                    << w2 << describe(*set) << picture(*set);
                if (grid_alone) continue;  // a gap wide enough for the grid itself (4 m)
                const XY fc{a_cell.x + 0.5, a_cell.y + 0.5};
                const XY tc{b_cell.x + 0.5, b_cell.y + 0.5};
                const auto pts = set->polyline_through(r.path, fc, tc);
                ASSERT_TRUE(pts.has_value()) << w2;
                expect_clear_on_the_ground(m, *set, *pts, w2);
                bool gap_found = false;
                for (const auto& p : set->passages())
                    gap_found = gap_found || (p.kind == PassageKind::gap && p.passable &&
                                              std::abs(p.width_m() - gap) < 0.06);
                EXPECT_TRUE(gap_found) << w2 << describe(*set);
            }
        }
    }
}

}  // namespace
