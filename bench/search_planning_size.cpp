// offroad-search-bench: the planning-size grid search benchmark (was the three DISABLED_
// SearchBenchmark tests of tests/core/test_search.cpp). An 87 M-cell intermediate map
// (5150 x 16900 at 0.5 m), inflated by the clearance, then JPS and A* on 1-5 km queries; prints
// the figures. Two obstacle layouts: "trees" (discs of radius 1-5 cells, 3.5 % of the cells,
// plus building rectangles of 8-80 cells, 1.5 %) and "noise" (5 % single random cells plus the
// same rectangles).
//   offroad-search-bench [trees|noise|noise-plain|all]   (default all; noise-plain: clearance 0)
// Exit status 1 when JPS and A* both find a route but of different lengths, 2 on a bad argument.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numbers>
#include <random>
#include <string>

#include "offroad/common/stats.hpp"
#include "offroad/map/intermediate_map.hpp"
#include "offroad/search/grid_search.hpp"
#include "offroad/search/occupancy.hpp"

namespace {

using offroad::map::CellClass;
using offroad::map::IntermediateMap;
using offroad::search::Cell;
using offroad::search::OccupancyGrid;
using offroad::search::SearchLimits;
using offroad::search::SearchResult;
using offroad::search::SearchStatus;
using offroad::search::SearchWorkspace;

Cell random_free_cell(const OccupancyGrid& g, std::mt19937& rng) {
    std::uniform_int_distribution<int> dx(0, g.width() - 1);
    std::uniform_int_distribution<int> dy(0, g.height() - 1);
    for (;;) {
        const Cell c{dx(rng), dy(rng)};
        if (g.free(c.x, c.y)) return c;
    }
}

/// The benchmark map: trees (discs) or noise (single cells), then building rectangles.
IntermediateMap make_map(bool noise, std::mt19937& rng) {
    offroad::geo::GridSpec spec;
    spec.width = 5150;
    spec.height = 16900;
    spec.cell_size_m = 0.5;
    IntermediateMap m(spec);
    auto cells = m.mutable_cells();
    std::fill(cells.begin(), cells.end(), static_cast<std::uint8_t>(CellClass::free));
    const auto paint = [&](int x, int y, CellClass c) {
        if (m.contains(x, y)) cells[m.index(x, y)] = static_cast<std::uint8_t>(c);
    };
    const std::size_t total = m.grid().cell_count();
    std::size_t painted = 0;
    if (noise) {
        std::bernoulli_distribution tree(0.05);
        for (auto& c : cells)
            if (tree(rng)) c = static_cast<std::uint8_t>(CellClass::tree);
    } else {
        while (painted < total * 35 / 1000) {
            const int cx = std::uniform_int_distribution<int>(0, spec.width - 1)(rng);
            const int cy = std::uniform_int_distribution<int>(0, spec.height - 1)(rng);
            const int r = std::uniform_int_distribution<int>(1, 5)(rng);
            for (int dy = -r; dy <= r; ++dy)
                for (int dx = -r; dx <= r; ++dx)
                    if (dx * dx + dy * dy <= r * r) {
                        paint(cx + dx, cy + dy, CellClass::tree);
                        ++painted;
                    }
        }
    }
    painted = 0;
    while (painted < total * 15 / 1000) {
        const int w = std::uniform_int_distribution<int>(8, 80)(rng);
        const int h = std::uniform_int_distribution<int>(8, 80)(rng);
        const int x0 = std::uniform_int_distribution<int>(0, spec.width - w)(rng);
        const int y0 = std::uniform_int_distribution<int>(0, spec.height - h)(rng);
        for (int y = y0; y < y0 + h; ++y)
            for (int x = x0; x < x0 + w; ++x) paint(x, y, CellClass::obstacle);
        painted += static_cast<std::size_t>(w * h);
    }
    return m;
}

/// JPS and A* on 1-5 km queries; returns the number of queries whose lengths disagree.
int run_queries(const char* label, const OccupancyGrid& g, double cell_m, std::mt19937& rng) {
    SearchLimits limits;
    limits.time_limit_s = 60.0;
    int mismatches = 0;
    for (const double km : {1.0, 2.0, 3.5, 5.0, 5.0}) {
        const double cells_away = km * 1000.0 / cell_m;
        Cell s{};
        Cell t{};
        for (;;) {
            s = random_free_cell(g, rng);
            const double a =
                std::uniform_real_distribution<double>(0.0, 2.0 * std::numbers::pi)(rng);
            t = {static_cast<int>(s.x + cells_away * std::cos(a)),
                 static_cast<int>(s.y + cells_away * std::sin(a))};
            if (g.free(t.x, t.y)) break;
        }
        SearchWorkspace jws;
        const SearchResult j = offroad::search::jps(g, s, t, jws, limits);
        SearchWorkspace aws;
        const SearchResult a = offroad::search::astar(g, s, t, aws, limits);
        std::printf(
            "[%s] %.1f km (%d,%d)->(%d,%d) octile %.0f: JPS %s %.1f cells, %zu expanded, %.3f s, "
            "workspace %.1f MB | A* %s %.1f cells, %zu expanded, %.2f s, workspace %.1f MB | "
            "peak RSS %.1f MB\n",
            label, km, s.x, s.y, t.x, t.y, offroad::search::octile_distance(s, t),
            std::string(offroad::search::to_string(j.status)).c_str(), j.length_cells, j.expanded,
            j.seconds, static_cast<double>(jws.memory_bytes()) / 1048576.0,
            std::string(offroad::search::to_string(a.status)).c_str(), a.length_cells, a.expanded,
            a.seconds, static_cast<double>(aws.memory_bytes()) / 1048576.0,
            offroad::common::peak_rss_mb());
        if (j.status == SearchStatus::found && a.status == SearchStatus::found &&
            std::abs(j.length_cells - a.length_cells) > 1e-6) {
            std::printf("[%s] MISMATCH: JPS %.9f cells, A* %.9f cells\n", label, j.length_cells,
                        a.length_cells);
            ++mismatches;
        }
    }
    return mismatches;
}

/// One layout at one clearance; returns the number of mismatching queries.
int planning_size_benchmark(bool noise, double clearance_m) {
    using offroad::common::peak_rss_mb;
    const char* label = noise ? "noise" : "trees";
    std::mt19937 rng(2024);
    offroad::common::Stopwatch sw;
    const IntermediateMap m = make_map(noise, rng);
    const double build_s = sw.elapsed_s();
    const std::size_t total = m.grid().cell_count();
    std::size_t blocked_raw = 0;
    for (const auto c : m.cells()) blocked_raw += offroad::map::is_traversable(c) ? 0 : 1;
    const double rss0 = peak_rss_mb();
    sw.restart();
    const OccupancyGrid g = OccupancyGrid::from_map(m, clearance_m);
    const double inflate_s = sw.elapsed_s();
    const double rss1 = peak_rss_mb();
    std::printf(
        "[%s] map %d x %d = %.1f M cells, map memory %.1f MB, built in %.2f s; not traversable "
        "%.2f %%\n",
        label, m.grid().width, m.grid().height, static_cast<double>(total) / 1e6,
        static_cast<double>(m.memory_bytes()) / 1048576.0, build_s,
        100.0 * static_cast<double>(blocked_raw) / static_cast<double>(total));
    std::printf(
        "[%s] OccupancyGrid %zu bytes (%.1f MB); from_map clearance %.1f m: %.2f s, blocked %.2f "
        "%%; peak RSS %.1f -> %.1f MB\n",
        label, g.memory_bytes(), static_cast<double>(g.memory_bytes()) / 1048576.0, clearance_m,
        inflate_s, 100.0 * static_cast<double>(g.blocked_count()) / static_cast<double>(total),
        rss0, rss1);
    return run_queries(label, g, m.grid().cell_size_m, rng);
}

}  // namespace

int main(int argc, char** argv) {
    const std::string which = argc > 1 ? argv[1] : "all";
    if (argc > 2 ||
        (which != "all" && which != "trees" && which != "noise" && which != "noise-plain")) {
        std::fprintf(stderr, "usage: offroad-search-bench [trees|noise|noise-plain|all]\n");
        return 2;
    }
    int mismatches = 0;
    if (which == "all" || which == "trees") mismatches += planning_size_benchmark(false, 1.2);
    if (which == "all" || which == "noise") mismatches += planning_size_benchmark(true, 1.2);
    if (which == "all" || which == "noise-plain") mismatches += planning_size_benchmark(true, 0.0);
    return mismatches == 0 ? 0 : 1;
}
