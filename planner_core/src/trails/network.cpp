#include "offroad/trails/network.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>
#include <unordered_set>

#include <boost/geometry.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/segment.hpp>
#include <boost/geometry/index/rtree.hpp>
#include <boost/iterator/function_output_iterator.hpp>

#include "offroad/collision/ground_rule.hpp"
#include "offroad/collision/passages.hpp"
#include "offroad/map/rasterize.hpp"
#include "offroad/terrain/terrain.hpp"

namespace offroad::trails {

namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;

using geo::XY;
using BPoint = bg::model::d2::point_xy<double>;
using BSegment = bg::model::segment<BPoint>;
using BBox = bg::model::box<BPoint>;
using BPolygon =
    bg::model::polygon<BPoint, false, true>;  // counter-clockwise or either: we close it

namespace {

BPoint bp(const XY& p) {
    return {p.x, p.y};
}

BPolygon to_polygon(const std::vector<XY>& pts) {
    BPolygon poly;
    for (const auto& p : pts) poly.outer().push_back(bp(p));
    if (!pts.empty()) poly.outer().push_back(bp(pts.front()));
    bg::correct(poly);
    return poly;
}

struct SplitPoint {
    std::size_t segment;
    double t;
    XY p;
};

using Lines = std::vector<std::vector<XY>>;
using SegValue = std::pair<BBox, std::pair<std::uint32_t, std::uint32_t>>;  // (line, segment)
using SegTree = bgi::rtree<SegValue, bgi::quadratic<16>>;
using HalfEdge = std::pair<std::uint32_t, Edge>;  // (from, edge)

/// Parameter in [0, 1] of the point of segment a-b nearest to p (0 for a zero-length segment).
double param_on(const XY& a, const XY& b, const XY& p) {
    const double dx = b.x - a.x;
    const double dy = b.y - a.y;
    const double len2 = dx * dx + dy * dy;
    return len2 > 0.0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / len2, 0.0, 1.0) : 0.0;
}

/// The grade of a line (grid coordinates) from its end nodes' elevations (0 without a terrain or
/// where one is unknown).
float end_node_grade(const map::MapBuilder& builder, const std::vector<XY>& line) {
    const terrain::Terrain* t = builder.terrain();
    if (t == nullptr) return 0.0F;
    const auto& g = builder.frame().grid();
    double len = 0.0;
    for (std::size_t k = 0; k + 1 < line.size(); ++k)
        len += std::hypot(line[k + 1].x - line[k].x, line[k + 1].y - line[k].y);
    len *= g.cell_size_m;
    const auto za = t->elevation_m(g.grid_to_planning(line.front().x, line.front().y));
    const auto zb = t->elevation_m(g.grid_to_planning(line.back().x, line.back().y));
    if (!za || !zb || !(len > 0.0)) return 0.0F;
    return static_cast<float>((*zb - *za) / len);
}

/// The trail (and, with include_roads, road) polylines of at least two points, grid coordinates;
/// ways closed to the vehicle (map::MapFeature::closed) left out, sealed ways (underground ones
/// whose grade is within the limit, limited-access roads the vehicle drives) taken. levelled: per
/// line, whether it is on a bridge, in a tunnel or sealed (it joins other lines only at shared
/// vertices); kinds: how it is driven.
Lines source_lines(const map::MapBuilder& builder, const NetworkParams& params,
                   std::vector<bool>& levelled, std::vector<LineKind>& kinds) {
    Lines src;
    for (const auto& f : builder.features()) {
        const bool way = f.cls == map::FeatureClass::trail ||
                         (params.include_roads && f.cls == map::FeatureClass::road);
        // A tunnel's grade is its end nodes' (steep_pieces): over the limit it is closed.
        const bool sealed = f.sealed && !f.level_crossing &&
                            ((way && f.steep_pieces.empty()) ||
                             (params.include_roads && f.cls == map::FeatureClass::rail_motorway));
        // Closed to the vehicle: not in its network; a level crossing's deck lies on its line.
        if (!sealed && (!way || f.closed || f.level_crossing)) continue;
        // One way only off the surface: on the grid an off-road leg does not know a road's
        // direction, and a surface road's one-way steps the grid blocks would send a route onto
        // the grid along the road's cells anyway.
        LineKind kind{sealed, f.cls != map::FeatureClass::trail, sealed ? f.oneway : 0};
        for (const auto& line : f.lines)
            if (line.size() >= 2) {
                if (sealed && (f.bridge || f.underground))
                    kind.grade = end_node_grade(builder, line);
                src.push_back(line);
                levelled.push_back(f.bridge || sealed);
                kinds.push_back(kind);
            }
    }
    return src;
}

/// Whether p is one of the line's vertices (a shared OSM node), within 1e-6 cells.
bool is_vertex(const std::vector<XY>& line, const XY& p) {
    return std::any_of(line.begin(), line.end(), [&p](const XY& v) {
        return std::abs(v.x - p.x) < 1e-6 && std::abs(v.y - p.y) < 1e-6;
    });
}

/// The bounding box of every segment, tagged with its (line, segment) index.
std::vector<SegValue> segment_boxes(const Lines& src) {
    std::vector<SegValue> seg_values;
    for (std::uint32_t l = 0; l < src.size(); ++l) {
        for (std::uint32_t s = 0; s + 1 < src[l].size(); ++s) {
            BBox box;
            bg::envelope(BSegment(bp(src[l][s]), bp(src[l][s + 1])), box);
            seg_values.push_back({box, {l, s}});
        }
    }
    return seg_values;
}

/// Adds a split point to both lines wherever two segments intersect (Boost.Geometry segment
/// intersections; each pair once, neighbouring segments of one line skipped) — but where one of
/// them is on a bridge or in a tunnel (levelled), only at a vertex both share: a bridge passes
/// over the road below without a junction.
void split_at_intersections(const Lines& src, const std::vector<bool>& levelled,
                            const std::vector<SegValue>& seg_values, const SegTree& seg_tree,
                            std::vector<std::vector<SplitPoint>>& splits) {
    for (const auto& [box, id] : seg_values) {
        // Not a structured binding: clang 14 (the fuzz preset) cannot capture one in a lambda.
        const std::uint32_t l = id.first;
        const std::uint32_t s = id.second;
        const BSegment seg(bp(src[l][s]), bp(src[l][s + 1]));
        seg_tree.query(bgi::intersects(box),
                       boost::make_function_output_iterator([&](const SegValue& o) {
                           const auto [m, t] = o.second;
                           if (m < l || (m == l && t <= s + 1))
                               return;  // each pair once, skip neighbours
                           const BSegment other(bp(src[m][t]), bp(src[m][t + 1]));
                           std::vector<BPoint> hits;
                           bg::intersection(seg, other, hits);
                           for (const auto& h : hits) {
                               const XY p{h.x(), h.y()};
                               if ((levelled[l] || levelled[m]) &&
                                   !(is_vertex(src[l], p) && is_vertex(src[m], p)))
                                   continue;
                               splits[l].push_back({s, param_on(src[l][s], src[l][s + 1], p), p});
                               splits[m].push_back({t, param_on(src[m][t], src[m][t + 1], p), p});
                           }
                       }));
    }
}

/// Moves every line end that stops within snap cells of another line onto its nearest point
/// there and splits that line at it — not onto a bridge or tunnel line (levelled), which a line
/// ending under or over it does not reach. The R-tree holds the segments as they were before
/// snapping.
void snap_line_ends(Lines& src, const std::vector<bool>& levelled, const SegTree& seg_tree,
                    double snap, std::vector<std::vector<SplitPoint>>& splits) {
    for (std::uint32_t l = 0; l < src.size(); ++l) {
        for (const bool at_end : {false, true}) {
            XY& end = at_end ? src[l].back() : src[l].front();
            const BBox around(BPoint(end.x - snap, end.y - snap),
                              BPoint(end.x + snap, end.y + snap));
            double best = snap;
            std::uint32_t bm = UINT32_MAX;
            std::uint32_t bs = 0;
            XY bpnt{};
            seg_tree.query(bgi::intersects(around),
                           boost::make_function_output_iterator([&](const SegValue& o) {
                               const auto [m, t] = o.second;
                               if (m == l || levelled[m]) return;
                               const XY& a = src[m][t];
                               const XY& b = src[m][t + 1];
                               const double u = param_on(a, b, end);
                               const XY q{a.x + u * (b.x - a.x), a.y + u * (b.y - a.y)};
                               const double d = std::hypot(q.x - end.x, q.y - end.y);
                               if (d > 1e-9 && d <= best) {
                                   best = d;
                                   bm = m;
                                   bs = t;
                                   bpnt = q;
                               }
                           }));
            if (bm != UINT32_MAX) {
                splits[bm].push_back({bs, param_on(src[bm][bs], src[bm][bs + 1], bpnt), bpnt});
                end = bpnt;
            }
        }
    }
}

/// One line with its split points inserted in order along it (sorts the split points).
std::vector<XY> noded_line(const std::vector<XY>& line, std::vector<SplitPoint>& sp) {
    std::sort(sp.begin(), sp.end(), [](const SplitPoint& a, const SplitPoint& b) {
        return a.segment != b.segment ? a.segment < b.segment : a.t < b.t;
    });
    std::vector<XY> pts;
    std::size_t k = 0;
    for (std::size_t s = 0; s + 1 < line.size(); ++s) {
        pts.push_back(line[s]);
        for (; k < sp.size() && sp[k].segment == s; ++k) pts.push_back(sp[k].p);
    }
    pts.push_back(line.back());
    return pts;
}

/// The network's nodes and its lines as node-id polylines, with each line's kind.
struct NodedLines {
    std::vector<XY> nodes;
    std::vector<std::vector<std::uint32_t>> lines;
    std::vector<LineKind> kinds;
};

/// Densifies each noded line to steps of at most spacing cells and merges points that coincide
/// (to 1e-4 cells) into one node; lines of fewer than two distinct nodes are dropped.
NodedLines densify_and_merge(const Lines& src, const std::vector<LineKind>& kinds,
                             std::vector<std::vector<SplitPoint>>& splits, double spacing) {
    NodedLines out;
    std::unordered_map<std::uint64_t, std::uint32_t> node_of;
    auto node_id = [&](const XY& p) {
        const auto qx = static_cast<std::int64_t>(std::llround(p.x * 1e4));
        const auto qy = static_cast<std::int64_t>(std::llround(p.y * 1e4));
        const std::uint64_t key =
            (static_cast<std::uint64_t>(qx) << 32) ^ static_cast<std::uint64_t>(qy & 0xffffffff);
        const auto [it, inserted] =
            node_of.try_emplace(key, static_cast<std::uint32_t>(out.nodes.size()));
        if (inserted) out.nodes.push_back(p);
        return it->second;
    };
    for (std::uint32_t l = 0; l < src.size(); ++l) {
        const std::vector<XY> pts = noded_line(src[l], splits[l]);
        std::vector<std::uint32_t> ids;
        auto push = [&](const XY& p) {
            const std::uint32_t id = node_id(p);
            if (ids.empty() || ids.back() != id) ids.push_back(id);
        };
        for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
            const XY& a = pts[i];
            const XY& b = pts[i + 1];
            push(a);
            const double len = std::hypot(b.x - a.x, b.y - a.y);
            const int pieces = static_cast<int>(std::ceil(len / spacing));
            for (int j = 1; j < pieces; ++j) {
                const double t = static_cast<double>(j) / pieces;
                push({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)});
            }
        }
        push(pts.back());
        if (ids.size() >= 2) {
            out.lines.push_back(std::move(ids));
            out.kinds.push_back(kinds[l]);
        }
    }
    return out;
}

