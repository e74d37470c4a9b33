#include "offroad/geo/gdal_env.hpp"

#include <cstdint>
#include <mutex>
#include <string>
#include <utility>

#include <cpl_conv.h>
#include <cpl_error.h>
#include <gdal.h>
#include <ogr_api.h>

namespace offroad::geo {
namespace {

thread_local std::string last_error;

void CPL_STDCALL quiet_handler(CPLErr level, CPLErrorNum /*code*/, const char* message) {
    if (level >= CE_Failure && message != nullptr) last_error = message;
}

}  // namespace

void ensure_gdal() {
    static std::once_flag once;
    std::call_once(once, [] {
        GDALAllRegister();
        CPLSetErrorHandler(quiet_handler);
        // Never let GDAL look for or write sidecar files next to user data on open.
        CPLSetConfigOption("GDAL_PAM_ENABLED", "NO");
        CPLSetConfigOption("OGR_GEOJSON_MAX_OBJ_SIZE", "0");
        // Bounded block cache (GDAL defaults to 5 % of RAM); the user's GDAL_CACHEMAX wins.
        if (CPLGetConfigOption("GDAL_CACHEMAX", nullptr) == nullptr)
            GDALSetCacheMax64(std::int64_t{64} * 1024 * 1024);
    });
}

std::string take_gdal_error() {
    std::string message;
    message.swap(last_error);
    while (!message.empty() && (message.back() == '\n' || message.back() == ' '))
        message.pop_back();
    for (char& ch : message)
        if (ch == '\n') ch = ' ';
    return message;
}

namespace {

/// "" when one block of `band` fits in kMaxRasterBlockBytes, else why not (`what` names the band).
/// With pixel interleaving one block holds every band's pixels: `bands` of them.
std::string block_problem(GDALRasterBandH band, const std::string& what, int bands = 1) {
    int bx = 0;
    int by = 0;
    GDALGetBlockSize(band, &bx, &by);
    const double bytes = static_cast<double>(bx) * static_cast<double>(by) *
                         GDALGetDataTypeSizeBytes(GDALGetRasterDataType(band)) * bands;
    if (bx > 0 && by > 0 && bytes <= static_cast<double>(kMaxRasterBlockBytes)) return "";
    return what + ": a block of " + std::to_string(bx) + " x " + std::to_string(by) + " pixels" +
           (bands > 1 ? " x " + std::to_string(bands) + " bands" : "") + " would take " +
           std::to_string(static_cast<long long>(bytes / 1048576.0)) + " MB, over the " +
           std::to_string(kMaxRasterBlockBytes / 1048576) +
           " MB one block may take: the header is corrupt";
}

}  // namespace

std::string raster_block_problem(void* dataset) {
    const auto ds = static_cast<GDALDatasetH>(dataset);
    const int count = GDALGetRasterCount(ds);
    const char* interleave = GDALGetMetadataItem(ds, "INTERLEAVE", "IMAGE_STRUCTURE");
    if (count > 1 && interleave != nullptr && std::string(interleave) == "PIXEL")
        if (auto why = block_problem(GDALGetRasterBand(ds, 1), "band 1 (pixel interleaved)", count);
            !why.empty())
            return why;
    for (int b = 1; b <= count; ++b) {
        GDALRasterBandH band = GDALGetRasterBand(ds, b);
        const std::string name = "band " + std::to_string(b);
        if (auto why = block_problem(band, name); !why.empty()) return why;
        if (auto why = block_problem(GDALGetMaskBand(band), name + " mask"); !why.empty())
            return why;
        for (int o = 0; o < GDALGetOverviewCount(band); ++o)
            if (auto why = block_problem(GDALGetOverview(band, o),
                                         name + " overview " + std::to_string(o + 1));
                !why.empty())
                return why;
    }
    return "";
}

std::string probe_raster_pixels(void* dataset) {
    const auto ds = static_cast<GDALDatasetH>(dataset);
    const int count = GDALGetRasterCount(ds);
    if (count < 1) return "no raster band";
    if (std::string why = raster_block_problem(dataset); !why.empty()) return why;
    const int w = GDALGetRasterXSize(ds);
    const int h = GDALGetRasterYSize(ds);
    take_gdal_error();
    double value = 0.0;
    // Every band: a band-interleaved file cut short loses its last bands' blocks first.
    for (int b = 1; b <= count; ++b) {
        GDALRasterBandH band = GDALGetRasterBand(ds, b);
        for (const auto& [x, y] : {std::pair{0, 0}, std::pair{w - 1, h - 1}})
            if (GDALRasterIO(band, GF_Read, x, y, 1, 1, &value, 1, 1, GDT_Float64, 0, 0) !=
                CE_None) {
                const std::string why = take_gdal_error();
                return "band " + std::to_string(b) + ": " + (why.empty() ? "read failed" : why);
            }
    }
    return "";
}

}  // namespace offroad::geo
