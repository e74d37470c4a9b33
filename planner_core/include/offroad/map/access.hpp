#pragma once
// Which mapped ways (trails and roads) a vehicle may drive: the way's highway type and OSM access
// tags (WayAccess) against the vehicle's rules (VehicleAccess, part of terrain::VehicleProfile).
// GraphHopper's car and 4WD access parsers are the model (issue 26 points 4 and 6).

#include <string>
#include <string_view>
#include <vector>

#include "offroad/geo/vector_io.hpp"

namespace offroad::map {

/// The tags of one way that decide who may drive it.
struct WayAccess {
    std::string highway;  ///< the highway=* value ("track", "footway", ...); empty: not a highway
    /// The most specific access value for a motor car: motorcar, else motor_vehicle, else
    /// vehicle, else access (OSM's order of precedence); empty when none is tagged.
    std::string motor_access;
    /// motor_access came from motorcar or motor_vehicle (an explicit word for motor vehicles).
    bool motor_explicit = false;
    bool agricultural = false;  ///< agricultural=yes|designated|permissive
    bool forestry = false;      ///< forestry=yes|designated|permissive
};

/// The WayAccess of a feature's tags.
WayAccess way_access_of(const geo::Tags& tags);

/// A vehicle's rules for mapped ways. Defaults: car4x4's.
struct VehicleAccess {
    /// Highway types the vehicle does not drive unless a motorcar or motor_vehicle tag allows it
    /// (a value in access_values other than the agricultural/forestry words).
    std::vector<std::string> closed_highways = {"path",     "footway", "bridleway",
                                                "cycleway", "steps",   "pedestrian"};
    /// The access values the vehicle may use. "agricultural" and "forestry" here also open ways
    /// tagged agricultural=yes or forestry=yes whatever their motor access says (an operator's
    /// vehicle on farm and forest tracks).
    std::vector<std::string> access_values = {"yes",         "designated",  "permissive",
                                              "destination", "discouraged", "agricultural",
                                              "forestry"};
    /// Speed through a ford (ford=yes on a way, or on a node a way shares where it meets
    /// water), km/h: the speed of the ford cells (CellClass::ford, the water the ford's deck
    /// carves); 0 = the vehicle does not ford (the ford stays water).
    double ford_kmh = 5.0;
    /// [false] The vehicle drives along limited-access roads (`highway=motorway`,
    /// `motorway_link`, `trunk` and `trunk_link` with `motorroad=yes`): they join its trail
    /// network as roads off the surface grid, entered and left only where they share a node with
    /// another way it drives (their links' ends), each direction as `oneway` allows. Their
    /// carriageways stay barriers to crossing on the grid either way. The off-road presets keep
    /// false (no driving along them).
    bool limited_access_roads = false;
};

/// Whether a vehicle with these rules may drive the way: its highway type is not closed (or a
/// motorcar/motor_vehicle value it may use opens it), and its motor access is untagged or a value
/// it may use, or (with "agricultural"/"forestry" in access_values) the way is tagged for that.
bool open_for(const WayAccess& way, const VehicleAccess& vehicle);

bool operator==(const VehicleAccess& a, const VehicleAccess& b);

/// A barrier node on a way (barrier=* on a node the way shares): its kind, its own access tags
/// and locked=yes.
struct BarrierNode {
    std::string kind;  ///< the barrier=* value
    WayAccess access;  ///< the node's access tags (highway left empty)
    bool locked = false;
};

/// Whether the barrier closes the way to the vehicle: bollard, cycle_barrier, block, chain,
/// jersey_barrier, kissing_gate, stile, turnstile, full-height_turnstile, log, motorcycle_barrier
/// and bar close it unless the node's motorcar/motor_vehicle tag is a value the vehicle may use;
/// gate, lift_gate, swing_gate, cattle_grid and any other kind leave it open unless locked=yes or
/// the node's motor access is a value the vehicle may not use.
bool closes(const BarrierNode& barrier, const VehicleAccess& vehicle);

}  // namespace offroad::map
