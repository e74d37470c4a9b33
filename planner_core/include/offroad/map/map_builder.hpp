#pragma once
// MapBuilder: turns a georeferenced raster and vector layers into the intermediate map, and keeps
// it up to date as user keep-out/passable areas are added or removed (paper §3.2, §3.8).

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "offroad/common/diagnostics.hpp"
#include "offroad/common/stats.hpp"
#include "offroad/geo/frame.hpp"
#include "offroad/geo/raster.hpp"
#include "offroad/geo/vector_io.hpp"
#include "offroad/map/access.hpp"
#include "offroad/map/classes.hpp"
#include "offroad/map/classify.hpp"
#include "offroad/map/intermediate_map.hpp"
#include "offroad/map/tag_rules.hpp"
#include "offroad/terrain/landcover.hpp"
#include "offroad/terrain/terrain.hpp"

namespace offroad::map {

/// A vector file to load: auto-classified by tags, or forced to one class (optionally with a
/// buffer width for its lines and points).
struct LayerInput {
    std::string path;
    std::optional<FeatureClass> forced_class;
    std::optional<double> width_m;
};

/// What one layer contributed.
struct LayerReport {
    std::string path;
    std::optional<FeatureClass> forced_class;
    std::array<int, kFeatureClassCount> features{};  ///< per FeatureClass, features inside
    std::array<int, kGroundClassCount> ground{};     ///< ground features inside, per GroundClass
    int unclassified = 0;                            ///< features no tag rule matched (ignored)
    int ground_without_area = 0;  ///< ground-cover lines/points (ignored: no polygon)
    /// trails and roads closed to the vehicle (MapFeature::closed; not an underground way it may
    /// drive, which is closed on the surface only)
    int closed_ways = 0;
    int steep_pieces = 0;  ///< pieces of ways steeper along the way than the limit
    /// Features per tag rule (tag_rules() order; forced layers count under no rule).
    std::vector<int> rules = std::vector<int>(tag_rules().size(), 0);
    int off_ground = 0;   ///< water, railways, motorways on bridges or underground (not painted)
    int way_decks = 0;    ///< trails and roads on bridges or in tunnels (underground ones too)
    int way_tunnels = 0;  ///< of which in tunnels or building passages
    /// Trails and roads underground (in a tunnel, not a building passage) the vehicle may drive:
    /// sealed lines of the network, off the surface (MapFeature::underground)
    int underground_ways = 0;
    int level_crossing_nodes = 0;  ///< railway=level_crossing points read
    int fords = 0;                 ///< ford=yes ways and nodes read
    int level_crossings = 0;       ///< crossing decks made (a node on a trail or road line)
    int barrier_nodes = 0;         ///< barrier=* points on a trail or road line (shared node)
    int barriers_closed = 0;       ///< of which close the way to the vehicle (map::closes)
    geo::VectorFileSummary file;