/// Whether grid point p keeps the clearance: its cell is free, or it is in a passage's tube.
bool point_clear(const XY& p, const search::OccupancyGrid& grid,
                 const collision::PassageSet* passages) {
    if (grid.free(static_cast<int>(std::floor(p.x)), static_cast<int>(std::floor(p.y))))
        return true;
    return passages != nullptr && passages->covers(p);
}

/// Per node: 1 when it lies on a line that is not sealed (on the surface), else 0.
std::vector<std::uint8_t> surface_nodes(std::size_t n,
                                        const std::vector<std::vector<std::uint32_t>>& lines,
                                        const std::vector<LineKind>& kinds) {
    std::vector<std::uint8_t> on(n, 0);
    for (std::size_t l = 0; l < lines.size(); ++l)
        if (!kinds[l].sealed)
            for (const std::uint32_t id : lines[l]) on[id] = 1;
    return on;
}

/// 1 for each node that keeps the clearance (point_clear) or lies only on sealed lines, else 0.
std::vector<std::uint8_t> usable_nodes(const std::vector<XY>& nodes,
                                       const std::vector<std::uint8_t>& on_surface,
                                       const search::OccupancyGrid& grid,
                                       const collision::PassageSet* passages) {
    std::vector<std::uint8_t> usable(nodes.size());
    for (std::size_t i = 0; i < nodes.size(); ++i)
        usable[i] = on_surface[i] == 0 || point_clear(nodes[i], grid, passages) ? 1 : 0;
    return usable;
}

