// libFuzzer target: the vector feature reader (OGR through GDAL's in-memory files, reprojection,
// the vertex and coordinate checks, MakeValid, clipping) and the tag classifier (by rules and
// forced into a class) on the features of arbitrary GeoJSON bytes, in the frame
// of a small UTM 34S raster made once in memory.
#include <optional>

#include "fuzz_support.hpp"
#include "offroad/common/diagnostics.hpp"
#include "offroad/common/error.hpp"
#include "offroad/geo/frame.hpp"
#include "offroad/geo/vector_io.hpp"
#include "offroad/map/classify.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace offroad;
    const geo::PlanningFrame& f = fuzz::utm34s_frame();
    const fuzz::MemFile file(data, size, "input.geojson");
    common::Diagnostics diagnostics;
    try {
        const auto features = geo::read_vector_file(file.path(), f, 10.0, diagnostics);
        // The tag classifier on every feature's tags, by rules and forced into each class.
        for (const auto& feature : features) {
            (void)map::classify_by_tags(feature.tags);
            for (const auto cls : {map::FeatureClass::trail, map::FeatureClass::obstacle,
                                   map::FeatureClass::ground, map::FeatureClass::passable})
                (void)map::classify_forced(feature.tags, cls, std::nullopt);
        }
    } catch (const common::InputError&) {
    }
    return 0;
}
