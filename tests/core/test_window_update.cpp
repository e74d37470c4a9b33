// Window updates after an edit (issue 27 point 2): an occupancy grid and a cost field updated
// from the previous ones for the edited window only must equal a full rebuild, cell for cell and
// block for block, on random edits (both clearance rules, several clearances and block sizes,
// windows on the borders, chains of edits); and bad sizes are refused.

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <stdexcept>

#include "offroad/map/intermediate_map.hpp"
#include "offroad/search/cost_search.hpp"
#include "offroad/search/occupancy.hpp"

namespace {

using offroad::map::CellClass;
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

}  // namespace
