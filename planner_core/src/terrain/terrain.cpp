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

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

/// Closes a GDAL dataset handle.
struct DatasetCloser {
    void operator()(void* ds) const {
        if (ds != nullptr) GDALClose(static_cast<GDALDatasetH>(ds));
    }
};
using DatasetPtr = std::unique_ptr<void, DatasetCloser>;

/// GDAL utility option list from words; freed by the caller through CSLDestroy.
struct StringList {
    char** list = nullptr;
    explicit StringList(const std::vector<std::string>& words) {
        for (const auto& w : words) list = CSLAddString(list, w.c_str());
    }
    ~StringList() { CSLDestroy(list); }
    StringList(const StringList&) = delete;
    StringList& operator=(const StringList&) = delete;
};

/// Band 1 of a dataset as floats, its no-data value (if any) turned into NaN.
std::vector<float> read_band_nan(GDALDatasetH ds) {
    GDALRasterBandH band = GDALGetRasterBand(ds, 1);
    const int w = GDALGetRasterXSize(ds);
    const int h = GDALGetRasterYSize(ds);
    std::vector<float> values(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
    if (GDALRasterIO(band, GF_Read, 0, 0, w, h, values.data(), w, h, GDT_Float32, 0, 0) != CE_None)
        throw std::runtime_error("reading a raster band failed: " + geo::take_gdal_error());
    int has_nodata = 0;
    const double nodata = GDALGetRasterNoDataValue(band, &has_nodata);
    if (has_nodata != 0 && !std::isnan(nodata)) {
        const auto nd = static_cast<float>(nodata);
        for (float& v : values)
            if (v == nd) v = kNaN;
    }
    return values;
}

/// Horn's slope (degrees) of band 1 by GDAL's DEM processing (`gdaldem slope -compute_edges`),
/// NaN where the source has no data. The source's geotransform must be in metres.
std::vector<float> horn_slope_deg(GDALDatasetH dem) {
    const StringList words({"-of", "MEM", "-alg", "Horn", "-compute_edges"});
    GDALDEMProcessingOptions* options = GDALDEMProcessingOptionsNew(words.list, nullptr);
    int usage_error = 0;
    const DatasetPtr slope(GDALDEMProcessing("", dem, "slope", nullptr, options, &usage_error));
    GDALDEMProcessingOptionsFree(options);
    if (!slope) throw std::runtime_error("slope computation failed: " + geo::take_gdal_error());
    return read_band_nan(static_cast<GDALDatasetH>(slope.get()));
}

/// A MEM dataset holding the elevations (Float32, no data = NaN) on a north-up grid.
DatasetPtr mem_dem(const std::vector<float>& elevation, int width, int height, double west_m,
                   double north_m, double pixel_m) {
    geo::ensure_gdal();
    GDALDriverH mem = GDALGetDriverByName("MEM");
    DatasetPtr ds(GDALCreate(mem, "", width, height, 1, GDT_Float32, nullptr));
    if (!ds) throw std::runtime_error("cannot create an in-memory DEM: " + geo::take_gdal_error());
    const auto h = static_cast<GDALDatasetH>(ds.get());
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

/// The DEM as opened: the dataset (band 1 only), its CRS and pixel -> CRS affine.
struct Source {
    std::string path;
    DatasetPtr ds;
    OGRSpatialReference crs;
    std::array<double, 6> gt{};
};

Source open_dem(const std::string& path) {
    geo::ensure_gdal();
    geo::take_gdal_error();
    Source s;
    s.path = path;
    s.ds.reset(GDALOpenEx(path.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY | GDAL_OF_VERBOSE_ERROR,
                          nullptr, nullptr, nullptr));
    if (!s.ds) {
        const std::string why = geo::take_gdal_error();
        throw common::InputError(path + ": cannot open the DEM as a raster" +
                                 (why.empty() ? "" : " (" + why + ")"));
    }
    const auto h = static_cast<GDALDatasetH>(s.ds.get());
    if (GDALGetRasterCount(h) < 1) throw common::InputError(path + ": the DEM has no raster band");
    const OGRSpatialReferenceH srs = GDALGetSpatialRef(h);
    if (srs == nullptr || OGRSpatialReference::FromHandle(srs)->IsEmpty())
        throw common::InputError(path + ": the DEM has no coordinate reference system");
    s.crs = *OGRSpatialReference::FromHandle(srs);
    s.crs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    if (GDALGetGeoTransform(h, s.gt.data()) != CE_None)
        throw common::InputError(path + ": the DEM has no georeferencing (geotransform)");
    if (GDALGetRasterCount(h) > 1) {  // warp band 1 only: a VRT of it
        const StringList words({"-of", "VRT", "-b", "1"});
        GDALTranslateOptions* opts = GDALTranslateOptionsNew(words.list, nullptr);
        DatasetPtr one(GDALTranslate("", h, opts, nullptr));
        GDALTranslateOptionsFree(opts);
        if (!one) throw common::InputError(path + ": cannot read band 1 of the DEM");
        s.ds = std::move(one);
    }
    return s;
}

/// The DEM's pixel size in planning metres at the map centre (the smaller side): its pixel at
/// the map centre and its two neighbours projected into the planning CRS.
double source_resolution_m(const Source& src, const geo::PlanningFrame& frame) {
    const auto& g = frame.grid();
    const geo::XY centre = g.grid_to_planning(g.width / 2.0, g.height / 2.0);
    const geo::CoordTransform to_dem(frame.crs(), src.crs);
    const geo::CoordTransform to_plan(src.crs, frame.crs());
    geo::XY c = centre;
    const auto& t = src.gt;
    const double det = t[1] * t[5] - t[2] * t[4];
    std::vector<geo::XY> pts;
    if (to_dem.transform(c) && det != 0.0) {
        const double px = (t[5] * (c.x - t[0]) - t[2] * (c.y - t[3])) / det;
        const double py = (-t[4] * (c.x - t[0]) + t[1] * (c.y - t[3])) / det;
        const auto crs_of = [&](double u, double v) {
            return geo::XY{t[0] + u * t[1] + v * t[2], t[3] + u * t[4] + v * t[5]};
        };
        pts = {crs_of(px, py), crs_of(px + 1, py), crs_of(px, py + 1)};
    }
    if (pts.empty() || !to_plan.transform(pts))
        throw common::InputError(src.path +
                                 ": the map centre cannot be projected into the DEM's CRS");
    const double dx = std::hypot(pts[1].x - pts[0].x, pts[1].y - pts[0].y);
    const double dy = std::hypot(pts[2].x - pts[0].x, pts[2].y - pts[0].y);
    const double res = std::min(dx, dy);
    if (!(res > 0.0) || !std::isfinite(res))
        throw common::InputError(src.path + ": the DEM's pixel size cannot be measured");
    return res;
}

std::string to_wkt(const OGRSpatialReference& crs) {
    char* wkt = nullptr;
    const char* const opts[] = {"FORMAT=WKT2_2018", nullptr};
    crs.exportToWkt(&wkt, opts);
    std::string out = wkt != nullptr ? wkt : "";
    CPLFree(wkt);
    return out;
}

/// gdalwarp's words for the DEM warp: the grid's extent plus 2 DEM pixels, snapped to whole
/// pixels of res_m from the grid's north-west corner.
std::vector<std::string> warp_words(const geo::PlanningFrame& frame, double res_m) {
    const auto& g = frame.grid();
    const double margin = 2.0 * res_m;
    const double west = g.origin_x - margin;
    const double north = g.origin_y + margin;
    const double span_x = g.width * g.cell_size_m + 2.0 * margin;
    const double span_y = g.height * g.cell_size_m + 2.0 * margin;
    const double east = west + std::ceil(span_x / res_m - 1e-9) * res_m;
    const double south = north - std::ceil(span_y / res_m - 1e-9) * res_m;
    const auto num = [](double v) {
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.17g", v);
        return std::string(buf);
    };
    return {"-of",      "MEM",      "-r",         "bilinear", "-t_srs",   to_wkt(frame.crs()),
            "-te",      num(west),  num(south),   num(east),  num(north), "-tr",
            num(res_m), num(res_m), "-dstnodata", "nan",      "-ot",      "Float32"};
}

DatasetPtr warp_dem(const Source& src, const geo::PlanningFrame& frame, double res_m) {
    const StringList words(warp_words(frame, res_m));
    GDALWarpAppOptions* opts = GDALWarpAppOptionsNew(words.list, nullptr);
    if (opts == nullptr)
        throw common::InputError(src.path + ": bad warp options: " + geo::take_gdal_error());
    GDALDatasetH in = static_cast<GDALDatasetH>(src.ds.get());
    int usage_error = 0;
    geo::take_gdal_error();
    DatasetPtr out(GDALWarp("", nullptr, 1, &in, opts, &usage_error));
    GDALWarpAppOptionsFree(opts);
    if (!out)
        throw common::InputError(src.path + ": warping the DEM to " + frame.crs_name() +
                                 " failed (" + geo::take_gdal_error() + ")");
    return out;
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
Cover measure_cover(const Terrain::Data& d, const Source& src, const geo::PlanningFrame& frame) {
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
    const auto h = static_cast<GDALDatasetH>(src.ds.get());
    const double w_px = GDALGetRasterXSize(h);
    const double h_px = GDALGetRasterYSize(h);
    const auto& t = src.gt;
    const double det = t[1] * t[5] - t[2] * t[4];
    std::size_t no_data = 0;
    for (const geo::XY& q : missing) {
        const double px = (t[5] * (q.x - t[0]) - t[2] * (q.y - t[3])) / det;
        const double py = (-t[4] * (q.x - t[0]) + t[1] * (q.y - t[3])) / det;
        if (px >= 1.0 && px <= w_px - 1.0 && py >= 1.0 && py <= h_px - 1.0) ++no_data;
    }
    const auto n = static_cast<double>(samples);
    cover.with_elevation = static_cast<double>(with) / n;
    cover.no_data = static_cast<double>(no_data) / n;
    cover.in_extent = cover.with_elevation + cover.no_data;
    return cover;
}

std::string percent(double share) {
    char buf[32];
    if (share > 0.0 && share < 0.001)
        std::snprintf(buf, sizeof buf, "< 0.1 %%");
    else
        std::snprintf(buf, sizeof buf, "%.1f %%", 100.0 * share);
    return buf;
}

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
    const Source src = open_dem(path);
    const double res_m = source_resolution_m(src, frame);
    const DatasetPtr warped = warp_dem(src, frame, res_m);
    const auto wh = static_cast<GDALDatasetH>(warped.get());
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
