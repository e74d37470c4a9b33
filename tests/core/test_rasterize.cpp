// Tests for scan conversion (offroad/map/rasterize.hpp), checked against brute force on
// fixed-seed random geometry. Random coordinates are non-integer doubles, so (with probability
// one) no vertex or edge falls exactly on a cell centre or a cell edge; cells whose centres lie
// within 1e-9 of a boundary are not compared, as the two methods may round differently there.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <queue>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "offroad/map/rasterize.hpp"

namespace {

using offroad::geo::XY;
using offroad::map::CellWindow;
using offroad::map::fill_capsule;
using offroad::map::fill_polygon;
using offroad::map::fill_supercover;
using offroad::map::signed_area;
using offroad::map::SpanSink;
using offroad::map::winding_number;

using Ring = std::vector<XY>;
using Rings = std::vector<Ring>;
using Cell = std::pair<int, int>;  // (column, row)
using CellSet = std::set<Cell>;

constexpr double kAmbiguous = 1e-9;

/// All cells emitted by one rasterisation call (with repetitions), checking every span is
/// non-empty and inside the window.
struct Collector {
    CellWindow window;
    std::vector<Cell> cells;
    int bad_spans = 0;

    SpanSink sink() {
        return [this](int row, int c_begin, int c_end) {
            if (!(c_begin < c_end) || row < window.r0 || row >= window.r1 ||
                c_begin < window.c0 || c_end > window.c1)
                ++bad_spans;
            for (int c = c_begin; c < c_end; ++c) cells.emplace_back(c, row);
        };
    }
    CellSet set() const { return CellSet(cells.begin(), cells.end()); }
    bool has_duplicates() const { return set().size() != cells.size(); }
};

CellSet polygon_cells(const Rings& rings, const CellWindow& w, bool* dup = nullptr) {
    Collector col{w, {}, 0};
    fill_polygon(rings, w, col.sink());
    EXPECT_EQ(col.bad_spans, 0);
    if (dup != nullptr) *dup = col.has_duplicates();
    return col.set();
}

CellSet capsule_cells(XY a, XY b, double radius, const CellWindow& w) {
    Collector col{w, {}, 0};
    fill_capsule(a, b, radius, w, col.sink());
    EXPECT_EQ(col.bad_spans, 0);
    return col.set();
}

CellSet supercover_cells(XY a, XY b, const CellWindow& w) {
    Collector col{w, {}, 0};
    fill_supercover(a, b, w, col.sink());
    EXPECT_EQ(col.bad_spans, 0);
    return col.set();
}

XY centre(int c, int r) { return {c + 0.5, r + 0.5}; }

double point_segment_distance(XY p, XY a, XY b) {
    const double dx = b.x - a.x;
    const double dy = b.y - a.y;
    const double len2 = dx * dx + dy * dy;
    double t = 0.0;
    if (len2 > 0.0) t = std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / len2, 0.0, 1.0);
    return std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
}

double distance_to_rings(XY p, const Rings& rings) {
    double d = std::numeric_limits<double>::infinity();
    for (const Ring& ring : rings)
        for (std::size_t i = 0; i < ring.size(); ++i)
            d = std::min(d, point_segment_distance(p, ring[i], ring[(i + 1) % ring.size()]));
    return d;
}

/// Whether segment a-b meets the closed box [x0,x1]x[y0,y1] (Liang-Barsky clipping).
bool segment_meets_box(XY a, XY b, double x0, double y0, double x1, double y1) {
    double t0 = 0.0;
    double t1 = 1.0;
    const double dx = b.x - a.x;
    const double dy = b.y - a.y;
    const double p[4] = {-dx, dx, -dy, dy};
    const double q[4] = {a.x - x0, x1 - a.x, a.y - y0, y1 - a.y};
    for (int i = 0; i < 4; ++i) {
        if (p[i] == 0.0) {
            if (q[i] < 0.0) return false;
            continue;
        }
        const double t = q[i] / p[i];
        if (p[i] < 0.0)
            t0 = std::max(t0, t);
        else
            t1 = std::min(t1, t);
        if (t0 > t1) return false;
    }
    return true;
}

/// The documented rule: inside the outer ring (winding number != 0) and inside no hole
/// (winding number == 0 for every other ring), whatever the orientations.
bool inside_polygon(const Rings& rings, XY p) {
    if (rings.empty() || winding_number(rings[0], p) == 0) return false;
    for (std::size_t k = 1; k < rings.size(); ++k)
        if (winding_number(rings[k], p) != 0) return false;
    return true;
}

