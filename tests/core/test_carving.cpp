// Carving features never make a passage wider on the grid than on the ground (issue 13, point 6):
// a bridge deck or a passable area carves only cells wholly inside its true geometry, checked
// against the vectors for several widths and angles at 0.2 m and 0.5 m cells.

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "offroad/common/diagnostics.hpp"
#include "offroad/geo/raster.hpp"
#include "offroad/map/map_builder.hpp"
#include "offroad/map/rasterize.hpp"
#include "test_support.hpp"

namespace {

using offroad::geo::XY;
using offroad::map::CellClass;

// The synthetic raster: 200 x 200 px of 1 m in UTM 34S; world (x, y) = (X0 + u, Y0 - v).
constexpr double X0 = 455000.0;
constexpr double Y0 = 6234000.0;

std::string world_ring(const std::vector<std::array<double, 2>>& uv) {
    std::vector<std::array<double, 2>> pts;
    for (const auto& p : uv) pts.push_back({X0 + p[0], Y0 - p[1]});
    pts.push_back(pts.front());
    return R"({"type":"Polygon","coordinates":[)" + offroad::test::coords(pts) + "]}";
}

double segment_distance(XY p, XY a, XY b) {
    const double dx = b.x - a.x;
    const double dy = b.y - a.y;
    const double t =
        std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
    return std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
}

// A river (v 80..120 m) crossed at (100, 100) by a track bridge of width W at angle A from the
// v axis. Every trail cell inside the river is wholly inside the deck (its four corners within
// W / 2 of the bridge line, in metres), and the deck is carved where it is wide enough: the cell
// under the bridge's midpoint is trail when W / 2 exceeds a cell diagonal.
TEST(Carving, BridgeDecksCarveOnlyCellsWhollyInsideTheDeck) {
    offroad::test::TempDir dir("carving-bridge");
    const std::string raster_path = dir.file("base.tif");
    offroad::test::write_geotiff(raster_path, {});
    const offroad::geo::GeoRaster raster(raster_path);
    for (const double width_m : {2.5, 3.0, 4.2, 6.0}) {
        for (const double angle_deg : {0.0, 17.0, 45.0, 70.0}) {
            const double a = angle_deg * M_PI / 180.0;
            const XY p0{100.0 - 40.0 * std::sin(a), 100.0 - 40.0 * std::cos(a)};
            const XY p1{100.0 + 40.0 * std::sin(a), 100.0 + 40.0 * std::cos(a)};
            const std::string layer = dir.file("f.geojson");
            const std::string line =
                R"({"type":"LineString","coordinates":)" +
                offroad::test::coords({{X0 + p0.x, Y0 - p0.y}, {X0 + p1.x, Y0 - p1.y}}) + "}";
            offroad::test::write_text(layer,
                                      offroad::test::feature_collection(
                                          {{R"({"natural":"water"})",
                                            world_ring({{0, 80}, {200, 80}, {200, 120}, {0, 120}})},
                                           {R"({"highway":"track","bridge":"yes","width":")" +
                                                std::to_string(width_m) + R"("})",
                                            line}}));
            for (const double cell_m : {0.2, 0.5}) {
                offroad::map::MapBuilder builder(raster, cell_m);
                offroad::common::Diagnostics d;
                builder.add_layer({layer, std::nullopt, std::nullopt}, d);
                builder.build();
                const auto& m = builder.map();
                const auto& g = m.grid();
                // Grid -> raster metres (u, v): planning is the raster's CRS here.
                const auto uv = [&](double x, double y) {
                    const XY q = g.grid_to_planning(x, y);
                    return XY{q.x - X0, Y0 - q.y};
                };
                int carved = 0;
                for (int y = 0; y < m.height(); ++y) {
                    for (int x = 0; x < m.width(); ++x) {
                        if (m.at(x, y) != CellClass::trail) continue;
                        const XY c = uv(x + 0.5, y + 0.5);
                        if (c.y < 80.0 + cell_m || c.y > 120.0 - cell_m) continue;  // on land
                        ++carved;
                        for (const auto& [dx, dy] : {std::pair{0, 0}, {1, 0}, {0, 1}, {1, 1}}) {
                            const XY corner = uv(x + dx, y + dy);
                            ASSERT_LE(segment_distance(corner, p0, p1), width_m / 2.0 + 1e-9)
                                << "width " << width_m << " angle " << angle_deg << " cell "
                                << cell_m << " cell (" << x << ", " << y << ")";
                        }
                    }
                }
                const XY mid = g.planning_to_grid(X0 + 100.0, Y0 - 100.0);
                const bool wide = width_m / 2.0 > cell_m * std::sqrt(2.0);
                EXPECT_EQ(
                    m.at(static_cast<int>(mid.x), static_cast<int>(mid.y)) == CellClass::trail,
                    wide)
                    << "width " << width_m << " angle " << angle_deg << " cell " << cell_m;
                EXPECT_EQ(carved > 0, wide);
            }
        }
    }
}

