#include "offroad/terrain/terrain.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <cpl_conv.h>
#include <cpl_string.h>
#include <gdal.h>
#include <gdal_utils.h>
#include <ogr_spatialref.h>
#include <ogr_srs_api.h>

#include "gdal_warp.hpp"
#include "offroad/common/error.hpp"
#include "offroad/geo/gdal_env.hpp"

namespace offroad::terrain {

struct Terrain::Data {
    int width = 0, height = 0;
    double west_m = 0, north_m = 0, pixel_m = 1;
    double coverage = 0;
    std::string source;
    std::vector<float> elevation, slope;
};

namespace {

using detail::DatasetPtr;
using detail::handle;
using detail::SourceRaster;
using detail::StringList;

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

/// Band 1 of a dataset as floats, its no-data value (if any) and every value that is not finite
/// (infinities: also what a Float64 value beyond Float32's range becomes) turned into NaN.
std::vector<float> read_band_nan(GDALDatasetH ds) {
    GDALRasterBandH band = GDALGetRasterBand(ds, 1);
    const int w = GDALGetRasterXSize(ds);
    const int h = GDALGetRasterYSize(ds);
    std::vector<float> values(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
    if (GDALRasterIO(band, GF_Read, 0, 0, w, h, values.data(), w, h, GDT_Float32, 0, 0) != CE_None)
        throw std::runtime_error("reading a raster band failed: " + geo::take_gdal_error());
    int has_nodata = 0;
    const double nodata = GDALGetRasterNoDataValue(band, &has_nodata);
    const bool drop = has_nodata != 0 && !std::isnan(nodata);
    const auto nd = static_cast<float>(nodata);
    for (float& v : values)
        if (!std::isfinite(v) || (drop && v == nd)) v = kNaN;
    return values;
}

/// Horn's slope (degrees) of band 1 by GDAL's DEM processing (`gdaldem slope -compute_edges`),
/// NaN where the source has no data. The source's geotransform must be in metres.
std::vector<float> horn_slope_deg(GDALDatasetH dem) {
    const StringList words({"-of", "MEM", "-alg", "Horn", "-compute_edges"});
    GDALDEMProcessingOptions* options = GDALDEMProcessingOptionsNew(words.get(), nullptr);
    int usage_error = 0;
    const DatasetPtr slope(GDALDEMProcessing("", dem, "slope", nullptr, options, &usage_error));
    GDALDEMProcessingOptionsFree(options);
    if (!slope) throw std::runtime_error("slope computation failed: " + geo::take_gdal_error());
    return read_band_nan(handle(slope));
}

/// A MEM dataset holding the elevations (Float32, no data = NaN) on a north-up grid.
DatasetPtr mem_dem(const std::vector<float>& elevation, int width, int height, double west_m,
                   double north_m, double pixel_m) {
    geo::ensure_gdal();
    GDALDriverH mem = GDALGetDriverByName("MEM");
    DatasetPtr ds(GDALCreate(mem, "", width, height, 1, GDT_Float32, nullptr));
    if (!ds) throw std::runtime_error("cannot create an in-memory DEM: " + geo::take_gdal_error());
    const GDALDatasetH h = handle(ds);
    std::array<double, 6> gt{west_m, pixel_m, 0.0, north_m, 0.0, -pixel_m};
    GDALSetGeoTransform(h, gt.data());
    GDALRasterBandH band = GDALGetRasterBand(h, 1);
    GDALSetRasterNoDataValue(band, std::numeric_limits<double>::quiet_NaN());
    if (GDALRasterIO(band, GF_Write, 0, 0, width, height, const_cast<float*>(elevation.data()),
                     width, height, GDT_Float32, 0, 0) != CE_None)
        throw std::runtime_error("cannot fill an in-memory DEM: " + geo::take_gdal_error());
    return ds;
}

/// Bilinear interpolation of a raster at pixel coordinates (px, py) (pixel centres at +0.5).
/// Within half a pixel of the outer edge it extrapolates linearly from the two nearest centres,
/// so a plane is reproduced exactly up to the raster's edge. nullopt outside the raster or when
/// any of the four pixels is NaN.
std::optional<double> bilinear(const std::vector<float>& values, int width, int height, double px,
                               double py) {
    if (!(px >= 0.0 && py >= 0.0 && px <= width && py <= height)) return std::nullopt;
    const double fx = px - 0.5;
    const double fy = py - 0.5;
    const int c0 = std::clamp(static_cast<int>(std::floor(fx)), 0, std::max(0, width - 2));
    const int r0 = std::clamp(static_cast<int>(std::floor(fy)), 0, std::max(0, height - 2));
    const int c1 = std::min(c0 + 1, width - 1);
    const int r1 = std::min(r0 + 1, height - 1);
    const double tx = c1 == c0 ? 0.0 : fx - c0;
    const double ty = r1 == r0 ? 0.0 : fy - r0;
    const auto at = [&](int c, int r) {
        return static_cast<double>(
            values[static_cast<std::size_t>(r) * static_cast<std::size_t>(width) +
                   static_cast<std::size_t>(c)]);
    };
    const double v00 = at(c0, r0), v10 = at(c1, r0), v01 = at(c0, r1), v11 = at(c1, r1);
    if (std::isnan(v00) || std::isnan(v10) || std::isnan(v01) || std::isnan(v11))
        return std::nullopt;
    const double top = v00 + (v10 - v00) * tx;
    const double bottom = v01 + (v11 - v01) * tx;
    return top + (bottom - top) * ty;
}

/// How the DEM covers the planning grid, measured on sampled cell centres.
struct Cover {
    double with_elevation = 0;  ///< share of samples with an elevation
    double in_extent = 0;       ///< share inside the DEM's extent (with data or not)
    double no_data = 0;         ///< share inside the extent without an elevation
};

/// Samples every k-th cell centre of the grid (k so that about 1e6 samples are taken): the share
/// with an elevation, and of those without, the share inside the source DEM's extent (more than
/// one DEM pixel from its edge) = no data there, the rest = not covered.
Cover measure_cover(const Terrain::Data& d, const SourceRaster& src,
                    const geo::PlanningFrame& frame) {
    const auto& g = frame.grid();
    const auto cells = static_cast<double>(g.cell_count());
    const int k = std::max(1, static_cast<int>(std::ceil(std::sqrt(cells / 1e6))));
    std::size_t samples = 0;
    std::size_t with = 0;
    std::vector<geo::XY> missing;
    for (int r = k / 2; r < g.height; r += k)
        for (int c = k / 2; c < g.width; c += k) {
            const geo::XY p = g.grid_to_planning(c + 0.5, r + 0.5);
            ++samples;
            if (bilinear(d.elevation, d.width, d.height, (p.x - d.west_m) / d.pixel_m,
                         (d.north_m - p.y) / d.pixel_m))
                ++with;
            else
                missing.push_back(p);
        }
    Cover cover;
    if (samples == 0) return cover;
    const geo::CoordTransform to_dem(frame.crs(), src.crs);
    to_dem.transform(missing);  // failed points are non-finite and count as not covered
    std::size_t no_data = 0;
    for (const geo::XY& q : missing) {
        const auto px = src.crs_to_pixel(q);
        if (px && px->x >= 1.0 && px->x <= src.width - 1.0 && px->y >= 1.0 &&
            px->y <= src.height - 1.0)
            ++no_data;
    }
    const auto n = static_cast<double>(samples);
    cover.with_elevation = static_cast<double>(with) / n;
    cover.no_data = static_cast<double>(no_data) / n;
    cover.in_extent = cover.with_elevation + cover.no_data;
    return cover;
}

using detail::percent;

/// Errors and warnings about the cover: no elevation at all, an extent covering less than
/// 99.9 % of the map (an error unless allow_partial), no-data cells inside the DEM's extent.
void report_cover(const std::string& path, const Cover& cover, const DemOptions& options,
                  common::Diagnostics& diagnostics) {
    if (cover.with_elevation <= 0.0)
        throw common::InputError("DEM " + path + " does not cover the map (no elevation at any " +
                                 "map cell)");
    if (cover.in_extent < 0.999) {
        if (!options.allow_partial)
            throw common::InputError("DEM " + path + " covers only " + percent(cover.in_extent) +
                                     " of the map; --allow-partial-dem plans the rest as " +
                                     "unknown ground");
        diagnostics.warn("DEM " + path + " covers only " + percent(cover.in_extent) +
                         " of the map; the rest is planned as unknown ground");
    }
    if (cover.no_data > 0.0)
        diagnostics.warn("DEM " + path + " has no data at " + percent(cover.no_data) +
                         " of the map; those cells are planned as unknown ground");
}

}  // namespace

Terrain::Terrain(std::shared_ptr<const Data> data) : data_(std::move(data)) {}

Terrain Terrain::load(const std::string& path, const geo::PlanningFrame& frame,
                      const DemOptions& options, common::Diagnostics& diagnostics) {
    const SourceRaster src = detail::open_source(path, "DEM");
    if (src.type == GDT_Unknown || GDALDataTypeIsComplex(src.type) != 0)
        throw common::InputError(path + ": the DEM's band is " + GDALGetDataTypeName(src.type) +
                                 ", not elevations (real or integer numbers)");
    const double res_m = detail::source_resolution_m(src, frame);
    const DatasetPtr warped =
        detail::warp_to_frame(src, frame, res_m, {"bilinear", "Float32", "nan"}, 2);
    const GDALDatasetH wh = handle(warped);
    std::array<double, 6> gt{};
    GDALGetGeoTransform(wh, gt.data());
    auto d = std::make_shared<Data>();
    d->source = path;
    d->width = GDALGetRasterXSize(wh);
    d->height = GDALGetRasterYSize(wh);
    d->west_m = gt[0];
    d->north_m = gt[3];
    d->pixel_m = gt[1];
    try {
        d->elevation = read_band_nan(wh);
        d->slope = horn_slope_deg(wh);
    } catch (const std::runtime_error& e) {
        throw common::InputError(path + ": " + e.what());
    }
    const Cover cover = measure_cover(*d, src, frame);
    d->coverage = cover.with_elevation;
    report_cover(path, cover, options, diagnostics);
    return Terrain(std::move(d));
}

Terrain Terrain::from_elevation(std::vector<float> elevation_m, int width, int height,
                                double west_m, double north_m, double pixel_m) {
    if (width <= 0 || height <= 0 || !(pixel_m > 0.0) ||
        elevation_m.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height))
        throw std::invalid_argument("Terrain::from_elevation: size or pixel does not match");
    auto d = std::make_shared<Data>();
    d->width = width;
    d->height = height;
    d->west_m = west_m;
    d->north_m = north_m;
    d->pixel_m = pixel_m;
    {
        const DatasetPtr dem = mem_dem(elevation_m, width, height, west_m, north_m, pixel_m);
        d->slope = horn_slope_deg(static_cast<GDALDatasetH>(dem.get()));
    }
    d->elevation = std::move(elevation_m);
    const auto valid = std::count_if(d->elevation.begin(), d->elevation.end(),
                                     [](float v) { return !std::isnan(v); });
    d->coverage = static_cast<double>(valid) / static_cast<double>(d->elevation.size());
    return Terrain(std::move(d));
}

std::optional<double> Terrain::elevation_m(geo::XY p_m) const {
    const Data& d = *data_;
    return bilinear(d.elevation, d.width, d.height, (p_m.x - d.west_m) / d.pixel_m,
                    (d.north_m - p_m.y) / d.pixel_m);
}

std::optional<double> Terrain::slope_deg(geo::XY p_m) const {
    const Data& d = *data_;
    const auto s = bilinear(d.slope, d.width, d.height, (p_m.x - d.west_m) / d.pixel_m,
                            (d.north_m - p_m.y) / d.pixel_m);
    if (!s) return std::nullopt;
    return std::clamp(*s, 0.0, 90.0);  // the edge extrapolation may leave [0, 90]
}

int Terrain::width() const {
    return data_->width;
}
int Terrain::height() const {
    return data_->height;
}
double Terrain::pixel_m() const {
    return data_->pixel_m;
}
double Terrain::west_m() const {
    return data_->west_m;
}
double Terrain::north_m() const {
    return data_->north_m;
}
double Terrain::coverage() const {
    return data_->coverage;
}
const std::string& Terrain::source() const {
    return data_->source;
}
std::size_t Terrain::memory_bytes() const {
    return (data_->elevation.size() + data_->slope.size()) * sizeof(float) + sizeof(Data);
}
const std::vector<float>& Terrain::elevation_raster() const {
    return data_->elevation;
}
const std::vector<float>& Terrain::slope_raster() const {
    return data_->slope;
}

}  // namespace offroad::terrain
