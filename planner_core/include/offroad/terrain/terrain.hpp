#pragma once
// Terrain: a digital elevation model warped into the planning CRS (GDAL's warper) at about its own
// resolution, its slope by Horn's method (GDAL's DEM processing, what `gdaldem slope` computes),
// both sampled bilinearly at any planning point.

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "offroad/common/diagnostics.hpp"
#include "offroad/geo/frame.hpp"

namespace offroad::terrain {

/// How a DEM is read. Defaults in brackets.
struct DemOptions {
    /// [false] a DEM whose extent covers less than 99.9 % of the map is an error (InputError
    /// "DEM F covers only 63.2 % of the map; --allow-partial-dem plans the rest as unknown
    /// ground"); true: a warning, and the uncovered cells are unknown ground (see Terrain). A DEM
    /// covering none of it ("does not cover the map") is an error either way; no-data cells
    /// inside its extent are a warning either way.
    bool allow_partial = false;
};

/// A DEM on a regular north-up grid in the planning CRS: elevation (metres) and slope (degrees,
/// Horn) per pixel, NaN where the DEM has no data. Cells where the DEM has no data (or that it
/// does not cover) are unknown: elevation_m and slope_deg return nullopt there, and the planner
/// treats them as passable at the off-road speed of their ground with no grade (never as 0 m).
/// Immutable after construction; safe to share read-only between threads.
class Terrain {
public:
    /// Opens any GDAL raster with a CRS (GeoTIFF, SRTM .hgt, VRT) holding one band of
    /// elevations (of any real or integer type; an alpha band after it marks where there is
    /// data, as does a no-data value), warps it to the frame's planning CRS over the grid's
    /// extent (plus a margin of 2 DEM pixels) at about the DEM's own resolution (bilinear
    /// resampling), and computes the slope. Throws common::InputError naming the file:
    /// unreadable, several bands of values (a colour or multi-band image), complex values, a
    /// block over geo::kMaxRasterBlockBytes, no CRS, not covering the map (unless
    /// options.allow_partial). Warnings (no-data cells inside the map, partial cover) go to
    /// diagnostics.
    static Terrain load(const std::string& path, const geo::PlanningFrame& frame,
                        const DemOptions& options, common::Diagnostics& diagnostics);

    /// A DEM given as elevations on a north-up grid in planning metres (tests, synthetic maps):
    /// pixel (c, r) covers [west_m + c p, west_m + (c+1) p] x [north_m - (r+1) p, north_m - r p],
    /// p = pixel_m; NaN = no data. The slope is computed the same way as by load.
    static Terrain from_elevation(std::vector<float> elevation_m, int width, int height,
                                  double west_m, double north_m, double pixel_m);

    /// Bilinear elevation at a planning point; nullopt outside the DEM or next to no-data.
    std::optional<double> elevation_m(geo::XY p_m) const;
    /// Bilinear Horn slope (degrees) at a planning point; nullopt outside or next to no-data.
    std::optional<double> slope_deg(geo::XY p_m) const;

    int width() const;
    int height() const;
    double pixel_m() const;  ///< pixel side of the warped DEM, metres
    double west_m() const;
    double north_m() const;
    /// Share (0..1) of the planning grid's cells whose centre has an elevation (load: sampled
    /// on about 1e6 cell centres; from_elevation: the share of its own pixels with data).
    double coverage() const;
    const std::string& source() const;  ///< the file it was read from ("" for from_elevation)
    std::size_t memory_bytes() const;
    /// The warped elevation raster (row-major, NaN = no data), e.g. for a hillshade.
    const std::vector<float>& elevation_raster() const;
    /// The Horn slope raster in degrees (row-major, NaN = no data).
    const std::vector<float>& slope_raster() const;

    struct Data;  ///< defined by the implementation

private:
    explicit Terrain(std::shared_ptr<const Data> data);
    std::shared_ptr<const Data> data_;
};

}  // namespace offroad::terrain
