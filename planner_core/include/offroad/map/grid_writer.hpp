#pragma once
// Writes the intermediate map as a GeoTIFF of class codes (with colour table and class names) in
// the grid's CRS, for checking over the orthophoto in a GIS.

#include <string>

#include "offroad/geo/frame.hpp"
#include "offroad/map/intermediate_map.hpp"

namespace offroad::map {

/// Writes atomically (temporary file in the same directory, then rename). Throws
/// common::InputError naming the path when it cannot be written.
void write_grid_geotiff(const IntermediateMap& map, const geo::PlanningFrame& frame,
                        const std::string& path);

}  // namespace offroad::map