/// Whether the surface step a-b keeps the clearance: its supercover cells are all free, or its
/// points sampled `step` cells apart all keep it (point_clear).
bool surface_step_clear(const XY& pa, const XY& pb, const search::OccupancyGrid& grid, double step,
                        const collision::PassageSet* passages) {
    const map::CellWindow all{0, 0, grid.width(), grid.height()};
    bool clear = true;
    map::fill_supercover(pa, pb, all, [&](int r, int c0, int c1) {
        for (int c = c0; c < c1 && clear; ++c) clear = grid.free(c, r);
    });
    if (clear || passages == nullptr || !passages->any_opened()) return clear;
    const int n =
        std::max(1, static_cast<int>(std::ceil(std::hypot(pb.x - pa.x, pb.y - pa.y) / step)));
    for (int k = 0; k <= n; ++k) {
        const double t = static_cast<double>(k) / n;
        if (!point_clear({pa.x + t * (pb.x - pa.x), pa.y + t * (pb.y - pa.y)}, grid, passages))
            return false;
    }
    return true;
}

/// The directed edges of every step along a line between usable nodes — a sealed line's at
/// once, a surface line's when surface_step_clear —, in the directions the line's oneway allows,
/// each (from, to) once, sorted by (from, to). steps: the node pairs with an edge.
std::vector<HalfEdge> clear_half_edges(const std::vector<XY>& nodes,
                                       const std::vector<std::vector<std::uint32_t>>& lines,
                                       const std::vector<LineKind>& kinds,
                                       const std::vector<std::uint8_t>& usable,
                                       const search::OccupancyGrid& grid, double cell_m,
                                       const collision::PassageSet* passages, std::size_t& steps) {
    const double step = collision::sample_step_m(cell_m) / cell_m;
    std::unordered_set<std::uint64_t> seen;        // directed (from, to)
    std::unordered_set<std::uint64_t> seen_steps;  // unordered pairs
    std::vector<HalfEdge> half;
    const auto key = [](std::uint32_t a, std::uint32_t b) {
        return (static_cast<std::uint64_t>(a) << 32) | b;
    };
    for (std::size_t l = 0; l < lines.size(); ++l) {
        const auto& ids = lines[l];
        const LineKind& kind = kinds[l];
        for (std::size_t i = 0; i + 1 < ids.size(); ++i) {
            const std::uint32_t a = ids[i];
            const std::uint32_t b = ids[i + 1];
            if (!usable[a] || !usable[b]) continue;
            const bool forward = kind.oneway >= 0 && !seen.count(key(a, b));
            const bool backward = kind.oneway <= 0 && !seen.count(key(b, a));
            if (!forward && !backward) continue;
            if (!kind.sealed && !surface_step_clear(nodes[a], nodes[b], grid, step, passages))
                continue;
            const float len =
                static_cast<float>(std::hypot(nodes[b].x - nodes[a].x, nodes[b].y - nodes[a].y));
            const bool road = kind.sealed && kind.road;
            if (forward) {
                seen.insert(key(a, b));
                half.push_back({a, {b, len, kind.sealed, road, kind.grade}});
            }
            if (backward) {
                seen.insert(key(b, a));
                half.push_back({b, {a, len, kind.sealed, road, -kind.grade}});
            }
            seen_steps.insert(key(std::min(a, b), std::max(a, b)));
        }
    }
    steps = seen_steps.size();
    std::sort(half.begin(), half.end(), [](const auto& x, const auto& y) {
        return x.first != y.first ? x.first < y.first : x.second.to < y.second.to;
    });
    return half;
}

}  // namespace

