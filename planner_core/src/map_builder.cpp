#include "offroad/map/map_builder.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>

#include <boost/geometry.hpp>
#include <boost/geometry/index/rtree.hpp>
#include <boost/iterator/function_output_iterator.hpp>

#include "offroad/common/error.hpp"
#include "offroad/map/tag_rules.hpp"
#include "offroad/map/way_grade.hpp"
#include "offroad/terrain/sampling.hpp"

namespace offroad::map {

namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;

using common::InputError;
using geo::XY;

namespace {

using BoxPoint = bg::model::point<int, 2, bg::cs::cartesian>;
using Box = bg::model::box<BoxPoint>;
using IndexEntry = std::pair<Box, std::size_t>;

Box to_box(const CellWindow& w) {
    return Box(BoxPoint(w.c0, w.r0), BoxPoint(w.c1, w.r1));
}

constexpr std::uint8_t code(CellClass c) {
    return static_cast<std::uint8_t>(c);
}

/// Whether a cell byte is traversable off-road ground (free or a ground class): what ground
/// features, roads and trails paint over.
constexpr bool is_offroad_ground(std::uint8_t v) {
    return ground_of(static_cast<CellClass>(v)).has_value();
}

/// Ground features are painted in this order, so where they overlap the later one wins whatever
/// the load order: the slower or riskier cover is kept.
constexpr std::array<GroundClass, kGroundClassCount> kGroundPaintOrder{
    GroundClass::open,   GroundClass::grass, GroundClass::built, GroundClass::scrub,
    GroundClass::forest, GroundClass::loose, GroundClass::rock,  GroundClass::wetland};

/// Land-cover classes that are painted (others are ignored): ground, water, obstacle, tree.
constexpr bool landcover_paints(CellClass c) {
    return ground_of(c).has_value() || c == CellClass::water || c == CellClass::obstacle ||
           c == CellClass::tree;
}

void check_max_slope(double max_slope_deg) {
    if (!(max_slope_deg >= 0.0 && max_slope_deg <= 90.0)) {
        char buf[96];
        std::snprintf(buf, sizeof buf, "max slope %g deg: must be between 0 and 90 degrees",
                      max_slope_deg);
        throw InputError(buf);
    }
}

// Paint stages, in order.
enum Stage : int {
    kGround = 0,
    kRoadSurface,
    kTrailSurface,
    kTree,
    kWater,
    kObstacle,
    kRailMotorway,
    kBridge,
    kPassable,
    kRestricted,
};

/// The paint stage of a feature class: its place in tag_rules.hpp's effects table.
int stage_of(FeatureClass c) {
    return effect_of(c).stage;
}

/// What the rail and motorway stage paints: barrier cells, which the bridge, tunnel and
/// level-crossing decks that follow carve (and no building's cells).
constexpr std::uint8_t kRailCode = code(CellClass::barrier);

bool is_user_area(FeatureClass c) {
    return c == FeatureClass::restricted || c == FeatureClass::passable;
}

}  // namespace

struct MapBuilder::PixelLattice {
    int step = 16;
    int nx = 0;
    int ny = 0;
    std::vector<XY> nodes;  // raster pixel position of grid point (i*step, j*step)

