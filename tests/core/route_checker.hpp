#pragma once
// Test-only route checker, independent of the planner: reads the original vector files (every
// layer) with OGR, reprojects them and the route with OGR into UTM, and measures clearances,
// the route's ends, its curvature and its place on the map with GEOS.

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

class OGRGeometry;

namespace offroad::test {

/// One obstacle source: polygons are used as they are; lines and points are buffered by
/// buffer_m (half the physical width). A line or point whose buffer comes out as 0 m (or less)
/// is an error, not an obstacle that vanishes: give the file a buffer (FILE:BUFFER_M in the CLI).
/// Bridge features (see VectorRouteChecker) cut their decks out of the lines of waterway sources.
struct ObstacleSource {
    std::string path;
    double buffer_m = 0.0;         ///< for lines and points (a diameter_crown tag: half of it)
    bool waterway_widths = false;  ///< river 5 m, stream/canal/ditch/drain 1.5 m half-width
};

/// Why VectorRouteChecker::verdict rejected a route.
enum class RouteProblem {
    none,         ///< the route passes
    unreadable,   ///< the route file cannot be read or reprojected
    no_route,     ///< the file has no role=route LineString
    off_start,    ///< the route does not start within the end tolerance of the start
    off_goal,     ///< the route does not end within the end tolerance of the goal
    outside_map,  ///< the route leaves the map raster, or passes closer than allowed to its edge
    curvature,    ///< |curvature| over the limit somewhere
    obstacle,     ///< the route passes closer than allowed to an obstacle
};

/// Short name of a problem ("none", "unreadable", ..., "obstacle").
std::string_view to_string(RouteProblem p);

/// The outcome of one check: what is wrong (the first problem found) and a one-line
/// description of it ("" when the route passes).
struct RouteVerdict {
    RouteProblem problem = RouteProblem::none;
    std::string message;
    bool ok() const { return problem == RouteProblem::none; }
};

/// Checks exported routes against the original vectors. Every input problem is an exception
/// (std::runtime_error naming the file and, where it applies, the feature): a file that cannot
/// be opened, a feature without geometry, a feature that cannot be reprojected, a line or point
/// with a 0 m buffer, a bridge whose width is unknown.
class VectorRouteChecker {
  public:
    /// utm_epsg: the metric CRS for the checks (e.g. 32734). bridge_files: features tagged
    /// bridge=* (other than "no") cut their deck out of waterway lines: the line buffered by half
    /// its width (the `width` tag in metres, else 3 m for highway=track|path|footway|bridleway|
    /// cycleway and 6 m for other highways, as the planner's map builder paints bridges; polygon
    /// parts carve nothing). map_raster: when given, routes must stay on that raster's footprint
    /// (its georeferenced rectangle; no-data areas inside it are not checked) and keep the
    /// clearance from its edge, as the planner treats the outside of the map as blocked.
    VectorRouteChecker(const std::vector<ObstacleSource>& sources,
                       const std::vector<std::string>& bridge_files, int utm_epsg,
                       const std::string& map_raster = {});
    ~VectorRouteChecker();
    VectorRouteChecker(const VectorRouteChecker&) = delete;
    VectorRouteChecker& operator=(const VectorRouteChecker&) = delete;

    /// The route in `geojson_path` (the role=route feature) passes when it starts/ends within
    /// end_tolerance_m of the given lon/lat, stays on the map (when one was given) keeping
    /// clearance_m - tolerance_m from its edge, has |curvature| <= max_curvature when
    /// max_curvature > 0 (resampled at 1 m, each run of segments driven in one direction on its
    /// own: a cusp is a stop, not a turn) and keeps at least clearance_m - tolerance_m from every
    /// obstacle. Else the first problem, in that order.
    RouteVerdict verdict(const std::string& geojson_path, double clearance_m, double tolerance_m,
                         double start_lon, double start_lat, double goal_lon, double goal_lat,
                         double end_tolerance_m = 1.0, double max_curvature = 0.0) const;
    /// verdict(...).message: "" when the route passes, else a one-line description.
    std::string check(const std::string& geojson_path, double clearance_m, double tolerance_m,
                      double start_lon, double start_lat, double goal_lon, double goal_lat,
                      double end_tolerance_m = 1.0, double max_curvature = 0.0) const;
    /// Largest |curvature| (1/m) of the line resampled every step_m (turning angle over the mean
    /// of the two steps), in the checker's own UTM frame: samples every step_m from the start,
    /// plus the last three at step_m spacing ending at the line's end, so the final partial step
    /// is measured too; a line shorter than two steps (and at least 0.2 steps long) is measured
    /// at its ends and its middle.
    static double max_curvature_of(const OGRGeometry& line_utm, double step_m);

    /// Compass bearings (degrees clockwise from true north, [0, 360)) of the vehicle at the
    /// route's ends, from the segments' own lon/lat coordinates (great-circle initial bearing; no
    /// planner code involved): from the first point to the first vertex >= 0.2 m away within its
    /// run of one direction, and likewise at the end, turned by 180 degrees where that run is
    /// driven backwards. nullopt when the file has no segments.
    static std::optional<std::pair<double, double>> end_bearings_deg(
        const std::string& geojson_path);
    /// The role=segment features (of every layer) in index order, joined into runs of one
    /// direction: (driven backwards, lon/lat points). Empty when the file cannot be read.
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
