#pragma once
// Writes the intermediate map as a GeoTIFF of class codes (with colour table and class names) in
// the grid's CRS, for checking over the orthophoto in a GIS. One byte per cell: class and ground
// as one enumeration, see classes.hpp (the byte is the CellClass value, 0..17: free, trail, road,
// obstacle, water, tree, restricted, outside, forest, scrub, grass, wetland, loose, rock, built,
// steep, ford, barrier); entry i of the colour table is cell_colour(i) and category name i is
// to_string(i).

#include <string>

#include "offroad/geo/frame.hpp"
#include "offroad/map/intermediate_map.hpp"

namespace offroad::map {

/// Writes atomically (temporary file in the same directory, then rename; GDAL's side-car
/// <path>.aux.xml, which holds the category names, is renamed with it). Throws
/// common::InputError naming the path when it cannot be written.
void write_grid_geotiff(const IntermediateMap& map, const geo::PlanningFrame& frame,
                        const std::string& path);

}  // namespace offroad::map
