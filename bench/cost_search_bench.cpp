// offroad-cost-search-bench: cost_search (search/cost_search.hpp) at planning size — an 87 M-cell
// map (5150 x 16900 cells at 0.5 m, Swellendam's size) of open ground with forest, scrub and
// wetland blobs and small obstacles, inflated by 1.2 m; 1-3 km queries by the car4x4 profile's
// travel time, optionally with random hills as a DEM (grade). For each heuristic block size
// (and "octile": one block, so the coarse bound is 0) it prints the median and p95 query time
// and expansions, and checks that every block size finds the same optimal cost (exit 1 if not).
//   offroad-cost-search-bench [QUERIES] [--dem]

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "offroad/common/stats.hpp"
#include "offroad/map/intermediate_map.hpp"
#include "offroad/search/cost_search.hpp"
#include "offroad/search/occupancy.hpp"
#include "offroad/terrain/profile.hpp"
#include "offroad/terrain/terrain.hpp"
#include "offroad/terrain/travel_cost.hpp"

namespace {

using offroad::map::CellClass;
using offroad::map::IntermediateMap;
using offroad::search::Cell;
using offroad::search::OccupancyGrid;

constexpr int kW = 5150;
constexpr int kH = 16900;
constexpr double kCell = 0.5;

void disc(IntermediateMap& m, int cx, int cy, int r, CellClass c) {
    for (int y = std::max(0, cy - r); y <= std::min(kH - 1, cy + r); ++y)
        for (int x = std::max(0, cx - r); x <= std::min(kW - 1, cx + r); ++x)
            if ((x - cx) * (x - cx) + (y - cy) * (y - cy) <= r * r)
                m.mutable_cells()[m.index(x, y)] = static_cast<std::uint8_t>(c);
}

IntermediateMap make_map(std::mt19937& rng) {
    offroad::geo::GridSpec spec;
    spec.width = kW;
    spec.height = kH;
    spec.cell_size_m = kCell;
    IntermediateMap m(spec);
    std::fill(m.mutable_cells().begin(), m.mutable_cells().end(), std::uint8_t{0});
    std::uniform_int_distribution<int> x(0, kW - 1);
    std::uniform_int_distribution<int> y(0, kH - 1);
    std::uniform_int_distribution<int> big(40, 200);  // 20-100 m
    for (int i = 0; i < 900; ++i) disc(m, x(rng), y(rng), big(rng), CellClass::forest);
    for (int i = 0; i < 300; ++i) disc(m, x(rng), y(rng), big(rng), CellClass::scrub);
    for (int i = 0; i < 120; ++i) disc(m, x(rng), y(rng), big(rng), CellClass::wetland);
    std::uniform_int_distribution<int> small(1, 5);
    for (int i = 0; i < 400000; ++i) disc(m, x(rng), y(rng), small(rng), CellClass::obstacle);
    return m;
}

/// Random hills over the map, 30 m pixels.
offroad::terrain::Terrain make_dem(std::mt19937& rng) {
    const int w = static_cast<int>(kW * kCell / 30.0) + 2;
    const int h = static_cast<int>(kH * kCell / 30.0) + 2;
    std::vector<float> z(static_cast<std::size_t>(w) * h, 0.0F);
    std::uniform_real_distribution<double> px(0.0, w);
    std::uniform_real_distribution<double> py(0.0, h);
    std::uniform_real_distribution<double> amp(10.0, 80.0);
    std::uniform_real_distribution<double> sig(3.0, 12.0);
    for (int k = 0; k < 150; ++k) {
        const double cx = px(rng), cy = py(rng), a = amp(rng), s = sig(rng);
        for (int r = 0; r < h; ++r)
            for (int c = 0; c < w; ++c)
                z[static_cast<std::size_t>(r) * w + c] += static_cast<float>(
                    a * std::exp(-((c - cx) * (c - cx) + (r - cy) * (r - cy)) / (2 * s * s)));
    }
    return offroad::terrain::Terrain::from_elevation(std::move(z), w, h, -30.0, 30.0, 30.0);
}

double pct(std::vector<double> v, double q) {
    std::sort(v.begin(), v.end());
    return v[static_cast<std::size_t>(std::lround(q * (v.size() - 1)))];
}

}  // namespace

int main(int argc, char** argv) {
    const int queries = argc > 1 && argv[1][0] != '-' ? std::atoi(argv[1]) : 30;
    bool dem = false;
    for (int i = 1; i < argc; ++i) dem = dem || std::strcmp(argv[i], "--dem") == 0;
    std::mt19937 rng(11);
    offroad::common::Stopwatch sw;
    IntermediateMap m = make_map(rng);
    const OccupancyGrid g = OccupancyGrid::from_map(m, 1.2);
    std::printf("map %d x %d at %.1f m, grid %.1f s\n", kW, kH, kCell, sw.elapsed_s());
    const offroad::terrain::Terrain terrain = make_dem(rng);
    const offroad::terrain::TravelCost cost(offroad::terrain::default_profile(),
                                            offroad::terrain::Objective::time,
                                            dem ? &terrain : nullptr);
    std::vector<std::pair<Cell, Cell>> pairs;
    std::uniform_int_distribution<int> ux(0, kW - 1);
    std::uniform_int_distribution<int> uy(0, kH - 1);
    while (static_cast<int>(pairs.size()) < queries) {
        const Cell a{ux(rng), uy(rng)};
        const Cell b{ux(rng), uy(rng)};
        const double d = std::hypot(a.x - b.x, a.y - b.y) * kCell;
        if (g.free(a.x, a.y) && g.free(b.x, b.y) && d >= 1000.0 && d <= 3000.0)
            pairs.push_back({a, b});
    }
    std::vector<double> reference;
    int mismatches = 0;
    for (const int block : {8, 16, 32, 1 << 20}) {
        sw.restart();
        const offroad::search::CostField field(g, m, std::min(block, kH));
        const double field_s = sw.elapsed_s();
        offroad::search::SearchWorkspace ws;
        std::vector<double> secs;
        std::vector<double> exps;
        for (std::size_t i = 0; i < pairs.size(); ++i) {
            sw.restart();
            const auto r =
                offroad::search::cost_search(g, field, cost, pairs[i].first, pairs[i].second, ws);
            secs.push_back(sw.elapsed_s());
            exps.push_back(static_cast<double>(r.expanded));
            const double c = r.status == offroad::search::SearchStatus::found ? r.cost : -1.0;
            if (reference.size() <= i) reference.push_back(c);
            if (std::abs(reference[i] - c) > 1e-6 * std::abs(c)) ++mismatches;
        }
        std::printf(
            "%s block %-8s field %.2f s: median %.3f s, p95 %.3f s, max %.3f s; expanded "
            "median %.0f, p95 %.0f; workspace %.0f MB\n",
            dem ? "dem" : "flat", block > kH ? "octile" : std::to_string(block).c_str(), field_s,
            pct(secs, 0.5), pct(secs, 0.95), pct(secs, 1.0), pct(exps, 0.5), pct(exps, 0.95),
            ws.memory_bytes() / 1e6);
    }
    std::printf("mismatched costs: %d\n", mismatches);
    return mismatches == 0 ? 0 : 1;
}
