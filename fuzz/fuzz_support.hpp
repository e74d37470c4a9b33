#pragma once
// Shared pieces of the libFuzzer targets: a per-process scratch file for readers that take a
// path, GDAL's in-memory files for those that go through GDAL, a small map's planning frame,
// and the rule every target keeps:
// bad input may only end in common::InputError (any other exception, a crash or a sanitizer
// report is a finding).

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>

#include <cpl_vsi.h>
#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <memory>

#include "offroad/geo/frame.hpp"
#include "offroad/geo/gdal_env.hpp"
#include "offroad/geo/raster.hpp"

namespace offroad::fuzz {

/// Writes the input to /tmp/offroad-fuzz-<pid>-<name> (rewritten for every input) and returns
/// the path.
inline std::string scratch_file(const std::uint8_t* data, std::size_t size, const char* name) {
    const std::string path =
        "/tmp/offroad-fuzz-" + std::to_string(::getpid()) + "-" + std::string(name);
    std::ofstream(path, std::ios::binary | std::ios::trunc)
        .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    return path;
}

/// The input as a GDAL in-memory file (/vsimem/NAME) for the lifetime of the object.
class MemFile {
  public:
    MemFile(const std::uint8_t* data, std::size_t size, const std::string& name)
        : path_("/vsimem/" + name) {
        VSIFCloseL(VSIFileFromMemBuffer(path_.c_str(), const_cast<GByte*>(data),
                                        static_cast<vsi_l_offset>(size), FALSE));
    }
    ~MemFile() { VSIUnlink(path_.c_str()); }
    MemFile(const MemFile&) = delete;
    MemFile& operator=(const MemFile&) = delete;
    const std::string& path() const { return path_; }

  private:
    std::string path_;
};

/// The planning frame of a 200 x 200 px GeoTIFF at 1 m near Swellendam (UTM 34S), made once in
/// /vsimem: the map the vector, route and project targets place their input on.
inline const geo::PlanningFrame& utm34s_frame() {
    static const std::unique_ptr<geo::PlanningFrame> f = [] {
        geo::ensure_gdal();
        GDALDriver* gtiff = GetGDALDriverManager()->GetDriverByName("GTiff");
        GDALDataset* ds = gtiff->Create("/vsimem/fuzz_frame.tif", 200, 200, 1, GDT_Byte, nullptr);
        double gt[6] = {364000.0, 1.0, 0.0, 6238000.0, 0.0, -1.0};
        ds->SetGeoTransform(gt);
        OGRSpatialReference srs;
        srs.importFromEPSG(32734);
        ds->SetSpatialRef(&srs);
        GDALClose(ds);
        const geo::GeoRaster raster("/vsimem/fuzz_frame.tif");
        return std::make_unique<geo::PlanningFrame>(geo::PlanningFrame::for_raster(raster, 1.0));
    }();
    return *f;
}

}  // namespace offroad::fuzz