    int classified() const;
};

/// A classified feature in grid coordinates, ready to rasterise.
struct MapFeature {
    FeatureClass cls = FeatureClass::obstacle;
    double width_m = 0.0;
    bool bridge = false;
    /// width_m came from the feature's tags or its layer (Classification::width_tagged); a bridge
    /// without one takes its deck outline's width when the map has one (MapBuilder::add_layer).
    bool width_tagged = false;
    GroundClass ground = GroundClass::open;  ///< cls == ground: which cover
    WayAccess way;                           ///< trail or road: its highway type and access tags
    /// Trail or road the vehicle may not drive (map::open_for against MapBuilder's
    /// vehicle_access): not painted, not in the trail network, carves nothing. A barrier node
    /// that does not close its way to the vehicle: not painted, blocks nothing.
    bool closed = false;
    /// In a tunnel or a building passage (tunnel=*, bridge is set too for a trail or road): a
    /// building passage is a deck like a bridge's that also carves the building; any other
    /// tunnel's way is `underground` (not painted); water, railways and motorways in a tunnel
    /// are not on the ground (map::on_ground).
    bool tunnel = false;
    /// A trail or road in a tunnel other than a building passage (Classification::underground):
    /// always `closed` on the surface (not painted, carves nothing); `sealed` when the vehicle
    /// may drive it.
    bool underground = false;
    /// A limited-access road (Classification::limited_access): painted as barrier cells; `sealed`
    /// when the vehicle drives along such roads (VehicleAccess::limited_access_roads).
    bool limited_access = false;
    /// Travel direction along the lines (Classification::oneway): +1 forward, -1 backward, 0 both.
    /// The trail network obeys it on sealed lines.
    int oneway = 0;
    /// A line of the trail network off the surface grid (recomputed with `closed`): an
    /// underground way, or a limited-access road for a vehicle that drives along them. Its steps
    /// are not checked on the grid, its inner nodes are no snap targets, and it joins other lines
    /// only at the vertices they share (trails::TrailNetwork); the drivable stage keeps the
    /// route's stretches on it as they are.
    bool sealed = false;
    /// A level crossing's deck: the piece of a trail or road line around a railway=level_crossing
    /// node it shares, a bridge over the rails (carves them). Not a line of the network.
    bool level_crossing = false;
    /// A junction deck (level_crossing is set too): the piece of a trail or road around a node it
    /// shares with a limited-access road, carving that road's barrier cells. No crossing of the
    /// route's list (map::route_crossings).
    bool junction = false;
    /// A ford: a trail or road tagged ford=yes, or the deck of a ford=yes node (level_crossing is
    /// set: a node's deck); `closed` when the vehicle does not ford (ford_kmh 0).
    bool ford = false;
    /// A barrier node on a way (barrier=* on a node a trail or road shares): an obstacle disc
    /// across the way (its width + 1 m) where it closes the way to the vehicle (map::closes),
    /// else `closed` (not painted, blocks nothing).
    std::optional<BarrierNode> barrier_node;
    /// Trail or road: the pieces (grid coordinates) whose sustained grade along the way exceeds
    /// the slope limit (way_grade.hpp; empty without terrain): painted steep where no gentle
    /// way's band covers them. A bridge's grade is its end nodes' (the whole bridge is one piece
    /// when that exceeds the limit).
    std::vector<std::vector<geo::XY>> steep_pieces;
    /// With steep pieces: the rest of the lines (split_by_grade's gentle pieces), whose band is
    /// engineered ground; empty when there are none (then the lines are).
    std::vector<std::vector<geo::XY>> gentle_pieces;
    std::vector<geo::XY> points;
    std::vector<std::vector<geo::XY>> lines;
    std::vector<std::vector<std::vector<geo::XY>>> polygons;  ///< rings: outer first, then holes
    CellWindow bounds;  ///< cells this feature can change (clipped to the grid)
};

/// Shared, immutable terrain and land cover (the planner and the app read them too).
using TerrainPtr = std::shared_ptr<const terrain::Terrain>;
using LandCoverPtr = std::shared_ptr<const terrain::LandCover>;

/// Identifies a user area (restricted or passable) for later removal.
using UserAreaId = std::uint64_t;

/// Builds and maintains the intermediate map. Paint order inside any window:
///  1. raster footprint (outside / free);
///  2. land cover (set_landcover): LandCover::class_at at each cell centre inside the footprint —
///     ground classes, water, obstacle and tree codes are painted, others ignored;
///  3. ground features (polygons only) over free and ground cells, in the fixed priority
///     open < grass < built < scrub < forest < loose < rock < wetland (the later wins where they
///     overlap, whatever the load order);
///  4. road, then trail surfaces (over free, ground, and for trails road cells), tree, water,
///     obstacle (barrier nodes that close their way among them), railways and motorways, then
///     the decks — trails and roads on bridges, in building passages, at level crossings, fords
///     and junctions — which repaint the water, rail and motorway cells wholly inside them (a
///     building passage also obstacle cells); underground ways are not painted; the rail and
///     motorway cells left become obstacle. Not painted: ways closed to the vehicle and open
///     barrier nodes (MapFeature::closed), water, rails and motorways on a bridge or underground
///     (map::on_ground);
///  5. steep (set_terrain): every traversable cell whose Terrain::slope_deg at the centre
///     exceeds max_slope_deg (unknown slope: the cell stays), except cells within half its width
///     plus ClassWidths::way_shoulder_m of an open trail or road line (a mapped way is
///     engineered: the hillside slope under it does not close it); then the steep pieces of the
///     ways (sustained grade along the way over the limit) take their traversable cells within
///     the same distance;
///  6. passable areas (clear obstacle/water/tree/steep to free in the cells wholly inside them),
///     restricted areas (block, win);
///  7. the trail-centreline bits.
/// Each cell's value depends only on the inputs and the cell, so rebuilding any window gives the
/// same bytes as a full rebuild there.
class MapBuilder {
  public:
    /// Sets up the planning frame. cell_size_m: grid cell side; default the raster's resolution.
    MapBuilder(const geo::GeoRaster& raster, std::optional<double> cell_size_m,
               ClassWidths widths = {});
    ~MapBuilder();
    MapBuilder(const MapBuilder&) = delete;
    MapBuilder& operator=(const MapBuilder&) = delete;