std::string describe(const Cell& c) {
    std::ostringstream os;
    os << "(c=" << c.first << ", r=" << c.second << ")";
    return os.str();
}

/// Compares a rasterisation to a brute-force predicate over every cell of the window; returns
/// the number of mismatching (unambiguous) cells and reports the first few.
template <class Inside, class Margin>
int compare_to_brute_force(const CellSet& got, const CellWindow& w, Inside inside,
                           Margin margin) {
    int mismatches = 0;
    for (int r = w.r0; r < w.r1; ++r)
        for (int c = w.c0; c < w.c1; ++c) {
            const XY p = centre(c, r);
            if (margin(p) < kAmbiguous) continue;
            const bool expected = inside(p);
            const bool actual = got.count({c, r}) != 0;
            if (expected != actual) {
                if (++mismatches <= 5)
                    ADD_FAILURE() << "cell " << describe({c, r}) << " expected "
                                  << (expected ? "filled" : "empty") << ", got "
                                  << (actual ? "filled" : "empty");
            }
        }
    return mismatches;
}

int compare_polygon(const Rings& rings, const CellWindow& w, const CellSet& got) {
    return compare_to_brute_force(
        got, w, [&](XY p) { return inside_polygon(rings, p); },
        [&](XY p) { return distance_to_rings(p, rings); });
}

Ring reversed(Ring ring) {
    std::reverse(ring.begin(), ring.end());
    return ring;
}

Ring ccw(Ring ring) { return signed_area(ring) > 0 ? ring : reversed(ring); }
Ring cw(Ring ring) { return signed_area(ring) < 0 ? ring : reversed(ring); }

Ring star(XY c, int points, double r_out, double r_in, double phase) {
    Ring ring;
    for (int i = 0; i < 2 * points; ++i) {
        const double a = phase + i * std::numbers::pi / points;
        const double r = (i % 2 == 0) ? r_out : r_in;
        ring.push_back({c.x + r * std::cos(a), c.y + r * std::sin(a)});
    }
    return ring;
}

Ring rect(double x0, double y0, double x1, double y1) {
    return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

/// Random star-shaped (generally concave) ring around c: angles evenly spaced with jitter.
Ring random_star(std::mt19937& rng, XY c, int n, double r_min, double r_max) {
    std::uniform_real_distribution<double> jitter(-0.35, 0.35);
    std::uniform_real_distribution<double> radius(r_min, r_max);
    const double phase = std::uniform_real_distribution<double>(0.0, 6.28)(rng);
    Ring ring;
    for (int i = 0; i < n; ++i) {
        const double a = phase + (i + jitter(rng)) * 2.0 * std::numbers::pi / n;
        const double r = radius(rng);
        ring.push_back({c.x + r * std::cos(a), c.y + r * std::sin(a)});
    }
    return ring;
}

bool four_connected(const CellSet& cells) {
    if (cells.empty()) return true;
    std::set<Cell> seen{*cells.begin()};
    std::queue<Cell> todo;
    todo.push(*cells.begin());
    while (!todo.empty()) {
        const Cell c = todo.front();
        todo.pop();
        const Cell next[4] = {{c.first + 1, c.second},
                              {c.first - 1, c.second},
                              {c.first, c.second + 1},
                              {c.first, c.second - 1}};
        for (const Cell& n : next)
            if (cells.count(n) != 0 && seen.insert(n).second) todo.push(n);
    }
    return seen.size() == cells.size();
}

CellSet restrict_to(const CellSet& cells, const CellWindow& w) {
    CellSet out;
    for (const Cell& c : cells)
        if (c.first >= w.c0 && c.first < w.c1 && c.second >= w.r0 && c.second < w.r1)
            out.insert(c);
    return out;
}

CellWindow random_subwindow(std::mt19937& rng, const CellWindow& full) {
    std::uniform_int_distribution<int> col(full.c0, full.c1);
    std::uniform_int_distribution<int> row(full.r0, full.r1);
    int c0 = col(rng), c1 = col(rng), r0 = row(rng), r1 = row(rng);
    if (c0 > c1) std::swap(c0, c1);
    if (r0 > r1) std::swap(r0, r1);
    return {c0, r0, c1, r1};
}

}  // namespace

// --- 1. winding-number fill of concave polygons with holes ------------------------------------