    XY at(double u, double v) const {
        const double fu = std::clamp(u / step, 0.0, static_cast<double>(nx - 1));
        const double fv = std::clamp(v / step, 0.0, static_cast<double>(ny - 1));
        const int i = std::min(static_cast<int>(fu), nx - 2);
        const int j = std::min(static_cast<int>(fv), ny - 2);
        const double tu = fu - i;
        const double tv = fv - j;
        const auto& p00 = nodes[static_cast<std::size_t>(j) * nx + i];
        const auto& p10 = nodes[static_cast<std::size_t>(j) * nx + i + 1];
        const auto& p01 = nodes[static_cast<std::size_t>(j + 1) * nx + i];
        const auto& p11 = nodes[static_cast<std::size_t>(j + 1) * nx + i + 1];
        return {(1 - tv) * ((1 - tu) * p00.x + tu * p10.x) + tv * ((1 - tu) * p01.x + tu * p11.x),
                (1 - tv) * ((1 - tu) * p00.y + tu * p10.y) + tv * ((1 - tu) * p01.y + tu * p11.y)};
    }
};

struct MapBuilder::Index {
    bgi::rtree<IndexEntry, bgi::quadratic<16>> tree;
};

int LayerReport::classified() const {
    return std::accumulate(features.begin(), features.end(), 0);
}

MapBuilder::MapBuilder(const geo::GeoRaster& raster, std::optional<double> cell_size_m,
                       ClassWidths widths)
    : frame_(geo::PlanningFrame::for_raster(raster, cell_size_m)),
      widths_(widths),
      mask_(raster.read_validity_mask()),
      index_(std::make_unique<Index>()) {
    for (const auto& p : frame_.raster_outline()) outline_grid_.push_back(to_grid(p));
    if (!mask_.all_valid()) {
        const auto& g = frame_.grid();
        lattice_ = std::make_unique<PixelLattice>();
        lattice_->nx = g.width / lattice_->step + 2;
        lattice_->ny = g.height / lattice_->step + 2;
        lattice_->nodes.resize(static_cast<std::size_t>(lattice_->nx) * lattice_->ny);
        for (int j = 0; j < lattice_->ny; ++j) {
            for (int i = 0; i < lattice_->nx; ++i) {
                const XY pm = g.grid_to_planning(i * lattice_->step, j * lattice_->step);
                const auto px = frame_.planning_to_pixel(pm.x, pm.y);
                lattice_->nodes[static_cast<std::size_t>(j) * lattice_->nx + i] =
                    px.value_or(XY{-1e9, -1e9});
            }
        }
    }
}

MapBuilder::~MapBuilder() = default;

XY MapBuilder::to_grid(const XY& p) const {
    return frame_.grid().planning_to_grid(p.x, p.y);
}

CellWindow MapBuilder::bounds_of(const MapFeature& f) const {
    double minu = std::numeric_limits<double>::max();
    double minv = minu;
    double maxu = std::numeric_limits<double>::lowest();
    double maxv = maxu;
    auto add = [&](const XY& p) {
        minu = std::min(minu, p.x);
        maxu = std::max(maxu, p.x);
        minv = std::min(minv, p.y);
        maxv = std::max(maxv, p.y);
    };
    for (const auto& p : f.points) add(p);
    for (const auto& l : f.lines)
        for (const auto& p : l) add(p);
    for (const auto& poly : f.polygons)
        for (const auto& ring : poly)
            for (const auto& p : ring) add(p);
    const bool way = f.cls == FeatureClass::trail || f.cls == FeatureClass::road;
    // A way's bounds hold its shoulder too: the cells whose steep paint it decides.
    const double pad =
        (f.width_m / 2.0 + (way ? widths_.way_shoulder_m : 0.0)) / frame_.grid().cell_size_m + 2.0;
    const auto& g = frame_.grid();
    const CellWindow w{static_cast<int>(std::clamp(std::floor(minu - pad), -1.0, g.width + 1.0)),
                       static_cast<int>(std::clamp(std::floor(minv - pad), -1.0, g.height + 1.0)),
                       static_cast<int>(std::clamp(std::ceil(maxu + pad), -1.0, g.width + 1.0)),
                       static_cast<int>(std::clamp(std::ceil(maxv + pad), -1.0, g.height + 1.0))};
    return w.intersect({0, 0, g.width, g.height});
}

MapFeature MapBuilder::make_feature(const Classification& c, const geo::VectorFeature& vf) const {
    MapFeature f;
    f.cls = c.cls;
    f.width_m = c.width_m;
    f.bridge = c.bridge;
    f.width_tagged = c.width_tagged;
    f.ground = c.ground;
    f.way = c.way;
    f.tunnel = c.tunnel;
    f.underground = c.underground;
    f.limited_access = c.limited_access;
    f.oneway = c.oneway;
    f.ford = c.ford;
    if (c.cls != FeatureClass::ground) {  // ground cover is painted from its polygons only
        for (const auto& p : vf.points) f.points.push_back(to_grid(p));
        for (const auto& line : vf.lines) {
            std::vector<XY> g;
            g.reserve(line.size());
            for (const auto& p : line) g.push_back(to_grid(p));
            f.lines.push_back(std::move(g));
        }
    }
    for (const auto& poly : vf.polygons) {
        std::vector<std::vector<XY>> rings;
        for (const auto& ring : poly) {
            std::vector<XY> g;
            g.reserve(ring.size());
            for (const auto& p : ring) g.push_back(to_grid(p));
            rings.push_back(std::move(g));
        }
        f.polygons.push_back(std::move(rings));
    }
    f.bounds = bounds_of(f);
    return f;
}

bool MapBuilder::take_way_node(const geo::VectorFeature& vf, LayerReport& report) {
    if (vf.points.empty() || !vf.lines.empty() || !vf.polygons.empty()) return false;
    if (const auto it = vf.tags.find("railway");
        it != vf.tags.end() && it->second == "level_crossing") {
        ++report.level_crossing_nodes;
        for (const auto& p : vf.points) crossing_points_.emplace_back(to_grid(p), false);
        return true;
    }
    if (const auto it = vf.tags.find("ford"); it != vf.tags.end() && it->second == "yes") {
        ++report.fords;
        for (const auto& p : vf.points) crossing_points_.emplace_back(to_grid(p), true);
        return true;
    }
    const auto it = vf.tags.find("barrier");
    if (it == vf.tags.end() || it->second == "wall" || it->second == "fence" ||
        it->second == "hedge")
        return false;  // no barrier node (those are obstacles by the tag rules)
    BarrierNode node;
    node.kind = it->second;
    node.access = way_access_of(vf.tags);
    node.access.highway.clear();
    const auto locked = vf.tags.find("locked");
    node.locked = locked != vf.tags.end() && locked->second == "yes";
    for (const auto& p : vf.points) barrier_points_.emplace_back(to_grid(p), node);
    return true;
}

LayerReport MapBuilder::add_layer(const LayerInput& input, common::Diagnostics& diagnostics) {
    LayerReport report;
    report.path = input.path;
    report.forced_class = input.forced_class;
    const std::size_t first_new = features_.size();
    ++features_serial_;  // (before anything changes: also when reading fails half-way)
    constexpr double kClipMarginM = 100.0;
    const auto raw =
        geo::read_vector_file(input.path, frame_, kClipMarginM, diagnostics, &report.file);
    for (const auto& vf : raw) {
        // A bridge's deck outline (man_made=bridge): the width of the bridges it holds.
        if (const auto it = vf.tags.find("man_made");
            it != vf.tags.end() && it->second == "bridge" && !input.forced_class)
            for (const auto& poly : vf.polygons)
                if (!poly.empty() && poly.front().size() >= 3) {
                    std::vector<XY> ring;
                    for (const auto& p : poly.front()) ring.push_back(to_grid(p));
                    bridge_outlines_.push_back(std::move(ring));
                }
        if (!input.forced_class && take_way_node(vf, report)) continue;
        std::optional<Classification> c;
        if (input.forced_class)
            c = classify_forced(vf.tags, *input.forced_class, input.width_m, widths_);
        else
            c = classify_by_tags(vf.tags, widths_);
        if (!c) {
            ++report.unclassified;
            continue;
        }
        if (c->cls == FeatureClass::ground && vf.polygons.empty()) {
            ++report.ground_without_area;
            continue;
        }
        MapFeature f = make_feature(*c, vf);
        if (f.bounds.empty()) continue;
        ++report.features[static_cast<std::size_t>(c->cls)];
        if (c->cls == FeatureClass::ground) ++report.ground[static_cast<std::size_t>(c->ground)];
        if (c->rule >= 0) ++report.rules[static_cast<std::size_t>(c->rule)];
        if (c->ford) ++report.fords;
        if (!on_ground(c->cls, c->bridge, c->tunnel)) ++report.off_ground;
        if ((c->cls == FeatureClass::trail || c->cls == FeatureClass::road) && c->bridge) {
            ++report.way_decks;
            if (c->tunnel) ++report.way_tunnels;
        }
        if (is_user_area(f.cls)) {
            const UserAreaId id = next_id_++;
            user_areas_.emplace(id, std::move(f));
        } else {
            index_->tree.insert({to_box(f.bounds), features_.size()});
            features_.push_back(std::move(f));
        }
    }
    if (report.file.features_inside == 0) {
        diagnostics.warn(input.path + ": no feature inside the raster (" +
                         std::to_string(report.file.features_read) + " read)");
    } else if (report.classified() == 0 && report.unclassified == 0) {
        diagnostics.warn(input.path + ": no feature on the raster (" +
                         std::to_string(report.file.features_inside) + " only near its edge)");
    } else if (report.classified() == 0) {
        diagnostics.warn(input.path + ": none of its " + std::to_string(report.unclassified) +
                         " features matched a classification rule (give the class with --layer)");
    }
    if (report.ground_without_area > 0)
        diagnostics.warn(input.path + ": " + std::to_string(report.ground_without_area) +
                         " ground-cover lines or points ignored (ground is painted from polygons)");
    update_closed();
    update_steep_pieces(first_new);
    for (std::size_t i = first_new; i < features_.size(); ++i) {
        // (an underground way the vehicle may drive is `closed` on the surface only)
        if (features_[i].closed && !(features_[i].underground && features_[i].sealed))
            ++report.closed_ways;
        if (features_[i].sealed && features_[i].underground) ++report.underground_ways;
        report.steep_pieces += static_cast<int>(features_[i].steep_pieces.size());
    }
    const CellWindow widened = resolve_bridge_widths();
    for (std::size_t i = first_new; i < features_.size(); ++i) {
        const MapFeature& f = features_[i];
        if (f.limited_access && on_ground(f.cls, f.bridge, f.tunnel))
            for (const auto& line : f.lines)
                junction_points_.insert(junction_points_.end(), line.begin(), line.end());
    }
    report.level_crossings = add_level_crossings();
    {
        const std::size_t before = features_.size();
        report.barrier_nodes = add_barrier_nodes();
        for (std::size_t i = before; i < features_.size(); ++i)
            if (!features_[i].closed) ++report.barriers_closed;
    }
    if (built_) {
        CellWindow changed = widened;
        for (const auto& f : features_) changed = changed.unite(f.bounds);
        rebuild_window(changed);
    }
    return report;
}

namespace {

/// The chord of `ring` through p along direction n (unit): its length, when p is inside.
std::optional<double> chord_through(const std::vector<XY>& ring, const XY& p, const XY& n) {
    if (winding_number(ring, p) == 0) return std::nullopt;
    double ahead = std::numeric_limits<double>::infinity();
    double behind = -ahead;
    for (std::size_t i = 0; i < ring.size(); ++i) {
        const XY& a = ring[i];
        const XY& b = ring[(i + 1) % ring.size()];
        // p + t n = a + u (b - a): solve for t, u.
        const double ex = b.x - a.x;
        const double ey = b.y - a.y;
        const double det = n.x * (-ey) - n.y * (-ex);
        if (std::abs(det) < 1e-12) continue;
        const double rx = a.x - p.x;
        const double ry = a.y - p.y;
        const double t = (rx * (-ey) - ry * (-ex)) / det;
        const double u = (n.x * ry - n.y * rx) / det;
        if (u < 0.0 || u > 1.0) continue;
        if (t >= 0.0) ahead = std::min(ahead, t);
        if (t <= 0.0) behind = std::max(behind, t);
    }
    if (!std::isfinite(ahead) || !std::isfinite(behind)) return std::nullopt;
    return ahead - behind;
}

}  // namespace

CellWindow MapBuilder::resolve_bridge_widths() {
    CellWindow changed;
    if (bridge_outlines_.empty()) return changed;
    const double cell = frame_.grid().cell_size_m;
    for (std::size_t k = 0; k < features_.size(); ++k) {
        MapFeature& f = features_[k];
        if (!f.bridge || f.width_tagged || f.lines.empty()) continue;
        // The middle of the longest line and its direction there.
        const auto& line =
            *std::max_element(f.lines.begin(), f.lines.end(),
                              [](const auto& a, const auto& b) { return a.size() < b.size(); });
        if (line.size() < 2) continue;
        const auto [mid, dir] = line_middle(line);
        for (const auto& ring : bridge_outlines_) {
            const auto chord = chord_through(ring, mid, {-dir.y, dir.x});
            if (!chord) continue;
            const double width = *chord * cell;
            if (std::abs(width - f.width_m) > 1e-9) {
                changed = changed.unite(f.bounds);
                index_->tree.remove({to_box(f.bounds), k});
                f.width_m = width;
                f.bounds = bounds_of(f);
                index_->tree.insert({to_box(f.bounds), k});
                changed = changed.unite(f.bounds);
            }
            break;
        }
    }
    return changed;
}

std::array<int, kFeatureClassCount> MapBuilder::feature_counts() const {
    std::array<int, kFeatureClassCount> counts{};
    for (const auto& f : features_) ++counts[static_cast<std::size_t>(f.cls)];
    for (const auto& [id, f] : user_areas_) ++counts[static_cast<std::size_t>(f.cls)];
    return counts;
}

std::array<int, kGroundClassCount> MapBuilder::ground_counts() const {
    std::array<int, kGroundClassCount> counts{};
    for (const auto& f : features_)
        if (f.cls == FeatureClass::ground) ++counts[static_cast<std::size_t>(f.ground)];
    return counts;
}

void MapBuilder::build(common::StageTimes* times) {
    common::Stopwatch sw;
    map_ = IntermediateMap(frame_.grid());
    built_ = true;
    rebuild_window(map_.full_window());
    last_update_ = {};
    update_log_.clear();
    log_base_ = revision_;
    if (times != nullptr) times->add("rasterise", sw.elapsed_s());
}

void MapBuilder::paint_base(const CellWindow& w) {
    auto cells = map_.mutable_cells();
    for (int r = w.r0; r < w.r1; ++r)
        std::fill_n(cells.begin() + static_cast<std::ptrdiff_t>(map_.index(w.c0, r)), w.c1 - w.c0,
                    code(CellClass::outside));
    fill_polygon({outline_grid_}, w, [&](int r, int b, int e) {
        const std::size_t row = map_.index(0, r);
        for (int c = b; c < e; ++c) {
            if (lattice_) {
                const XY px = lattice_->at(c + 0.5, r + 0.5);
                if (!mask_.is_valid(px.x, px.y)) continue;
            }
            cells[row + static_cast<std::size_t>(c)] = code(CellClass::free);
        }
    });
}

void MapBuilder::paint_feature(const MapFeature& f, const CellWindow& window, int stage) {
    const CellWindow w = window.intersect(f.bounds);
    if (w.empty()) return;
    auto cells = map_.mutable_cells();
    const std::size_t width = static_cast<std::size_t>(map_.width());

    auto apply = [&](auto&& op) {
        return [&, op](int r, int b, int e) {
            std::uint8_t* row = cells.data() + static_cast<std::size_t>(r) * width;
            for (int c = b; c < e; ++c) op(row[c]);
        };
    };
    SpanSink sink;
    // Blocking features (tag_rules.hpp's effects table) also take every cell their outline touches.
    const bool outline_cover = effect_of(f.cls).blocks && stage != kBridge;
    switch (stage) {
        case kGround: {
            const std::uint8_t cover = code(ground_cell(f.ground));
            sink = apply([cover](std::uint8_t& v) {
                if (is_offroad_ground(v)) v = cover;
            });
            break;
        }
        case kRoadSurface:
            sink = apply([](std::uint8_t& v) {
                if (is_offroad_ground(v)) v = code(CellClass::road);
            });
            break;
        case kTrailSurface:
            sink = apply([](std::uint8_t& v) {
                if (is_offroad_ground(v) || v == code(CellClass::road)) v = code(CellClass::trail);
            });
            break;
        case kBridge: {  // bridge, tunnel, level-crossing and ford decks: map::carves
            const std::uint8_t surface = f.ford                         ? code(CellClass::ford)
                                         : f.cls == FeatureClass::trail ? code(CellClass::trail)
                                                                        : code(CellClass::road);
            const bool tunnel = f.tunnel;
            sink = apply([surface, tunnel](std::uint8_t& v) {
                if (v == code(CellClass::water) || v == kRailCode ||
                    (tunnel && v == code(CellClass::obstacle)))
                    v = surface;
            });
            break;
        }
        case kRailMotorway:
            sink = apply([](std::uint8_t& v) {
                if (v != code(CellClass::outside)) v = kRailCode;
            });
            break;
        case kPassable:
            sink = apply([](std::uint8_t& v) {
                if (v == code(CellClass::obstacle) || v == code(CellClass::water) ||
                    v == code(CellClass::tree) || v == code(CellClass::steep) || v == kRailCode)
                    v = code(CellClass::free);
            });
            break;
        default: {  // tree, water, obstacle, restricted
            const std::uint8_t target = code(painted_cell(f.cls));
            sink = apply([target](std::uint8_t& v) {
                if (v != code(CellClass::outside)) v = target;
            });
            break;
        }
    }
    // A blocking line or point takes every cell its buffer may touch (the ground rule of
    // collision/ground_rule.hpp): cells whose centres are within the half-width plus half a cell
    // diagonal. Carving features (bridges, passable areas) take only cells wholly inside them
    // (centres within the half-width minus half a cell diagonal; polygon cells by centre, less
    // every cell the outline touches), so a carved passage is never wider on the grid than on
    // the ground. Surfaces (trails, roads, ground) go by cell centre.
    const bool carving = stage == kBridge || stage == kPassable;
    const double radius = f.width_m / 2.0 / map_.cell_size_m() + (outline_cover ? M_SQRT1_2 : 0.0) -
                          (carving ? M_SQRT1_2 : 0.0);
    if (!carving || radius > 0.0) {
        for (const auto& p : f.points) {
            fill_capsule(p, p, radius, w, sink);
            if (outline_cover) fill_supercover(p, p, w, sink);
        }
        for (const auto& line : f.lines) {
            for (std::size_t i = 0; i + 1 < line.size(); ++i) {
                fill_capsule(line[i], line[i + 1], radius, w, sink);
                if (outline_cover) fill_supercover(line[i], line[i + 1], w, sink);
            }
        }
    }
    if (stage == kBridge) return;  // a bridge is its line only, never an area
    for (const auto& poly : f.polygons) {
        if (carving) {
            fill_polygon_inside(poly, w, sink);
            continue;
        }
        fill_polygon(poly, w, sink);
        if (!outline_cover) continue;
        for (const auto& ring : poly)
            for (std::size_t i = 0; i < ring.size(); ++i)
                fill_supercover(ring[i], ring[(i + 1) % ring.size()], w, sink);
    }
}

void MapBuilder::paint_landcover(const CellWindow& w) {
    if (!landcover_) return;
    const terrain::LandCoverSampler sampler(*landcover_, map_.grid());
    auto cells = map_.mutable_cells();
    for (int r = w.r0; r < w.r1; ++r) {
        std::uint8_t* row = cells.data() + map_.index(0, r);
        for (int c = w.c0; c < w.c1; ++c) {
            if (row[c] == code(CellClass::outside)) continue;
            const auto cls = sampler.at(c, r);
            if (cls && landcover_paints(*cls)) row[c] = code(*cls);
        }
    }
}

void MapBuilder::paint_steep(const CellWindow& w, const std::vector<std::size_t>& hits) {
    if (!terrain_ || w.empty()) return;
    // The open ways' bands (half width + shoulder): engineered ground the slope does not close.
    const int ww = w.c1 - w.c0;
    std::vector<std::uint8_t> band(static_cast<std::size_t>(ww) * (w.r1 - w.r0), 0);
    const auto band_sink = [&](std::uint8_t value) -> SpanSink {
        return [&band, &w, ww, value](int r, int b, int e) {
            std::fill(band.begin() + static_cast<std::ptrdiff_t>(r - w.r0) * ww + (b - w.c0),
                      band.begin() + static_cast<std::ptrdiff_t>(r - w.r0) * ww + (e - w.c0),
                      value);
        };
    };
    const double cell = map_.cell_size_m();
    const auto fill_lines = [&](const MapFeature& f, const std::vector<std::vector<XY>>& lines,
                                const SpanSink& sink) {
        const double radius = (f.width_m / 2.0 + widths_.way_shoulder_m) / cell;
        const CellWindow fw = w.intersect(f.bounds);
        for (const auto& line : lines) {
            if (line.size() == 1) fill_capsule(line[0], line[0], radius, fw, sink);
            for (std::size_t i = 0; i + 1 < line.size(); ++i)
                fill_capsule(line[i], line[i + 1], radius, fw, sink);
        }
    };
    const auto is_way = [](const MapFeature& f) {
        return (f.cls == FeatureClass::trail || f.cls == FeatureClass::road) && !f.closed;
    };
    // A way's steep pieces are not engineered ground: the slope decides there, and the piece's
    // own cells are closed whatever the slope sampled at their centres says — except where the
    // band of another way's gentle stretch (or of its own next to the piece) covers them: a steep
    // way does not close the road it joins or crosses.
    for (const std::size_t i : hits)
        if (is_way(features_[i])) fill_lines(features_[i], features_[i].steep_pieces, band_sink(2));
    for (const std::size_t i : hits) {
        const MapFeature& f = features_[i];
        if (is_way(f))
            fill_lines(f, f.steep_pieces.empty() ? f.lines : f.gentle_pieces, band_sink(1));
    }

    terrain::SlopeSampler sampler(*terrain_, map_.grid());
    auto cells = map_.mutable_cells();
    for (int r = w.r0; r < w.r1; ++r) {
        sampler.set_row(r);
        std::uint8_t* row = cells.data() + map_.index(0, r);
        const std::uint8_t* brow = band.data() + static_cast<std::size_t>(r - w.r0) * ww - w.c0;
        // Unknown slope is never over the limit: such cells stay as they are.
        sampler.cells_over(w.c0, w.c1, max_slope_deg_, [row, brow](int c) {
            if (brow[c] != 1 && is_traversable(row[c])) row[c] = code(CellClass::steep);
        });
        for (int c = w.c0; c < w.c1; ++c)
            if (brow[c] == 2 && is_traversable(row[c])) row[c] = code(CellClass::steep);
    }
}

bool MapBuilder::update_closed() {
    bool changed = false;
    for (auto& f : features_) {
        const bool way = f.cls == FeatureClass::trail || f.cls == FeatureClass::road;
        const bool shut = f.barrier_node ? !closes(*f.barrier_node, vehicle_access_)
                                         : way && (!open_for(f.way, vehicle_access_) ||
                                                   (f.ford && !(vehicle_access_.ford_kmh > 0.0)));
        // Off the surface: an underground way is never painted; it and (for a vehicle that
        // drives them) a limited-access road are sealed lines of the network.
        const bool closed = shut || (way && f.underground);
        const bool sealed = (way && f.underground && !shut) ||
                            (f.limited_access && vehicle_access_.limited_access_roads &&
                             open_for(f.way, vehicle_access_));
        changed = changed || closed != f.closed || sealed != f.sealed;
        f.closed = closed;
        f.sealed = sealed;
    }
    return changed;
}

void MapBuilder::update_steep_pieces(std::size_t first) {
    for (std::size_t i = first; i < features_.size(); ++i) {
        auto& f = features_[i];
        f.steep_pieces.clear();
        f.gentle_pieces.clear();
        if (!terrain_ || (f.cls != FeatureClass::trail && f.cls != FeatureClass::road)) continue;
        if (f.bridge) {
            // A bridge's grade is its end nodes', not the valley's below it.
            for (const auto& line : f.lines) {
                if (line.size() < 2) continue;
                const auto& g = frame_.grid();
                const XY a = g.grid_to_planning(line.front().x, line.front().y);
                const XY b = g.grid_to_planning(line.back().x, line.back().y);
                const auto za = terrain_->elevation_m(a);
                const auto zb = terrain_->elevation_m(b);
                double len = 0.0;
                for (std::size_t k = 0; k + 1 < line.size(); ++k)
                    len += std::hypot(line[k + 1].x - line[k].x, line[k + 1].y - line[k].y);
                len *= g.cell_size_m;
                if (za && zb && len > 0.0 &&
                    std::abs(*zb - *za) / len > std::tan(max_slope_deg_ * M_PI / 180.0))
                    f.steep_pieces.push_back(line);
            }
            continue;
        }
        for (const auto& line : f.lines) {
            auto split = split_by_grade(line, frame_.grid(), *terrain_, max_slope_deg_);
            for (auto& p : split.steep) f.steep_pieces.push_back(std::move(p));
            for (auto& p : split.gentle) f.gentle_pieces.push_back(std::move(p));
        }
        if (f.steep_pieces.empty()) f.gentle_pieces.clear();  // then the lines themselves
    }
}

int MapBuilder::closed_way_count() const {
    return static_cast<int>(
        std::count_if(features_.begin(), features_.end(), [](const MapFeature& f) {
            return f.closed && !f.barrier_node && !f.level_crossing && !(f.underground && f.sealed);
        }));
}

std::pair<int, int> MapBuilder::barrier_counts() const {
    int on_ways = 0;
    int closing = 0;
    for (const auto& f : features_) {
        if (!f.barrier_node) continue;
        ++on_ways;
        if (!f.closed) ++closing;
    }
    return {on_ways, closing};
}

int MapBuilder::steep_piece_count() const {
    int n = 0;
    for (const auto& f : features_)
        if (!f.closed) n += static_cast<int>(f.steep_pieces.size());
    return n;
}

void MapBuilder::set_vehicle_access(VehicleAccess access) {
    vehicle_access_ = std::move(access);
    if (update_closed()) {
        ++features_serial_;
        rebuild_all();
    }
}

void MapBuilder::paint_features(const CellWindow& w, const std::vector<std::size_t>& hits) {
    for (const GroundClass g : kGroundPaintOrder)
        for (const std::size_t i : hits)
            if (features_[i].cls == FeatureClass::ground && features_[i].ground == g)
                paint_feature(features_[i], w, kGround);
    for (int stage = kRoadSurface; stage <= kRailMotorway; ++stage)
        for (const std::size_t i : hits) {
            const auto& f = features_[i];
            if (stage_of(f.cls) == stage && !f.closed && on_ground(f.cls, f.bridge, f.tunnel))
                paint_feature(f, w, stage);
        }
    for (const std::size_t i : hits) {
        const auto& f = features_[i];
        if (f.bridge && !f.closed && (f.cls == FeatureClass::trail || f.cls == FeatureClass::road))
            paint_feature(f, w, kBridge);
    }
}

int MapBuilder::add_barrier_nodes() {
    std::vector<MapFeature> made;
    std::vector<std::pair<XY, BarrierNode>> left;
    const double tol = 0.05 / frame_.grid().cell_size_m;  // as add_level_crossings
    for (auto& [p, node] : barrier_points_) {
        const int c = static_cast<int>(std::floor(p.x));
        const int r = static_cast<int>(std::floor(p.y));
        double width = 0.0;
        index_->tree.query(bgi::intersects(to_box(CellWindow{c, r, c + 1, r + 1})),
                           boost::make_function_output_iterator([&](const IndexEntry& e) {
                               const MapFeature& f = features_[e.second];
                               if ((f.cls != FeatureClass::trail && f.cls != FeatureClass::road) ||
                                   f.level_crossing)
                                   return;
                               for (const auto& line : f.lines)
                                   for (const auto& q : line)
                                       if (std::hypot(q.x - p.x, q.y - p.y) < tol)
                                           width = std::max(width, f.width_m);
                           }));
        if (!(width > 0.0)) {
            left.emplace_back(p, node);  // a later layer's way may hold it
            continue;
        }
        MapFeature f;
        f.cls = FeatureClass::obstacle;
        f.width_m = width + 1.0;  // across the way and its edges
        f.points.push_back(p);
        f.barrier_node = node;
        f.closed = !closes(node, vehicle_access_);
        f.bounds = bounds_of(f);
        made.push_back(std::move(f));
    }
    barrier_points_ = std::move(left);
    for (auto& f : made) {
        index_->tree.insert({to_box(f.bounds), features_.size()});
        features_.push_back(std::move(f));
    }
    return static_cast<int>(made.size());
}

std::optional<MapFeature> MapBuilder::deck_around(const XY& p, const MapFeature& f, bool ford,
                                                  bool junction) const {
    // A deck of this many metres each side of the node along the way: across a double track or
    // a motorway-wide crossing at 45 degrees (it carves only rail and motorway cells).
    constexpr double kReachM = 10.0;
    const double reach = kReachM / frame_.grid().cell_size_m;
    for (const auto& line : f.lines) {
        // The node is one of the way's vertices (OSM: a shared node; GDAL's OSM driver stores
        // the ways' nodes to 1e-7 degrees, about a centimetre: within 5 cm).
        std::size_t at = line.size();
        const double tol = 0.05 / frame_.grid().cell_size_m;
        for (std::size_t i = 0; i < line.size(); ++i)
            if (std::hypot(line[i].x - p.x, line[i].y - p.y) < tol) at = i;
        if (at == line.size()) continue;
        // The line from `reach` before the node to `reach` after it.
        std::vector<XY> back{line[at]};
        double left = reach;
        for (std::size_t i = at; i > 0 && left > 0.0; --i) {
            const XY& a = line[i];
            const XY& b = line[i - 1];
            const double len = std::hypot(b.x - a.x, b.y - a.y);
            const double t = len > left ? left / len : 1.0;
            back.push_back({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)});
            left -= len;
        }
        std::vector<XY> piece(back.rbegin(), back.rend());
        left = reach;
        for (std::size_t i = at; i + 1 < line.size() && left > 0.0; ++i) {
            const XY& a = line[i];
            const XY& b = line[i + 1];
            const double len = std::hypot(b.x - a.x, b.y - a.y);
            const double t = len > left ? left / len : 1.0;
            piece.push_back({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)});
            left -= len;
        }
        if (piece.size() < 2) continue;
        MapFeature deck;
        deck.cls = f.cls;
        deck.width_m = f.width_m;
        deck.width_tagged = f.width_tagged;
        deck.bridge = true;
        deck.level_crossing = true;
        deck.junction = junction;
        deck.ford = ford;
        deck.way = f.way;
        deck.closed = f.closed || (ford && !(vehicle_access_.ford_kmh > 0.0));
        deck.lines.push_back(std::move(piece));
        deck.bounds = bounds_of(deck);
        return deck;
    }
    return std::nullopt;
}

