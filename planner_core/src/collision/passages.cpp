#include "offroad/collision/passages.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_set>

#include <boost/geometry.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/segment.hpp>
#include <boost/geometry/index/rtree.hpp>
#include <boost/iterator/function_output_iterator.hpp>

#include "offroad/collision/ground_check.hpp"
#include "offroad/collision/ground_rule.hpp"
#include "offroad/common/error.hpp"
#include "offroad/map/map_builder.hpp"
#include "offroad/map/rasterize.hpp"
#include "offroad/map/tag_rules.hpp"

namespace offroad::collision {

namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;

using geo::XY;
using search::Cell;

std::string_view to_string(PassageKind k) {
    switch (k) {
        case PassageKind::bridge:
            return "bridge";
        case PassageKind::gap:
            return "gap";
        case PassageKind::area:
            return "passable area";
    }
    return "passage";
}

std::vector<XY> turning_points(const std::vector<Cell>& path) {
    std::vector<XY> out;
    for (std::size_t i = 0; i < path.size(); ++i) {
        if (i > 0 && i + 1 < path.size()) {
            const int dx0 = path[i].x - path[i - 1].x;
            const int dy0 = path[i].y - path[i - 1].y;
            const int dx1 = path[i + 1].x - path[i].x;
            const int dy1 = path[i + 1].y - path[i].y;
            if (dx0 == dx1 && dy0 == dy1) continue;
        }
        out.push_back({path[i].x + 0.5, path[i].y + 0.5});
    }
    return out;
}

namespace {

/// Sampling of an axis when measuring its clearance: 2 cm where it is close to the threshold,
/// wider where it is far (distances are 1-Lipschitz, so a step of half the margin cannot miss a
/// point below the threshold).
constexpr double kFineStep_m = 0.02;
constexpr double kCoarseStep_m = 1.0;
/// Blocked stretches longer than this are not passages (a bridge line along a river, say).
constexpr double kMaxRun_m = 2000.0;

using BPoint = bg::model::d2::point_xy<double>;
using BSegment = bg::model::segment<BPoint>;
using BBox = bg::model::box<BPoint>;

double dist(const XY& a, const XY& b) {
    return std::hypot(a.x - b.x, a.y - b.y);
}

XY lerp(const XY& a, const XY& b, double t) {
    return {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
}

Cell cell_at(const XY& p) {
    return {static_cast<int>(std::floor(p.x)), static_cast<int>(std::floor(p.y))};
}

std::uint64_t key(int x, int y) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(y)) << 32) |
           static_cast<std::uint32_t>(x);
}

/// A candidate way through a narrow place, in grid coordinates.
struct Candidate {
    PassageKind kind;
    std::vector<XY> axis;
};

/// Point of a polyline at arc length s (clamped), and the index of its segment.
struct Walker {
    const std::vector<XY>& pts;
    std::vector<double> s;  ///< arc length at each vertex
    explicit Walker(const std::vector<XY>& p) : pts(p), s(p.size(), 0.0) {
        for (std::size_t i = 1; i < p.size(); ++i) s[i] = s[i - 1] + dist(p[i - 1], p[i]);
    }
    double length() const { return s.back(); }
    std::size_t segment(double a) const {
        const auto it = std::upper_bound(s.begin(), s.end(), a);
        const auto i = static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - s.begin(), 1)) - 1;
        return std::min(i, pts.size() - 2);
    }
    XY at(double a) const {
        a = std::clamp(a, 0.0, length());
        const std::size_t i = segment(a);
        const double len = s[i + 1] - s[i];
        return len > 0.0 ? lerp(pts[i], pts[i + 1], (a - s[i]) / len) : pts[i];
    }
    /// The polyline between arc lengths a <= b.
    std::vector<XY> between(double a, double b) const {
        std::vector<XY> out{at(a)};
        for (std::size_t i = 1; i + 1 < pts.size(); ++i)
            if (s[i] > a && s[i] < b) out.push_back(pts[i]);
        out.push_back(at(b));
        return out;
    }
};

/// The trail and road lines' ends, to follow a bridge line onto the lines it joins.
class LineEnds {
  public:
    explicit LineEnds(const map::MapBuilder& builder) {
        for (const auto& f : builder.features()) {
            if (f.cls != map::FeatureClass::trail && f.cls != map::FeatureClass::road) continue;
            if (f.closed || f.level_crossing) continue;
            for (const auto& l : f.lines) {
                if (l.size() < 2) continue;
                lines_.push_back({&l, f.bridge});
                const auto id = static_cast<int>(lines_.size() - 1);
                ends_.emplace(end_key(l.front()), id);
                ends_.emplace(end_key(l.back()), id);
            }
        }
    }
    /// The one line not in `used` that has an end at p (nullptr when none or several do), and
    /// whether it is a bridge.
    const std::vector<XY>* next(const XY& p, const std::unordered_set<const void*>& used,
                                bool& bridge) const {
        const auto [b, e] = ends_.equal_range(end_key(p));
        const std::vector<XY>* found = nullptr;
        int count = 0;
        for (auto it = b; it != e; ++it) {
            const auto& [line, is_bridge] = lines_[static_cast<std::size_t>(it->second)];
            if (used.count(line) != 0) continue;
            ++count;
            found = line;
            bridge = is_bridge;
        }
        return count == 1 ? found : nullptr;
    }

