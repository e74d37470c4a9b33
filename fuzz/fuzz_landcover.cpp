// libFuzzer target: the land-cover path (issue 24). A structure-aware GeoTIFF
// (fuzz_terrain_input.hpp) is opened by terrain::LandCover::load over the fuzz frame (the shared
// opener, the type rule, the nearest-neighbour warp, the code-to-class mapping and its warnings)
// with the ESA WorldCover preset or a mapping with negative and large codes; what loads is
// painted by a MapBuilder on the fuzz frame's raster (the classification into cell classes), and
// every cell must then hold a valid class.
#include <cstdio>
#include <cstdlib>
#include <memory>

#include "fuzz_terrain_input.hpp"
#include "offroad/common/diagnostics.hpp"
#include "offroad/common/error.hpp"
#include "offroad/map/classes.hpp"
#include "offroad/map/map_builder.hpp"
#include "offroad/terrain/landcover.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace offroad;
    FuzzedDataProvider in(data, size);
    const bool esa = in.ConsumeBool();
    const fuzz::FuzzedRaster file(in, "landcover.tif");
    if (file.path().empty()) return 0;
    static const terrain::LandcoverMapping custom = terrain::parse_landcover_map(
        "esa-worldcover,-5=rock,0=open,1=water,2=obstacle,"
        "255=wetland,40000=built,-32768=loose");
    static const geo::GeoRaster frame_raster("/vsimem/fuzz_frame.tif");
    try {
        common::Diagnostics diagnostics;
        auto lc = std::make_shared<const terrain::LandCover>(
            terrain::LandCover::load(file.path(), fuzz::utm34s_frame(),
                                     esa ? terrain::esa_worldcover() : custom, diagnostics));
        map::MapBuilder builder(frame_raster, 1.0);
        builder.set_landcover(lc);
        builder.build();
        for (const auto cell : builder.map().cells())
            if (static_cast<int>(cell) >= map::kCellClassCount) {
                std::fprintf(stderr, "fuzz_landcover: cell class %d\n", static_cast<int>(cell));
                std::abort();
            }
        if (std::getenv("OFFROAD_FUZZ_VERBOSE") != nullptr) std::fprintf(stderr, "loaded\n");
    } catch (const common::InputError& e) {
        if (std::getenv("OFFROAD_FUZZ_VERBOSE") != nullptr) std::fprintf(stderr, "%s\n", e.what());
    }
    return 0;
}