int MapBuilder::add_level_crossings() {
    int made = 0;
    std::vector<MapFeature> decks;
    // The trail and road features (not decks) near p, not in `made` with point n.
    const auto ways_near = [&](const XY& p, std::size_t n,
                               const std::vector<std::pair<std::size_t, std::size_t>>& done) {
        std::vector<std::size_t> near;
        const int c = static_cast<int>(std::floor(p.x));
        const int r = static_cast<int>(std::floor(p.y));
        index_->tree.query(
            bgi::intersects(to_box(CellWindow{c, r, c + 1, r + 1})),
            boost::make_function_output_iterator([&](const IndexEntry& e) {
                const MapFeature& f = features_[e.second];
                if ((f.cls != FeatureClass::trail && f.cls != FeatureClass::road) ||
                    f.level_crossing || f.underground)
                    return;
                if (std::find(done.begin(), done.end(), std::make_pair(n, e.second)) == done.end())
                    near.push_back(e.second);
            }));
        std::sort(near.begin(), near.end());
        return near;
    };
    for (std::size_t n = 0; n < crossing_points_.size(); ++n) {
        const auto& [p, ford] = crossing_points_[n];
        for (const std::size_t k : ways_near(p, n, crossings_made_))
            if (auto deck = deck_around(p, features_[k], ford, false)) {
                decks.push_back(std::move(*deck));
                crossings_made_.emplace_back(n, k);
                ++made;
            }
    }
    // Where a way meets a limited-access road at a node they share (a link's end at a junction),
    // the way's deck around it carves the road's barrier cells: the way stays continuous, and a
    // vehicle driving along such roads reaches the link there.
    for (std::size_t n = 0; n < junction_points_.size(); ++n) {
        const XY& p = junction_points_[n];
        for (const std::size_t k : ways_near(p, n, junctions_made_))
            if (auto deck = deck_around(p, features_[k], false, true)) {
                decks.push_back(std::move(*deck));
                junctions_made_.emplace_back(n, k);
            }
    }
    for (auto& d : decks) {
        index_->tree.insert({to_box(d.bounds), features_.size()});
        features_.push_back(std::move(d));
    }
    if (!decks.empty()) update_steep_pieces(features_.size() - decks.size());
    return made;
}