  private:
    static std::uint64_t end_key(const XY& p) {
        return key(static_cast<int>(std::llround(p.x * 1000.0)),
                   static_cast<int>(std::llround(p.y * 1000.0)));
    }
    std::vector<std::pair<const std::vector<XY>*, bool>> lines_;
    std::unordered_multimap<std::uint64_t, int> ends_;
};

/// Extends `axis` past its end by `ext` cells: along the one line that continues it there
/// (bridge lines without limit, up to 8 lines), else straight on. used: the lines the axis
/// already follows.
void extend_end(std::vector<XY>& axis, const LineEnds& ends, double ext,
                std::unordered_set<const void*> used) {
    double left = ext;
    for (int links = 0; links < 8 && left > 0.0; ++links) {
        bool bridge = false;
        const std::vector<XY>* next = ends.next(axis.back(), used, bridge);
        if (next == nullptr) break;
        used.insert(next);
        std::vector<XY> line = *next;
        if (dist(line.back(), axis.back()) < dist(line.front(), axis.back()))
            std::reverse(line.begin(), line.end());
        for (std::size_t i = 1; i < line.size(); ++i) {
            const double d = dist(axis.back(), line[i]);
            if (!bridge && d > left) {
                axis.push_back(lerp(axis.back(), line[i], left / d));
                left = 0.0;
                break;
            }
            axis.push_back(line[i]);
            if (!bridge) left -= d;
        }
    }
    const std::size_t n = axis.size();
    const XY& a = axis[n - 2];
    const XY& b = axis[n - 1];
    const double len = dist(a, b);
    if (len <= 1e-12 || left <= 0.0) return;
    axis.push_back({b.x + (b.x - a.x) / len * left, b.y + (b.y - a.y) / len * left});
}

/// Bridge axes: each bridge line, followed onto the lines it joins (or straight on) by ext cells
/// at both ends.
void bridge_candidates(const map::MapBuilder& builder, double ext, std::vector<Candidate>& out) {
    const LineEnds ends(builder);
    for (const auto& f : builder.features()) {
        if (!f.bridge || f.closed) continue;  // a closed bridge is painted as nothing
        for (const auto& line : f.lines) {
            if (line.size() < 2) continue;
            std::vector<XY> axis(line.rbegin(), line.rend());
            extend_end(axis, ends, ext, {&line});
            std::reverse(axis.begin(), axis.end());
            extend_end(axis, ends, ext, {&line});
            out.push_back({PassageKind::bridge, std::move(axis)});
        }
    }
}

/// Whether the feature blocks the vehicle (map::effect_of, the map builder's table) on the
/// ground (map::on_ground: not water or rails on a bridge or underground).
bool blocking(const map::MapFeature& f) {
    return map::effect_of(f.cls).blocks && !f.closed && map::on_ground(f.cls, f.bridge, f.tunnel);
}

