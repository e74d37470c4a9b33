#pragma once
// Route quality metrics of the paper's Table 2: curvature standard deviation (CSD), minimum
// obstacle distance (MOD) and maximum |curvature|, measured on the route resampled uniformly.

#include <vector>

#include "offroad/geo/frame.hpp"
#include "offroad/map/intermediate_map.hpp"
#include "offroad/route/route.hpp"

namespace offroad::route {

struct RouteMetrics {
    double length_m = 0.0;
    double csd = 0.0;                ///< standard deviation of curvature, 1/m
    double max_abs_curvature = 0.0;  ///< 1/m
    double mod_m = 0.0;              ///< minimum distance from the route to a blocked cell centre (capped)
    int cusps = 0;                   ///< stops to change between forward and reverse
};

/// Points every step_m along a polyline (first and last exactly), planning metres.
std::vector<geo::XY> resample(const std::vector<geo::XY>& polyline, double step_m);

/// Discrete curvature at interior points of a uniformly resampled polyline: turning angle divided
/// by the mean of the two adjacent step lengths (signed, left turns positive).
std::vector<double> curvatures(const std::vector<geo::XY>& points);

/// Curvatures (as curvatures()) of each of the route's direction runs resampled at step_m: a cusp,
/// where the vehicle stops and reverses, is not a turn.
std::vector<double> route_curvatures(const Route& route, double step_m = 1.0);

/// Metrics of a route on a map: curvature on the route's direction runs resampled at step_m; MOD
/// from exact distance fields of map windows along the route, capped at mod_cap_m.
RouteMetrics measure(const Route& route, const map::IntermediateMap& map, double step_m = 1.0,
                     double mod_cap_m = 20.0);

}  // namespace offroad::route
