#pragma once
// Test-only route checker, independent of the planner: reads the original vector files with OGR,
// reprojects them and the route with OGR into UTM, and measures clearances with GEOS.

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

class OGRGeometry;

namespace offroad::test {

/// One obstacle source: polygons are used as they are; lines and points are buffered by
/// buffer_m (half the physical width). Features tagged bridge=* in `bridges` files cut gaps into
/// line obstacles (rivers) where they cross.
struct ObstacleSource {
    std::string path;
    double buffer_m = 0.0;             ///< for lines and points (a diameter_crown tag: half of it)
    bool waterway_widths = false;      ///< river 5 m, stream/canal/ditch/drain 1.5 m half-width
};

class VectorRouteChecker {
public:
    /// utm_epsg: the metric CRS for the checks (e.g. 32734).
    VectorRouteChecker(const std::vector<ObstacleSource>& sources,
                       const std::vector<std::string>& bridge_files, int utm_epsg);
    ~VectorRouteChecker();

    /// "" when the route in `geojson_path` (the role=route feature) keeps at least
    /// clearance_m - tolerance_m from every obstacle, starts/ends within end_tolerance_m of the
    /// given lon/lat and, when max_curvature > 0, has |curvature| <= max_curvature resampled at
    /// 1 m (each run of segments driven in one direction on its own: a cusp is a stop, not a
    /// turn); else a one-line description of the first problem.
    std::string check(const std::string& geojson_path, double clearance_m, double tolerance_m,
                      double start_lon, double start_lat, double goal_lon, double goal_lat,
                      double end_tolerance_m = 1.0, double max_curvature = 0.0) const;
    /// Largest |curvature| (1/m) of the route resampled every step_m by OGR (turning angle over
    /// step), in the checker's own UTM frame.
    static double max_curvature_of(const OGRGeometry& line_utm, double step_m);

    /// Compass bearings (degrees clockwise from true north, [0, 360)) of the vehicle at the
    /// route's ends, from the segments' own lon/lat coordinates (great-circle initial bearing; no
    /// planner code involved): from the first point to the first vertex >= 0.2 m away within its
    /// run of one direction, and likewise at the end, turned by 180 degrees where that run is
    /// driven backwards. nullopt when the file has no segments.
    static std::optional<std::pair<double, double>> end_bearings_deg(const std::string& geojson_path);
    /// The role=segment features in index order, joined into runs of one direction: (driven
    /// backwards, lon/lat points). Empty when the file cannot be read.
    static std::vector<std::pair<bool, std::vector<std::array<double, 2>>>> direction_runs(
        const std::string& geojson_path);
    /// Smallest difference between two compass bearings, degrees in [0, 180].
    static double bearing_difference_deg(double a_deg, double b_deg);

    /// Distance in metres from a lon/lat point to the nearest obstacle (0 inside).
    double distance_to_obstacles(double lon, double lat) const;
    std::size_t obstacle_count() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace offroad::test
