#pragma once
// Small synthetic rasters for the terrain tests of the route checker and the CLI: a float32 DEM
// and a byte class grid, north-up GeoTIFFs in an EPSG CRS, written with GDAL.

#include <array>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include "offroad/geo/gdal_env.hpp"

namespace offroad::test {

/// A north-up raster: west/north edge, pixel side (metres or degrees), size, CRS.
struct GridPlacement {
    double west = 0.0;
    double north = 0.0;
    double pixel = 1.0;
    int width = 1;
    int height = 1;
    int epsg = 32734;
    /// Centre of pixel (c, r) in the raster's CRS.
    std::array<double, 2> centre(int c, int r) const {
        return {west + (c + 0.5) * pixel, north - (r + 0.5) * pixel};
    }
};

/// Writes band 1 of a GeoTIFF of type T (GDT_Float32 or GDT_Byte) with value(x, y) at every pixel
/// centre; nodata when given.
template <typename T>
inline void write_raster(const std::string& path, const GridPlacement& g, GDALDataType type,
                         const std::function<T(double, double)>& value,
                         const double* nodata = nullptr) {
    geo::ensure_gdal();
    GDALDriver* drv = GetGDALDriverManager()->GetDriverByName("GTiff");
    std::unique_ptr<GDALDataset> ds(drv->Create(path.c_str(), g.width, g.height, 1, type, nullptr));
    if (!ds) throw std::runtime_error("cannot create " + path);
    std::array<double, 6> gt{g.west, g.pixel, 0.0, g.north, 0.0, -g.pixel};
    ds->SetGeoTransform(gt.data());
    OGRSpatialReference srs;
    srs.importFromEPSG(g.epsg);
    ds->SetSpatialRef(&srs);
    if (nodata != nullptr) ds->GetRasterBand(1)->SetNoDataValue(*nodata);
    std::vector<T> row(static_cast<std::size_t>(g.width));
    for (int r = 0; r < g.height; ++r) {
        for (int c = 0; c < g.width; ++c) {
            const auto p = g.centre(c, r);
            row[static_cast<std::size_t>(c)] = value(p[0], p[1]);
        }
        if (ds->GetRasterBand(1)->RasterIO(GF_Write, 0, r, g.width, 1, row.data(), g.width, 1, type,
                                           0, 0, nullptr) != CE_None)
            throw std::runtime_error("cannot write " + path);
    }
}

inline void write_dem(const std::string& path, const GridPlacement& g,
                      const std::function<float(double, double)>& z_m,
                      const double* nodata = nullptr) {
    write_raster<float>(path, g, GDT_Float32, z_m, nodata);
}

inline void write_class_grid(const std::string& path, const GridPlacement& g,
                             const std::function<unsigned char(double, double)>& cls) {
    write_raster<unsigned char>(path, g, GDT_Byte, cls);
}

}  // namespace offroad::test