void MapBuilder::paint_trail_lines(const CellWindow& w, const std::vector<std::size_t>& hits) {
    // Trail centreline layer: cells a trail line passes through, inside the raster.
    auto& bits = map_.mutable_trail_lines();
    for (int r = w.r0; r < w.r1; ++r)
        for (int c = w.c0; c < w.c1; ++c) bits.reset(map_.index(c, r));
    const auto cells = map_.cells();
    const SpanSink mark = [&](int r, int b, int e) {
        for (int c = b; c < e; ++c) {
            const std::size_t i = map_.index(c, r);
            if (cells[i] != code(CellClass::outside)) bits.set(i);
        }
    };
    for (const std::size_t i : hits) {
        const auto& f = features_[i];
        if (f.cls != FeatureClass::trail || f.closed || f.level_crossing) continue;
        const CellWindow fw = w.intersect(f.bounds);
        for (const auto& line : f.lines)
            for (std::size_t k = 0; k + 1 < line.size(); ++k)
                fill_supercover(line[k], line[k + 1], fw, mark);
    }
}

void MapBuilder::rebuild_window(const CellWindow& window) {
    const CellWindow w = window.intersect(map_.full_window());
    if (w.empty() || !built_) return;
    ++revision_;
    update_log_.emplace_back(revision_, w);
    if (update_log_.size() > kUpdateLogSize) {  // the oldest window is forgotten
        log_base_ = update_log_.front().first;
        update_log_.erase(update_log_.begin());
    }
    paint_base(w);
    paint_landcover(w);

    std::vector<std::size_t> hits;
    index_->tree.query(bgi::intersects(to_box(w)),
                       boost::make_function_output_iterator(
                           [&](const IndexEntry& e) { hits.push_back(e.second); }));
    std::sort(hits.begin(), hits.end());  // load order within a stage
    paint_features(w, hits);
    paint_steep(w, hits);
    for (const int stage : {kPassable, kRestricted})
        for (const auto& [id, f] : user_areas_)
            if (stage_of(f.cls) == stage) paint_feature(f, w, stage);
    paint_trail_lines(w, hits);
}

