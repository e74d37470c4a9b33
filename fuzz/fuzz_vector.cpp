// libFuzzer target: the vector feature reader (OGR through GDAL's in-memory files, reprojection,
// the vertex and coordinate checks, MakeValid, clipping) on arbitrary GeoJSON bytes, in the frame
// of a small UTM 34S raster made once in memory.
#include <memory>

#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include "fuzz_support.hpp"
#include "offroad/common/diagnostics.hpp"
#include "offroad/common/error.hpp"
#include "offroad/geo/frame.hpp"
#include "offroad/geo/gdal_env.hpp"
#include "offroad/geo/raster.hpp"
#include "offroad/geo/vector_io.hpp"

namespace {

/// A 200 x 200 px GeoTIFF at 1 m near Swellendam (UTM 34S), in /vsimem.
const offroad::geo::PlanningFrame& frame() {
    static const std::unique_ptr<offroad::geo::PlanningFrame> f = [] {
        offroad::geo::ensure_gdal();
        GDALDriver* gtiff = GetGDALDriverManager()->GetDriverByName("GTiff");
        GDALDataset* ds = gtiff->Create("/vsimem/frame.tif", 200, 200, 1, GDT_Byte, nullptr);
        double gt[6] = {364000.0, 1.0, 0.0, 6238000.0, 0.0, -1.0};
        ds->SetGeoTransform(gt);
        OGRSpatialReference srs;
        srs.importFromEPSG(32734);
        ds->SetSpatialRef(&srs);
        GDALClose(ds);
        const offroad::geo::GeoRaster raster("/vsimem/frame.tif");
        return std::make_unique<offroad::geo::PlanningFrame>(
            offroad::geo::PlanningFrame::for_raster(raster, 1.0));
    }();
    return *f;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace offroad;
    const geo::PlanningFrame& f = frame();
    const fuzz::MemFile file(data, size, "input.geojson");
    common::Diagnostics diagnostics;
    try {
        const auto features = geo::read_vector_file(file.path(), f, 10.0, diagnostics);
        (void)features;
    } catch (const common::InputError&) {
    }
    return 0;
}