struct TrailNetwork::Index {
    bgi::rtree<std::pair<BPoint, std::uint32_t>, bgi::quadratic<16>> nodes;
    bgi::rtree<std::pair<BSegment, std::pair<std::uint32_t, std::uint32_t>>, bgi::quadratic<16>>
        steps;
    bgi::rtree<BSegment, bgi::quadratic<16>> sealed_steps;
};

TrailNetwork::~TrailNetwork() = default;
TrailNetwork::TrailNetwork(TrailNetwork&&) noexcept = default;
TrailNetwork& TrailNetwork::operator=(TrailNetwork&&) noexcept = default;

TrailNetwork::TrailNetwork(const map::MapBuilder& builder, const search::OccupancyGrid& grid,
                           const NetworkParams& params, const collision::PassageSet* passages)
    : cell_size_m_(builder.map().cell_size_m()), index_(std::make_unique<Index>()) {
    // 1. Source polylines in grid coordinates.
    std::vector<bool> levelled;
    std::vector<LineKind> kinds;
    Lines src = source_lines(builder, params, levelled, kinds);
    const double snap = params.junction_snap_m / cell_size_m_;
    const double spacing = std::max(params.point_spacing_m / cell_size_m_, 0.25);

    // 2. Node the lines at their intersections (through an R-tree of all segments), and join
    // line ends that stop just short of a line.
    const std::vector<SegValue> seg_values = segment_boxes(src);
    const SegTree seg_tree(seg_values);
    std::vector<std::vector<SplitPoint>> splits(src.size());
    split_at_intersections(src, levelled, seg_values, seg_tree, splits);
    if (snap > 0.0) snap_line_ends(src, levelled, seg_tree, snap, splits);

    // 3. Densify each noded line and merge coincident points into nodes.
    NodedLines noded = densify_and_merge(src, kinds, splits, spacing);

    nodes_ = std::move(noded.nodes);
    lines_ = std::move(noded.lines);
    line_kinds_ = std::move(noded.kinds);
    check(grid, passages);
}

