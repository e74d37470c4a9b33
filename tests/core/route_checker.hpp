#pragma once
// Test-only route checker, independent of the planner: reads the original vector files (every
// layer) with OGR, reprojects them and the route with OGR into UTM, and measures clearances,
// the route's ends, its curvature and its place on the map with GEOS; with a DEM, the terrain
// slope along the route from its own GDALWarp + GDALDEMProcessing slope raster; with a written
// class grid and a vehicle profile, the route's ETA recomputed from the grid's cells. Also
// GridConnectivity: whether two points are connected on a written class grid at a clearance.

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

class OGRGeometry;

namespace offroad::test {

/// Class bytes of a written grid the checker knows (free 0 ... steep 15, ford 16, barrier 17).
inline constexpr int kGridClasses = 18;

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
    slope,        ///< the terrain under the route is steeper than the limit + tolerance
    eta,          ///< the route's eta_s differs from the recomputed ETA by more than allowed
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

/// The checker's own terrain: the DEM warped with GDALWarp to the checker's metric CRS (bilinear,
/// at the resolution gdalwarp chooses by default: about the DEM's own), then its slope by
/// GDALDEMProcessing "slope" -compute_edges (Horn's method) — what `gdalwarp -t_srs EPSG:N -r
/// bilinear` followed by `gdaldem slope -compute_edges` writes. Both sampled bilinearly between
/// pixel centres (nullopt outside the raster or next to no-data). Throws std::runtime_error naming
/// the file when it cannot be read or warped.
class CheckerDem {
  public:
    CheckerDem(const std::string& dem_path, int epsg);
    ~CheckerDem();
    CheckerDem(const CheckerDem&) = delete;
    CheckerDem& operator=(const CheckerDem&) = delete;
    /// At a point in the checker's CRS (metres).
    std::optional<double> elevation_m(double x, double y) const;
    std::optional<double> slope_deg(double x, double y) const;
    double pixel_m() const;  ///< pixel side of the warped DEM (x), metres
    const std::string& path() const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

/// What the ETA check needs of a vehicle profile, in its own words: speed (km/h) per class byte of
/// the written grid (0 = impassable, counted at 1 km/h as the planner's report does) and the
/// grade function documented for terrain::GradeSpeed, recomputed here: with g = rise / run along
/// travel and g_c = critical_grade_pct / 100 (or tan(max_slope_deg) when that is 0), the speed
/// factor is max(min_factor, 1 - (g / g_c)^2) uphill and max(min_factor, 1 - downhill_weight
/// (|g| / g_c)^2) downhill.
struct EtaProfile {
    std::string name;
    std::array<double, kGridClasses> speed_kmh{};
    double max_slope_deg = 20.0;
    double critical_grade_pct = 0.0;
    double downhill_weight = 0.5;
    double min_factor = 0.2;

    /// A preset name or a profile JSON file (read by the library's profile reader: the speeds are
    /// input data; the ETA arithmetic is this checker's own). Throws std::runtime_error.
    static EtaProfile from_spec(const std::string& spec);
    double grade_factor(double grade) const;
};

/// Where the terrain under a route is steepest (sampled every 1 m in the checker's CRS).
struct SlopeAlong {
    double max_slope_deg = 0.0;
    double lon = 0.0, lat = 0.0;  ///< of the steepest sample
    double distance_m = 0.0;      ///< of the steepest sample along the route
    int samples = 0;
    int unknown_samples = 0;  ///< outside the DEM or next to its no-data
    int exempt_samples = 0;   ///< on a mapped way's corridor (set_engineered_ways): not checked
};

/// Checks exported routes against the original vectors. Every input problem is an exception
/// (std::runtime_error naming the file and, where it applies, the feature): a file that cannot
/// be opened, a feature without geometry, a feature that cannot be reprojected, a line or point
/// with a 0 m buffer, a bridge whose width is unknown.
class VectorRouteChecker {
  public:
    /// utm_epsg: the metric CRS for the checks (e.g. 32734). bridge_files: features tagged
    /// bridge=* (other than "no") cut their deck out of waterway lines: the line buffered by half
    /// its width (the `width` tag in metres, else the `est_width` tag, else — when a
    /// man_made=bridge polygon of these files holds the line's middle — that outline's chord
    /// across the line there, else 3 m for highway=track|path|footway|bridleway|cycleway and 6 m
    /// for other highways, as the README says bridges are painted; polygon parts carve nothing).
    /// map_raster: when given, routes must stay on that raster's footprint (its georeferenced
    /// rectangle; no-data areas inside it are not checked) and keep the clearance from its edge, as
    /// the planner treats the outside of the map as blocked.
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

