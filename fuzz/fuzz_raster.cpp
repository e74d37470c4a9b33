// libFuzzer target: the raster open path (GeoRaster: GDAL open through /vsimem, georeferencing,
// the pixel probe, the validity mask) and the planning frame of what opens, at 1 m cells.
#include "fuzz_support.hpp"
#include "offroad/common/error.hpp"
#include "offroad/common/memory_budget.hpp"
#include "offroad/geo/frame.hpp"
#include "offroad/geo/raster.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace offroad;
    const fuzz::MemFile file(data, size, "input.tif");
    try {
        const geo::GeoRaster raster(file.path());
        const auto frame = geo::PlanningFrame::for_raster(raster, 1.0);
        // What the CLI does next: refuse a grid over the budget before allocating it.
        common::check_memory_budget(frame.grid().width, frame.grid().height, 1.0, 512.0);
        const auto mask = raster.read_validity_mask(256);
        (void)mask;
    } catch (const common::InputError&) {
    }
    return 0;
}