TrailNetwork::TrailNetwork(const TrailNetwork& geometry, const search::OccupancyGrid& grid,
                           const collision::PassageSet* passages)
    : cell_size_m_(geometry.cell_size_m_),
      line_kinds_(geometry.line_kinds_),
      nodes_(geometry.nodes_),
      lines_(geometry.lines_),
      index_(std::make_unique<Index>()) {
    check(grid, passages);
}

void TrailNetwork::check(const search::OccupancyGrid& grid, const collision::PassageSet* passages) {
    // 4. Usable nodes and collision-free steps, stored as CSR adjacency.
    on_lines_ = surface_nodes(nodes_.size(), lines_, line_kinds_);
    usable_ = usable_nodes(nodes_, on_lines_, grid, passages);
    const std::vector<HalfEdge> half = clear_half_edges(nodes_, lines_, line_kinds_, usable_, grid,
                                                        cell_size_m_, passages, step_count_);
    offsets_.assign(nodes_.size() + 1, 0);
    for (const auto& h : half) ++offsets_[h.first + 1];
    for (std::size_t i = 0; i < nodes_.size(); ++i) offsets_[i + 1] += offsets_[i];
    edges_.clear();
    edges_.reserve(half.size());
    for (const auto& h : half) edges_.push_back(h.second);

    // 5. Spatial indexes over what is usable on the surface; snapping only to nodes in free
    // cells (never inside a tunnel or onto a motorway) and to steps on the surface.
    const auto snappable = [&](std::uint32_t i) {
        return usable_[i] != 0 && on_lines_[i] != 0 &&
               grid.free(static_cast<int>(std::floor(nodes_[i].x)),
                         static_cast<int>(std::floor(nodes_[i].y)));
    };
    std::vector<std::pair<BPoint, std::uint32_t>> pv;
    for (std::uint32_t i = 0; i < nodes_.size(); ++i)
        if (snappable(i)) pv.push_back({bp(nodes_[i]), i});
    index_->nodes = decltype(index_->nodes)(pv);
    const auto has_edge = [&](std::uint32_t a, std::uint32_t b) {
        const auto n = neighbours(a);
        return std::any_of(n.begin(), n.end(), [b](const Edge& e) { return e.to == b; });
    };
    std::vector<std::pair<BSegment, std::pair<std::uint32_t, std::uint32_t>>> sv;
    for (std::uint32_t i = 0; i < nodes_.size(); ++i)
        for (const Edge& e : neighbours(i))
            if (!e.sealed && snappable(i) && snappable(e.to) && (i < e.to || !has_edge(e.to, i)))
                sv.push_back({BSegment(bp(nodes_[i]), bp(nodes_[e.to])), {i, e.to}});
    index_->steps = decltype(index_->steps)(sv);
    std::vector<BSegment> sealed;
    std::unordered_map<std::uint32_t, std::uint32_t> up;  // union-find over sealed steps' nodes
    const auto find = [&up](std::uint32_t x) {
        up.try_emplace(x, x);
        while (up[x] != x) x = up[x] = up[up[x]];
        return x;
    };
    for (std::uint32_t i = 0; i < nodes_.size(); ++i)
        for (const Edge& e : neighbours(i))
            if (e.sealed) {
                sealed.emplace_back(bp(nodes_[i]), bp(nodes_[e.to]));
                up[find(i)] = find(e.to);
            }
    index_->sealed_steps = decltype(index_->sealed_steps)(sealed);
    gates_.clear();
    std::vector<std::uint32_t> ends;
    for (const auto& [node, parent] : up)
        if (on_lines_[node] != 0) ends.push_back(node);
    std::sort(ends.begin(), ends.end());
    for (const std::uint32_t n : ends) gates_.push_back({n, find(n)});
}