    /// Adds the slope check to verdict (after the obstacle check): the terrain slope sampled
    /// every 1 m along the route (CheckerDem in the checker's CRS) must be <= max_slope_deg +
    /// tolerance_deg. Throws std::runtime_error when the DEM cannot be read.
    void set_slope_limit(const std::string& dem_path, double max_slope_deg,
                         double tolerance_deg = 1.0);
    /// The README's rule that a mapped way is engineered: route samples within half its width
    /// + 1 m of a line of these files tagged highway=* other than path, footway, bridleway,
    /// cycleway, steps and pedestrian (a car's roads and tracks; width: the width tag in metres,
    /// else 3 m for a track, 6 m for other highways) are left out of the slope check; the
    /// hillside slope there is not the way's. Throws std::runtime_error for an unreadable file.
    void set_engineered_ways(const std::vector<std::string>& files);
    /// A DEM for the ETA check's grade only (no slope limit); set_slope_limit sets it too.
    void set_dem(const std::string& dem_path);
    /// Adds the ETA check to verdict (last): the role=route feature's eta_s property must be
    /// within relative_tolerance of recompute_eta_s. Throws std::runtime_error when the grid
    /// cannot be read (not a north-up one-band byte raster with a CRS).
    void set_eta_check(const std::string& grid_path, const EtaProfile& profile,
                       double relative_tolerance = 0.02);
    /// The ETA (seconds) recomputed from the route file: the route resampled every 1 m (plus
    /// the final partial step) in the checker's CRS; each step's class is the grid's byte under
    /// the step's midpoint, its speed the profile's for that class x the grade factor of the
    /// step, with the grade from the route's Z coordinates (the
    /// exported elevations), or else from the DEM (set_dem / set_slope_limit), else level. nullopt
    /// when the file has no route or no ETA check is set.
    std::optional<double> recompute_eta_s(const std::string& geojson_path) const;
    /// The route's own eta_s property (the role=route feature's); nullopt when it has none.
    std::optional<double> route_eta_s(const std::string& geojson_path) const;
    /// The steepest terrain under the route; nullopt without a DEM or a readable route.
    std::optional<SlopeAlong> slope_along(const std::string& geojson_path) const;

    /// Distance in metres from a lon/lat point to the nearest obstacle (0 inside).
    double distance_to_obstacles(double lon, double lat) const;
    std::size_t obstacle_count() const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

/// Connectivity on a written class grid (offroad-plan info --write-grid: one byte per cell, the
/// cell class), independent of the planner's OccupancyGrid: a cell is usable when its class is
/// traversable (free, trail, road, the ground classes 8..14; and, with a profile, its speed is
/// > 0) and the distance between its centre and the centre of every blocked cell — the cells
/// beyond the grid's edge count as blocked — is more than clearance_m + 1e-4 m (the planner's
/// first-try rule, collision::clears). The blocked cells that touch a usable one are dilated by
/// the disc of that radius (own code), then usable cells are joined 4-connected (the same
/// components as 8-connected moves without corner cutting) by union-find over row runs.
class GridConnectivity {
  public:
    /// Throws std::runtime_error naming the file when it cannot be read (not a north-up, square-
    /// celled one-band raster with a CRS).
    GridConnectivity(const std::string& grid_path, double clearance_m,
                     const EtaProfile* profile = nullptr);
    ~GridConnectivity();
    GridConnectivity(const GridConnectivity&) = delete;
    GridConnectivity& operator=(const GridConnectivity&) = delete;

    struct Answer {
        bool connected = false;
        std::string why;  ///< "" when connected, else why not (an end not usable, no path)
    };
    Answer connected(double start_lon, double start_lat, double goal_lon, double goal_lat) const;
    std::size_t usable_cells() const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace offroad::test
