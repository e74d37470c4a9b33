// offroad-terrain-map-build: intermediate-map build time and peak RSS with and without a DEM
// (slope limit) and land cover. One mode per process, so each peak RSS is its own:
//   offroad-terrain-map-build RASTER [--cell M] [--dem FILE] [--max-slope DEG]
//                             [--landcover FILE] [--layer FILE]... [--restricted FILE]...
// Prints one "terrain_map_build" line of key=value figures; exits 2 with one line on bad input.
// bench/README.md shows the Swellendam command lines. Not run by ctest.

#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "offroad/common/diagnostics.hpp"
#include "offroad/common/error.hpp"
#include "offroad/common/stats.hpp"
#include "offroad/geo/raster.hpp"
#include "offroad/map/map_builder.hpp"
#include "offroad/terrain/landcover.hpp"
#include "offroad/terrain/terrain.hpp"

namespace {

using namespace offroad;

struct Options {
    std::string raster;
    double cell_m = 0.5;
    std::string dem;
    double max_slope_deg = 20.0;
    std::string landcover;
    std::vector<map::LayerInput> layers;
};

Options parse(int argc, char** argv) {
    Options o;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        const auto value = [&]() -> std::string {
            if (i + 1 >= argc) throw common::InputError(a + ": needs a value");
            return argv[++i];
        };
        if (a == "--cell")
            o.cell_m = std::stod(value());
        else if (a == "--dem")
            o.dem = value();
        else if (a == "--max-slope")
            o.max_slope_deg = std::stod(value());
        else if (a == "--landcover")
            o.landcover = value();
        else if (a == "--layer")
            o.layers.push_back({value(), std::nullopt, std::nullopt});
        else if (a == "--restricted")
            o.layers.push_back({value(), map::FeatureClass::restricted, std::nullopt});
        else if (o.raster.empty() && a.rfind("--", 0) != 0)
            o.raster = a;
        else
            throw common::InputError(a + ": unknown argument");
    }
    if (o.raster.empty()) throw common::InputError("no raster given");
    return o;
}

int run(const Options& o) {
    common::Stopwatch total;
    const geo::GeoRaster raster(o.raster);
    map::MapBuilder builder(raster, o.cell_m);
    common::Diagnostics diagnostics;
    common::Stopwatch sw;
    for (const auto& l : o.layers) builder.add_layer(l, diagnostics);
    const double layers_s = sw.elapsed_s();
    double dem_s = 0.0;
    if (!o.dem.empty()) {
        sw = {};
        terrain::DemOptions dem_options;
        dem_options.allow_partial = true;
        builder.set_terrain(std::make_shared<const terrain::Terrain>(terrain::Terrain::load(
                                o.dem, builder.frame(), dem_options, diagnostics)),
                            o.max_slope_deg);
        dem_s = sw.elapsed_s();
    }
    double landcover_s = 0.0;
    if (!o.landcover.empty()) {
        sw = {};
        builder.set_landcover(std::make_shared<const terrain::LandCover>(terrain::LandCover::load(
            o.landcover, builder.frame(), terrain::esa_worldcover(), diagnostics)));
        landcover_s = sw.elapsed_s();
    }
    sw = {};
    builder.build();
    const double build_s = sw.elapsed_s();
    // A changed slope limit re-marks the whole map: what an edit of the limit costs.
    double remark_s = 0.0;
    if (builder.terrain() != nullptr) {
        sw = {};
        builder.set_max_slope(o.max_slope_deg + 1.0);
        remark_s = sw.elapsed_s();
        builder.set_max_slope(o.max_slope_deg);
    }
    const auto counts = builder.map().count_classes();
    const auto& g = builder.map().grid();
    const double cells = static_cast<double>(g.cell_count());
    std::printf(
        "terrain_map_build raster=%s cell_m=%.2f grid=%dx%d cells_M=%.1f dem=%s max_slope_deg=%.1f "
        "layers_s=%.2f dem_load_s=%.2f landcover_load_s=%.2f build_s=%.2f remark_s=%.2f "
        "total_s=%.2f steep_pct=%.2f free_pct=%.2f map_MB=%.1f terrain_MB=%.1f peak_rss_MB=%.1f "
        "warnings=%zu\n",
        o.raster.c_str(), g.cell_size_m, g.width, g.height, cells / 1e6,
        o.dem.empty() ? "none" : o.dem.c_str(), o.max_slope_deg, layers_s, dem_s, landcover_s,
        build_s, remark_s, total.elapsed_s(),
        100.0 * static_cast<double>(counts[static_cast<std::size_t>(map::CellClass::steep)]) /
            cells,
        100.0 * static_cast<double>(counts[static_cast<std::size_t>(map::CellClass::free)]) / cells,
        static_cast<double>(builder.map().memory_bytes()) / 1e6,
        builder.terrain() != nullptr ? static_cast<double>(builder.terrain()->memory_bytes()) / 1e6
                                     : 0.0,
        common::peak_rss_mb(), diagnostics.warnings.size());
    for (const auto& w : diagnostics.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    try {
        return run(parse(argc, argv));
    } catch (const std::exception& e) {
        std::fprintf(stderr, "offroad-terrain-map-build: error: %s\n", e.what());
        return 2;
    }
}
