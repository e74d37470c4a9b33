#include "gdal_warp.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <cpl_conv.h>
#include <cpl_string.h>
#include <gdal_utils.h>

#include "offroad/common/error.hpp"
#include "offroad/common/input_file.hpp"
#include "offroad/geo/gdal_env.hpp"

namespace offroad::terrain::detail {

using common::InputError;

StringList::StringList(const std::vector<std::string>& words) {
    for (const auto& w : words) list_ = CSLAddString(list_, w.c_str());
}
StringList::~StringList() {
    CSLDestroy(list_);
}

std::optional<geo::XY> SourceRaster::crs_to_pixel(geo::XY p) const {
    const auto& t = gt;
    const double det = t[1] * t[5] - t[2] * t[4];
    if (det == 0.0) return std::nullopt;
    return geo::XY{(t[5] * (p.x - t[0]) - t[2] * (p.y - t[3])) / det,
                   (-t[4] * (p.x - t[0]) + t[1] * (p.y - t[3])) / det};
}

namespace {

/// Why the raster's bands are not one band of values (plus, at most, one alpha band after it),
/// or "" when they are.
std::string band_layout_problem(GDALDatasetH h, const std::string& what) {
    const int n = GDALGetRasterCount(h);
    if (n == 1) return "";
    if (n == 2 && GDALGetRasterColorInterpretation(GDALGetRasterBand(h, 2)) == GCI_AlphaBand &&
        GDALGetRasterColorInterpretation(GDALGetRasterBand(h, 1)) != GCI_AlphaBand)
        return "";
    const std::string kind = what == "DEM" ? "elevations" : "class codes";
    return "the " + what + " has " + std::to_string(n) + " bands; it must be one band of " + kind +
           " (an alpha band after it may mark where there is data), not a colour or multi-band " +
           "image (gdal_translate -b N extracts band N)";
}

}  // namespace

SourceRaster open_source(const std::string& path, const std::string& what) {
    geo::ensure_gdal();
    geo::take_gdal_error();
    if (const auto problem = common::input_file_problem(path))
        throw InputError(path + ": the " + what + " " + *problem);
    SourceRaster s;
    s.path = path;
    s.what = what;
    s.ds.reset(
        GDALOpenEx(path.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY, nullptr, nullptr, nullptr));
    if (!s.ds) {
        const std::string why = geo::take_gdal_error();
        throw InputError(path + ": cannot open the " + what + " as a raster" +
                         (why.empty() ? "" : " (" + why + ")"));
    }
    const GDALDatasetH h = handle(s.ds);
    if (GDALGetRasterCount(h) < 1) throw InputError(path + ": the " + what + " has no raster band");
    if (const std::string why = band_layout_problem(h, what); !why.empty())
        throw InputError(path + ": " + why);
    if (const std::string why = geo::probe_raster_pixels(h); !why.empty())
        throw InputError(path + ": the " + what +
                         "'s pixels cannot be read, the file is truncated or corrupt (" + why +
                         ")");
    const OGRSpatialReferenceH srs = GDALGetSpatialRef(h);
    if (srs == nullptr || OGRSpatialReference::FromHandle(srs)->IsEmpty())
        throw InputError(path + ": the " + what + " has no coordinate reference system");
    s.crs = *OGRSpatialReference::FromHandle(srs);
    s.crs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    if (GDALGetGeoTransform(h, s.gt.data()) != CE_None)
        throw InputError(path + ": the " + what + " has no georeferencing (geotransform)");
    s.width = GDALGetRasterXSize(h);
    s.height = GDALGetRasterYSize(h);
    s.type = GDALGetRasterDataType(GDALGetRasterBand(h, 1));
    s.alpha = GDALGetRasterCount(h) == 2;  // band_layout_problem: then band 2 is alpha
    return s;
}

double source_resolution_m(const SourceRaster& src, const geo::PlanningFrame& frame) {
    const auto& g = frame.grid();
    geo::XY c = g.grid_to_planning(g.width / 2.0, g.height / 2.0);
    const geo::CoordTransform to_src(frame.crs(), src.crs);
    const geo::CoordTransform to_plan(src.crs, frame.crs());
    std::vector<geo::XY> pts;
    if (to_src.transform(c)) {
        if (const auto px = src.crs_to_pixel(c)) {
            const auto& t = src.gt;
            const auto crs_of = [&t](double u, double v) {
                return geo::XY{t[0] + u * t[1] + v * t[2], t[3] + u * t[4] + v * t[5]};
            };
            pts = {crs_of(px->x, px->y), crs_of(px->x + 1, px->y), crs_of(px->x, px->y + 1)};
        }
    }
    if (pts.empty() || !to_plan.transform(pts))
        throw InputError(src.path + ": the map centre cannot be projected into the " + src.what +
                         "'s CRS");
    const double dx = std::hypot(pts[1].x - pts[0].x, pts[1].y - pts[0].y);
    const double dy = std::hypot(pts[2].x - pts[0].x, pts[2].y - pts[0].y);
    const double res = std::min(dx, dy);
    if (!(res > 0.0) || !std::isfinite(res))
        throw InputError(src.path + ": the " + src.what + "'s pixel size cannot be measured");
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

namespace {

std::vector<std::string> warp_words(const geo::PlanningFrame& frame, double res_m,
                                    const WarpSpec& spec, int margin_px) {
    const auto& g = frame.grid();
    const double margin = margin_px * res_m;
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
    return {"-of",      "MEM",      "-r",         spec.resampling, "-t_srs",   to_wkt(frame.crs()),
            "-te",      num(west),  num(south),   num(east),       num(north), "-tr",
            num(res_m), num(res_m), "-dstnodata", spec.dst_nodata, "-ot",      spec.type};
}

}  // namespace

DatasetPtr warp_to_frame(const SourceRaster& src, const geo::PlanningFrame& frame, double res_m,
                         const WarpSpec& spec, int margin_px) {
    // With a source alpha band the warper blends partly covered pixels with the destination's
    // fill weighted by its coverage: a NaN fill (the DEM's no-data) would turn every such pixel
    // into NaN, so it warps with a finite fill and a destination alpha band, and the coverage
    // is then cut at one half below (less is no data).
    constexpr const char* kFiniteFill = "-3.4028234663852886e+38";
    WarpSpec warp = spec;
    if (src.alpha && std::isnan(std::stod(spec.dst_nodata))) warp.dst_nodata = kFiniteFill;
    std::vector<std::string> words = warp_words(frame, res_m, warp, margin_px);
    if (src.alpha) words.emplace_back("-dstalpha");
    const StringList list(words);
    GDALWarpAppOptions* opts = GDALWarpAppOptionsNew(list.get(), nullptr);
    if (opts == nullptr)
        throw InputError(src.path + ": bad warp options (" + geo::take_gdal_error() + ")");
    GDALDatasetH in = handle(src.ds);
    int usage_error = 0;
    geo::take_gdal_error();
    DatasetPtr out(GDALWarp("", nullptr, 1, &in, opts, &usage_error));
    GDALWarpAppOptionsFree(opts);
    if (!out)
        throw InputError(src.path + ": warping the " + src.what + " to " + frame.crs_name() +
                         " failed (" + geo::take_gdal_error() + ")");
    if (src.alpha) {
        const GDALDatasetH h = handle(out);
        const int w = GDALGetRasterXSize(h);
        const int ht = GDALGetRasterYSize(h);
        const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(ht);
        std::vector<double> values(n);
        std::vector<double> cover(n);
        GDALRasterBandH band = GDALGetRasterBand(h, 1);
        GDALRasterBandH alpha = GDALGetRasterBand(h, GDALGetRasterCount(h));
        if (GDALRasterIO(band, GF_Read, 0, 0, w, ht, values.data(), w, ht, GDT_Float64, 0, 0) !=
                CE_None ||
            GDALRasterIO(alpha, GF_Read, 0, 0, w, ht, cover.data(), w, ht, GDT_Float64, 0, 0) !=
                CE_None)
            throw InputError(src.path + ": reading the warped " + src.what + " failed (" +
                             geo::take_gdal_error() + ")");
        const double nodata = std::stod(spec.dst_nodata);
        const double fill = std::stod(warp.dst_nodata);
        for (std::size_t i = 0; i < n; ++i)  // the warper's alpha runs to 255
            if (!(cover[i] >= 127.5) || values[i] == fill) values[i] = nodata;
        if (GDALRasterIO(band, GF_Write, 0, 0, w, ht, values.data(), w, ht, GDT_Float64, 0, 0) !=
            CE_None)
            throw InputError(src.path + ": writing the warped " + src.what + " failed (" +
                             geo::take_gdal_error() + ")");
        GDALSetRasterNoDataValue(band, nodata);
    }
    return out;
}

std::string percent(double share) {
    char buf[32];
    if (share > 0.0 && share < 0.001)
        std::snprintf(buf, sizeof buf, "< 0.1 %%");
    else
        std::snprintf(buf, sizeof buf, "%.1f %%", 100.0 * share);
    return buf;
}

}  // namespace offroad::terrain::detail
