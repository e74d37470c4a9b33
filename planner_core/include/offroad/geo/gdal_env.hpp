#pragma once
// GDAL/OGR process set-up and error capture, so GDAL's messages become our one-line errors.

#include <string>

namespace offroad::geo {

/// Registers all GDAL/OGR drivers once and installs a quiet error handler (idempotent,
/// thread-safe).
void ensure_gdal();

/// The text of the last GDAL/OGR error on this thread, or "" if none; clears it.
std::string take_gdal_error();

/// The most memory one block (tile or strip) of a raster band may take: GDAL allocates a whole
/// block to read any pixel of it, so a header claiming a 20 GB strip must be refused before the
/// first read. Real GeoTIFFs use blocks of kilobytes to a few megabytes.
inline constexpr long long kMaxRasterBlockBytes = 256LL * 1024 * 1024;

/// "" when every band of a raster dataset (a GDALDatasetH), its mask and its overviews have
/// blocks within kMaxRasterBlockBytes (pixel interleaved: band 1's block times the band count,
/// since one block holds them all), else which one does not and its size.
std::string raster_block_problem(void* dataset);

/// Checks the block sizes (raster_block_problem), then reads the first and last pixel of every
/// band of a raster dataset (a GDALDatasetH): "" when all read, else the band and the reason
/// (GDAL's, or "read failed" when it gives none). A file cut short after its header opens but
/// fails here, before anything trusts its pixels (in a band-interleaved file the last bands are
/// cut first).
std::string probe_raster_pixels(void* dataset);

}  // namespace offroad::geo
