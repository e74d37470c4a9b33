#pragma once
// Route: the planner's result as ordered segments tagged by how they were made, in planning
// coordinates (metres), plus what is exported with it.

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "offroad/geo/frame.hpp"

namespace offroad::route {

/// How a piece of the route was made.
enum class SegmentKind : unsigned char {
    trail,         ///< along the trail network
    offroad,       ///< grid search across open ground (A*/JPS leg)
    hybrid_astar,  ///< re-planned with Hybrid A* for curvature
    smoothed,      ///< smoothed (Voronoi field, curvature, smoothness)
};
inline constexpr int kSegmentKindCount = 4;
std::string_view to_string(SegmentKind kind);

/// Length of a polyline, in the units of its coordinates.
double polyline_length(const std::vector<geo::XY>& points);

/// One piece of the route: a polyline in planning CRS metres. Consecutive segments share their
/// join point (the last point of one is the first of the next).
struct Segment {
    SegmentKind kind = SegmentKind::offroad;
    std::vector<geo::XY> points_m;
    /// Driven backwards (a Reeds–Shepp piece of a vehicle that may reverse). Where the direction
    /// changes between two segments the route has a cusp: the vehicle stops there.
    bool reverse = false;
    /// Along a way off the surface grid (a road tunnel; a motorway for a vehicle that drives
    /// them: map::MapFeature::sealed), set on the global route: the drivable stage keeps it as
    /// it is.
    bool sealed = false;

    double length_m() const;
};

/// The whole route.
struct Route {
    std::vector<Segment> segments;

    double length_m() const;
    /// Metres per kind, for every kind that occurs, in SegmentKind order.
    std::vector<std::pair<SegmentKind, double>> length_by_kind_m() const;
    /// All points in order, join points once.
    std::vector<geo::XY> polyline_m() const;
    /// The route cut at its cusps: one polyline per run of segments driven in one direction.
    std::vector<std::vector<geo::XY>> direction_runs_m() const;
    /// Changes of direction between consecutive segments.
    int cusps() const;
    bool empty() const { return segments.empty(); }
};

/// A start or goal as the user gave it: WGS 84 position and optional compass bearing
/// (degrees clockwise from north).
struct Endpoint {
    double lon_deg = 0.0;
    double lat_deg = 0.0;
    std::optional<double> bearing_deg;
};

/// The most points RouteInfo::densify_step_m adds to a written route (see there).
inline constexpr std::size_t kMaxDensifiedPoints = 50000;

/// What is written beside the geometry.
struct RouteInfo {
    Endpoint start;
    Endpoint goal;
    /// Planner parameters as name -> value text (written as strings, in this order).
    std::vector<std::pair<std::string, std::string>> parameters;
    /// Extra numeric properties (metrics), written as numbers, in this order (the route report's
    /// are terrain::report_metrics: eta_s, climb_m, descent_m, max_grade_pct, max_slope_deg).
    std::vector<std::pair<std::string, double>> metrics;
    /// Metres per ground class name ("trail", "free", "forest", ...: terrain::RouteReport's
    /// length_by_ground_m), written as one GeoJSON object property in this order; empty: omitted.
    std::vector<std::pair<std::string, double>> length_by_ground_m;
    /// Elevation in metres at a planning point (nullopt or non-finite where unknown). When set
    /// and known at one route point at least, every exported point gets an elevation, rounded to
    /// millimetres (GeoJSON's
    /// third coordinate, GPX <ele>); points where it is unknown get it interpolated linearly
    /// along the route between the nearest known points (the nearest known one beyond the
    /// first/last). Unset, or unknown everywhere: 2-D output.
    std::function<std::optional<double>(geo::XY planning_m)> elevation_m;
    /// [0 = off] with an elevation sampler, write the route densified: every edge split into
    /// equal parts of at most this many metres (vertices kept), so the written elevations follow
    /// the terrain between the route's vertices and an ETA recomputed from the file's points
    /// matches the planner's (offroad-plan and the app use 1 m, the report's step). At most
    /// kMaxDensifiedPoints points are added: a route longer than that many steps (50 km at
    /// 1 m) is densified at its length / kMaxDensifiedPoints instead.
    double densify_step_m = 0.0;
    std::string generator = "offroad-planner";
    /// ISO 8601 UTC creation time; empty = now.
    std::string created_utc;
};

/// Current time as ISO 8601 UTC ("2026-12-13T04:13:26Z").
std::string now_utc_iso8601();

}  // namespace offroad::route
