// offroad-mapgen: deterministic output, and the demo map it makes builds into a map with every
// feature class where the vectors put it.

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>

#include "offroad/geo/raster.hpp"
#include "offroad/map/map_builder.hpp"
#include "test_support.hpp"

namespace {

using offroad::map::CellClass;
using offroad::map::FeatureClass;

std::string slurp(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

int run(const std::string& args) {
    const std::string cmd = std::string(OFFROAD_MAPGEN_EXE) + " " + args + " > /dev/null 2>&1";
    const int status = std::system(cmd.c_str());
    return WEXITSTATUS(status);
}

TEST(Mapgen, SameArgumentsGiveIdenticalFilesAndSeedsDiffer) {
    offroad::test::TempDir a("mapgen-a");
    offroad::test::TempDir b("mapgen-b");
    offroad::test::TempDir c("mapgen-c");
    const std::string args = " --width 500 --height 400 --pixel-size 1.0 --quiet";
    ASSERT_EQ(run("--out " + a.path().string() + args + " --seed 5"), 0);
    ASSERT_EQ(run("--out " + b.path().string() + args + " --seed 5"), 0);
    ASSERT_EQ(run("--out " + c.path().string() + args + " --seed 6"), 0);
    int files = 0;
    for (const auto& entry : std::filesystem::directory_iterator(a.path())) {
        const auto name = entry.path().filename();
        ASSERT_TRUE(std::filesystem::exists(b.path() / name)) << name;
        EXPECT_EQ(slurp(entry.path()), slurp(b.path() / name)) << name << " differs between runs";
        ++files;
    }
    EXPECT_GE(files, 10);
    EXPECT_NE(slurp(a.path() / "trails.geojson"), slurp(c.path() / "trails.geojson"));
    // The base image is a georeferenced raster we can open.
    const offroad::geo::GeoRaster raster((a.path() / "base.tif").string());
    EXPECT_EQ(raster.width(), 500);
    EXPECT_EQ(raster.height(), 400);
    EXPECT_TRUE(raster.is_geographic());
}

TEST(Mapgen, BadArgumentsExitTwo) {
    EXPECT_EQ(run("--preset nope --out /tmp/x"), 2);
    EXPECT_EQ(run("--width abc --out /tmp/x"), 2);
    EXPECT_EQ(run(""), 2);
}

TEST(Mapgen, DemoMapBuildsWithEveryClass) {
    const std::filesystem::path demo(OFFROAD_DEMO_DIR);
    if (!std::filesystem::exists(demo / "base.tif")) GTEST_SKIP() << "demo map not generated";
    const offroad::geo::GeoRaster raster((demo / "base.tif").string());
    offroad::map::MapBuilder b(raster, std::nullopt);
    offroad::common::Diagnostics d;
    for (const char* f : {"trails", "roads", "rivers", "water", "buildings", "trees"})
        b.add_layer({(demo / (std::string(f) + ".geojson")).string(), std::nullopt, std::nullopt}, d);
    b.add_layer({(demo / "restricted.geojson").string(), FeatureClass::restricted, std::nullopt}, d);
    b.build();
    EXPECT_TRUE(d.warnings.empty()) << d.warnings.front();
    EXPECT_NEAR(b.map().cell_size_m(), 0.5, 1e-6);
    const auto counts = b.map().count_classes();
    for (const auto cls : {CellClass::free, CellClass::trail, CellClass::road, CellClass::obstacle,
                           CellClass::water, CellClass::tree, CellClass::restricted})
        EXPECT_GT(counts[static_cast<int>(cls)], 1000u) << offroad::map::to_string(cls);
    // Every bridge keeps its middle passable although it crosses a river — but the footbridges
    // (highway=path, 1.5 m), which car4x4 (the builder's default vehicle access) does not drive.
    int bridges = 0;
    int footbridges = 0;
    for (const auto& f : b.features()) {
        if (!f.bridge || f.lines.empty()) continue;
        if (f.closed) {
            EXPECT_EQ(f.way.highway, "path");
            ++footbridges;
            continue;
        }
        const auto& line = f.lines.front();
        const auto& mid = line[line.size() / 2];
        const int c = static_cast<int>(mid.x);
        const int r = static_cast<int>(mid.y);
        const CellClass v = b.map().at(c, r);
        if (v == CellClass::restricted) continue;  // a keep-out area may cover a bridge
        EXPECT_TRUE(offroad::map::is_traversable(v)) << "bridge at " << c << "," << r;
        ++bridges;
    }
    EXPECT_GE(bridges, 2);
    EXPECT_GE(footbridges, 1);
}

}  // namespace