bool TrailNetwork::on_sealed_step(const XY& p, double tol_cells) const {
    if (index_->sealed_steps.empty()) return false;
    const BBox around(BPoint(p.x - tol_cells, p.y - tol_cells),
                      BPoint(p.x + tol_cells, p.y + tol_cells));
    bool hit = false;
    index_->sealed_steps.query(bgi::intersects(around),
                               boost::make_function_output_iterator([&](const BSegment& s) {
                                   hit = hit || bg::distance(s, bp(p)) <= tol_cells;
                               }));
    return hit;
}

std::size_t TrailNetwork::usable_count() const {
    return static_cast<std::size_t>(std::count(usable_.begin(), usable_.end(), std::uint8_t{1}));
}

std::vector<std::uint32_t> TrailNetwork::nodes_covered_by(const std::vector<XY>& polygon) const {
    const BPolygon poly = to_polygon(polygon);
    std::vector<std::uint32_t> out;
    index_->nodes.query(bgi::covered_by(poly), boost::make_function_output_iterator(
                                                   [&](const std::pair<BPoint, std::uint32_t>& v) {
                                                       out.push_back(v.second);
                                                   }));
    std::sort(out.begin(), out.end());
    return out;
}

std::vector<TrailNetwork::Crossing> TrailNetwork::boundary_crossings(
    const std::vector<XY>& polygon) const {
    const BPolygon poly = to_polygon(polygon);
    std::vector<Crossing> out;
    index_->steps.query(
        bgi::intersects(poly),
        boost::make_function_output_iterator(
            [&](const std::pair<BSegment, std::pair<std::uint32_t, std::uint32_t>>& v) {
                const auto& ring = poly.outer();
                for (std::size_t i = 0; i + 1 < ring.size(); ++i) {
                    std::vector<BPoint> hits;
                    bg::intersection(v.first, BSegment(ring[i], ring[i + 1]), hits);
                    for (const auto& h : hits) {
                        const XY p{h.x(), h.y()};
                        const XY& a = nodes_[v.second.first];
                        const XY& b = nodes_[v.second.second];
                        const bool nearer_a =
                            std::hypot(p.x - a.x, p.y - a.y) <= std::hypot(p.x - b.x, p.y - b.y);
                        out.push_back({p, nearer_a ? v.second.first : v.second.second});
                    }
                }
            }));
    std::sort(out.begin(), out.end(), [](const Crossing& a, const Crossing& b) {
        return a.point.x != b.point.x ? a.point.x < b.point.x : a.point.y < b.point.y;
    });
    return out;
}

std::uint32_t TrailNetwork::nearest_usable(const XY& p, double max_dist_cells) const {
    std::uint32_t best = UINT32_MAX;
    index_->nodes.query(
        bgi::nearest(bp(p), 1),
        boost::make_function_output_iterator([&](const std::pair<BPoint, std::uint32_t>& v) {
            if (bg::distance(v.first, bp(p)) <= max_dist_cells) best = v.second;
        }));
    return best;
}

std::size_t TrailNetwork::memory_bytes() const {
    std::size_t bytes = nodes_.size() * sizeof(XY) + usable_.size() + on_lines_.size() +
                        offsets_.size() * 4 + edges_.size() * sizeof(Edge) +
                        line_kinds_.size() * sizeof(LineKind);
    for (const auto& l : lines_) bytes += l.size() * 4;
    return bytes;
}

}  // namespace offroad::trails
