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
    passable,    ///< user-passable: clears obstacle/water/tree/steep under it
    ground,      ///< ground cover (forest, scrub, grass, wetland, ...): traversable at its speed
    /// railways at grade and limited-access roads (motorways): blocked, painted as obstacle
    /// cells, crossed only on bridges, in tunnels and at level crossings (tag_rules.hpp)
    rail_motorway,
};
inline constexpr int kFeatureClassCount = 9;

/// Ground cover of a traversable off-road cell: what the vehicle profile gives a speed for.
/// `open` is ground no data classifies (and cells of unknown cover): the off-road default.
enum class GroundClass : std::uint8_t { open, forest, scrub, grass, wetland, loose, rock, built };
inline constexpr int kGroundClassCount = 8;

/// Class of a grid cell; stored as one byte per cell. Class and ground share the byte as one
/// enumeration: a traversable off-road cell is `free` (open ground) or one of the ground classes
/// 8..14; a trail, road or ford cell is driven at its own speed whatever lies under it, and a
/// blocked cell has no ground, so no cell needs both. `steep`: ground steeper than the vehicle's
/// slope limit (blocked like an obstacle). 18 classes: the cost search's per-block class sets
/// are 32-bit masks, so up to 32 fit.
enum class CellClass : std::uint8_t {
    free = 0,  ///< open ground (GroundClass::open)
    trail = 1,
    road = 2,
    obstacle = 3,
    water = 4,
    tree = 5,
    restricted = 6,
    outside = 7,  ///< outside the raster or where it has no data
    forest = 8,
    scrub = 9,
    grass = 10,  ///< grass, meadow, crop
    wetland = 11,
    loose = 12,  ///< sand, beach, scree, shingle
    rock = 13,   ///< bare rock
    built = 14,  ///< residential, industrial, commercial land
    steep = 15,  ///< steeper than the slope limit: blocked
    /// a ford's deck through water (ford=yes on a way, or 10 m of a way each side of a ford=yes
    /// node): driven at the profile's ford speed (VehicleAccess::ford_kmh), part of the network
    ford = 16,
    /// a railway at grade or a limited-access road (motorway) no deck crosses: blocked
    barrier = 17,
};
inline constexpr int kCellClassCount = 18;
static_assert(kCellClassCount <= 32, "the cost search's per-block class masks are 32-bit");

std::string_view to_string(FeatureClass c);
std::string_view to_string(CellClass c);
std::optional<FeatureClass> feature_class_from_string(std::string_view name);
std::string_view to_string(GroundClass g);
/// "open", "forest", ... (to_string's words); nullopt for anything else.
std::optional<GroundClass> ground_class_from_string(std::string_view name);
/// "free", "trail", ..., "steep" (to_string's words, plus the ground words: "open" = free);
/// nullopt for anything else.
std::optional<CellClass> cell_class_from_string(std::string_view name);

/// The cell class of off-road ground of this cover (open -> free).
constexpr CellClass ground_cell(GroundClass g) {
    return g == GroundClass::open ? CellClass::free
                                  : static_cast<CellClass>(7 + static_cast<int>(g));
}
/// The ground of a traversable off-road cell (free -> open); nullopt for trail, road, blocked.
constexpr std::optional<GroundClass> ground_of(CellClass c) {
    if (c == CellClass::free) return GroundClass::open;
    const int v = static_cast<int>(c);
    if (v >= 8 && v <= 14) return static_cast<GroundClass>(v - 7);
    return std::nullopt;
}

/// Whether a cell of this class is part of the mapped network (trail, road, ford): priced as a
/// way (the length objective's 1 per metre), not as off-road ground.
constexpr bool is_network(CellClass c) {
    return c == CellClass::trail || c == CellClass::road || c == CellClass::ford;
}

/// Whether a vehicle may enter a cell of this class.
constexpr bool is_traversable(CellClass c) {
    return c == CellClass::free || c == CellClass::trail || c == CellClass::road ||
           c == CellClass::ford || ground_of(c).has_value();
}
constexpr bool is_traversable(std::uint8_t code) {
    return is_traversable(static_cast<CellClass>(code));
}

/// Whether lines and points of this class block (and so are buffered by their width).
constexpr bool is_blocking(FeatureClass c) {
    return c == FeatureClass::obstacle || c == FeatureClass::water || c == FeatureClass::tree ||
           c == FeatureClass::restricted;  // ground is traversable
}

/// Display colour of a cell class (RGBA), used by the grid GeoTIFF colour table and the GUI.
struct Rgba {
    std::uint8_t r, g, b, a;
};
Rgba cell_colour(CellClass c);

}  // namespace offroad::map
