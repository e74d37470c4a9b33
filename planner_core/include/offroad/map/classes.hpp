#pragma once
// Feature classes (what a vector feature is) and cell classes (what one grid cell of the
// intermediate map holds).

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace offroad::map {

/// Class of an input feature.
enum class FeatureClass : std::uint8_t {
    trail,       ///< off-road trail network (paper's trails): traversable, preferred
    road,        ///< other roads: traversable
    obstacle,    ///< buildings, walls, fences: blocked
    water,       ///< rivers, streams, lakes, dams: blocked (bridges excepted)
    tree,        ///< trees (crowns): blocked
    restricted,  ///< user keep-out: blocked, overrides everything
    passable,    ///< user-passable: clears obstacle/water/tree under it
};
inline constexpr int kFeatureClassCount = 7;

/// Class of a grid cell; stored as one byte per cell.
enum class CellClass : std::uint8_t {
    free = 0,
    trail = 1,
    road = 2,
    obstacle = 3,
    water = 4,
    tree = 5,
    restricted = 6,
    outside = 7,  ///< outside the raster or where it has no data
};
inline constexpr int kCellClassCount = 8;

std::string_view to_string(FeatureClass c);
std::string_view to_string(CellClass c);
std::optional<FeatureClass> feature_class_from_string(std::string_view name);

/// Whether a vehicle may enter a cell of this class.
constexpr bool is_traversable(CellClass c) {
    return c == CellClass::free || c == CellClass::trail || c == CellClass::road;
}
constexpr bool is_traversable(std::uint8_t code) {
    return is_traversable(static_cast<CellClass>(code));
}

/// Whether lines and points of this class block (and so are buffered by their width).
constexpr bool is_blocking(FeatureClass c) {
    return c == FeatureClass::obstacle || c == FeatureClass::water || c == FeatureClass::tree ||
           c == FeatureClass::restricted;
}

/// Display colour of a cell class (RGBA), used by the grid GeoTIFF colour table and the GUI.
struct Rgba {
    std::uint8_t r, g, b, a;
};
Rgba cell_colour(CellClass c);

}  // namespace offroad::map