/// Gap axes: at each end of a blocking line, the nearest other blocking geometry (lines, polygon
/// outlines, points, each with its half width) within 2 x clearance + 3 cells of free space;
/// the axis crosses the free interval between them at its middle, at right angles, clearance +
/// the larger half width + 3 cells to each side.
void gap_candidates(const map::MapBuilder& builder, double clearance_cells,
                    std::vector<Candidate>& out) {
    const double cell = builder.map().cell_size_m();
    struct Owner {
        std::size_t id;  ///< which point, line or ring of all: an end's own line is skipped
        double half;     ///< its half width, cells
    };
    struct EndLine {
        const std::vector<XY>* line;
        Owner owner;
    };
    using Value = std::pair<BSegment, Owner>;
    std::vector<Value> segs;
    std::vector<EndLine> lines;  ///< the blocking obstacle lines whose ends may leave gaps
    std::size_t next_id = 0;
    const auto add_feature = [&](const map::MapFeature& f) {
        const double half = f.width_m / 2.0 / cell;
        for (const auto& p : f.points)
            segs.push_back({{{p.x, p.y}, {p.x, p.y}}, {next_id++, half}});
        for (const auto& l : f.lines) {
            const Owner o{next_id++, half};
            if (f.cls == map::FeatureClass::obstacle) lines.push_back({&l, o});
            for (std::size_t i = 0; i + 1 < l.size(); ++i)
                segs.push_back({{{l[i].x, l[i].y}, {l[i + 1].x, l[i + 1].y}}, o});
        }
        for (const auto& poly : f.polygons)
            for (const auto& ring : poly) {
                const Owner o{next_id++, 0.0};
                for (std::size_t i = 0; i < ring.size(); ++i) {
                    const XY& a = ring[i];
                    const XY& b = ring[(i + 1) % ring.size()];
                    segs.push_back({{{a.x, a.y}, {b.x, b.y}}, o});
                }
            }
    };
    for (const auto& f : builder.features())
        if (blocking(f)) add_feature(f);
    for (const auto& [id, f] : builder.user_areas())
        if (blocking(f)) add_feature(f);
    if (lines.empty()) return;
    const bgi::rtree<Value, bgi::quadratic<16>> tree(segs);
    const double narrow = 2.0 * clearance_cells + 3.0;  // wider gaps the grid proves itself
    for (const EndLine& end_line : lines) {
        // Not a structured binding: clang 14 (the fuzz preset) cannot capture one in a lambda.
        const std::vector<XY>* line = end_line.line;
        const Owner own = end_line.owner;
        if (line->size() < 2) continue;
        for (const bool at_back : {false, true}) {
            const XY e = at_back ? line->back() : line->front();
            const double reach = narrow + 2.0 * own.half + 2.0;
            const BBox around({e.x - reach, e.y - reach}, {e.x + reach, e.y + reach});
            double best = std::numeric_limits<double>::infinity();
            XY q{};
            double half_q = 0.0;
            tree.query(
                bgi::intersects(around), boost::make_function_output_iterator([&](const Value& v) {
                    if (v.second.id == own.id) return;  // the end's own line
                    const XY a{bg::get<0, 0>(v.first), bg::get<0, 1>(v.first)};
                    const XY b{bg::get<1, 0>(v.first), bg::get<1, 1>(v.first)};
                    const double dx = b.x - a.x;
                    const double dy = b.y - a.y;
                    const double l2 = dx * dx + dy * dy;
                    const double t =
                        l2 > 0.0 ? std::clamp(((e.x - a.x) * dx + (e.y - a.y) * dy) / l2, 0.0, 1.0)
                                 : 0.0;
                    const XY c{a.x + t * dx, a.y + t * dy};
                    const double free = dist(e, c) - own.half - v.second.half;
                    if (free < best) {
                        best = free;
                        q = c;
                        half_q = v.second.half;
                    }
                }));
            if (!(best > 0.0) || best > narrow) continue;
            const double d = dist(e, q);
            if (d <= 1e-9) continue;
            const XY u{(q.x - e.x) / d, (q.y - e.y) / d};
            const XY from{e.x + u.x * own.half, e.y + u.y * own.half};
            const XY to{q.x - u.x * half_q, q.y - u.y * half_q};
            const XY mid = lerp(from, to, 0.5);
            const XY n{-u.y, u.x};
            const double len = clearance_cells + std::max(own.half, half_q) + 3.0;
            out.push_back(
                {PassageKind::gap,
                 {{mid.x - n.x * len, mid.y - n.y * len}, {mid.x + n.x * len, mid.y + n.y * len}}});
        }
    }
}

