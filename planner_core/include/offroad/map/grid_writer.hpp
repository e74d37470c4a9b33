#pragma once
// Writes the intermediate map as a GeoTIFF of class codes (with colour table and class names) in
// the grid's CRS, for checking over the orthophoto in a GIS. One byte per cell: class and ground
// as one enumeration, see classes.hpp (the byte is the CellClass value, 0..17: free, trail, road,
// obstacle, water, tree, restricted, outside, forest, scrub, grass, wetland, loose, rock, built,
// steep, ford, barrier); entry i of the colour table is cell_colour(i) and category name i is
// to_string(i). With the map's structures, a second band "structure" codes each cell's
// crossing (StructureKind: 0 none, 1 bridge, 2 tunnel, 3 level_crossing, 4 ford, 5 gate,
// 6 barrier_node), with its category names (GeoTIFF keeps a colour table on band 1 only; the
// colours are map::structure_colour), so bridges, tunnels, level crossings,
// fords and barrier nodes show apart from the trail and road cells they lie on.

#include <string>
#include <vector>

#include "offroad/geo/frame.hpp"
#include "offroad/map/crossings.hpp"
#include "offroad/map/intermediate_map.hpp"

namespace offroad::map {

/// Writes atomically (temporary file in the same directory, then rename; GDAL's side-car
/// <path>.aux.xml, which holds the category names, is renamed with it). Throws
/// common::InputError naming the path when it cannot be written.
/// structures: when given (map_structures), the second band.
void write_grid_geotiff(const IntermediateMap& map, const geo::PlanningFrame& frame,
                        const std::string& path,
                        const std::vector<MapStructure>* structures = nullptr);

}  // namespace offroad::map
