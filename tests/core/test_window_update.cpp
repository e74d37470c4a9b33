// Window updates after an edit (issue 27 point 2): an occupancy grid and a cost field updated
// from the previous ones for the edited window only must equal a full rebuild, cell for cell and
// block for block, on random edits (both clearance rules, several clearances and block sizes,
// windows on the borders, chains of edits); a trail network re-checked on the edited grid with
// the old one's noded lines equals a network built afresh; and bad sizes are refused.

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <stdexcept>

#include "offroad/common/diagnostics.hpp"
#include "offroad/geo/raster.hpp"
#include "offroad/map/intermediate_map.hpp"
#include "offroad/map/map_builder.hpp"
#include "offroad/search/cost_search.hpp"
#include "offroad/search/occupancy.hpp"
#include "offroad/trails/network.hpp"
#include "test_support.hpp"

namespace {

using offroad::map::CellClass;
using offroad::map::FeatureClass;
using offroad::map::IntermediateMap;
using offroad::search::CellDistance;
using offroad::search::CostField;
using offroad::search::OccupancyGrid;

constexpr CellClass kClasses[] = {CellClass::free,  CellClass::forest, CellClass::grass,
                                  CellClass::trail, CellClass::water,  CellClass::obstacle,
                                  CellClass::steep, CellClass::ford,   CellClass::barrier};

IntermediateMap random_map(std::mt19937& rng, int width, int height, double cell_m) {
    offroad::geo::GridSpec spec;
    spec.width = width;
    spec.height = height;
    spec.cell_size_m = cell_m;
    spec.origin_y = height * cell_m;
    IntermediateMap m(spec);
    std::uniform_int_distribution<int> pick(0, 99);
    for (auto& c : m.mutable_cells()) {
        const int r = pick(rng);  // mostly free ground, some forest and grass, 8 % blocked
        c = static_cast<std::uint8_t>(r < 60   ? CellClass::free
                                      : r < 80 ? CellClass::forest
                                      : r < 92 ? CellClass::grass
                                      : r < 96 ? CellClass::obstacle
                                               : CellClass::water);
    }
    return m;
}

struct Window {
    int c0, r0, c1, r1;
};

/// Repaints a random window (some on the map's edges) with random rectangles of random classes;
/// returns the window.
Window random_edit(std::mt19937& rng, IntermediateMap& m) {
    std::uniform_int_distribution<int> side(1, 40);
    const int w = side(rng);
    const int h = side(rng);
    std::uniform_int_distribution<int> x(-5, m.width() - w + 5);
    std::uniform_int_distribution<int> y(-5, m.height() - h + 5);
    Window win{x(rng), y(rng), 0, 0};
    win.c1 = win.c0 + w;
    win.r1 = win.r0 + h;
    std::uniform_int_distribution<std::size_t> cls(0, std::size(kClasses) - 1);
    const int rects = std::uniform_int_distribution<int>(1, 4)(rng);
    for (int k = 0; k < rects; ++k) {
        const CellClass c = kClasses[cls(rng)];
        std::uniform_int_distribution<int> xr(win.c0, win.c1 - 1);
        std::uniform_int_distribution<int> yr(win.r0, win.r1 - 1);
        const int ax = xr(rng), bx = xr(rng), ay = yr(rng), by = yr(rng);
        for (int yy = std::min(ay, by); yy <= std::max(ay, by); ++yy)
            for (int xx = std::min(ax, bx); xx <= std::max(ax, bx); ++xx)
                if (m.contains(xx, yy))
                    m.mutable_cells()[m.index(xx, yy)] = static_cast<std::uint8_t>(c);
    }
    return win;
}

/// Both copies (rows and the transposed columns) of two grids are equal.
::testing::AssertionResult same_grid(const OccupancyGrid& a, const OccupancyGrid& b) {
    if (!(a == b)) return ::testing::AssertionFailure() << "the rows differ";
    for (int x = -1; x <= a.width(); ++x)
        for (int k = 0; k < a.words_per_column(); ++k)
            if (a.column_words(x)[k] != b.column_words(x)[k])
                return ::testing::AssertionFailure()
                       << "column " << x << " word " << k << " differs";
    return ::testing::AssertionSuccess();
}

TEST(WindowUpdate, GridAndFieldUpdatedFromTheOldOnesEqualAFullBuildOnRandomEdits) {
    std::mt19937 rng(2027);
    int differing_edits = 0;
    for (const CellDistance rule : {CellDistance::cell_squares, CellDistance::centres}) {
        for (const double clearance_m : {0.0, 0.7, 2.3}) {
            for (const int block : {16, 7}) {
                IntermediateMap m = random_map(rng, 203, 141, 0.5);
                OccupancyGrid grid = OccupancyGrid::from_map(m, clearance_m, nullptr, rule);
                CostField field(grid, m, block);
                for (int edit = 0; edit < 12; ++edit) {
                    const Window w = random_edit(rng, m);
                    OccupancyGrid next = OccupancyGrid::updated(grid, m, w.c0, w.r0, w.c1, w.r1,
                                                                clearance_m, nullptr, rule);
                    const OccupancyGrid full =
                        OccupancyGrid::from_map(m, clearance_m, nullptr, rule);
                    ASSERT_TRUE(same_grid(next, full))
                        << "rule " << static_cast<int>(rule) << " clearance " << clearance_m
                        << " edit " << edit;
                    const CostField next_field =
                        CostField::updated(field, grid, next, m, w.c0, w.r0, w.c1, w.r1);
                    const CostField full_field(full, m, block);
                    ASSERT_TRUE(next_field.same_blocks(full_field))
                        << "block " << block << " clearance " << clearance_m << " edit " << edit;
                    EXPECT_NE(next_field.serial(), field.serial());
                    if (!(next == grid)) ++differing_edits;
                    grid = std::move(next);  // the next edit updates the updated ones
                    field = next_field;
                }
            }
        }
    }
    EXPECT_GT(differing_edits, 100);  // the edits did change the grids (of 144)
}

TEST(WindowUpdate, AnUpdateThatIgnoresPartOfTheEditIsCaught) {
    // The check above can fail: an update told a window that misses the edited cells keeps the
    // old grid there, which then differs from the full build.
    std::mt19937 rng(7);
    IntermediateMap m = random_map(rng, 120, 90, 0.5);
    const OccupancyGrid grid = OccupancyGrid::from_map(m, 1.0);
    for (int y = 40; y < 50; ++y)
        for (int x = 60; x < 70; ++x)
            m.mutable_cells()[m.index(x, y)] = static_cast<std::uint8_t>(CellClass::obstacle);
    const OccupancyGrid wrong = OccupancyGrid::updated(grid, m, 0, 0, 10, 10, 1.0);
    EXPECT_FALSE(same_grid(wrong, OccupancyGrid::from_map(m, 1.0)));
    const OccupancyGrid right = OccupancyGrid::updated(grid, m, 60, 40, 70, 50, 1.0);
    EXPECT_TRUE(same_grid(right, OccupancyGrid::from_map(m, 1.0)));
}

TEST(WindowUpdate, DifferentSizesAreRefused) {
    std::mt19937 rng(8);
    const IntermediateMap a = random_map(rng, 50, 40, 1.0);
    const IntermediateMap b = random_map(rng, 51, 40, 1.0);
    const OccupancyGrid ga = OccupancyGrid::from_map(a, 1.0);
    const OccupancyGrid gb = OccupancyGrid::from_map(b, 1.0);
    EXPECT_THROW(OccupancyGrid::updated(ga, b, 0, 0, 5, 5, 1.0), std::invalid_argument);
    EXPECT_THROW(OccupancyGrid::updated(ga, a, 0, 0, 5, 5, -1.0), std::invalid_argument);
    const CostField fa(ga, a);
    EXPECT_THROW(CostField::updated(fa, ga, gb, a, 0, 0, 5, 5), std::invalid_argument);
    EXPECT_THROW(CostField::updated(fa, ga, ga, b, 0, 0, 5, 5), std::invalid_argument);
}

/// Two networks are the same graph: nodes, usable flags, steps and their lengths, and what the
/// snapping asks of them.
::testing::AssertionResult same_network(const offroad::trails::TrailNetwork& a,
                                        const offroad::trails::TrailNetwork& b) {
    if (a.node_count() != b.node_count() || a.edge_count() != b.edge_count() ||
        a.lines() != b.lines())
        return ::testing::AssertionFailure() << "sizes or lines differ";
    for (std::uint32_t i = 0; i < a.node_count(); ++i) {
        if (a.node(i).x != b.node(i).x || a.node(i).y != b.node(i).y || a.usable(i) != b.usable(i))
            return ::testing::AssertionFailure() << "node " << i << " differs";
        const auto na = a.neighbours(i);
        const auto nb = b.neighbours(i);
        if (na.size() != nb.size()) return ::testing::AssertionFailure() << "node " << i;
        for (std::size_t k = 0; k < na.size(); ++k)
            if (na[k].to != nb[k].to || na[k].length_cells != nb[k].length_cells)
                return ::testing::AssertionFailure() << "step of node " << i << " differs";
    }
    for (int y = 5; y < 200; y += 10)
        for (int x = 5; x < 300; x += 10) {
            const offroad::geo::XY p{x + 0.5, y + 0.5};
            if (a.nearest_usable(p, 8.0) != b.nearest_usable(p, 8.0))
                return ::testing::AssertionFailure() << "nearest usable node at " << x << ", " << y;
            const std::vector<offroad::geo::XY> box{
                {p.x - 6, p.y - 6}, {p.x + 6, p.y - 6}, {p.x + 6, p.y + 6}, {p.x - 6, p.y + 6}};
            if (a.nodes_covered_by(box) != b.nodes_covered_by(box) ||
                a.boundary_crossings(box).size() != b.boundary_crossings(box).size())
                return ::testing::AssertionFailure() << "the indexes differ at " << x << ", " << y;
        }
    return ::testing::AssertionSuccess();
}

TEST(WindowUpdate, ANetworkReCheckedOnTheEditedGridEqualsOneBuiltAfresh) {
    offroad::test::TempDir dir("window_update");
    offroad::test::RasterSpec spec;
    spec.width = 300;
    spec.height = 200;
    offroad::test::write_geotiff(dir.file("base.tif"), spec);
    const auto w = [](double x, double y) {
        return std::array<double, 2>{455000.0 + x, 6234000.0 - y};
    };
    std::vector<std::pair<std::string, std::string>> ways;
    for (int k = 0; k < 5; ++k) {  // a grid of tracks: five across, five down, and a diagonal
        const double v = 20.0 + 40.0 * k;
        ways.emplace_back(
            R"({"highway":"track"})",
            "{\"type\":\"LineString\",\"coordinates\":" +
                offroad::test::coords({w(2.0, v * 0.66 + 7), w(298.0, v * 0.66 + 11)}) + "}");
        ways.emplace_back(R"({"highway":"track"})",
                          "{\"type\":\"LineString\",\"coordinates\":" +
                              offroad::test::coords({w(v * 1.4 + 3, 2.0), w(v * 1.4 + 9, 198.0)}) +
                              "}");
    }
    ways.emplace_back(R"({"highway":"path"})",
                      "{\"type\":\"LineString\",\"coordinates\":" +
                          offroad::test::coords({w(5.0, 5.0), w(295.0, 195.0)}) + "}");
    offroad::test::write_text(dir.file("t.geojson"), offroad::test::feature_collection(ways));
    const offroad::geo::GeoRaster raster(dir.file("base.tif"));
    offroad::map::MapBuilder builder(raster, 1.0);
    offroad::common::Diagnostics d;
    builder.add_layer({dir.file("t.geojson"), std::nullopt, std::nullopt}, d);
    builder.build();
    const double clearance_m = 1.2;
    const OccupancyGrid grid0 = OccupancyGrid::from_map(builder.map(), clearance_m);
    const offroad::trails::TrailNetwork first(builder, grid0);
    ASSERT_GT(first.usable_count(), 100u);
    std::mt19937 rng(31);
    std::uniform_real_distribution<double> pos(20.0, 280.0);
    const auto& g = builder.frame().grid();
    int fewer = 0;
    for (int round = 0; round < 8; ++round) {
        const double x = pos(rng), y = pos(rng) * 0.66;
        builder.add_user_area(
            FeatureClass::restricted,
            {{g.grid_to_planning(x, y), g.grid_to_planning(x + 25, y),
              g.grid_to_planning(x + 25, y + 18), g.grid_to_planning(x, y + 18)}});
        const OccupancyGrid grid = OccupancyGrid::from_map(builder.map(), clearance_m);
        const offroad::trails::TrailNetwork fresh(builder, grid);
        const offroad::trails::TrailNetwork rechecked(first, grid);
        ASSERT_TRUE(same_network(rechecked, fresh)) << "round " << round;
        // The comparison can fail: the old lines checked on the old grid are not the new network.
        if (rechecked.usable_count() < first.usable_count()) {
            EXPECT_FALSE(same_network(offroad::trails::TrailNetwork(first, grid0), fresh));
        }
        if (rechecked.usable_count() < first.usable_count()) ++fewer;
    }
    EXPECT_GT(fewer, 0);  // the keep-out areas did close parts of the network
}

}  // namespace
