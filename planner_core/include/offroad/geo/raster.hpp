#pragma once
// GeoRaster: an opened, georeferenced raster (GeoTIFF or any GDAL format) and its pixel <-> CRS affine.

#include <array>
#include <memory>
#include <string>
#include <vector>

#include <ogr_spatialref.h>

class GDALDataset;

namespace offroad::geo {

/// Pixel-space <-> raster-CRS affine transform (GDAL geotransform) and its inverse.
class Affine {
public:
    Affine() = default;
    explicit Affine(const std::array<double, 6>& gt);
    /// Pixel/line (corner-based, pixel (i,j) spans [i,i+1)x[j,j+1)) to CRS coordinates.
    void forward(double px, double py, double& x, double& y) const;
    /// CRS coordinates to pixel/line.
    void inverse(double x, double y, double& px, double& py) const;
    const std::array<double, 6>& coefficients() const { return gt_; }

private:
    std::array<double, 6> gt_{0, 1, 0, 0, 0, 1};
    std::array<double, 6> inv_{0, 1, 0, 0, 0, 1};
};

/// Validity mask of a raster (alpha band / nodata), possibly decimated; empty when all valid.
struct ValidityMask {
    int width = 0;   ///< mask columns
    int height = 0;  ///< mask rows
    double scale_x = 1.0;  ///< raster pixels per mask column
    double scale_y = 1.0;  ///< raster pixels per mask row
    std::vector<unsigned char> valid;  ///< 1 = raster has data there

    bool all_valid() const { return valid.empty(); }
    /// Whether raster pixel position (px, py) has data (positions outside the raster: false).
    bool is_valid(double px, double py) const;
};

/// An opened raster with a usable georeference. Throws common::InputError otherwise.
class GeoRaster {
public:
    explicit GeoRaster(const std::string& path);
    ~GeoRaster();
    GeoRaster(GeoRaster&&) noexcept;
    GeoRaster& operator=(GeoRaster&&) noexcept;
    GeoRaster(const GeoRaster&) = delete;
    GeoRaster& operator=(const GeoRaster&) = delete;

    const std::string& path() const { return path_; }
    int width() const { return width_; }
    int height() const { return height_; }
    int band_count() const { return bands_; }
    const Affine& pixel_to_crs() const { return affine_; }
    const OGRSpatialReference& crs() const { return crs_; }
    /// Short human name of the CRS, e.g. "WGS 84 (EPSG:4326)".
    std::string crs_name() const;
    bool is_geographic() const { return crs_.IsGeographic() != 0; }

    /// Reads the dataset's validity mask (alpha or nodata), decimated so that neither side
    /// exceeds max_side: a pixel has data when any band that is not an alpha band has data there
    /// (by its GDAL mask: the alpha band, a per-dataset mask, or its own no-data value). Returns
    /// an empty mask when every pixel has data.
    ValidityMask read_validity_mask(int max_side = 8192) const;

    GDALDataset* dataset() const { return dataset_.get(); }

private:
    struct Closer {
        void operator()(GDALDataset* ds) const;
    };
    std::string path_;
    std::unique_ptr<GDALDataset, Closer> dataset_;
    int width_ = 0;
    int height_ = 0;
    int bands_ = 0;
    Affine affine_;
    OGRSpatialReference crs_;
};

/// Human name of a CRS, e.g. "WGS 84 / UTM zone 34S (EPSG:32734)".
std::string describe_crs(const OGRSpatialReference& srs);

}  // namespace offroad::geo