/// Passable-area axes: the two centre lines of the outer ring's minimum-area bounding rectangle,
/// each extended by ext cells past the rectangle.
void area_candidates(const map::MapBuilder& builder, double ext, std::vector<Candidate>& out) {
    for (const auto& [id, f] : builder.user_areas()) {
        if (f.cls != map::FeatureClass::passable) continue;
        for (const auto& poly : f.polygons) {
            if (poly.empty() || poly.front().size() < 3) continue;
            bg::model::multi_point<BPoint> mp;
            for (const auto& p : poly.front()) bg::append(mp, BPoint(p.x, p.y));
            bg::model::polygon<BPoint> hull;
            bg::convex_hull(mp, hull);
            const auto& h = hull.outer();
            if (h.size() < 4) continue;
            double best_area = std::numeric_limits<double>::infinity();
            XY best_u{1.0, 0.0};
            double lo_u = 0, hi_u = 0, lo_v = 0, hi_v = 0;
            for (std::size_t i = 0; i + 1 < h.size(); ++i) {
                const double dx = h[i + 1].x() - h[i].x();
                const double dy = h[i + 1].y() - h[i].y();
                const double len = std::hypot(dx, dy);
                if (len <= 1e-12) continue;
                const XY u{dx / len, dy / len};
                double a0 = std::numeric_limits<double>::infinity(), a1 = -a0, b0 = a0, b1 = -a0;
                for (const auto& p : h) {
                    const double pu = p.x() * u.x + p.y() * u.y;
                    const double pv = -p.x() * u.y + p.y() * u.x;
                    a0 = std::min(a0, pu);
                    a1 = std::max(a1, pu);
                    b0 = std::min(b0, pv);
                    b1 = std::max(b1, pv);
                }
                const double area = (a1 - a0) * (b1 - b0);
                if (area < best_area) {
                    best_area = area;
                    best_u = u;
                    lo_u = a0;
                    hi_u = a1;
                    lo_v = b0;
                    hi_v = b1;
                }
            }
            const XY u = best_u;
            const XY v{-u.y, u.x};
            const auto world = [&](double a, double b) {
                return XY{a * u.x + b * v.x, a * u.y + b * v.y};
            };
            const double mu = 0.5 * (lo_u + hi_u);
            const double mv = 0.5 * (lo_v + hi_v);
            out.push_back({PassageKind::area, {world(lo_u - ext, mv), world(hi_u + ext, mv)}});
            out.push_back({PassageKind::area, {world(mu, lo_v - ext), world(mu, hi_v + ext)}});
        }
    }
}

/// The axis polyline between arc lengths a and b, cut into pieces of at most max_piece cells.
std::vector<XY> fine_axis(const Walker& w, double a, double b, double max_piece) {
    const std::vector<XY> coarse = w.between(a, b);
    std::vector<XY> out{coarse.front()};
    for (std::size_t i = 0; i + 1 < coarse.size(); ++i) {
        const int k =
            std::max(1, static_cast<int>(std::ceil(dist(coarse[i], coarse[i + 1]) / max_piece)));
        for (int j = 1; j <= k; ++j) out.push_back(lerp(coarse[i], coarse[i + 1], double(j) / k));
    }
    return out;
}

/// Lower bound of the exact clearance (metres) over the segment a-b, sampled every 2 cm where it
/// is near `need` (wider where it is far above): with d and d' at the ends of a step of length
/// l, the clearance between them is at least (d + d' - l) / 2 (distances are 1-Lipschitz).
/// best / where: the least clearance sampled and its point, updated.
double segment_lower_bound(const BlockingArea& area, const XY& a, const XY& b, double cell,
                           double need, double limit, double& best, XY& where) {
    const double len = dist(a, b) * cell;
    double t = 0.0;
    double d_prev = area.distance_m(a, limit);
    if (d_prev < best) {
        best = d_prev;
        where = a;
    }
    double lb = d_prev;
    while (t < len) {
        const double margin = d_prev - need;
        const double step =
            std::clamp(margin > 0.0 ? 0.5 * margin : kFineStep_m, kFineStep_m, kCoarseStep_m);
        const double t_next = std::min(len, t + step);
        const XY q = len > 0.0 ? lerp(a, b, t_next / len) : b;
        const double d = area.distance_m(q, limit);
        lb = std::min(lb, 0.5 * (d_prev + d - (t_next - t)));
        if (d < best) {
            best = d;
            where = q;
        }
        d_prev = d;
        t = t_next;
    }
    return std::max(0.0, lb);
}

/// The least clearance within `radius_m` of axis point `at` along segment a-b, sampled every
/// 2 cm (refines the adaptive sampling where the passage is narrowest).
void refine_least(const BlockingArea& area, const XY& a, const XY& b, const XY& at, double radius_m,
                  double cell, double limit, double& best, XY& where) {
    const double len = dist(a, b) * cell;
    if (!(len > 0.0)) return;
    const double t0 =
        ((at.x - a.x) * (b.x - a.x) + (at.y - a.y) * (b.y - a.y)) / (dist(a, b) * dist(a, b)) * len;
    for (double t = std::max(0.0, t0 - radius_m); t <= std::min(len, t0 + radius_m);
         t += kFineStep_m) {
        const XY q = lerp(a, b, t / len);
        const double d = area.distance_m(q, limit);
        if (d < best) {
            best = d;
            where = q;
        }
    }
}

/// Blocked stretches of an axis, as arc lengths (cells) of the free samples that bound them.
struct Run {
    double free_a;
    double free_b;
};