UserAreaId MapBuilder::add_user_area(FeatureClass kind, const std::vector<geo::Ring>& rings_m) {
    if (!is_user_area(kind))
        throw InputError("a user area must be restricted or passable, not " +
                         std::string(to_string(kind)));
    if (rings_m.empty() || rings_m.front().size() < 3)
        throw InputError("a user area polygon needs at least 3 vertices");
    geo::VectorFeature vf;
    vf.polygons.push_back(rings_m);
    Classification c;
    c.cls = kind;
    c.width_m = widths_.default_for(kind);
    MapFeature f = make_feature(c, vf);
    const UserAreaId id = next_id_++;
    const CellWindow bounds = f.bounds;
    user_areas_.emplace(id, std::move(f));
    last_update_ = bounds;
    rebuild_window(bounds);
    return id;
}

UserAreaId MapBuilder::add_user_area_wgs84(FeatureClass kind,
                                           const std::vector<geo::Ring>& rings_deg) {
    std::vector<geo::Ring> rings_m;
    for (const auto& ring : rings_deg) {
        geo::Ring out;
        for (const auto& p : ring) {
            const auto q = frame_.wgs84_to_planning(p.x, p.y);
            if (!q)
                throw InputError("user area vertex (" + std::to_string(p.x) + ", " +
                                 std::to_string(p.y) + ") cannot be projected");
            out.push_back(*q);
        }
        rings_m.push_back(std::move(out));
    }
    return add_user_area(kind, rings_m);
}

