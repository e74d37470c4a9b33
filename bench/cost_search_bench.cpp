// offroad-cost-search-bench: the non-uniform leg searches (search/cost_search.hpp) at planning
// size — an 87 M-cell map (5150 x 16900 cells at 0.5 m, Swellendam's size) of open ground with
// forest, scrub and wetland blobs and small obstacles, inflated by 1.2 m; 1-3 km queries by the
// car4x4 profile's travel time, optionally with random hills as a DEM (grade).
// First the exact cost_search (block 16) with a time limit of --exact-s seconds (0: skipped) as
// the reference; then corridor_cost_search for several radii and epsilons: median and p95 query
// time and expansions, fallbacks to the shortest path, and the cost ratio to the exact optimum on
// the queries the exact search finished (exit 1 when a ratio is below 1 - 1e-9: a bug); last
// guided_cost_search (the planner's default) the same way, with the stage counts.
// --all-blocks adds the old comparison of the exact search's block sizes (8, 16, 32, 64),
// which must agree on every cost (exit 1 if not).
//   offroad-cost-search-bench [QUERIES] [--dem] [--exact-s S] [--all-blocks]
// (BENCH_DEBUG=1 in the environment prints every corridor query: radius, fallback, expansions.)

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

using Pairs = std::vector<std::pair<Cell, Cell>>;

struct Setup {
    const IntermediateMap& m;
    const OccupancyGrid& g;
    const offroad::terrain::TravelCost& cost;
    const Pairs& pairs;
    bool dem;
};

/// The exact search with each block size; the costs must agree. Returns the mismatches.
int compare_blocks(const Setup& st, double limit_s) {
    std::vector<double> reference;
    int mismatches = 0;
    offroad::common::Stopwatch sw;
    offroad::search::SearchLimits limits;
    limits.time_limit_s = limit_s;
    for (const int block : {8, 16, 32, 64}) {
        sw.restart();
        const offroad::search::CostField field(st.g, st.m, block);
        const double field_s = sw.elapsed_s();
        offroad::search::SearchWorkspace ws;
        std::vector<double> secs;
        std::vector<double> exps;
        for (std::size_t i = 0; i < st.pairs.size(); ++i) {
            sw.restart();
            const auto r = offroad::search::cost_search(st.g, field, st.cost, st.pairs[i].first,
                                                        st.pairs[i].second, ws, limits);
            secs.push_back(sw.elapsed_s());
            exps.push_back(static_cast<double>(r.expanded));
            const double c = r.status == offroad::search::SearchStatus::found ? r.cost : -1.0;
            if (reference.size() <= i) reference.push_back(c);
            if (c >= 0.0 && reference[i] >= 0.0 && std::abs(reference[i] - c) > 1e-6 * c)
                ++mismatches;
        }
        std::printf(
            "%s exact block %-8s field %.2f s: median %.3f s, p95 %.3f s, max %.3f s; "
            "expanded median %.0f, p95 %.0f; workspace %.0f MB\n",
            st.dem ? "dem" : "flat", std::to_string(block).c_str(), field_s, pct(secs, 0.5),
            pct(secs, 0.95), pct(secs, 1.0), pct(exps, 0.5), pct(exps, 0.95),
            ws.memory_bytes() / 1e6);
    }
    return mismatches;
}

}  // namespace

