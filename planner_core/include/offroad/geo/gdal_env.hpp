#pragma once
// GDAL/OGR process set-up and error capture, so GDAL's messages become our one-line errors.

#include <string>

namespace offroad::geo {

/// Registers all GDAL/OGR drivers once and installs a quiet error handler (idempotent,
/// thread-safe).
void ensure_gdal();

/// The text of the last GDAL/OGR error on this thread, or "" if none; clears it.
std::string take_gdal_error();

/// Reads band 1's first and last pixel of a raster dataset (a GDALDatasetH): "" when both read,
/// else GDAL's reason ("read failed" when it gives none). A file cut short after its header opens
/// but fails here, before anything trusts its pixels.
std::string probe_raster_pixels(void* dataset);

}  // namespace offroad::geo