bool MapBuilder::remove_user_area(UserAreaId id) {
    const auto it = user_areas_.find(id);
    if (it == user_areas_.end()) return false;
    const CellWindow bounds = it->second.bounds;
    user_areas_.erase(it);
    last_update_ = bounds;
    rebuild_window(bounds);
    return true;
}

void MapBuilder::rebuild_all() {
    ++revision_;
    if (built_) {
        rebuild_window(map_.full_window());
        last_update_ = {};
    }
    update_log_.clear();
    log_base_ = revision_;
}

std::optional<CellWindow> MapBuilder::changed_since(std::uint64_t generation) const {
    if (generation > revision_ || generation < log_base_) return std::nullopt;
    CellWindow changed;
    for (const auto& [rev, w] : update_log_)
        if (rev > generation) changed = changed.unite(w);
    return changed;
}

void MapBuilder::set_terrain(TerrainPtr terrain, double max_slope_deg) {
    check_max_slope(max_slope_deg);
    terrain_ = std::move(terrain);
    max_slope_deg_ = max_slope_deg;
    update_steep_pieces();
    rebuild_all();
}

void MapBuilder::set_max_slope(double max_slope_deg) {
    check_max_slope(max_slope_deg);
    if (max_slope_deg == max_slope_deg_) return;
    max_slope_deg_ = max_slope_deg;
    if (!terrain_) return;
    update_steep_pieces();
    rebuild_all();
}

void MapBuilder::set_landcover(LandCoverPtr landcover) {
    landcover_ = std::move(landcover);
    rebuild_all();
}

}  // namespace offroad::map
