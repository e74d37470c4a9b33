#pragma once
// The map's crossings (issue 26 point 8): its structures — bridge, tunnel, level-crossing and
// ford decks, barrier nodes — as drawn by --write-grid's second band and the app's overlay, and
// the ones a route uses, in order along it.

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "offroad/geo/frame.hpp"
#include "offroad/map/map_builder.hpp"
#include "offroad/map/rasterize.hpp"

namespace offroad::map {

/// One crossing of a route.
struct RouteCrossing {
    /// "bridge", "tunnel", "level_crossing", "ford", or a barrier node's kind ("gate",
    /// "lift_gate", ...).
    std::string kind;
    geo::XY position_m;  ///< the deck's middle or the node, planning metres
    double along_m;      ///< where the route passes it: metres from the route's start
};

/// What a structure of the map is; the value is its code in --write-grid's "structure" band.
enum class StructureKind : std::uint8_t {
    none = 0,
    bridge = 1,          ///< a deck over water, rails or a road (bridge=*)
    tunnel = 2,          ///< a building passage's deck, or an underground way the vehicle drives
    level_crossing = 3,  ///< a way's deck over the rails at a railway=level_crossing node
    ford = 4,            ///< a ford's deck through water
    gate = 5,            ///< a barrier node that leaves its way open to the vehicle
    barrier = 6,         ///< a barrier node that closes its way to the vehicle
};
inline constexpr int kStructureKindCount = 7;
std::string_view to_string(StructureKind k);
/// Drawing colour (the band's colour table; the app's overlay).
Rgba structure_colour(StructureKind k);

/// One structure: a deck's or an underground way's lines, or a barrier node's point (grid
/// coordinates), with its width.
struct MapStructure {
    StructureKind kind = StructureKind::none;
    std::vector<std::vector<geo::XY>> lines;
    std::vector<geo::XY> points;
    double width_m = 0.0;
};

/// The map's structures for its vehicle: the open decks (junction decks, which only keep a way
/// continuous where it meets a motorway, left out), the underground ways the vehicle may drive
/// (MapFeature::sealed), and the barrier nodes on ways (gate or barrier by map::closes).
std::vector<MapStructure> map_structures(const MapBuilder& builder);

/// The structure codes of window w's cells (row-major, w's width x height, 0 = none): each
/// structure's cells within half its width of its lines or point, painted in StructureKind
/// order (a later kind wins where two overlap).
void paint_structures(const std::vector<MapStructure>& structures, const CellWindow& w,
                      double cell_size_m, std::span<std::uint8_t> out);

/// The decks (open trails and roads on a bridge, in a building passage, at a level crossing or a
/// ford; an underground way only when the route passes both its ends too)
/// whose middle the route passes within half the deck's width + 0.5 m, and the barrier nodes
/// that leave their way open to the vehicle that it passes as near, sorted along the route. In
/// plan view: a route passing under a short bridge near its middle is counted as on it.
std::vector<RouteCrossing> route_crossings(const MapBuilder& builder,
                                           const std::vector<geo::XY>& polyline_m);

}  // namespace offroad::map
