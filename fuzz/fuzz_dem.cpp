// libFuzzer target: the DEM path (issue 24). A structure-aware GeoTIFF (fuzz_terrain_input.hpp:
// band count, data type, alpha, colour table, no-data, blocks, compression, CRS, geotransform,
// pixel values, a cut or a changed byte) is opened by terrain::Terrain::load over the fuzz frame
// (the shared opener, the warp to UTM 34S, Horn's slope by GDAL), with or without a partial cover
// allowed; what loads is sampled at every 10th cell centre, whose slope must lie in [0, 90]
// degrees and whose elevation must be finite.
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "fuzz_terrain_input.hpp"
#include "offroad/common/diagnostics.hpp"
#include "offroad/common/error.hpp"
#include "offroad/terrain/terrain.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace offroad;
    FuzzedDataProvider in(data, size);
    const bool allow_partial = in.ConsumeBool();
    const fuzz::FuzzedRaster file(in, "dem.tif");
    if (file.path().empty()) return 0;
    try {
        common::Diagnostics diagnostics;
        terrain::DemOptions options;
        options.allow_partial = allow_partial;
        const auto t =
            terrain::Terrain::load(file.path(), fuzz::utm34s_frame(), options, diagnostics);
        const auto& g = fuzz::utm34s_frame().grid();
        for (int r = 0; r < g.height; r += 10)
            for (int c = 0; c < g.width; c += 10) {
                const geo::XY p = g.grid_to_planning(c + 0.5, r + 0.5);
                const auto z = t.elevation_m(p);
                const auto s = t.slope_deg(p);
                if ((z && !std::isfinite(*z)) || (s && !(*s >= 0.0 && *s <= 90.0))) {
                    std::fprintf(stderr, "fuzz_dem: elevation %g / slope %g at cell %d,%d\n",
                                 z.value_or(0.0), s.value_or(0.0), c, r);
                    std::abort();
                }
            }
        if (std::getenv("OFFROAD_FUZZ_VERBOSE") != nullptr) std::fprintf(stderr, "loaded\n");
    } catch (const common::InputError& e) {
        if (std::getenv("OFFROAD_FUZZ_VERBOSE") != nullptr) std::fprintf(stderr, "%s\n", e.what());
    }
    return 0;
}
