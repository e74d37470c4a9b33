#pragma once
// Classification of vector features from OSM-style tags, with the documented default widths.

#include <optional>
#include <string>

#include "offroad/geo/vector_io.hpp"
#include "offroad/map/access.hpp"
#include "offroad/map/classes.hpp"

namespace offroad::map {

/// Default widths (metres) used to buffer lines and points when a feature has no `width` tag.
/// Tuning: these are the physical widths of the things; clearance is added by the planner.
struct ClassWidths {
    double trail_m = 3.0;          ///< trail surface painted as class trail (not blocking)
    double road_m = 6.0;           ///< road surface painted as class road (not blocking)
    double river_m = 10.0;         ///< waterway=river
    double stream_m = 3.0;         ///< waterway=stream|canal|ditch|drain
    double water_line_m = 3.0;     ///< other water lines (explicit water layer)
    double tree_crown_m = 6.0;     ///< natural=tree: crown diameter (radius 3 m)
    double barrier_m = 0.5;        ///< barrier=wall|fence
    double obstacle_line_m = 1.0;  ///< other obstacle lines/points (explicit obstacle layer)
    double restricted_line_m = 1.0;
    double passable_line_m = 1.0;
    double cliff_m = 1.0;  ///< natural=cliff (its line is the cliff edge)
    double hedge_m = 1.0;  ///< barrier=hedge
    /// railway=rail|light_rail|narrow_gauge|subway: one track's sleepers and ballast shoulders
    double railway_m = 3.0;
    double motorway_m = 10.0;      ///< highway=motorway: one carriageway (two lanes, shoulder)
    double motorway_link_m = 5.0;  ///< highway=motorway_link, trunk_link + motorroad=yes
    double motorroad_m = 8.0;      ///< highway=trunk + motorroad=yes
    /// A mapped way's engineered shoulder: steep ground is not painted within half the way's
    /// width plus this of its line (the vehicle's body may overhang a cut or a fill; 0..3 m).
    double way_shoulder_m = 1.0;

    /// Default width for a class when nothing more specific is known.
    double default_for(FeatureClass c) const;
};

/// The outcome of classifying one feature.
struct Classification {
    FeatureClass cls = FeatureClass::obstacle;
    double width_m = 0.0;  ///< buffer width for lines and points (full width, not radius)
    bool bridge = false;   ///< trail/road that stays passable over water
    GroundClass ground = GroundClass::open;  ///< cls == ground: which cover
    /// width_m is the feature's own `width` (else `est_width`) tag or the layer's width, not the
    /// class default (a bridge without one takes its deck outline's width: map::MapBuilder).
    bool width_tagged = false;
    /// cls == trail or road: its highway type and access tags (who may drive it: access.hpp).
    WayAccess way;
    /// tunnel=* (not `no`) on a rule that reads levels: a trail or road in a tunnel or a
    /// building passage (`bridge` is set too: a building passage is a deck that carves water,
    /// rails, motorways and the building; any other tunnel's way is `underground`); water or a
    /// railway/motorway underground (not painted).
    bool tunnel = false;
    /// ford=yes on a trail or road: a deck through water (bridge is set too; its cells are
    /// CellClass::ford) where the vehicle fords (VehicleAccess::ford_kmh > 0).
    bool ford = false;
    /// cls == trail or road in a tunnel other than a building passage (tunnel=yes, culvert, ...):
    /// off the surface — not painted, carves nothing — and a sealed line of the trail network,
    /// joined to the surface only at the nodes it shares at its ends (map::MapFeature::sealed).
    bool underground = false;
    /// A limited-access road (highway=motorway|motorway_link, trunk|trunk_link + motorroad=yes;
    /// cls == rail_motorway): `way` holds its highway and access tags, for a profile that drives
    /// along such roads (VehicleAccess::limited_access_roads).
    bool limited_access = false;
    /// Direction of travel a motor vehicle may take along the way's lines: +1 forward only
    /// (oneway=yes|true|1, implied by highway=motorway|motorway_link|trunk_link and
    /// junction=roundabout|circular), -1 backward only (oneway=-1|reverse), 0 both (no tag,
    /// oneway=no|false|0, or another value such as reversible).
    int oneway = 0;
    /// The index of the tag rule that matched (tag_rules()); -1 for a forced class without one.
    int rule = -1;
};

/// The oneway direction of a way's tags (Classification::oneway).
int oneway_of(const geo::Tags& tags);

/// Classifies by OSM tags (first rule that matches wins, in this order: the table of
/// tag_rules.hpp):
///  building=*                               -> obstacle
///  barrier=wall|fence                       -> obstacle, 0.5 m
///  boundary=protected_area, or access=no on a feature that is not a highway -> restricted (so
///                                              a forest tagged access=no is restricted, not
///                                              forest; a highway tagged access=no is a way closed
///                                              to the vehicles it names: access.hpp)
///  highway=track|path|footway|bridleway|cycleway -> trail; other highway=* -> road
///  waterway=river -> water 10 m; waterway=stream|canal|ditch|drain -> water 3 m;
///  waterway=riverbank|dock                  -> water
///  natural=water, landuse=reservoir|basin, water=* -> water (so natural=wetland with a water=*
///                                              tag is water, the blocked reading)
///  natural=tree                             -> tree, crown diameter 6 m (tag diameter_crown wins)
///  natural=cliff                            -> obstacle, 1 m (the cliff line)
///  barrier=hedge                            -> obstacle, 1 m
///  natural=wetland, wetland=*               -> ground wetland (before the other ground rules:
///                                              landuse=meadow + wetland=wet_meadow is wetland)
///  landuse=forest, natural=wood             -> ground forest
///  natural=scrub|heath                      -> ground scrub
///  landuse=meadow|grass|farmland|farmyard, natural=grassland -> ground grass
///  natural=sand|beach|scree|shingle         -> ground loose
///  natural=bare_rock|rock                   -> ground rock
///  landuse=residential|industrial|commercial -> ground built
/// Ground features (FeatureClass::ground, Classification::ground says which cover) are
/// traversable; only their polygons are painted (MapBuilder ignores ground lines and points).
/// A `width` tag (metres, "3", "3.5 m"), else an `est_width` tag, overrides the width;
/// `bridge=*` other than "no" on a trail or road marks a bridge (without either tag its deck is
/// its `man_made=bridge` outline's width where the map has one: map::MapBuilder). Returns nullopt
/// when no rule matches (feature ignored).
std::optional<Classification> classify_by_tags(const geo::Tags& tags,
                                               const ClassWidths& widths = {});

/// Classification for a layer given a class explicitly: the class is forced; width is the layer
/// width when given, else the feature's `width` tag, else the class default. A forced ground
/// layer (`--layer ground=FILE`) takes the cover from the tags (the ground rules above, whatever
/// other rule the tags also match), open ground when none of them matches. A forced trail or road
/// layer keeps its features' access tags but not their highway type (the layer says they are
/// trails: the vehicle's closed highway types do not apply).
Classification classify_forced(const geo::Tags& tags, FeatureClass cls,
                               std::optional<double> layer_width_m, const ClassWidths& widths = {});

/// Parses an OSM width value in metres ("3", "3.5", "3.5 m", "3,5"); nullopt if not a length.
std::optional<double> parse_width_m(const std::string& value);

}  // namespace offroad::map