/// Where the grid blocks the axis between free samples (every 0.1 cell); runs whose free gap is
/// shorter than `merge` cells join into one (a deck whose middle cells the grid calls free).
std::vector<Run> blocked_runs(const Walker& w, const search::OccupancyGrid& grid, double merge) {
    const double total = w.length();
    const double step = 0.1;
    const int n = static_cast<int>(std::ceil(total / step));
    std::vector<char> fr(static_cast<std::size_t>(n) + 1);
    Cell prev{};
    for (int k = 0; k <= n; ++k) {
        const Cell q = cell_at(w.at(std::min(k * step, total)));
        bool free = grid.free(q.x, q.y);
        // Through a cell corner: the step needs both cells beside it (no corner cutting).
        if (k > 0 && q.x != prev.x && q.y != prev.y)
            free = free && grid.free(q.x, prev.y) && grid.free(prev.x, q.y);
        fr[static_cast<std::size_t>(k)] = free ? 1 : 0;
        prev = q;
    }
    std::vector<Run> runs;
    for (int k = 1; k <= n; ++k) {
        if (!(fr[static_cast<std::size_t>(k - 1)] != 0 && fr[static_cast<std::size_t>(k)] == 0))
            continue;
        int j = k;
        while (j <= n && fr[static_cast<std::size_t>(j)] == 0) ++j;
        if (j > n) break;  // blocked to the end: no way out
        const Run r{(k - 1) * step, std::min(j * step, total)};
        if (!runs.empty() && r.free_a - runs.back().free_b < merge)
            runs.back().free_b = r.free_b;
        else
            runs.push_back(r);
        k = j;
    }
    return runs;
}

/// The passages along one candidate axis: every stretch the grid blocks between free cells,
/// measured on the true geometry.
void measure_candidate(const map::MapBuilder& builder, const search::OccupancyGrid& grid,
                       double clearance_m, const Candidate& c, std::vector<Passage>& out) {
    const double cell = builder.map().cell_size_m();
    if (c.axis.size() < 2) return;
    const Walker w(c.axis);
    const double total = w.length();
    if (!(total > 0.0)) return;
    const double step = 0.1;
    const double need = clearance_m - kCheckTolerance_m;
    const double limit = clearance_m + 1.0;
    // From a run's free end outwards along the axis: the first point whose cell and the eight
    // around it are free, so that the vehicle leaving the passage there has room to turn
    // (within 3 m, and while the axis stays free; else the run's own end).
    const auto roomy = [&](double from, double dir) {
        const auto free_at = [&](double a) {
            const Cell k = cell_at(w.at(a));
            return grid.free(k.x, k.y);
        };
        const auto room_at = [&](double a) {
            const Cell k = cell_at(w.at(a));
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx)
                    if (grid.blocked(k.x + dx, k.y + dy)) return false;
            return true;
        };
        const double reach = 3.0 / cell;
        for (double a = from; std::abs(a - from) <= reach && a >= 0.0 && a <= total;
             a += dir * step) {
            if (!free_at(a)) break;
            if (room_at(a)) return a;
        }
        return from;
    };
    for (Run run : blocked_runs(w, grid, 2.0 * clearance_m / cell + 4.0)) {
        if ((run.free_b - run.free_a) * cell > kMaxRun_m) continue;
        run.free_a = roomy(run.free_a, -1.0);
        run.free_b = roomy(run.free_b, 1.0);
        // The entry and exit points: the middles of the axis's chords through the end cells.
        const Cell ca = cell_at(w.at(run.free_a));
        const Cell cb = cell_at(w.at(run.free_b));
        double a0 = run.free_a;
        while (a0 - step >= 0.0 && cell_at(w.at(a0 - step)) == ca) a0 -= step;
        double b1 = run.free_b;
        while (b1 + step <= total && cell_at(w.at(b1 + step)) == cb) b1 += step;
        Passage p;
        p.kind = c.kind;
        p.axis = fine_axis(w, 0.5 * (a0 + run.free_a), 0.5 * (run.free_b + b1), 0.5 / cell);
        p.end_a = ca;
        p.end_b = cb;
        XY lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
        XY hi{-lo.x, -lo.y};
        for (const auto& q : p.axis) {
            lo = {std::min(lo.x, q.x), std::min(lo.y, q.y)};
            hi = {std::max(hi.x, q.x), std::max(hi.y, q.y)};
        }
        const BlockingArea area(builder, lo, hi, limit / cell + 2.0);
        double best = std::numeric_limits<double>::infinity();
        double least_lb = best;
        std::size_t at = 0;
        for (std::size_t i = 0; i + 1 < p.axis.size(); ++i) {
            const double before = best;
            p.lower_bound_m.push_back(segment_lower_bound(area, p.axis[i], p.axis[i + 1], cell,
                                                          need, limit, best, p.narrowest));
            least_lb = std::min(least_lb, p.lower_bound_m.back());
            if (best < before) at = i;
        }
        // The width reported: the least clearance, sampled every 2 cm round where it was found.
        for (std::size_t i = at > 0 ? at - 1 : 0; i <= std::min(at + 1, p.axis.size() - 2); ++i)
            refine_least(area, p.axis[i], p.axis[i + 1], p.narrowest, 0.6, cell, limit, best,
                         p.narrowest);
        p.min_clearance_m = best;
        p.passable = least_lb >= need;
        p.tube_m = p.passable ? least_lb - need : 0.0;
        out.push_back(std::move(p));
    }
}