TEST(Rasterize, ConcaveStarWithSquareHoleMatchesBruteForce) {
    const XY c{25.37, 24.81};
    const Ring outer = star(c, 5, 18.3, 8.7, 0.123);
    const Ring hole = rect(c.x - 4.13, c.y - 3.91, c.x + 4.27, c.y + 4.06);
    const CellWindow w{-3, -4, 56, 55};

    // Brute force as documented: inside the outer ring and not inside the hole.
    CellSet expected;
    const Rings both{outer, hole};
    for (int r = w.r0; r < w.r1; ++r)
        for (int col = w.c0; col < w.c1; ++col) {
            const XY p = centre(col, r);
            ASSERT_GT(distance_to_rings(p, both), kAmbiguous);
            if (winding_number(outer, p) != 0 && winding_number(hole, p) == 0)
                expected.insert({col, r});
        }
    ASSERT_GT(expected.size(), 300u);
    EXPECT_EQ(expected.count({25, 24}), 0u);  // inside the hole
    EXPECT_EQ(expected.count({25, 36}), 1u);  // in the ring of the star

    int variants = 0;
    for (const Ring& o : {ccw(outer), cw(outer)})
        for (const Ring& h : {ccw(hole), cw(hole)}) {
            SCOPED_TRACE(++variants);
            bool dup = true;
            const CellSet got = polygon_cells({o, h}, w, &dup);
            EXPECT_FALSE(dup);
            EXPECT_EQ(got, expected);
            EXPECT_EQ(compare_polygon({o, h}, w, got), 0);
        }
}

TEST(Rasterize, UShapeWithHoleMatchesBruteForce) {
    const Ring outer{{5.3, 5.2},   {40.7, 5.2},  {40.7, 35.6}, {30.1, 35.6},
                     {30.1, 15.4}, {15.9, 15.4}, {15.9, 35.6}, {5.3, 35.6}};
    const Ring hole = rect(20.2, 8.3, 26.6, 12.1);
    const CellWindow w{0, 0, 45, 40};

    CellSet expected;
    for (int r = w.r0; r < w.r1; ++r)
        for (int col = w.c0; col < w.c1; ++col) {
            const XY p = centre(col, r);
            if (winding_number(outer, p) != 0 && winding_number(hole, p) == 0)
                expected.insert({col, r});
        }
    // Spot checks of the shape itself.
    EXPECT_EQ(expected.count({22, 25}), 0u);  // the notch of the U
    EXPECT_EQ(expected.count({22, 10}), 0u);  // the hole
    EXPECT_EQ(expected.count({22, 6}), 1u);   // base below the hole
    EXPECT_EQ(expected.count({8, 30}), 1u);   // left arm
    EXPECT_EQ(expected.count({35, 30}), 1u);  // right arm
    EXPECT_EQ(expected.count({3, 10}), 0u);   // outside

    for (const Ring& o : {ccw(outer), cw(outer)})
        for (const Ring& h : {ccw(hole), cw(hole)}) {
            bool dup = true;
            EXPECT_EQ(polygon_cells({o, h}, w, &dup), expected);
            EXPECT_FALSE(dup);
        }
    // Without the hole the hole's cells are filled.
    const CellSet no_hole = polygon_cells({outer}, w);
    EXPECT_EQ(no_hole.count({22, 10}), 1u);
    EXPECT_EQ(no_hole.count({22, 25}), 0u);
}

TEST(Rasterize, RandomStarShapedPolygonsWithHolesMatchBruteForce) {
    std::mt19937 rng(20240517);
    std::uniform_real_distribution<double> pos(12.0, 28.0);
    std::uniform_int_distribution<int> count(3, 24);
    std::bernoulli_distribution coin(0.5);
    const CellWindow w{-2, -3, 43, 42};
    int total_cells = 0;
    for (int iter = 0; iter < 150; ++iter) {
        SCOPED_TRACE(iter);
        const XY c{pos(rng), pos(rng)};
        const Ring outer = random_star(rng, c, count(rng), 1.5, 12.0);
        Rings rings{coin(rng) ? outer : reversed(outer)};
        if (iter % 3 != 0) {
            // A hole strictly inside: a random star within the disc inscribed around c.
            double d = distance_to_rings(c, {outer});
            if (d > 1.0) {
                const Ring hole = random_star(rng, c, count(rng), 0.2 * d, 0.9 * d);
                rings.push_back(coin(rng) ? hole : reversed(hole));
            }
        }
        bool dup = true;
        const CellSet got = polygon_cells(rings, w, &dup);
        EXPECT_FALSE(dup);
        EXPECT_EQ(compare_polygon(rings, w, got), 0);
        // Same result as the documented outer-minus-hole predicate.
        if (rings.size() == 2) {
            for (const Cell& cell : got) {
                const XY p = centre(cell.first, cell.second);
                EXPECT_NE(winding_number(rings[0], p), 0);
                EXPECT_EQ(winding_number(rings[1], p), 0);
            }
        }
        total_cells += static_cast<int>(got.size());
    }
    EXPECT_GT(total_cells, 10000);
}