// A wall (u 90..110 m, every v) with a drawn passable area through it: a rotated rectangle of
// width W. Every free cell inside the wall is wholly inside the passable polygon.
TEST(Carving, PassableAreasCarveOnlyCellsWhollyInsideThem) {
    offroad::test::TempDir dir("carving-gap");
    const std::string raster_path = dir.file("base.tif");
    offroad::test::write_geotiff(raster_path, {});
    const std::string walls = dir.file("walls.geojson");
    offroad::test::write_text(
        walls,
        offroad::test::feature_collection(
            {{R"({"building":"yes"})", world_ring({{90, 0}, {110, 0}, {110, 200}, {90, 200}})}}));
    const offroad::geo::GeoRaster raster(raster_path);
    for (const double width_m : {1.5, 3.0, 5.0}) {
        for (const double angle_deg : {0.0, 30.0, 60.0}) {
            const double a = angle_deg * M_PI / 180.0;
            // The rectangle's axis through (100, 100) at angle a from the u axis, 60 m long.
            const XY axis{std::cos(a), std::sin(a)};
            const XY normal{-axis.y, axis.x};
            std::vector<XY> uv_ring;
            for (const auto& [s, t] :
                 {std::pair{-30.0, -0.5}, {30.0, -0.5}, {30.0, 0.5}, {-30.0, 0.5}})
                uv_ring.push_back({100.0 + s * axis.x + t * width_m * normal.x,
                                   100.0 + s * axis.y + t * width_m * normal.y});
            for (const double cell_m : {0.2, 0.5}) {
                offroad::map::MapBuilder builder(raster, cell_m);
                offroad::common::Diagnostics d;
                builder.add_layer({walls, std::nullopt, std::nullopt}, d);
                builder.build();
                offroad::geo::Ring ring_m;
                for (const XY& p : uv_ring) ring_m.push_back({X0 + p.x, Y0 - p.y});
                builder.add_user_area(offroad::map::FeatureClass::passable, {ring_m});
                const auto& m = builder.map();
                const auto& g = m.grid();
                std::vector<XY> ring_grid;
                for (const XY& p : ring_m) ring_grid.push_back(g.planning_to_grid(p.x, p.y));
                int carved = 0;
                for (int y = 0; y < m.height(); ++y) {
                    for (int x = 0; x < m.width(); ++x) {
                        const XY c = g.grid_to_planning(x + 0.5, y + 0.5);
                        const double u = c.x - X0;
                        if (u < 90.0 + cell_m || u > 110.0 - cell_m) continue;  // not the wall
                        if (m.at(x, y) != CellClass::free) continue;
                        ++carved;
                        for (const auto& [dx, dy] : {std::pair{0, 0}, {1, 0}, {0, 1}, {1, 1}})
                            ASSERT_NE(offroad::map::winding_number(ring_grid,
                                                                   {static_cast<double>(x + dx),
                                                                    static_cast<double>(y + dy)}),
                                      0)
                                << "width " << width_m << " angle " << angle_deg << " cell "
                                << cell_m << " cell (" << x << ", " << y << ")";
                    }
                }
                EXPECT_GT(carved, 0) << "width " << width_m << " angle " << angle_deg;
            }
        }
    }
}

}  // namespace
