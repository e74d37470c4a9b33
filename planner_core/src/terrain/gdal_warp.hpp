#pragma once
// Private helpers of the terrain module: open a georeferenced one-band raster and warp it with
// GDALWarp onto a north-up grid in the planning CRS covering a PlanningFrame's grid.

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <gdal.h>
#include <ogr_spatialref.h>

#include "offroad/geo/frame.hpp"

namespace offroad::terrain::detail {

/// Closes a GDAL dataset handle.
struct DatasetCloser {
    void operator()(void* ds) const {
        if (ds != nullptr) GDALClose(static_cast<GDALDatasetH>(ds));
    }
};
using DatasetPtr = std::unique_ptr<void, DatasetCloser>;
inline GDALDatasetH handle(const DatasetPtr& p) {
    return static_cast<GDALDatasetH>(p.get());
}

/// A NULL-terminated GDAL option list built from words (RAII).
class StringList {
  public:
    explicit StringList(const std::vector<std::string>& words);
    ~StringList();
    StringList(const StringList&) = delete;
    StringList& operator=(const StringList&) = delete;
    char** get() const { return list_; }

  private:
    char** list_ = nullptr;
};

/// A raster input as opened: one band of values (and perhaps an alpha band after it, which the
/// warp takes as the source's mask), its CRS (traditional GIS axis order) and pixel -> CRS affine.
struct SourceRaster {
    std::string path;
    std::string what;  ///< "DEM", "land cover": how errors name it
    DatasetPtr ds;
    OGRSpatialReference crs;
    std::array<double, 6> gt{};
    int width = 0, height = 0;
    GDALDataType type = GDT_Unknown;  ///< band 1's data type
    bool alpha = false;               ///< band 2 is an alpha band (the data's coverage)

    /// Continuous pixel coordinates of a point in the raster's CRS (nullopt: singular affine).
    std::optional<geo::XY> crs_to_pixel(geo::XY p) const;
};

/// Opens path as a raster with a CRS and a geotransform. Throws common::InputError naming the
/// file: unreadable, no band, more than one band of values (a colour or multi-band image: the
/// only second band allowed is an alpha band), pixels that do not read, no CRS, no geotransform.
SourceRaster open_source(const std::string& path, const std::string& what);

/// The source's pixel size in planning metres at the map centre (the smaller of its two
/// sides): its pixel there and the two neighbours projected into the planning CRS (for a
/// geographic raster: the pixel size in degrees times the metres per degree there).
double source_resolution_m(const SourceRaster& src, const geo::PlanningFrame& frame);

/// How to warp: gdalwarp's -r, -ot, -dstnodata words.
struct WarpSpec {
    std::string resampling;
    std::string type;
    std::string dst_nodata;
};

/// GDALWarp of the band (its alpha band, if any, as the source mask: a pixel at least half
/// covered is data, the rest is dst_nodata) to a MEM dataset whose band 1 is the warped band in the
/// planning CRS: extent = the frame's grid plus margin_px pixels of res_m on every side, snapped to
/// whole pixels from its north-west corner, pixel res_m. Throws common::InputError naming the file
/// when the warp fails.
DatasetPtr warp_to_frame(const SourceRaster& src, const geo::PlanningFrame& frame, double res_m,
                         const WarpSpec& spec, int margin_px);

/// The WKT2 text of a CRS.
std::string to_wkt(const OGRSpatialReference& crs);

/// A share as the warnings print it: "12.3 %", "< 0.1 %" for a small non-zero share.
std::string percent(double share);

}  // namespace offroad::terrain::detail