TEST(Rasterize, RandomSelfCrossingRingsFollowNonZeroRule) {
    std::mt19937 rng(777);
    std::uniform_real_distribution<double> pos(-4.7, 30.3);
    std::uniform_int_distribution<int> count(3, 12);
    const CellWindow w{-6, -6, 33, 33};
    for (int iter = 0; iter < 150; ++iter) {
        SCOPED_TRACE(iter);
        Ring ring;
        const int n = count(rng);
        for (int i = 0; i < n; ++i) ring.push_back({pos(rng), pos(rng)});
        bool dup = true;
        const CellSet got = polygon_cells({ring}, w, &dup);
        EXPECT_FALSE(dup);
        EXPECT_EQ(compare_to_brute_force(
                      got, w, [&](XY p) { return winding_number(ring, p) != 0; },
                      [&](XY p) { return distance_to_rings(p, {ring}); }),
                  0);
    }
}

// --- 2. self-intersecting rings --------------------------------------------------------------

TEST(Rasterize, PentagramCentreIsFilled) {
    const XY c{20.4, 20.6};
    Ring pentagram;
    for (int k = 0; k < 5; ++k) {
        const double a = std::numbers::pi / 2 + k * 4.0 * std::numbers::pi / 5.0;
        pentagram.push_back({c.x + 15.3 * std::cos(a), c.y + 15.3 * std::sin(a)});
    }
    EXPECT_EQ(std::abs(winding_number(pentagram, c)), 2);
    const CellWindow w{0, 0, 41, 41};
    for (const Ring& ring : {pentagram, reversed(pentagram)}) {
        bool dup = true;
        const CellSet got = polygon_cells({ring}, w, &dup);
        EXPECT_FALSE(dup);
        EXPECT_EQ(got.count({20, 20}), 1u) << "centre (winding 2) must be filled";
        // A point in a tip (winding 1) is filled too.
        const XY tip{c.x, c.y + 12.0};
        EXPECT_EQ(std::abs(winding_number(ring, tip)), 1);
        EXPECT_EQ(got.count({static_cast<int>(tip.x), static_cast<int>(tip.y)}), 1u);
        EXPECT_EQ(compare_polygon({ring}, w, got), 0);
    }
}

TEST(Rasterize, AsymmetricBowTieFollowsNonZeroRule) {
    // Two lobes of different size wound in opposite directions (winding +1 and -1).
    const Ring bow{{1.3, 2.2}, {25.6, 14.9}, {25.8, 1.1}, {1.1, 8.4}};
    const CellWindow w{0, 0, 30, 20};
    const CellSet got = polygon_cells({bow}, w);
    EXPECT_EQ(compare_polygon({bow}, w, got), 0);
    // Both lobes are filled.
    EXPECT_EQ(got.count({2, 5}), 1u);
    EXPECT_EQ(got.count({24, 7}), 1u);
}

TEST(Rasterize, SymmetricBowTieFollowsNonZeroRule) {
    // Exactly symmetric bow-tie: its signed area is exactly zero, but both lobes have non-zero
    // winding number (+1 and -1) and so must be filled.
    const Ring bow{{2.25, 2.25}, {12.25, 12.25}, {12.25, 2.25}, {2.25, 12.25}};
    ASSERT_EQ(signed_area(bow), 0.0);
    EXPECT_EQ(std::abs(winding_number(bow, {3.5, 7.5})), 1);
    EXPECT_EQ(std::abs(winding_number(bow, {11.5, 7.5})), 1);
    const CellWindow w{0, 0, 15, 15};
    const CellSet got = polygon_cells({bow}, w);
    EXPECT_FALSE(got.empty());
    EXPECT_EQ(got.count({3, 7}), 1u) << "left lobe";
    EXPECT_EQ(got.count({11, 7}), 1u) << "right lobe";
    EXPECT_EQ(compare_polygon({bow}, w, got), 0);
}

