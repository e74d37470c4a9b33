// Thread safety of the planner on one prepared map (issue 13 point 5): several threads planning on
// one Planner (and so one MapBuilder, its grids and networks) at once give exactly the sequential
// results, with mixed vehicles, objectives and parameters that need different cached structures;
// the cache keeps a bounded number of parameter sets. Run under the tsan preset too.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "offroad/common/diagnostics.hpp"
#include "offroad/geo/gdal_env.hpp"
#include "offroad/geo/raster.hpp"
#include "offroad/map/map_builder.hpp"
#include "offroad/planner/pair_sampler.hpp"
#include "offroad/planner/planner.hpp"
#include "offroad/search/occupancy.hpp"
#include "offroad/terrain/profile.hpp"

namespace {

using offroad::planner::Planner;
using offroad::planner::PlannerParams;
using offroad::planner::Pose;

const std::filesystem::path kDemo(OFFROAD_DEMO_DIR);

/// The demo map as offroad-plan loads it (test_support.cpp demo_map_args), at 0.5 m cells.
struct DemoMap {
    std::unique_ptr<offroad::geo::GeoRaster> raster;
    std::unique_ptr<offroad::map::MapBuilder> builder;
};

const DemoMap* demo_map() {
    static const std::unique_ptr<DemoMap> map = [] {
        offroad::geo::ensure_gdal();
        if (!std::filesystem::exists(kDemo / "base.tif")) return std::unique_ptr<DemoMap>();
        auto m = std::make_unique<DemoMap>();
        m->raster = std::make_unique<offroad::geo::GeoRaster>((kDemo / "base.tif").string());
        m->builder = std::make_unique<offroad::map::MapBuilder>(*m->raster, 0.5);
        offroad::common::Diagnostics d;
        for (const char* f : {"trails", "roads", "rivers", "water", "buildings", "trees"})
            m->builder->add_layer(
                {(kDemo / (std::string(f) + ".geojson")).string(), std::nullopt, std::nullopt}, d);
        m->builder->add_layer({(kDemo / "restricted.geojson").string(),
                               offroad::map::FeatureClass::restricted, std::nullopt},
                              d);
        m->builder->build();
        return m;
    }();
    return map.get();
}

#define REQUIRE_DEMO(var)            \
    const DemoMap* var = demo_map(); \
    if (var == nullptr) GTEST_SKIP() << "demo map not generated"

struct Query {
    Pose start;
    Pose goal;
    PlannerParams params;
};

/// Generous wall-clock limits (TSan runs ~10x slower): results must not depend on the clock.
PlannerParams base_params() {
    PlannerParams p;
    p.time_limit_s = 300.0;
    p.drivable_params.search_time_limit_s = 120.0;
    return p;
}

/// n seeded random queries in cells free at 1.4 m, options mixed by index: three vehicles (car,
/// tracked skid-steer 2.2 m wide, ATV: clearances 1.2, 1.4, 0.9 m) with their profiles, time and
/// length objectives, with and without trails, drivable or global only.
std::vector<Query> mixed_queries(const offroad::map::MapBuilder& b, std::size_t n) {
    const auto grid = offroad::search::OccupancyGrid::from_map(b.map(), 1.4);
    const auto pairs = offroad::planner::sample_pairs(grid, b.frame().grid(), n, 100.0, 13);
    EXPECT_EQ(pairs.size(), n);
    std::vector<Query> out;
    for (std::size_t i = 0; i < pairs.size(); ++i) {
        Query q{{pairs[i].start_m, pairs[i].start_bearing_deg},
                {pairs[i].goal_m, pairs[i].goal_bearing_deg},
                base_params()};
        auto& v = q.params.drivable_params.vehicle;
        static constexpr std::array<const char*, 3> kProfiles{"car4x4", "tracked", "atv"};
        q.params.profile = offroad::terrain::preset(kProfiles[i % 3]);
        if (i % 3 == 1) {
            v.model = offroad::kinematics::VehicleModel::skid;
            v.width_m = 2.2;
        } else if (i % 3 == 2) {
            v.wheelbase_m = 1.3;
            v.width_m = 1.2;
        }
        q.params.clearance_m = v.clearance_m();
        q.params.objective = (i / 3) % 2 == 0 ? offroad::terrain::Objective::time
                                              : offroad::terrain::Objective::length;
        q.params.use_trails = (i / 6) % 2 == 0;
        q.params.drivable = i % 4 != 3;
        out.push_back(std::move(q));
    }
    return out;
}

/// What must be identical: status, error text, and every route point bit for bit.
struct Outcome {
    offroad::planner::PlanStatus status;
    std::string error;
    std::vector<offroad::geo::XY> points;
    double eta_s;
    bool operator==(const Outcome& o) const {
        return status == o.status && error == o.error && eta_s == o.eta_s &&
               points.size() == o.points.size() &&
               std::equal(points.begin(), points.end(), o.points.begin(),
                          [](const auto& a, const auto& b) { return a.x == b.x && a.y == b.y; });
    }
};

Outcome outcome(const offroad::planner::PlanResult& r) {
    return {r.status, r.error, r.route.polyline_m(), r.report.eta_s};
}

std::vector<Outcome> sequential(const offroad::map::MapBuilder& b, const std::vector<Query>& qs) {
    Planner planner(b);
    std::vector<Outcome> out;
    for (const auto& q : qs) out.push_back(outcome(planner.plan(q.start, q.goal, q.params)));
    return out;
}

/// Every thread plans every query on the one planner, thread t starting at query t * n / threads
/// (so at any moment the threads ask for different parameters and caches); results[t][i].
std::vector<std::vector<Outcome>> concurrent(Planner& planner, const std::vector<Query>& qs,
                                             int threads) {
    std::vector<std::vector<Outcome>> results(static_cast<std::size_t>(threads),
                                              std::vector<Outcome>(qs.size()));
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t) {
        pool.emplace_back([&, t] {
            const std::size_t n = qs.size();
            for (std::size_t k = 0; k < n; ++k) {
                const std::size_t i = (k + static_cast<std::size_t>(t) * n / threads) % n;
                results[static_cast<std::size_t>(t)][i] =
                    outcome(planner.plan(qs[i].start, qs[i].goal, qs[i].params));
            }
        });
    }
    for (auto& th : pool) th.join();
    return results;
}

