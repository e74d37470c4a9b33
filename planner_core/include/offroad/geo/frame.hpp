#pragma once
// PlanningFrame: the metric planning CRS and grid of a map, with exact grid <-> raster pixel <-> WGS84
// transforms.

#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <ogr_spatialref.h>

class OGRGeometry;

#include "offroad/geo/raster.hpp"

namespace offroad::geo {

/// A 2-D point; which CRS it is in is said by the function that takes or returns it.
struct XY {
    double x = 0.0;
    double y = 0.0;
};

/// Square-cell planning grid, north-up in the planning CRS. Cell (c, r) spans
/// [origin_x + c*s, origin_x + (c+1)*s] x [origin_y - (r+1)*s, origin_y - r*s]; row 0 is north.
/// "Grid coordinates" (u, v) are continuous: u = column, v = row, cell centres at (c+0.5, r+0.5).
struct GridSpec {
    int width = 0;
    int height = 0;
    double cell_size_m = 1.0;
    double origin_x = 0.0;  ///< west edge, planning CRS metres
    double origin_y = 0.0;  ///< north edge, planning CRS metres

    std::size_t cell_count() const {
        return static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    }
    XY grid_to_planning(double u, double v) const {
        return {origin_x + u * cell_size_m, origin_y - v * cell_size_m};
    }
    XY planning_to_grid(double x, double y) const {
        return {(x - origin_x) / cell_size_m, (origin_y - y) / cell_size_m};
    }
};

/// Wraps an OGRCoordinateTransformation; Transform is serialised by a mutex (PROJ objects are
/// not safe to share between threads).
class CoordTransform {
public:
    CoordTransform(const OGRSpatialReference& from, const OGRSpatialReference& to);
    ~CoordTransform();
    CoordTransform(const CoordTransform&) = delete;
    CoordTransform& operator=(const CoordTransform&) = delete;

    /// Transforms in place; false if PROJ failed for any point.
    bool transform(std::vector<XY>& points) const;
    bool transform(XY& point) const;
    /// Transforms an OGR geometry in place; false if PROJ failed.
    bool transform(OGRGeometry& geometry) const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

/// The planning frame of one raster: metric CRS (the raster's own if projected in metres, else a
/// local transverse Mercator centred on the map, scale 1 at the centre), the grid covering the
/// raster's extent, and exact transforms.
class PlanningFrame {
public:
    /// Builds the frame; cell_size_m defaults to the raster's ground resolution (smaller pixel side).
    static PlanningFrame for_raster(const GeoRaster& raster, std::optional<double> cell_size_m);

    PlanningFrame(PlanningFrame&&) noexcept;
    PlanningFrame& operator=(PlanningFrame&&) noexcept;
    ~PlanningFrame();

    const GridSpec& grid() const { return grid_; }
    const OGRSpatialReference& crs() const { return crs_; }
    std::string crs_name() const { return describe_crs(crs_); }
    /// Raster pixel sides in metres at the map centre (x: along rows, y: along columns).
    double raster_pixel_width_m() const { return pixel_w_m_; }
    double raster_pixel_height_m() const { return pixel_h_m_; }

    // Exact transforms (PROJ). Each throws nothing; returns std::nullopt when PROJ fails.
    std::optional<XY> wgs84_to_planning(double lon_deg, double lat_deg) const;
    std::optional<XY> planning_to_wgs84(double x_m, double y_m) const;  ///< returns (lon, lat)
    std::optional<XY> pixel_to_planning(double px, double py) const;
    std::optional<XY> planning_to_pixel(double x_m, double y_m) const;
    std::optional<XY> wgs84_to_grid(double lon_deg, double lat_deg) const;
    std::optional<XY> grid_to_wgs84(double u, double v) const;  ///< returns (lon, lat)
    std::optional<XY> pixel_to_wgs84(double px, double py) const;
    std::optional<XY> wgs84_to_pixel(double lon_deg, double lat_deg) const;

    /// Planning-frame heading (radians, counter-clockwise from +x) of a compass bearing (degrees
    /// clockwise from true north) at a planning point; includes the grid convergence.
    std::optional<double> bearing_to_heading(double x_m, double y_m, double bearing_deg) const;
    /// The inverse: compass bearing in [0, 360) of a planning-frame heading at a planning point.
    std::optional<double> heading_to_bearing(double x_m, double y_m, double heading_rad) const;

    /// Transform from any CRS into the planning CRS (used for vector layers).
    std::unique_ptr<CoordTransform> transform_from(const OGRSpatialReference& source) const;

    /// The raster's outline in planning coordinates (densified edges, closed ring).
    const std::vector<XY>& raster_outline() const { return outline_; }

private:
    PlanningFrame() = default;

    GridSpec grid_;
    OGRSpatialReference crs_;
    OGRSpatialReference raster_crs_;
    OGRSpatialReference wgs84_;
    Affine pixel_affine_;
    double pixel_w_m_ = 0.0;
    double pixel_h_m_ = 0.0;
    std::unique_ptr<CoordTransform> to_wgs84_;
    std::unique_ptr<CoordTransform> from_wgs84_;
    std::unique_ptr<CoordTransform> raster_to_plan_;  ///< null when raster CRS == planning CRS
    std::unique_ptr<CoordTransform> plan_to_raster_;
    std::vector<XY> outline_;
};

/// WGS 84 with lon, lat axis order.
OGRSpatialReference wgs84_lonlat();

}  // namespace offroad::geo