/// The chain: the cells the axis passes through from end_a to end_b (sampled every 0.1 cell), a
/// 4-connected line of single cells (a diagonal step takes the cell under its midpoint between),
/// without the two ends. One cell wide, so that an end is not also beside a second chain cell.
std::vector<Cell> chain_cells(const Passage& p) {
    std::vector<Cell> seq;
    const auto add = [&](const Cell& k) {
        if (!seq.empty() && seq.back() == k) return;
        if (!seq.empty() && k.x != seq.back().x && k.y != seq.back().y) {
            // Diagonal: through the cell that shares a side with both.
            const Cell c1{k.x, seq.back().y};
            const Cell c2{seq.back().x, k.y};
            seq.push_back(c1);  // either joins them 4-connected; the axis replaces the stretch
            (void)c2;
        }
        seq.push_back(k);
    };
    for (std::size_t i = 0; i + 1 < p.axis.size(); ++i) {
        const double len = dist(p.axis[i], p.axis[i + 1]);
        const int n = std::max(1, static_cast<int>(std::ceil(len / 0.1)));
        for (int k = 0; k <= n; ++k) add(cell_at(lerp(p.axis[i], p.axis[i + 1], double(k) / n)));
    }
    std::vector<Cell> out;
    std::unordered_set<std::uint64_t> seen{key(p.end_a.x, p.end_a.y), key(p.end_b.x, p.end_b.y)};
    for (const auto& k : seq)
        if (seen.insert(key(k.x, k.y)).second) out.push_back(k);
    return out;
}

/// Arc length (cells) along a polyline of the point nearest to q, and that point.
std::pair<double, XY> nearest_on(const std::vector<XY>& axis, const XY& q) {
    double best = std::numeric_limits<double>::infinity();
    double s_best = 0.0;
    XY p_best = axis.front();
    double s = 0.0;
    for (std::size_t i = 0; i + 1 < axis.size(); ++i) {
        const XY& a = axis[i];
        const XY& b = axis[i + 1];
        const double len = dist(a, b);
        const double t =
            len > 0.0
                ? std::clamp(((q.x - a.x) * (b.x - a.x) + (q.y - a.y) * (b.y - a.y)) / (len * len),
                             0.0, 1.0)
                : 0.0;
        const XY c = lerp(a, b, t);
        const double d = dist(q, c);
        if (d < best) {
            best = d;
            s_best = s + t * len;
            p_best = c;
        }
        s += len;
    }
    return {s_best, p_best};
}

}  // namespace

std::optional<Passage::Entry> PassageSet::entry_of(const PassageSet& set, const Passage& p,
                                                   const Cell& f) {
    const XY centre{f.x + 0.5, f.y + 0.5};
    const auto [s, point] = nearest_on(p.axis, centre);
    // Every 0.05 cell from the centre to the axis: a free cell of the grid or the tube.
    const double len = dist(centre, point);
    const int n = std::max(1, static_cast<int>(std::ceil(len / 0.05)));
    for (int k = 0; k <= n; ++k) {
        const XY q = lerp(centre, point, double(k) / n);
        const Cell c = cell_at(q);
        if (!set.grid_->free(c.x, c.y) && !set.covers(q)) return std::nullopt;
    }
    return Passage::Entry{f, s, point};
}

