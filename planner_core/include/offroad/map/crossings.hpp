#pragma once
// The crossings a route uses (issue 26 point 8): the bridge, tunnel, level-crossing and ford
// decks and the open barrier nodes (gates) of the map that it passes, in order along it.

#include <string>
#include <vector>

#include "offroad/geo/frame.hpp"
#include "offroad/map/map_builder.hpp"

namespace offroad::map {

/// One crossing of a route.
struct RouteCrossing {
    /// "bridge", "tunnel", "level_crossing", "ford", or a barrier node's kind ("gate",
    /// "lift_gate", ...).
    std::string kind;
    geo::XY position_m;  ///< the deck's middle or the node, planning metres
    double along_m;      ///< where the route passes it: metres from the route's start
};

/// The decks (open trails and roads on a bridge, in a tunnel, at a level crossing or a ford)
/// whose middle the route passes within half the deck's width + 0.5 m, and the barrier nodes
/// that leave their way open to the vehicle that it passes as near, sorted along the route. In
/// plan view: a route passing under a short bridge near its middle is counted as on it.
std::vector<RouteCrossing> route_crossings(const MapBuilder& builder,
                                           const std::vector<geo::XY>& polyline_m);

}  // namespace offroad::map
