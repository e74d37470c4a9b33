#pragma once
// RouteReport: what a route means on the ground — ETA by the vehicle profile, metres per ground
// class, climb and descent, the steepest grade along it and the steepest terrain under it, and
// its elevation profile — measured by sampling the route every step_m.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "offroad/map/intermediate_map.hpp"
#include "offroad/route/route.hpp"
#include "offroad/terrain/profile.hpp"
#include "offroad/terrain/terrain.hpp"

namespace offroad::terrain {

/// One sample of the route's elevation profile.
struct ProfileSample {
    double distance_m = 0.0;            ///< along the route from the start
    geo::XY position_m;                 ///< planning metres
    std::optional<double> elevation_m;  ///< nullopt without a DEM or on no-data
    double grade_pct = 0.0;  ///< along travel over the step that ends here (0 at the start)
    map::CellClass cls = map::CellClass::free;  ///< the grid cell under the sample
};

struct RouteReport {
    /// Seconds: sum over steps of step length / (speed of the cell class at the step's midpoint
    /// x grade factor of the step). A step on an impassable class counts at 1 km/h.
    double eta_s = 0.0;
    /// Metres per cell class that occurs ("trail", "road", "free", "forest", ...), class order.
    std::vector<std::pair<std::string, double>> length_by_ground_m;
    double climb_m = 0.0;        ///< sum of positive elevation steps (0 without a DEM)
    double descent_m = 0.0;      ///< sum of negative elevation steps, as a positive number
    double max_grade_pct = 0.0;  ///< largest |grade| of any step along the route
    double max_slope_deg = 0.0;  ///< largest terrain slope (Horn) at any sample
    bool has_elevation = false;  ///< a DEM was given and covered some of the route
    std::vector<ProfileSample> samples;
};

/// Measures the route (planning metres) every step_m (and at its end). terrain may be null.
/// Samples lie on the route's polyline at distances 0, step_m, 2 step_m, ... and its length; a
/// step is the stretch of the polyline between two samples (its length is the arc length, so the
/// steps add up to the route's length). The class of a sample or a step midpoint is the map cell
/// under it (outside the grid: outside). A step's grade is (z_end - z_start) / step length when
/// both ends have an elevation, else 0. An empty route gives an empty report. Throws
/// std::invalid_argument when step_m is not > 0.
RouteReport report_route(const route::Route& route, const map::IntermediateMap& map,
                         const Terrain* terrain, const VehicleProfile& profile,
                         double step_m = 1.0);

/// The report's numbers for route::RouteInfo::metrics, in this order: eta_s, climb_m, descent_m,
/// max_grade_pct, max_slope_deg (the elevation ones are 0 when !has_elevation).
std::vector<std::pair<std::string, double>> report_metrics(const RouteReport& report);

}  // namespace offroad::terrain