std::shared_ptr<const PassageSet> PassageSet::find(
    const map::MapBuilder& builder, std::shared_ptr<const search::OccupancyGrid> grid,
    double clearance_m, const std::atomic<bool>* cancel) {
    auto set = std::make_shared<PassageSet>();
    set->grid_ = std::move(grid);
    set->cell_m_ = builder.map().cell_size_m();
    set->clearance_m_ = clearance_m;
    const double cells = clearance_m / set->cell_m_;
    std::vector<Candidate> candidates;
    bridge_candidates(builder, cells + 3.0, candidates);
    gap_candidates(builder, cells, candidates);
    area_candidates(builder, cells + 3.0, candidates);
    for (const auto& c : candidates) {
        if (cancel != nullptr && cancel->load(std::memory_order_relaxed)) throw common::Cancelled();
        measure_candidate(builder, *set->grid_, clearance_m, c, set->passages_);
    }
    // The same passage found twice (a bridge of several lines, both ends of a gap): keep one.
    auto& ps = set->passages_;
    std::vector<Passage> unique;
    for (auto& p : ps) {
        const bool dup = std::any_of(unique.begin(), unique.end(), [&](const Passage& u) {
            return (u.end_a == p.end_a && u.end_b == p.end_b) ||
                   (u.end_a == p.end_b && u.end_b == p.end_a);
        });
        if (!dup) unique.push_back(std::move(p));
    }
    ps = std::move(unique);
    // Open the passable ones whose chains keep a cell away from every other chain and end.
    const auto& g = *set->grid_;
    std::unordered_set<std::uint64_t> taken;  ///< cells of opened chains and ends, and around
    const auto near_taken = [&](const Cell& k) {
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx)
                if (taken.count(key(k.x + dx, k.y + dy)) != 0) return true;
        return false;
    };
    std::vector<std::vector<Cell>> chains(ps.size());
    for (std::size_t i = 0; i < ps.size(); ++i) {
        Passage& p = ps[i];
        if (!p.passable) continue;
        std::vector<Cell> chain = chain_cells(p);
        if (chain.empty()) continue;
        bool clash = near_taken(p.end_a) || near_taken(p.end_b);
        for (const auto& k : chain) clash = clash || near_taken(k);
        if (clash) continue;
        p.opened = true;
        for (const auto& k : chain) {
            taken.insert(key(k.x, k.y));
            set->chain_[key(k.x, k.y)] = static_cast<int>(i);
        }
        taken.insert(key(p.end_a.x, p.end_a.y));
        taken.insert(key(p.end_b.x, p.end_b.y));
        chains[i] = std::move(chain);
    }
    if (set->chain_.empty()) return set;
    auto search = std::make_unique<search::OccupancyGrid>(g);
    for (const auto& chain : chains)
        for (const auto& k : chain) search->set_blocked(k.x, k.y, false);
    // Every free cell from which a legal step enters a chain: one of its ends, next to one (a
    // path there is routed through the end), an entry whose way to the axis keeps the clearance,
    // or else closed.
    std::vector<Cell> close;
    std::unordered_set<std::uint64_t> judged;
    for (std::size_t i = 0; i < ps.size(); ++i) {
        Passage& p = ps[i];
        const auto next_to_end = [&](const Cell& f) {
            return std::max(std::abs(f.x - p.end_a.x), std::abs(f.y - p.end_a.y)) <= 1 ||
                   std::max(std::abs(f.x - p.end_b.x), std::abs(f.y - p.end_b.y)) <= 1;
        };
        for (const auto& k : chains[i]) {
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const Cell f{k.x + dx, k.y + dy};
                    if (dx == 0 && dy == 0) continue;
                    if (search->blocked(f.x, f.y) || set->chain_of(f.x, f.y) >= 0) continue;
                    if (next_to_end(f)) continue;
                    const bool legal =
                        dx == 0 || dy == 0 || (search->free(k.x, f.y) && search->free(f.x, k.y));
                    if (!legal || !judged.insert(key(f.x, f.y)).second) continue;
                    if (auto e = entry_of(*set, p, f)) {
                        p.entries.push_back(*e);
                    } else {
                        close.push_back(f);
                    }
                }
        }
    }
    for (const auto& f : close) search->set_blocked(f.x, f.y, true);
    set->search_ = std::move(search);
    return set;
}

int PassageSet::chain_of(int x, int y) const {
    if (chain_.empty()) return -1;
    const auto it = chain_.find(key(x, y));
    return it == chain_.end() ? -1 : it->second;
}

bool PassageSet::covers(const XY& p) const {
    const double need = clearance_m_ - kCheckTolerance_m;
    for (const auto& ps : passages_) {
        if (!ps.opened) continue;
        for (std::size_t i = 0; i + 1 < ps.axis.size(); ++i) {
            // Within lb - need of this piece of the axis: clearance >= lb - distance >= need.
            const double tube = (ps.lower_bound_m[i] - need) / cell_m_;
            const XY& a = ps.axis[i];
            const XY& b = ps.axis[i + 1];
            if (p.x < std::min(a.x, b.x) - tube || p.x > std::max(a.x, b.x) + tube ||
                p.y < std::min(a.y, b.y) - tube || p.y > std::max(a.y, b.y) + tube)
                continue;
            const double dx = b.x - a.x;
            const double dy = b.y - a.y;
            const double l2 = dx * dx + dy * dy;
            const double t =
                l2 > 0.0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / l2, 0.0, 1.0) : 0.0;
            if (std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy)) <= tube) return true;
        }
    }
    return false;
}