int main(int argc, char** argv) {
    const int queries = argc > 1 && argv[1][0] != '-' ? std::atoi(argv[1]) : 30;
    bool dem = false;
    bool all_blocks = false;
    double exact_s = 10.0;
    for (int i = 1; i < argc; ++i) {
        dem = dem || std::strcmp(argv[i], "--dem") == 0;
        all_blocks = all_blocks || std::strcmp(argv[i], "--all-blocks") == 0;
        if (std::strcmp(argv[i], "--exact-s") == 0 && i + 1 < argc) exact_s = std::atof(argv[++i]);
    }
    std::mt19937 rng(11);
    offroad::common::Stopwatch sw;
    IntermediateMap m = make_map(rng);
    const OccupancyGrid g = OccupancyGrid::from_map(m, 1.2);
    std::size_t blocked = 0;
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) blocked += g.blocked(x, y) ? 1 : 0;
    std::printf("map %d x %d at %.1f m (%.0f %% blocked after inflation), grid %.1f s\n", kW, kH,
                kCell, 100.0 * static_cast<double>(blocked) / (static_cast<double>(kW) * kH),
                sw.elapsed_s());
    const offroad::terrain::Terrain terrain = make_dem(rng);
    const offroad::terrain::TravelCost cost(offroad::terrain::default_profile(),
                                            offroad::terrain::Objective::time,
                                            dem ? &terrain : nullptr);
    Pairs pairs;
    std::uniform_int_distribution<int> ux(0, kW - 1);
    std::uniform_int_distribution<int> uy(0, kH - 1);
    while (static_cast<int>(pairs.size()) < queries) {
        const Cell a{ux(rng), uy(rng)};
        const Cell b{ux(rng), uy(rng)};
        const double d = std::hypot(a.x - b.x, a.y - b.y) * kCell;
        if (g.free(a.x, a.y) && g.free(b.x, b.y) && d >= 1000.0 && d <= 3000.0)
            pairs.push_back({a, b});
    }
    const Setup st{m, g, cost, pairs, dem};
    int bad = all_blocks ? compare_blocks(st, exact_s > 0.0 ? exact_s : 10.0) : 0;
    sw.restart();
    const offroad::search::CostField field(g, m, 16);
    std::printf("field (block 16) %.2f s\n", sw.elapsed_s());
    std::vector<double> exact(pairs.size(), -1.0);
    if (exact_s > 0.0) {
        offroad::search::SearchWorkspace ws;
        offroad::search::SearchLimits limits;
        limits.time_limit_s = exact_s;
        std::vector<double> secs;
        int done = 0;
        for (std::size_t i = 0; i < pairs.size(); ++i) {
            sw.restart();
            const auto r = offroad::search::cost_search(g, field, cost, pairs[i].first,
                                                        pairs[i].second, ws, limits);
            secs.push_back(sw.elapsed_s());
            if (r.status == offroad::search::SearchStatus::found) {
                exact[i] = r.cost;
                ++done;
            }
        }
        std::printf("%s exact (limit %.1f s): finished %d of %zu, median %.3f s, p95 %.3f s\n",
                    dem ? "dem" : "flat", exact_s, done, pairs.size(), pct(secs, 0.5),
                    pct(secs, 0.95));
    }
    struct Mode {
        int radius;
        double eps;
    };
    for (const Mode mode : {Mode{4, 1.0}, Mode{2, 1.0}, Mode{8, 1.0}}) {
        offroad::search::CorridorOptions opt;
        opt.radius_blocks = mode.radius;
        opt.epsilon = mode.eps;
        offroad::search::SearchWorkspace ws;
        std::vector<double> secs;
        std::vector<double> exps;
        std::vector<double> ratios;
        int fallbacks = 0;
        int failed = 0;
        for (std::size_t i = 0; i < pairs.size(); ++i) {
            sw.restart();
            const auto r = offroad::search::corridor_cost_search(g, field, cost, pairs[i].first,
                                                                 pairs[i].second, ws, {}, opt);
            secs.push_back(sw.elapsed_s());
            exps.push_back(static_cast<double>(r.expanded));
            fallbacks += r.shortest_fallback ? 1 : 0;
            if (std::getenv("BENCH_DEBUG") != nullptr)
                std::printf("  q%zu radius %d fallback %d expanded %zu %.3f s\n", i,
                            r.corridor_radius_blocks, r.shortest_fallback ? 1 : 0, r.expanded,
                            secs.back());
            if (r.status != offroad::search::SearchStatus::found) {
                ++failed;
                continue;
            }
            if (exact[i] > 0.0) ratios.push_back(r.cost / exact[i]);
            if (exact[i] > 0.0 && r.cost < exact[i] * (1.0 - 1e-9)) ++bad;
        }
        std::printf(
            "%s corridor R %d eps %.1f: median %.3f s, p95 %.3f s, max %.3f s; expanded "
            "median %.0f, p95 %.0f; not found %d, fallbacks %d; cost / exact on %zu: "
            "median %.4f, max %.4f; workspace %.0f MB\n",
            dem ? "dem" : "flat", mode.radius, mode.eps, pct(secs, 0.5), pct(secs, 0.95),
            pct(secs, 1.0), pct(exps, 0.5), pct(exps, 0.95), failed, fallbacks, ratios.size(),
            ratios.empty() ? 0.0 : pct(ratios, 0.5), ratios.empty() ? 0.0 : pct(ratios, 1.0),
            ws.memory_bytes() / 1e6);
    }
    {  // the planner's default: guided_cost_search
        offroad::search::SearchWorkspace ws;
        std::vector<double> secs;
        std::vector<double> exps;
        std::vector<double> ratios;
        int stages[4] = {0, 0, 0, 0};
        int failed = 0;
        for (std::size_t i = 0; i < pairs.size(); ++i) {
            sw.restart();
            const auto r = offroad::search::guided_cost_search(g, field, cost, pairs[i].first,
                                                               pairs[i].second, ws);
            secs.push_back(sw.elapsed_s());
            exps.push_back(static_cast<double>(r.expanded));
            ++stages[std::clamp(r.stage, 0, 3)];
            if (r.status != offroad::search::SearchStatus::found) {
                ++failed;
                continue;
            }
            if (exact[i] > 0.0) ratios.push_back(r.cost / exact[i]);
            if (exact[i] > 0.0 && r.cost < exact[i] * (1.0 - 1e-9)) ++bad;
        }
        std::printf(
            "%s guided: median %.3f s, p95 %.3f s, max %.3f s; expanded median %.0f, p95 %.0f; "
            "not found %d, stages %d/%d/%d/%d; cost / exact on %zu: median %.4f, max %.4f; "
            "workspace %.0f MB, field %.1f MB\n",
            dem ? "dem" : "flat", pct(secs, 0.5), pct(secs, 0.95), pct(secs, 1.0), pct(exps, 0.5),
            pct(exps, 0.95), failed, stages[0], stages[1], stages[2], stages[3], ratios.size(),
            ratios.empty() ? 0.0 : pct(ratios, 0.5), ratios.empty() ? 0.0 : pct(ratios, 1.0),
            ws.memory_bytes() / 1e6, field.memory_bytes() / 1e6);
    }
    std::printf("errors (block costs differing, corridor below the optimum): %d\n", bad);
    return bad == 0 ? 0 : 1;
}
