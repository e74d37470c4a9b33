#pragma once
// Route export to GeoJSON (RFC 7946) and GPX 1.1 through OGR, written atomically.

#include <string>

#include "offroad/geo/frame.hpp"
#include "offroad/route/route.hpp"

namespace offroad::route {

/// GeoJSON FeatureCollection in WGS 84 lon/lat (at most 7 decimals): first Feature the whole
/// route as one LineString with "role":"route" and properties length_m, length_by_kind_m
/// (object kind -> m), length_by_ground_m (object class -> m, when info has it), start and goal
/// (objects lon, lat, bearing_deg or null), parameters (object), the metrics, created,
/// generator; then one Feature per segment with
/// "role":"segment", "kind", "index" and "length_m". With info.elevation_m every position is
/// [lon, lat, elevation_m] (RFC 7946 section 3.1.1; see RouteInfo::elevation_m for unknown
/// points). Throws common::InputError naming the path
/// when it cannot be written; an existing file is replaced only when the new one is complete.
void write_geojson(const Route& route, const geo::PlanningFrame& frame, const RouteInfo& info,
                   const std::string& path);

/// GPX 1.1: one trk with one trkseg per segment, and one rte whose rtepts are the route's start,
/// the joins between segments and its end. With info.elevation_m every point has <ele> (the same
/// elevations as write_geojson). Same error and atomicity rules as write_geojson.
void write_gpx(const Route& route, const geo::PlanningFrame& frame, const RouteInfo& info,
               const std::string& path);

}  // namespace offroad::route