TEST(Rasterize, DoublyWoundRingIsFilled) {
    const Ring sq = rect(2.3, 2.4, 9.7, 8.6);
    Ring twice = sq;
    twice.insert(twice.end(), sq.begin(), sq.end());
    const CellWindow w{0, 0, 12, 12};
    EXPECT_EQ(std::abs(winding_number(twice, {5.5, 5.5})), 2);
    EXPECT_EQ(polygon_cells({twice}, w), polygon_cells({sq}, w));
    EXPECT_EQ(polygon_cells({sq}, w).size(), 8u * 7u);
}

TEST(Rasterize, DegenerateRingsAreEmpty) {
    const CellWindow w{0, 0, 10, 10};
    EXPECT_TRUE(polygon_cells({}, w).empty());
    EXPECT_TRUE(polygon_cells(Rings{Ring{{1.2, 1.3}, {5.6, 7.8}}}, w).empty());
    // Collinear ring with exactly zero area.
    const Ring flat{{1.25, 1.25}, {3.5, 3.5}, {5.75, 5.75}};
    ASSERT_EQ(signed_area(flat), 0.0);
    EXPECT_TRUE(polygon_cells(Rings{flat}, w).empty());
    EXPECT_TRUE(polygon_cells({rect(1.2, 1.3, 8.7, 8.6)}, CellWindow{}).empty());
}

// --- 3. window independence ------------------------------------------------------------------

TEST(Rasterize, PolygonSubWindowMatchesFullWindow) {
    std::mt19937 rng(99);
    std::uniform_real_distribution<double> pos(10.0, 30.0);
    const CellWindow full{-5, -5, 45, 45};
    for (int iter = 0; iter < 30; ++iter) {
        SCOPED_TRACE(iter);
        const XY c{pos(rng), pos(rng)};
        const Ring outer = random_star(rng, c, 5 + iter % 15, 2.0, 14.0);
        const double d = distance_to_rings(c, {outer});
        const Rings rings{outer, random_star(rng, c, 6, 0.2 * d, 0.9 * d)};
        const CellSet all = polygon_cells(rings, full);
        for (int k = 0; k < 20; ++k) {
            const CellWindow sub = random_subwindow(rng, full);
            EXPECT_EQ(polygon_cells(rings, sub), restrict_to(all, sub));
        }
        // Windows entirely beyond the geometry see nothing.
        EXPECT_TRUE(polygon_cells(rings, CellWindow{50, 50, 60, 60}).empty());
        EXPECT_TRUE(polygon_cells(rings, CellWindow{-30, -30, -10, -10}).empty());
    }
}

TEST(Rasterize, CapsuleSubWindowMatchesFullWindow) {
    std::mt19937 rng(4242);
    std::uniform_real_distribution<double> pos(2.0, 38.0);
    std::uniform_real_distribution<double> rad(0.0, 7.0);
    const CellWindow full{-10, -10, 50, 50};
    for (int iter = 0; iter < 40; ++iter) {
        SCOPED_TRACE(iter);
        const XY a{pos(rng), pos(rng)};
        const XY b = iter % 10 == 0 ? a : XY{pos(rng), pos(rng)};
        const double radius = rad(rng);
        const CellSet all = capsule_cells(a, b, radius, full);
        for (int k = 0; k < 20; ++k) {
            const CellWindow sub = random_subwindow(rng, full);
            EXPECT_EQ(capsule_cells(a, b, radius, sub), restrict_to(all, sub));
        }
    }
}

TEST(Rasterize, SupercoverSubWindowMatchesFullWindow) {
    std::mt19937 rng(31337);
    std::uniform_real_distribution<double> pos(-3.0, 43.0);
    const CellWindow full{-5, -5, 45, 45};
    for (int iter = 0; iter < 40; ++iter) {
        SCOPED_TRACE(iter);
        const XY a{pos(rng), pos(rng)};
        const XY b{pos(rng), pos(rng)};
        const CellSet all = supercover_cells(a, b, full);
        for (int k = 0; k < 20; ++k) {
            const CellWindow sub = random_subwindow(rng, full);
            EXPECT_EQ(supercover_cells(a, b, sub), restrict_to(all, sub));
            EXPECT_EQ(supercover_cells(b, a, sub), restrict_to(all, sub));
        }
    }
}

// --- 4. capsules -----------------------------------------------------------------------------

