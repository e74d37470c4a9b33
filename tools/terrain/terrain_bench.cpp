// offroad-terrain-bench: times Terrain::load and LandCover::load for a map raster's planning
// frame and reports what they hold and the process's peak RSS (never run by the tests).
//   offroad-terrain-bench MAP.tif CELL_M DEM [LANDCOVER [MAPPING]]

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <optional>
#include <string>

#include "offroad/common/error.hpp"
#include "offroad/common/stats.hpp"
#include "offroad/geo/raster.hpp"
#include "offroad/terrain/landcover.hpp"
#include "offroad/terrain/terrain.hpp"

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void print_warnings(const offroad::common::Diagnostics& d) {
    for (const auto& w : d.warnings) std::printf("  warning: %s\n", w.c_str());
}

}  // namespace

int main(int argc, char** argv) {
    using namespace offroad;
    if (argc < 4 || argc > 6) {
        std::fprintf(stderr,
                     "usage: offroad-terrain-bench MAP.tif CELL_M DEM [LANDCOVER [MAPPING]]\n");
        return 2;
    }
    try {
        const geo::GeoRaster raster(argv[1]);
        const auto frame = geo::PlanningFrame::for_raster(raster, std::atof(argv[2]));
        const auto& g = frame.grid();
        std::printf("map %s: %d x %d cells of %.2f m; peak RSS %.1f MB\n", argv[1], g.width,
                    g.height, g.cell_size_m, common::peak_rss_mb());
        common::Diagnostics d;
        const auto t0 = std::chrono::steady_clock::now();
        const auto t = terrain::Terrain::load(argv[3], frame, {}, d);
        std::printf(
            "Terrain::load %s: %.3f s; %d x %d px of %.2f m; %zu bytes; coverage %.4f; "
            "peak RSS %.1f MB\n",
            argv[3], seconds_since(t0), t.width(), t.height(), t.pixel_m(), t.memory_bytes(),
            t.coverage(), common::peak_rss_mb());
        print_warnings(d);
        if (argc >= 5) {
            const auto mapping =
                terrain::parse_landcover_map(argc == 6 ? argv[5] : "esa-worldcover");
            common::Diagnostics d2;
            const auto t1 = std::chrono::steady_clock::now();
            const auto lc = terrain::LandCover::load(argv[4], frame, mapping, d2);
            std::printf("LandCover::load %s: %.3f s; %zu bytes; peak RSS %.1f MB\n", argv[4],
                        seconds_since(t1), lc.memory_bytes(), common::peak_rss_mb());
            print_warnings(d2);
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "offroad-terrain-bench: error: %s\n", e.what());
        return 2;
    }
    return 0;
}