namespace {

/// Where a cell joins a passage's axis, for polyline_through: via (an end's centre, for a cell
/// next to an end), the point on the axis and its arc length (cells).
struct Join {
    std::optional<XY> via;
    XY point;
    double s = 0.0;
};

std::optional<Join> join_of(const Passage& p, const Cell& c, double length) {
    if (c == p.end_a) return Join{std::nullopt, p.axis.front(), 0.0};
    if (c == p.end_b) return Join{std::nullopt, p.axis.back(), length};
    for (const auto& e : p.entries)
        if (e.cell == c) return Join{std::nullopt, e.point, e.s_cells};
    const auto next_to = [&](const Cell& e) {
        return std::max(std::abs(c.x - e.x), std::abs(c.y - e.y)) <= 1;
    };
    if (next_to(p.end_a)) return Join{XY{p.end_a.x + 0.5, p.end_a.y + 0.5}, p.axis.front(), 0.0};
    if (next_to(p.end_b)) return Join{XY{p.end_b.x + 0.5, p.end_b.y + 0.5}, p.axis.back(), length};
    return std::nullopt;
}

}  // namespace

std::optional<std::vector<XY>> PassageSet::polyline_through(
    const std::vector<Cell>& path, const XY& from, const XY& to,
    std::vector<std::pair<std::size_t, std::size_t>>* axis_runs) const {
    if (path.empty()) return std::nullopt;
    std::vector<XY> out{from};
    std::vector<std::pair<std::size_t, std::size_t>> runs;  // indices into out
    bool first_part = true;
    // The turning points of path[a..b]; `from` stands for the path's first cell, `to` for its last.
    const auto emit_part = [&](std::size_t a, std::size_t b, bool last) {
        const std::vector<Cell> part(path.begin() + static_cast<std::ptrdiff_t>(a),
                                     path.begin() + static_cast<std::ptrdiff_t>(b) + 1);
        const std::vector<XY> tp = turning_points(part);
        for (std::size_t k = 0; k < tp.size(); ++k) {
            if (k == 0 && first_part) continue;
            if (k + 1 == tp.size() && last) continue;
            out.push_back(tp[k]);
        }
        first_part = false;
    };
    std::size_t start = 0;  // first cell of the current stretch outside chains
    std::size_t i = 0;
    while (i < path.size()) {
        const int pi = chain_of(path[i].x, path[i].y);
        if (pi < 0) {
            ++i;
            continue;
        }
        std::size_t j = i;
        while (j + 1 < path.size() && chain_of(path[j + 1].x, path[j + 1].y) == pi) ++j;
        if (i == 0 || j + 1 >= path.size()) return std::nullopt;
        const Passage& p = passages_[static_cast<std::size_t>(pi)];
        double length = 0.0;
        std::vector<double> s_at{0.0};
        for (std::size_t k = 1; k < p.axis.size(); ++k) {
            length += dist(p.axis[k - 1], p.axis[k]);
            s_at.push_back(length);
        }
        const auto in = join_of(p, path[i - 1], length);
        const auto outj = join_of(p, path[j + 1], length);
        if (!in || !outj) return std::nullopt;
        emit_part(start, i - 1, false);
        if (in->via) out.push_back(*in->via);
        const std::size_t run_first = out.size();
        out.push_back(in->point);
        if (in->s <= outj->s) {
            for (std::size_t k = 0; k < p.axis.size(); ++k)
                if (s_at[k] > in->s && s_at[k] < outj->s) out.push_back(p.axis[k]);
        } else {
            for (std::size_t k = p.axis.size(); k-- > 0;)
                if (s_at[k] < in->s && s_at[k] > outj->s) out.push_back(p.axis[k]);
        }
        out.push_back(outj->point);
        runs.emplace_back(run_first, out.size() - 1);
        if (outj->via) out.push_back(*outj->via);
        start = j + 1;
        i = j + 1;
    }
    emit_part(start, path.size() - 1, true);
    out.push_back(to);
    // Exact repeats dropped (an end cell's centre next to itself), the runs' indices remapped.
    std::vector<XY> clean;
    std::vector<std::size_t> index(out.size());
    for (std::size_t k = 0; k < out.size(); ++k) {
        if (clean.empty() || dist(clean.back(), out[k]) > 1e-12) clean.push_back(out[k]);
        index[k] = clean.size() - 1;
    }
    if (axis_runs != nullptr) {
        axis_runs->clear();
        for (const auto& [a, b] : runs) axis_runs->emplace_back(index[a], index[b]);
    }
    return clean;
}

std::size_t PassageSet::memory_bytes() const {
    std::size_t b = sizeof(*this) + chain_.size() * 32;
    for (const auto& p : passages_)
        b += sizeof(Passage) + p.axis.size() * (sizeof(XY) + sizeof(double));
    if (search_) b += search_->memory_bytes();
    return b;
}

}  // namespace offroad::collision