    /// Reads and classifies one vector file. Restricted and passable features become user areas.
    /// Throws common::InputError for an unreadable file; warnings go to diagnostics.
    LayerReport add_layer(const LayerInput& input, common::Diagnostics& diagnostics);

    /// Terrain for the slope limit: every traversable cell whose slope at its centre
    /// (Terrain::slope_deg) exceeds max_slope_deg becomes CellClass::steep (blocked; cells of
    /// unknown slope stay as they are; passable areas clear it). Null: no terrain. Bumps the
    /// revision and, when built, rebuilds every cell (last_update_window() is then empty, as
    /// after build). Throws common::InputError for a limit outside [0, 90] degrees.
    void set_terrain(TerrainPtr terrain, double max_slope_deg);
    /// The vehicle's rules for mapped ways (VehicleProfile::access): ways it may not drive are
    /// closed (MapFeature::closed). Rebuilds every cell when built and a way opens or closes.
    void set_vehicle_access(VehicleAccess access);
    const VehicleAccess& vehicle_access() const { return vehicle_access_; }
    /// Trails and roads closed to the vehicle; steep pieces of open ones (way_grade.hpp).
    int closed_way_count() const;
    int steep_piece_count() const;
    /// Barrier nodes on trails and roads, and how many of them close the way to the vehicle.
    std::pair<int, int> barrier_counts() const;
    /// Changes only the slope limit (rebuilds as set_terrain when built, a terrain is set and the
    /// limit differs). Throws common::InputError for a limit outside [0, 90] degrees.
    void set_max_slope(double max_slope_deg);
    /// Land cover painted under the vector features: cells with a mapped code take its class
    /// (ground classes, or water/obstacle/tree) before the ground features and everything else
    /// are painted. Null: none. Bumps the revision and rebuilds like set_terrain.
    void set_landcover(LandCoverPtr landcover);
    const terrain::Terrain* terrain() const { return terrain_.get(); }
    const TerrainPtr& terrain_shared() const { return terrain_; }
    const terrain::LandCover* landcover() const { return landcover_.get(); }
    double max_slope_deg() const { return max_slope_deg_; }

    /// Rasterises everything into a fresh map (stage times "rasterise" and "trail_layer").
    void build(common::StageTimes* times = nullptr);
    bool built() const { return built_; }

    /// Adds a restricted or passable polygon (rings in planning CRS metres, outer first, then
    /// holes). If the map is built, only the polygon's bounding box is recomputed.
    UserAreaId add_user_area(FeatureClass kind, const std::vector<geo::Ring>& rings_m);
    /// Same, rings given as WGS 84 lon/lat degrees. Throws InputError if they cannot be projected.
    UserAreaId add_user_area_wgs84(FeatureClass kind, const std::vector<geo::Ring>& rings_deg);
    /// Removes a user area; false if the id is unknown. Updates only its bounding box.
    bool remove_user_area(UserAreaId id);
    /// The cells recomputed by the last add/remove (empty after a full build).
    const CellWindow& last_update_window() const { return last_update_; }
    /// The update log: the cells that may differ between the map at revision `generation` and
    /// now — the union of the windows the user-area edits since then recomputed (empty: none
    /// changed) — or nullopt when something else changed cells since (a build, a layer, the
    /// terrain, land cover or vehicle access: every cell), or the log no longer reaches back
    /// that far (it keeps the last kUpdateLogSize windows).
    std::optional<CellWindow> changed_since(std::uint64_t generation) const;
    static constexpr std::size_t kUpdateLogSize = 64;
    /// Changes whenever the classified features or their closed flags change (a layer added,
    /// the vehicle access opening or closing a way), not with user areas, the terrain or the
    /// land cover: a trail network's noded lines hold while it stays the same.
    std::uint64_t features_serial() const { return features_serial_; }

    const IntermediateMap& map() const { return map_; }
    const geo::PlanningFrame& frame() const { return frame_; }
    const ClassWidths& widths() const { return widths_; }
    /// Feature counts per FeatureClass (file features and user areas).
    std::array<int, kFeatureClassCount> feature_counts() const;
    /// Ground features (file features of FeatureClass::ground) per GroundClass.
    std::array<int, kGroundClassCount> ground_counts() const;
    std::size_t user_area_count() const { return user_areas_.size(); }
    /// Classified file features (not user areas), in load order, in grid coordinates.
    const std::vector<MapFeature>& features() const { return features_; }
    /// User areas (restricted and passable; drawn or loaded as such), in grid coordinates.
    const std::map<UserAreaId, MapFeature>& user_areas() const { return user_areas_; }
    /// Increases whenever cells may have changed (build, layer, user area): lets planners know
    /// when their derived structures (clearance grid, trail network) are stale.
    std::uint64_t revision() const { return revision_; }

