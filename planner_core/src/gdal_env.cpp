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

std::string probe_raster_pixels(void* dataset) {
    const auto ds = static_cast<GDALDatasetH>(dataset);
    GDALRasterBandH band = GDALGetRasterBand(ds, 1);
    if (band == nullptr) return "no raster band";
    const int w = GDALGetRasterXSize(ds);
    const int h = GDALGetRasterYSize(ds);
    take_gdal_error();
    double value = 0.0;
    for (const auto& [x, y] : {std::pair{0, 0}, std::pair{w - 1, h - 1}})
        if (GDALRasterIO(band, GF_Read, x, y, 1, 1, &value, 1, 1, GDT_Float64, 0, 0) != CE_None) {
            const std::string why = take_gdal_error();
            return why.empty() ? "read failed" : why;
        }
    return "";
}

}  // namespace offroad::geo
