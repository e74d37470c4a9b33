// Tests of the TrailNetwork construction steps on small synthetic maps: joining line ends that
// stop just short of a line (junction snapping), densification to the point spacing, and which
// feature classes make up the network.
#include <array>
#include <cmath>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "offroad/common/diagnostics.hpp"
#include "offroad/geo/raster.hpp"
#include "offroad/map/map_builder.hpp"
#include "offroad/search/occupancy.hpp"
#include "offroad/trails/network.hpp"
#include "offroad/trails/router.hpp"
#include "test_support.hpp"

namespace {

using Points = std::vector<std::array<double, 2>>;
using offroad::trails::NetworkParams;
using offroad::trails::TrailNetwork;

/// A 400 x 400 m map at 1 m cells with the given lines, each with its OSM highway value; points in
/// metres from the top-left corner (x east, y south), which are also grid coordinates.
struct LineMap {
    offroad::test::TempDir dir{"trail_network"};
    std::unique_ptr<offroad::geo::GeoRaster> raster;
    std::unique_ptr<offroad::map::MapBuilder> builder;
    std::unique_ptr<offroad::search::OccupancyGrid> grid;

    explicit LineMap(const std::vector<std::pair<std::string, Points>>& lines) {
        offroad::test::RasterSpec spec;
        spec.width = 400;
        spec.height = 400;
        offroad::test::write_geotiff(dir.file("base.tif"), spec);
        std::vector<std::pair<std::string, std::string>> feats;
        for (const auto& [highway, line] : lines) {
            Points pts;
            for (const auto& p : line) pts.push_back({455000.0 + p[0], 6234000.0 - p[1]});
            feats.emplace_back(
                "{\"highway\":\"" + highway + "\"}",
                "{\"type\":\"LineString\",\"coordinates\":" + offroad::test::coords(pts) + "}");
        }
        offroad::test::write_text(dir.file("f.geojson"), offroad::test::feature_collection(feats));
        raster = std::make_unique<offroad::geo::GeoRaster>(dir.file("base.tif"));
        builder = std::make_unique<offroad::map::MapBuilder>(*raster, 1.0);
        offroad::common::Diagnostics d;
        builder->add_layer({dir.file("f.geojson"), std::nullopt, std::nullopt}, d);
        builder->build();
        grid = std::make_unique<offroad::search::OccupancyGrid>(
            offroad::search::OccupancyGrid::from_map(builder->map(), 1.2));
    }
};

/// Length (cells) of the graph route between the usable nodes nearest a and b, or -1 when there
/// is none.
double route_length(const TrailNetwork& n, offroad::geo::XY a, offroad::geo::XY b) {
    const auto from = n.nearest_usable(a, 0.5);
    const auto to = n.nearest_usable(b, 0.5);
    if (from == UINT32_MAX || to == UINT32_MAX) return -2.0;
    const auto p = offroad::trails::route_on_graph(n, {{from}, {0.0}, {to}, {0.0}});
    return p.found ? p.length_cells : -1.0;
}

// A line ending 0.3 m short of another line: within junction_snap_m (0.5 m) it joins that line
// at the nearest point, which becomes a junction of three steps.
TEST(TrailNetworkSteps, LineEndJustShortOfALineJoinsIt) {
    const LineMap m({{"track", {{20, 200}, {380, 200}}}, {"track", {{200, 20}, {200, 199.7}}}});
    const TrailNetwork n(*m.builder, *m.grid);
    const auto junction = n.nearest_usable({200.0, 200.0}, 1e-6);
    ASSERT_NE(junction, UINT32_MAX);
    EXPECT_EQ(n.neighbours(junction).size(), 3u);
    EXPECT_NEAR(route_length(n, {200.0, 20.0}, {20.0, 200.0}), 180.0 + 180.0, 1e-6);
    EXPECT_NEAR(route_length(n, {200.0, 20.0}, {380.0, 200.0}), 180.0 + 180.0, 1e-6);
}

// The same gap with a smaller junction_snap_m stays open: the lines are not connected.
TEST(TrailNetworkSteps, GapWiderThanTheSnapStaysOpen) {
    const LineMap m({{"track", {{20, 200}, {380, 200}}}, {"track", {{200, 20}, {200, 199.7}}}});
    NetworkParams params;
    params.junction_snap_m = 0.2;
    const TrailNetwork n(*m.builder, *m.grid, params);
    const auto on_line = n.nearest_usable({200.0, 200.0}, 1e-6);
    ASSERT_NE(on_line, UINT32_MAX);
    EXPECT_EQ(n.neighbours(on_line).size(), 2u);
    EXPECT_EQ(route_length(n, {200.0, 20.0}, {20.0, 200.0}), -1.0);
    // junction_snap_m = 0 turns snapping off altogether.
    params.junction_snap_m = 0.0;
    const TrailNetwork off(*m.builder, *m.grid, params);
    EXPECT_EQ(route_length(off, {200.0, 20.0}, {20.0, 200.0}), -1.0);
}

// A 300 m line is cut into equal steps no longer than point_spacing_m: ceil(300 / s) steps.
TEST(TrailNetworkSteps, DensifiesToThePointSpacing) {
    const LineMap m({{"track", {{20, 100}, {320, 100}}}});
    for (const double spacing_m : {2.0, 7.0}) {
        NetworkParams params;
        params.point_spacing_m = spacing_m;
        const TrailNetwork n(*m.builder, *m.grid, params);
        const auto steps = static_cast<std::size_t>(std::ceil(300.0 / spacing_m));
        ASSERT_EQ(n.lines().size(), 1u) << spacing_m;
        EXPECT_EQ(n.lines()[0].size(), steps + 1) << spacing_m;
        EXPECT_EQ(n.node_count(), steps + 1) << spacing_m;
        EXPECT_EQ(n.edge_count(), steps) << spacing_m;
        for (std::uint32_t i = 0; i < n.node_count(); ++i)
            for (const auto& e : n.neighbours(i))
                EXPECT_NEAR(e.length_cells, 300.0 / static_cast<double>(steps), 1e-4) << spacing_m;
        EXPECT_NEAR(route_length(n, {20.0, 100.0}, {320.0, 100.0}), 300.0, 1e-6) << spacing_m;
    }
}

// Roads are part of the network unless include_roads is false; trails always are.
TEST(TrailNetworkSteps, RoadsOnlyWithIncludeRoads) {
    const LineMap m({{"track", {{20, 100}, {320, 100}}}, {"residential", {{20, 300}, {320, 300}}}});
    const TrailNetwork with_roads(*m.builder, *m.grid);
    EXPECT_EQ(with_roads.lines().size(), 2u);
    EXPECT_NEAR(route_length(with_roads, {20.0, 300.0}, {320.0, 300.0}), 300.0, 1e-6);
    NetworkParams params;
    params.include_roads = false;
    const TrailNetwork trails_only(*m.builder, *m.grid, params);
    EXPECT_EQ(trails_only.lines().size(), 1u);
    EXPECT_EQ(trails_only.nearest_usable({170.0, 300.0}, 5.0), UINT32_MAX);
    EXPECT_NEAR(route_length(trails_only, {20.0, 100.0}, {320.0, 100.0}), 300.0, 1e-6);
}

}  // namespace