TEST(Rasterize, CapsuleMatchesBruteForceDistance) {
    std::mt19937 rng(123456);
    std::uniform_real_distribution<double> pos(3.0, 37.0);
    std::uniform_real_distribution<double> rad(0.05, 8.0);
    const CellWindow w{-8, -8, 48, 48};
    for (int iter = 0; iter < 300; ++iter) {
        SCOPED_TRACE(iter);
        const XY a{pos(rng), pos(rng)};
        XY b{pos(rng), pos(rng)};
        switch (iter % 6) {
            case 0: b = a; break;        // disk
            case 1: b.y = a.y; break;    // horizontal
            case 2: b.x = a.x; break;    // vertical
            case 3: b = {a.x + 1e-7, a.y - 3e-8}; break;  // nearly degenerate
            default: break;
        }
        const double radius = iter % 25 == 24 ? 0.0 : rad(rng);
        const CellSet got = capsule_cells(a, b, radius, w);
        EXPECT_EQ(compare_to_brute_force(
                      got, w, [&](XY p) { return point_segment_distance(p, a, b) <= radius; },
                      [&](XY p) { return std::abs(point_segment_distance(p, a, b) - radius); }),
                  0);
        if (radius > 1.0) {
            EXPECT_FALSE(got.empty());
        }
    }
}

TEST(Rasterize, CapsuleRadiusZero) {
    const CellWindow w{0, 0, 20, 20};
    // Off-centre geometry with radius 0 covers no centre.
    EXPECT_TRUE(capsule_cells({3.3, 4.7}, {15.1, 12.9}, 0.0, w).empty());
    EXPECT_TRUE(capsule_cells({3.3, 4.7}, {3.3, 4.7}, 0.0, w).empty());
    // A horizontal segment running exactly through centres (exact binary values) covers them.
    CellSet row;
    for (int c = 0; c <= 10; ++c) row.insert({c, 3});
    EXPECT_EQ(capsule_cells({0.5, 3.5}, {10.5, 3.5}, 0.0, w), row);
    // A vertical one likewise.
    CellSet column;
    for (int r = 2; r <= 9; ++r) column.insert({7, r});
    EXPECT_EQ(capsule_cells({7.5, 9.5}, {7.5, 2.5}, 0.0, w), column);
    // A point on a centre is that cell.
    EXPECT_EQ(capsule_cells({4.5, 6.5}, {4.5, 6.5}, 0.0, w), (CellSet{{4, 6}}));
}

TEST(Rasterize, CapsuleDiskExactCounts) {
    const CellWindow w{-10, -10, 10, 10};
    // Disk of radius 1.2 around a corner point (0,0): the four centres at distance 0.707.
    EXPECT_EQ(capsule_cells({0.0, 0.0}, {0.0, 0.0}, 1.2, w),
              (CellSet{{-1, -1}, {0, -1}, {-1, 0}, {0, 0}}));
    // Radius 0.1 around a centre: that one cell.
    EXPECT_EQ(capsule_cells({2.5, -3.5}, {2.5, -3.5}, 0.1, w), (CellSet{{2, -4}}));
    // Radius 1.05 around a centre: the plus-shaped five cells.
    EXPECT_EQ(capsule_cells({2.5, 2.5}, {2.5, 2.5}, 1.05, w),
              (CellSet{{2, 2}, {1, 2}, {3, 2}, {2, 1}, {2, 3}}));
}

// --- 5. supercover ---------------------------------------------------------------------------