  private:
    void rebuild_window(const CellWindow& window);
    void rebuild_all();
    void paint_base(const CellWindow& window);
    void paint_landcover(const CellWindow& window);
    void paint_features(const CellWindow& window, const std::vector<std::size_t>& hits);
    void paint_steep(const CellWindow& window, const std::vector<std::size_t>& hits);
    /// Recomputes MapFeature::closed from vehicle_access_; true when any changed.
    bool update_closed();
    /// Recomputes MapFeature::steep_pieces of features_[first..] from the terrain and the limit.
    void update_steep_pieces(std::size_t first = 0);
    /// Makes the level-crossing decks of crossing_points_ on the trail and road lines not yet
    /// crossed there; returns how many it made.
    int add_level_crossings();
    /// The deck of way f around its vertex p (10 m each side along the line), or nullopt when p
    /// is none of its vertices: a level crossing's, a ford node's or (junction) where a
    /// limited-access road ends at f.
    std::optional<MapFeature> deck_around(const geo::XY& p, const MapFeature& f, bool ford,
                                          bool junction) const;
    /// A point feature that marks a node of the ways (railway=level_crossing, ford=yes,
    /// barrier=* other than wall, fence, hedge): kept for add_level_crossings / add_barrier_nodes
    /// and counted in the report; true when it was one.
    bool take_way_node(const geo::VectorFeature& vf, LayerReport& report);
    /// Makes the obstacle features of barrier_points_ that lie on a trail or road line; returns
    /// how many it made.
    int add_barrier_nodes();
    void paint_trail_lines(const CellWindow& window, const std::vector<std::size_t>& hits);
    void paint_feature(const MapFeature& f, const CellWindow& window, int stage);
    MapFeature make_feature(const Classification& c, const geo::VectorFeature& vf) const;
    /// Gives every bridge without a width tag the width of the man_made=bridge outline around
    /// its line's middle (the chord across it there); returns the cells whose paint changed.
    CellWindow resolve_bridge_widths();
    CellWindow bounds_of(const MapFeature& f) const;
    geo::XY to_grid(const geo::XY& p) const;

    geo::PlanningFrame frame_;
    ClassWidths widths_;
    geo::ValidityMask mask_;
    std::vector<geo::XY> outline_grid_;
    struct PixelLattice;
    std::unique_ptr<PixelLattice> lattice_;  ///< grid -> raster pixel, only when mask_ is used
    std::vector<MapFeature> features_;
    /// Outer rings (grid coordinates) of man_made=bridge polygons: deck outlines.
    std::vector<std::vector<geo::XY>> bridge_outlines_;
    struct Index;
    std::unique_ptr<Index> index_;
    std::map<UserAreaId, MapFeature> user_areas_;
    UserAreaId next_id_ = 1;
    IntermediateMap map_;
    TerrainPtr terrain_;
    LandCoverPtr landcover_;
    double max_slope_deg_ = 20.0;
    /// railway=level_crossing and ford=yes nodes (grid coordinates; true: a ford) and the
    /// (node, feature) decks made.
    std::vector<std::pair<geo::XY, bool>> crossing_points_;
    std::vector<std::pair<std::size_t, std::size_t>> crossings_made_;
    /// The vertices of the limited-access roads on the ground, and the (vertex, way) pairs whose
    /// junction deck is made (add_level_crossings).
    std::vector<geo::XY> junction_points_;
    std::vector<std::pair<std::size_t, std::size_t>> junctions_made_;
    /// barrier=* points not yet on a way (grid coordinates).
    std::vector<std::pair<geo::XY, BarrierNode>> barrier_points_;
    VehicleAccess vehicle_access_;
    bool built_ = false;
    CellWindow last_update_;
    std::uint64_t revision_ = 0;
    /// (revision after, window) of each rebuild_window since log_base_, oldest first.
    std::vector<std::pair<std::uint64_t, CellWindow>> update_log_;
    /// The revision from which update_log_ is complete (set by every whole-map change).
    std::uint64_t log_base_ = 0;
    std::uint64_t features_serial_ = 0;
};

}  // namespace offroad::map
