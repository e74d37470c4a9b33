#include "offroad/geo/gdal_env.hpp"

#include <cstdint>
#include <mutex>
#include <string>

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
    while (!message.empty() && (message.back() == '\n' || message.back() == ' ')) message.pop_back();
    for (char& ch : message)
        if (ch == '\n') ch = ' ';
    return message;
}

}  // namespace offroad::geo