TEST(Rasterize, SupercoverCoversTouchesAndConnects) {
    std::mt19937 rng(8675309);
    std::uniform_real_distribution<double> pos(-2.0, 42.0);
    const CellWindow w{-6, -6, 46, 46};
    for (int iter = 0; iter < 200; ++iter) {
        SCOPED_TRACE(iter);
        const XY a{pos(rng), pos(rng)};
        XY b{pos(rng), pos(rng)};
        switch (iter % 8) {
            case 0: b = a; break;
            case 1: b.y = a.y; break;
            case 2: b.x = a.x; break;
            case 3: b = {a.x + (b.x - a.x) * 0.05, a.y + (b.y - a.y) * 0.05}; break;  // short
            default: break;
        }
        const CellSet got = supercover_cells(a, b, w);
        ASSERT_FALSE(got.empty());

        // Dense sampling: every sample's cell is emitted.
        int missing = 0;
        constexpr int kSamples = 10000;
        for (int i = 0; i <= kSamples; ++i) {
            const double t = static_cast<double>(i) / kSamples;
            const XY p{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
            if (got.count({static_cast<int>(std::floor(p.x)), static_cast<int>(std::floor(p.y))}) ==
                0)
                ++missing;
        }
        EXPECT_EQ(missing, 0);

        // Exact: every cell whose (slightly shrunk) square the segment crosses is emitted, and
        // every emitted cell's square comes within 1e-6 of the segment.
        for (int r = w.r0; r < w.r1; ++r)
            for (int c = w.c0; c < w.c1; ++c) {
                const bool emitted = got.count({c, r}) != 0;
                if (segment_meets_box(a, b, c + 1e-9, r + 1e-9, c + 1 - 1e-9, r + 1 - 1e-9)) {
                    EXPECT_TRUE(emitted) << describe({c, r}) << " touched but not emitted";
                }
                if (emitted) {
                    EXPECT_TRUE(segment_meets_box(a, b, c - 1e-6, r - 1e-6, c + 1 + 1e-6,
                                                  r + 1 + 1e-6))
                        << describe({c, r}) << " emitted but not touched";
                    EXPECT_LE(point_segment_distance(centre(c, r), a, b),
                              std::sqrt(2.0) / 2 + 1e-6);
                }
            }

        EXPECT_TRUE(four_connected(got));
        // Order of the end points does not matter.
        EXPECT_EQ(supercover_cells(b, a, w), got);
    }
}

TEST(Rasterize, SupercoverSimpleCases) {
    const CellWindow w{-5, -5, 10, 10};
    // A point: its cell.
    EXPECT_EQ(supercover_cells({2.3, 4.6}, {2.3, 4.6}, w), (CellSet{{2, 4}}));
    // Horizontal segment inside one row.
    EXPECT_EQ(supercover_cells({0.2, 1.5}, {3.7, 1.5}, w),
              (CellSet{{0, 1}, {1, 1}, {2, 1}, {3, 1}}));
    // Vertical segment inside one column, negative coordinates.
    EXPECT_EQ(supercover_cells({-1.5, -2.7}, {-1.5, 0.3}, w),
              (CellSet{{-2, -3}, {-2, -2}, {-2, -1}, {-2, 0}}));
    // Diagonal: a 4-connected staircase.
    const CellSet diag = supercover_cells({0.1, 0.3}, {2.9, 2.6}, w);
    EXPECT_TRUE(four_connected(diag));
    EXPECT_TRUE(diag.count({0, 0}) && diag.count({2, 2}));
}

// --- 6. duplicates ---------------------------------------------------------------------------

TEST(Rasterize, SinglePolygonCallNeverEmitsACellTwice) {
    std::mt19937 rng(2718);
    std::uniform_real_distribution<double> pos(0.3, 29.7);
    const CellWindow w{-2, -2, 32, 32};
    for (int iter = 0; iter < 100; ++iter) {
        SCOPED_TRACE(iter);
        // Several overlapping, self-crossing rings in one call.
        Rings rings;
        const int nrings = 1 + iter % 4;
        for (int k = 0; k < nrings; ++k) {
            Ring ring;
            for (int i = 0; i < 3 + (iter + k) % 9; ++i) ring.push_back({pos(rng), pos(rng)});
            rings.push_back(ring);
        }
        Collector col{w, {}, 0};
        fill_polygon(rings, w, col.sink());
        EXPECT_FALSE(col.has_duplicates());
        EXPECT_EQ(col.bad_spans, 0);
        EXPECT_EQ(compare_polygon(rings, w, col.set()), 0);
    }
    // Calling twice is allowed to emit the same cells again (spans overlap across calls).
    const Rings sq{rect(1.2, 1.3, 6.8, 6.9)};
    Collector col{w, {}, 0};
    fill_polygon(sq, w, col.sink());
    const std::size_t once = col.cells.size();
    fill_polygon(sq, w, col.sink());
    EXPECT_EQ(col.cells.size(), 2 * once);
    EXPECT_EQ(col.set().size(), once);
    EXPECT_EQ(once, 6u * 6u);
}

// --- 7. signed area and windows --------------------------------------------------------------

TEST(Rasterize, SignedAreaSign) {
    const Ring ccw_sq{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    EXPECT_DOUBLE_EQ(signed_area(ccw_sq), 1.0);
    EXPECT_DOUBLE_EQ(signed_area(reversed(ccw_sq)), -1.0);
    const Ring big = rect(-2.5, 1.0, 3.5, 5.0);  // counter-clockwise, 6 x 4
    EXPECT_DOUBLE_EQ(signed_area(big), 24.0);
    EXPECT_DOUBLE_EQ(signed_area(reversed(big)), -24.0);
    EXPECT_DOUBLE_EQ(signed_area(Ring{}), 0.0);
    EXPECT_DOUBLE_EQ(signed_area(Ring{{1, 1}, {2, 2}}), 0.0);
    // Winding number sign follows the orientation.
    EXPECT_EQ(winding_number(ccw_sq, {0.5, 0.5}), 1);
    EXPECT_EQ(winding_number(reversed(ccw_sq), {0.5, 0.5}), -1);
    EXPECT_EQ(winding_number(ccw_sq, {1.5, 0.5}), 0);
}

TEST(Rasterize, CellWindowOperations) {
    const CellWindow a{0, 0, 10, 8};
    const CellWindow b{5, -3, 15, 4};
    EXPECT_FALSE(a.empty());
    EXPECT_TRUE(CellWindow{}.empty());
    EXPECT_TRUE((CellWindow{3, 3, 3, 5}.empty()));
    EXPECT_TRUE((CellWindow{3, 3, 5, 3}.empty()));
    EXPECT_TRUE((CellWindow{5, 3, 3, 6}.empty()));

    const CellWindow i = a.intersect(b);
    EXPECT_EQ(i.c0, 5);
    EXPECT_EQ(i.r0, 0);
    EXPECT_EQ(i.c1, 10);
    EXPECT_EQ(i.r1, 4);
    const CellWindow i2 = b.intersect(a);
    EXPECT_EQ(std::tie(i2.c0, i2.r0, i2.c1, i2.r1), std::tie(i.c0, i.r0, i.c1, i.r1));

    // Disjoint and merely touching windows intersect to empty.
    EXPECT_TRUE(a.intersect(CellWindow{10, 0, 20, 8}).empty());
    EXPECT_TRUE(a.intersect(CellWindow{20, 20, 30, 30}).empty());
    EXPECT_TRUE(a.intersect(CellWindow{}).empty());

    const CellWindow u = a.unite(b);
    EXPECT_EQ(u.c0, 0);
    EXPECT_EQ(u.r0, -3);
    EXPECT_EQ(u.c1, 15);
    EXPECT_EQ(u.r1, 8);
    // Uniting with an empty window (wherever it is) gives the other one.
    const CellWindow far_empty{100, 100, 100, 200};
    const CellWindow ue = a.unite(far_empty);
    EXPECT_EQ(std::tie(ue.c0, ue.r0, ue.c1, ue.r1), std::tie(a.c0, a.r0, a.c1, a.r1));
    const CellWindow eu = far_empty.unite(a);
    EXPECT_EQ(std::tie(eu.c0, eu.r0, eu.c1, eu.r1), std::tie(a.c0, a.r0, a.c1, a.r1));
    EXPECT_TRUE(CellWindow{}.unite(CellWindow{}).empty());
}

namespace {

TEST(Rasterize, OverlappingHolesCutOutTheirUnion) {
    const Ring outer = rect(1.1, 1.2, 20.9, 20.8);
    const Ring hole_a = rect(4.2, 4.3, 12.7, 12.6);
    const Ring hole_b = reversed(rect(8.1, 8.2, 16.6, 16.7));  // either orientation
    const CellWindow w{0, 0, 22, 22};
    Collector col{w, {}, 0};
    fill_polygon({outer, hole_a, hole_b}, w, col.sink());
    const CellSet got = col.set();
    EXPECT_EQ(got.count({10, 10}), 0u);  // in both holes
    EXPECT_EQ(got.count({5, 5}), 0u);    // in hole a only
    EXPECT_EQ(got.count({15, 15}), 0u);  // in hole b only
    EXPECT_EQ(got.count({2, 2}), 1u);
    EXPECT_EQ(got.count({15, 5}), 1u);
    EXPECT_EQ(compare_polygon({outer, hole_a, hole_b}, w, got), 0);
}

TEST(Rasterize, DegenerateOuterRingFillsNothing) {
    const CellWindow w{0, 0, 20, 20};
    Collector col{w, {}, 0};
    fill_polygon({Ring{{1.1, 1.1}, {9.9, 9.9}}, rect(3.2, 3.3, 7.7, 7.6)}, w, col.sink());
    EXPECT_TRUE(col.cells.empty());
}

}  // namespace
