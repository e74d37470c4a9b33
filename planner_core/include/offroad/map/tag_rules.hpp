#pragma once
// The map's rules as data (issue 26 point 1, GraphHopper's tag parsers the model): the tag rules
// that turn OSM tags into a feature class and width, and what each feature class does on the map
// — the cells it paints, whether it blocks (the vehicle keeps its clearance from its geometry) and
// what it carves. The classifier (classify.hpp), the map builder's paint stages, the ground check,
// the narrow passages and the README's table (tag_rules_markdown) all read these tables; the test
// route checker does not (it implements the README's text in its own code).

#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "offroad/geo/vector_io.hpp"
#include "offroad/map/classes.hpp"

namespace offroad::map {

struct ClassWidths;

/// What a feature class does on the map.
struct ClassEffect {
    FeatureClass cls;
    /// Its geometry blocks: its cells are not traversable, its buffered lines and points take
    /// every cell they may touch (half a cell diagonal wider, and the outline's cells), and the
    /// ground check measures the clearance from its true geometry.
    bool blocks;
    /// Carves (a passable area): clears cells of the blocking classes under it, only those wholly
    /// inside it. Bridge and building-passage decks of trails and roads carve too: carves().
    bool carves;
    /// Paint order among the features (lower first; restricted last wins).
    int stage;
    std::string_view summary;  ///< one line, for the README
};

/// The effect of every feature class (kFeatureClassCount entries, in FeatureClass order).
std::span<const ClassEffect> class_effects();
const ClassEffect& effect_of(FeatureClass c);
/// The cell class a feature of class c paints (ground features: their cover's class).
CellClass painted_cell(FeatureClass c, GroundClass ground = GroundClass::open);
/// Whether a carver clears cells of a blocker's class: a bridge deck (a trail or road on a
/// bridge, at a level crossing, a ford or a junction, or in a building passage) carves water and
/// railways/motorways, a building passage's (carver_is_tunnel) also obstacles — an underground
/// way is no carver (MapFeature::closed on the surface); a passable area obstacle, water and tree
/// (and steep ground, which has no feature).
bool carves(FeatureClass carver_cls, bool carver_is_bridge, bool carver_is_tunnel,
            FeatureClass blocker);
/// Whether a feature of class cls with these levels is on the ground: water and
/// railways/motorways on bridges or in tunnels are not (not painted, blocking nothing).
bool on_ground(FeatureClass cls, bool bridge, bool tunnel);

/// One tag rule: the features whose tags match become `cls` with the default width `width`.
struct TagRule {
    std::string_view tags;  ///< the tags it matches, as the README's table names them
    bool (*match)(const geo::Tags& tags);
    FeatureClass cls;
    double ClassWidths::*width;   ///< the default width (a ClassWidths member)
    std::string_view width_text;  ///< the README's width column ("0.5 m", "— (polygons)")
    GroundClass ground = GroundClass::open;  ///< cls == ground: the cover
    /// The rule reads levels: bridge=* and tunnel=* (not "no"). A trail or road on a bridge or in
    /// a building passage is a deck (it carves what lies under it: carves()), in another tunnel
    /// it is underground (not painted, a sealed network line); water and railways/motorways
    /// on a bridge or underground (culverts, tunnels) are not on the ground: not painted, they
    /// block nothing.
    bool levels = false;
};

/// The tag rules in the order they are tried (the first that matches wins).
std::span<const TagRule> tag_rules();
/// The first rule the tags match, or nullptr.
const TagRule* match_tag_rule(const geo::Tags& tags);
/// The README's table of the tag rules (markdown, with a header and one row per rule).
std::string tag_rules_markdown();

}  // namespace offroad::map