TEST(PlannerThreads, FourThreadsOnOnePlannerGiveTheSequentialResults) {
    REQUIRE_DEMO(demo);
    const auto qs = mixed_queries(*demo->builder, 40);
    const auto expected = sequential(*demo->builder, qs);
    int ok = 0;
    for (const auto& e : expected) ok += e.status == offroad::planner::PlanStatus::ok ? 1 : 0;
    EXPECT_GE(ok, 30) << "most demo queries should be routable";
    Planner planner(*demo->builder);  // fresh: the threads build the caches concurrently
    const auto got = concurrent(planner, qs, 4);
    for (std::size_t t = 0; t < got.size(); ++t)
        for (std::size_t i = 0; i < qs.size(); ++i)
            EXPECT_TRUE(got[t][i] == expected[i])
                << "thread " << t << " query " << i << ": " << got[t][i].error << " / "
                << expected[i].error << ", " << got[t][i].points.size() << " vs "
                << expected[i].points.size() << " points";
}

// Concurrent queries whose parameters need different structures at once: clearance grids of four
// clearances, comfort off and on, graph and wavefront trail routing, other network spacing.
TEST(PlannerThreads, DifferentParametersAtOnceEachGetTheirOwnStructures) {
    REQUIRE_DEMO(demo);
    auto qs = mixed_queries(*demo->builder, 8);
    std::vector<Query> all;
    for (int variant = 0; variant < 4; ++variant) {
        for (auto q : qs) {
            q.params.clearance_m = 0.9 + 0.2 * variant;
            q.params.drivable_params.vehicle.width_m = 2.0 * (q.params.clearance_m - 0.3);
            q.params.comfort_clearance_m = variant % 2 == 0 ? 2.0 : 0.0;
            q.params.use_trails = true;
            q.params.trail_method = variant >= 2 ? offroad::trails::TrailMethod::wavefront
                                                 : offroad::trails::TrailMethod::graph;
            if (variant == 3) q.params.network.point_spacing_m *= 2.0;
            all.push_back(q);
        }
    }
    std::vector<Outcome> expected;
    for (std::size_t v = 0; v < 4; ++v) {  // each parameter set on a planner of its own
        const std::vector<Query> part(all.begin() + static_cast<long>(v * qs.size()),
                                      all.begin() + static_cast<long>((v + 1) * qs.size()));
        for (auto& o : sequential(*demo->builder, part)) expected.push_back(std::move(o));
    }
    Planner planner(*demo->builder);
    const auto got = concurrent(planner, all, 4);
    for (std::size_t t = 0; t < got.size(); ++t)
        for (std::size_t i = 0; i < all.size(); ++i)
            EXPECT_TRUE(got[t][i] == expected[i]) << "thread " << t << " query " << i;
}

// The caches keep the last few parameter sets, not one per clearance ever asked for: after ten
// clearances the planner holds no more than after the cache filled up.
TEST(PlannerThreads, CachesStayBoundedAcrossManyClearances) {
    REQUIRE_DEMO(demo);
    const auto qs = mixed_queries(*demo->builder, 1);
    Planner planner(*demo->builder);
    std::vector<std::size_t> bytes;
    for (int k = 0; k < 10; ++k) {
        PlannerParams p = qs[0].params;
        p.clearance_m = 0.8 + 0.1 * k;
        p.drivable = false;
        planner.plan(qs[0].start, qs[0].goal, p);
        bytes.push_back(planner.memory_bytes());
    }
    EXPECT_GT(bytes[4], bytes[0]) << "each new clearance is cached";
    EXPECT_LE(static_cast<double>(bytes[9]), 1.1 * static_cast<double>(bytes[5]))
        << "grids beyond Planner::kCachedGrids are evicted";
}

}  // namespace
