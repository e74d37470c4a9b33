// Vector feature generation for offroad-mapgen.
//
// Order of the stages (each later stage keeps clear of what the earlier ones placed):
// rivers -> roads (bridged over rivers) -> streams -> lakes -> protected areas -> trail network
// (bridges, road junctions, jittered grid, planar candidate graph, random spanning tree plus
// loops) -> buildings -> trees -> benchmark start/goal pairs.
#include "world.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <optional>
#include <string>

#include "random.hpp"

namespace offroad::mapgen {
namespace {

enum Kind : uint32_t {
  kRiver = 1,
  kStream = 2,
  kLake = 4,
  kRoad = 8,
  kTrail = 16,
  kBuilding = 32,
  kRestricted = 64,
};

// Distances in metres.
constexpr double kRiverHalfWidth = 4.8;    // drawn half width of a river
constexpr double kStreamHalfWidth = 1.5;   // drawn half width of a stream
constexpr double kRiverBridgeHalf = 14.0;  // half length of a bridge over a river (river buffer is 10 m)
constexpr double kStreamBridgeHalf = 8.0;
constexpr double kRiverClear = 12.0;  // non-bridge trails keep this far from a river centreline
constexpr double kStreamClear = 6.5;
constexpr double kLakeClear = 10.0;
constexpr double kRoadClear = 10.0;
constexpr double kTrailMinSep = 8.0;  // separation between trail centrelines away from junctions
constexpr double kTrackHalf = 1.5;
constexpr double kPathHalf = 0.75;
constexpr double kRoadHalf = 3.0;
constexpr double kVertexStep = 3.5;  // polyline vertex spacing

std::string num(double v, int prec) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", prec, v);
  std::string s(buf);
  if (s.find('.') != std::string::npos) {
    while (!s.empty() && s.back() == '0') s.pop_back();
    if (!s.empty() && s.back() == '.') s.pop_back();
  }
  return s;
}

// "long" axis u and "short" axis v of the map.
struct Axes {
  bool long_is_x = true;
  double L = 0.0, S = 0.0;
  Vec2 at(double u, double v) const { return long_is_x ? Vec2{u, v} : Vec2{v, u}; }
};

struct TNode {
  Vec2 p;
  int kind = 0;  // 0 grid point, 1 bridge end, 2 road junction
  Vec2 tangent;  // kinds 1/2: preferred direction of trails leaving the node
};

struct TEdge {
  int a = -1, b = -1;
  Polyline pts;  // from node a to node b
  double len = 0.0;
  bool bridge = false;
  bool stream_bridge = false;
};

// Locates the point at arc length s on a polyline and the mean tangent over +-window.
void locate(const Polyline& pl, double s, double window, Vec2& pos, Vec2& tangent) {
  auto at = [&](double t) {
    t = std::clamp(t, 0.0, polyline_length(pl));
    double acc = 0.0;
    for (size_t i = 1; i < pl.size(); ++i) {
      const double l = dist(pl[i - 1], pl[i]);
      if (acc + l >= t) return lerp(pl[i - 1], pl[i], l > 0 ? (t - acc) / l : 0.0);
      acc += l;
    }
    return pl.back();
  };
  pos = at(s);
  tangent = normalized(at(s + window) - at(s - window));
}

class Generator {
 public:
  Generator(const MapSpec& spec, const Logger& log)
      : spec_(spec),
        log_(log),
        W_(spec.width * spec.pixel_size),
        H_(spec.height * spec.pixel_size),
        grid_(W_, H_, 24.0) {
    ax_.long_is_x = W_ >= H_;
    ax_.L = std::max(W_, H_);
    ax_.S = std::min(W_, H_);
    area_km2_ = W_ * H_ * 1e-6;
    scale_ = std::clamp(ax_.S / 600.0, 0.25, 1.0);
    w_.spec = spec;
    w_.width_m = W_;
    w_.height_m = H_;
  }

  World run() {
    make_rivers();
    make_roads();
    make_streams();
    make_lakes();
    make_restricted();
    log_("hydrology and roads: " + std::to_string(river_lines_.size()) + " rivers, " +
         std::to_string(stream_lines_.size()) + " streams, " + std::to_string(lakes_.size()) + " lakes, " +
         std::to_string(road_lines_.size()) + " roads");
    make_trails();
    log_("trail network: " + std::to_string(w_.trail_nodes) + " nodes, " + std::to_string(w_.trails.size()) +
         " ways, " + std::to_string(w_.trail_junctions) + " junctions, " + std::to_string(w_.trail_dead_ends) +
         " dead ends, " + std::to_string(w_.bridges) + " bridges");
    make_buildings();
    make_trees();
    make_pairs();
    log_("objects: " + std::to_string(w_.buildings.size()) + " buildings, " + std::to_string(w_.trees.size()) +
         " trees, " + std::to_string(w_.pairs.size()) + " start/goal pairs");
    return std::move(w_);
  }

 private:
  Rng rng(uint64_t stream) const { return Rng(derive_seed(spec_.seed, stream)); }
  bool inside(Vec2 p, double m) const { return p.x >= m && p.x <= W_ - m && p.y >= m && p.y <= H_ - m; }
  bool all_inside(const Polyline& pl, double m) const {
    return std::all_of(pl.begin(), pl.end(), [&](Vec2 p) { return inside(p, m); });
  }
  std::vector<Polyline> clip(const Polyline& pl) const {
    constexpr double e = 0.05;  // stay strictly inside the raster extent
    return clip_polyline(pl, e, e, W_ - e, H_ - e);
  }
  bool in_lake(Vec2 p) const {
    return std::any_of(lakes_.begin(), lakes_.end(), [&](const Polygon& l) { return point_in_ring(p, l.outer); });
  }
  bool in_water(Vec2 p) const {
    return std::any_of(lakes_.begin(), lakes_.end(), [&](const Polygon& l) { return point_in_polygon(p, l); });
  }
  bool in_restricted(Vec2 p) const {
    return std::any_of(restricted_.begin(), restricted_.end(),
                       [&](const Polygon& r) { return point_in_polygon(p, r); });
  }
  bool in_building(Vec2 p, double margin) const {
    for (const PolyFeature& b : w_.buildings) {
      if (!b.bbox.contains(p, margin)) continue;
      if (point_in_ring(p, b.poly.outer)) return true;
    }
    return false;
  }

  // ---------------------------------------------------------------- rivers
  void make_rivers() {
    Rng r = rng(1);
    const int n = ax_.L >= 1000.0 ? 2 : 1;
    for (int k = 0; k < n; ++k) {
      const double frac = n == 1 ? r.uniform(0.4, 0.6) : (k == 0 ? r.uniform(0.25, 0.32) : r.uniform(0.68, 0.75));
      const double u0 = frac * ax_.L;
      const double max_amp = std::min(n == 1 ? 0.28 * ax_.L : 0.16 * ax_.L, 150.0);
      const double lam1 = r.uniform(0.5, 0.85) * std::min(ax_.S, 520.0);
      double a1 = lam1 * r.uniform(0.14, 0.24);
      const double lam2 = lam1 * r.uniform(0.33, 0.48);
      double a2 = lam2 * r.uniform(0.08, 0.16);
      const double lam3 = r.uniform(2.0, 3.5) * ax_.S;
      double a3 = r.uniform(0.02, 0.06) * ax_.S;
      const double sum = a1 + a2 + a3;
      if (sum > max_amp) {
        a1 *= max_amp / sum;
        a2 *= max_amp / sum;
        a3 *= max_amp / sum;
      }
      const double p1 = r.uniform(0, 2 * kPi), p2 = r.uniform(0, 2 * kPi), p3 = r.uniform(0, 2 * kPi);
      const GradientNoise nz(r.next());
      Polyline pl;
      for (double v = -40.0; v <= ax_.S + 40.0; v += 1.0) {
        const double u = u0 + a1 * std::sin(2 * kPi * v / lam1 + p1) + a2 * std::sin(2 * kPi * v / lam2 + p2) +
                         a3 * std::sin(2 * kPi * v / lam3 + p3) + 5.0 * nz.fbm(v / 45.0, 0.5, 3);
        pl.push_back(ax_.at(u, v));
      }
      for (Polyline& piece : clip(resample(pl, 3.0))) {
        if (polyline_length(piece) < 30.0) continue;
        grid_.add_polyline(piece, kRiver, static_cast<int>(river_lines_.size()));
        river_lines_.push_back(piece);
        LineFeature f;
        f.pts = piece;
        f.style = LineStyle::River;
        f.half_width = kRiverHalfWidth;
        f.tags = {{"waterway", "river"}, {"name", "Mapgen River " + std::to_string(k + 1)}};
        w_.rivers.push_back(std::move(f));
      }
    }
  }

  // Crossings of a polyline with the rivers: returns false when a river is crossed more than
  // once or at an angle below min_angle_deg. *count receives the number of crossings.
  bool river_crossings_ok(const Polyline& pl, double min_angle_deg, double edge_margin, int* count) const {
    int total = 0;
    std::vector<int> per_river(river_lines_.size(), 0);
    bool ok = true;
    for (size_t i = 1; i < pl.size(); ++i) {
      const Vec2 a = pl[i - 1], b = pl[i];
      grid_.query(std::min(a.x, b.x), std::min(a.y, b.y), std::max(a.x, b.x), std::max(a.y, b.y), kRiver,
                  [&](const Seg& s) {
                    double t = 0;
                    if (!seg_intersect(a, b, s.a, s.b, &t)) return;
                    ++total;
                    ++per_river[s.id];
                    const double c = std::fabs(dot(normalized(b - a), normalized(s.b - s.a)));
                    if (std::acos(std::min(1.0, c)) * 180.0 / kPi < min_angle_deg) ok = false;
                    if (!inside(lerp(a, b, t), edge_margin)) ok = false;
                  });
    }
    for (int c : per_river)
      if (c != 1) ok = false;
    if (count) *count = total;
    return ok;
  }

  // ---------------------------------------------------------------- roads
  Polyline road_curve(Rng& r, bool along_long, double pos) const {
    const double len = along_long ? ax_.L : ax_.S;
    const double across = along_long ? ax_.S : ax_.L;
    const double lam1 = r.uniform(0.8, 1.6) * len, a1 = lam1 * r.uniform(0.02, 0.05);
    const double lam2 = r.uniform(0.25, 0.45) * len, a2 = lam2 * r.uniform(0.01, 0.03);
    const double p1 = r.uniform(0, 2 * kPi), p2 = r.uniform(0, 2 * kPi);
    Polyline pl;
    for (double t = -30.0; t <= len + 30.0; t += 2.0) {
      double o = pos + a1 * std::sin(2 * kPi * t / lam1 + p1) + a2 * std::sin(2 * kPi * t / lam2 + p2);
      o = std::clamp(o, 0.08 * across, 0.92 * across);
      pl.push_back(along_long ? ax_.at(t, o) : ax_.at(o, t));
    }
    std::vector<Polyline> pieces = clip(resample(pl, 3.0));
    if (pieces.empty()) return {};
    return *std::max_element(pieces.begin(), pieces.end(),
                             [](const Polyline& x, const Polyline& y) { return x.size() < y.size(); });
  }

  void make_roads() {
    Rng r = rng(2);
    Polyline road1;
    for (int attempt = 0; attempt < 300; ++attempt) {
      Polyline pl = road_curve(r, true, r.uniform(0.25, 0.75) * ax_.S);
      if (pl.size() < 2) continue;
      const bool ok = river_crossings_ok(pl, attempt < 200 ? 60.0 : 35.0, 60.0, nullptr);
      if (ok || road1.empty()) road1 = pl;
      if (ok) break;
    }
    if (road1.size() < 2) return;
    road_lines_.push_back(road1);

    if (area_km2_ >= 0.9) {
      for (int attempt = 0; attempt < 300; ++attempt) {
        Polyline pl = road_curve(r, false, r.uniform(0.15, 0.85) * ax_.L);
        if (pl.size() < 2) continue;
        if (grid_.min_dist(pl, kRiver, 70.0) < 70.0) continue;
        // must cross road 1 exactly once, at a decent angle, away from the map border
        int crossings = 0;
        size_t i1 = 0, i2 = 0;
        Vec2 cp;
        double ang = 0.0;
        for (size_t j = 1; j < pl.size(); ++j)
          for (size_t i = 1; i < road1.size(); ++i) {
            double t = 0;
            if (seg_intersect(road1[i - 1], road1[i], pl[j - 1], pl[j], &t)) {
              ++crossings;
              i1 = i;
              i2 = j;
              cp = lerp(road1[i - 1], road1[i], t);
              ang = std::acos(std::min(1.0, std::fabs(dot(normalized(road1[i] - road1[i - 1]),
                                                           normalized(pl[j] - pl[j - 1])))));
            }
          }
        if (crossings != 1 || ang < 50.0 * kPi / 180.0 || !inside(cp, 80.0)) continue;
        // insert the crossing as a vertex shared by both roads (drop vertices closer than 1 m)
        auto insert_at = [&](Polyline& p, size_t i) {
          p.insert(p.begin() + static_cast<long>(i), cp);
          if (i + 1 < p.size() - 1 && dist(p[i + 1], cp) < 1.0) p.erase(p.begin() + static_cast<long>(i + 1));
          if (i - 1 > 0 && dist(p[i - 1], cp) < 1.0) p.erase(p.begin() + static_cast<long>(i - 1));
        };
        insert_at(road_lines_[0], i1);
        insert_at(pl, i2);
        road_lines_.push_back(pl);
        break;
      }
    }
    for (size_t k = 0; k < road_lines_.size(); ++k) {
      grid_.add_polyline(road_lines_[k], kRoad, static_cast<int>(k));
      split_road(road_lines_[k], k == 0 ? "tertiary" : "unclassified", static_cast<int>(k));
    }
  }

  // Splits a road into LineStrings with the river crossings as separate bridge pieces.
  void split_road(const Polyline& pl, const std::string& highway, int k) {
    std::vector<char> near(pl.size());
    for (size_t i = 0; i < pl.size(); ++i) near[i] = grid_.min_dist(pl[i], kRiver, kRiverBridgeHalf) < kRiverBridgeHalf;
    std::vector<std::pair<size_t, size_t>> bridges;
    for (size_t i = 0; i < pl.size(); ++i) {
      if (!near[i]) continue;
      size_t j = i;
      while (j + 1 < pl.size() && near[j + 1]) ++j;
      bridges.emplace_back(i > 0 ? i - 1 : 0, std::min(j + 1, pl.size() - 1));
      i = j;
    }
    auto emit = [&](size_t i0, size_t i1, bool bridge) {
      if (i1 <= i0) return;
      LineFeature f;
      f.pts.assign(pl.begin() + static_cast<long>(i0), pl.begin() + static_cast<long>(i1) + 1);
      f.style = bridge ? LineStyle::RoadBridge : LineStyle::Road;
      f.half_width = k == 0 ? kRoadHalf : kRoadHalf - 0.5;
      f.tags = {{"highway", highway}, {"surface", k == 0 ? "asphalt" : "gravel"}, {"width", k == 0 ? "6" : "5"}};
      f.tags.push_back({"name", "Mapgen Road " + std::to_string(k + 1)});
      if (bridge) {
        f.tags.push_back({"bridge", "yes"});
        f.tags.push_back({"layer", "1"});
        ++w_.bridges;
        road_bridges_.push_back(lerp(f.pts.front(), f.pts.back(), 0.5));
      }
      w_.roads.push_back(std::move(f));
    };
    size_t start = 0;
    for (auto [b0, b1] : bridges) {
      emit(start, b0, false);
      emit(b0, b1, true);
      start = b1;
    }
    emit(start, pl.size() - 1, false);
  }

  // ---------------------------------------------------------------- streams
  void make_streams() {
    if (river_lines_.empty()) return;
    Rng r = rng(3);
    const int n = std::clamp(static_cast<int>(std::lround(1.0 + area_km2_ * 1.2)), 2, 5);
    for (int k = 0; k < n; ++k) {
      for (int attempt = 0; attempt < 400; ++attempt) {
        const Vec2 spring{r.uniform(40.0, W_ - 40.0), r.uniform(40.0, H_ - 40.0)};
        // nearest river vertex
        double best = 1e18;
        Vec2 target;
        for (const Polyline& rl : river_lines_)
          for (const Vec2& v : rl)
            if (dist(v, spring) < best) {
              best = dist(v, spring);
              target = v;
            }
        if (best < 120.0 * scale_ || best > 420.0 * scale_) continue;
        if (!inside(target, 40.0)) continue;
        bool bad = false;
        for (Vec2 c : confluences_) bad = bad || dist(c, target) < 90.0;
        for (Vec2 c : road_bridges_) bad = bad || dist(c, target) < 80.0;
        if (bad || grid_.min_dist(target, kRoad, 60.0) < 60.0) continue;
        const Vec2 chord = target - spring;
        const double lc = length(chord);
        const Vec2 nrm = perp(normalized(chord));
        double b[4];
        for (int i = 0; i < 4; ++i) b[i] = r.normal_clamped(0.0, 0.07 * lc / (i + 1), 0.14 * lc / (i + 1));
        const GradientNoise nz(r.next());
        Polyline pl;
        const int m = std::max(8, static_cast<int>(lc));
        for (int i = 0; i <= m; ++i) {
          const double t = static_cast<double>(i) / m;
          double off = 0.0;
          for (int q = 0; q < 4; ++q) off += b[q] * std::sin((q + 1) * kPi * t);
          off += 4.0 * std::sin(kPi * t) * nz.fbm(t * lc / 30.0, 0.5, 2);
          pl.push_back(spring + chord * t + nrm * off);
        }
        pl.back() = target;
        pl = resample(pl, 3.0);
        pl.back() = target;  // shared exactly with the river vertex
        if (!all_inside(pl, 5.0)) continue;
        if (grid_.min_dist(pl, kRoad, 15.0) < 15.0) continue;
        if (grid_.min_dist(pl, kStream, 30.0) < 30.0) continue;
        // keep away from every river except for the last 30 m before the confluence
        const double total = polyline_length(pl);
        double acc = 0.0;
        for (size_t i = 1; i < pl.size() && !bad; ++i) {
          acc += dist(pl[i - 1], pl[i]);
          if (total - acc > 30.0 && grid_.min_dist(pl[i - 1], pl[i], kRiver, 16.0) < 16.0) bad = true;
        }
        if (bad) continue;
        grid_.add_polyline(pl, kStream, static_cast<int>(stream_lines_.size()));
        stream_lines_.push_back(pl);
        confluences_.push_back(target);
        LineFeature f;
        f.pts = pl;
        f.style = LineStyle::Stream;
        f.half_width = kStreamHalfWidth;
        f.tags = {{"waterway", "stream"}};
        w_.rivers.push_back(std::move(f));
        break;
      }
    }
  }

  // ---------------------------------------------------------------- polar blobs
  struct Blob {
    double amp[6] = {0, 0, 0, 0, 0, 0};
    double phase[6] = {0, 0, 0, 0, 0, 0};
    double radius(double th) const {
      double f = 1.0;
      for (int k = 2; k < 6; ++k) f += amp[k] * std::cos(k * th + phase[k]);
      return std::max(0.35, f);
    }
    Ring ring(Vec2 c, double R, int n, double rot) const {
      Ring out;
      for (int i = 0; i < n; ++i) {
        const double th = 2 * kPi * i / n;
        const double rr = R * radius(th);
        out.push_back(c + Vec2{std::cos(th + rot), std::sin(th + rot)} * rr);
      }
      return out;
    }
    double max_radius() const {
      double m = 0.0;
      for (int i = 0; i < 360; ++i) m = std::max(m, radius(2 * kPi * i / 360.0));
      return m;
    }
  };

  // ---------------------------------------------------------------- lakes
  void make_lakes() {
    Rng r = rng(4);
    const int n = std::clamp(static_cast<int>(std::lround(1.0 + area_km2_ * 1.5)), 2, 6);
    for (int k = 0; k < n; ++k) {
      for (int attempt = 0; attempt < 400; ++attempt) {
        const double R = (k == 0 ? r.uniform(40.0, 55.0) : r.uniform(20.0, 45.0)) * scale_;
        Blob b;
        for (int q = 2; q < 6; ++q) {
          b.amp[q] = r.uniform(0.0, 0.2) / std::sqrt(q - 1.0);
          b.phase[q] = r.uniform(0.0, 2 * kPi);
        }
        if (k < 2) b.amp[k == 0 ? 3 : 2] = r.uniform(0.28, 0.36);  // clearly concave
        const double rmax = R * b.max_radius();
        const Vec2 c{r.uniform(rmax + 15.0, W_ - rmax - 15.0), r.uniform(rmax + 15.0, H_ - rmax - 15.0)};
        if (rmax + 15.0 >= W_ - rmax - 15.0 || rmax + 15.0 >= H_ - rmax - 15.0) continue;
        const int nv = std::max(32, static_cast<int>(2 * kPi * rmax / 3.0));
        Polygon poly;
        poly.outer = b.ring(c, R, nv, r.uniform(0.0, 2 * kPi));
        if (!all_inside(poly.outer, 10.0)) continue;
        if (grid_.min_dist_ring(poly.outer, kRiver, 30.0) < 30.0) continue;
        if (grid_.min_dist_ring(poly.outer, kStream, 20.0) < 20.0) continue;
        if (grid_.min_dist_ring(poly.outer, kRoad, 25.0) < 25.0) continue;
        if (grid_.min_dist_ring(poly.outer, kLake, 35.0) < 35.0) continue;
        bool nested = false;
        for (const Polygon& o : lakes_)
          nested = nested || point_in_ring(o.outer[0], poly.outer) || point_in_ring(poly.outer[0], o.outer);
        if (nested) continue;
        if (k == 0) {  // an island
          bool ok = false;
          for (int t = 0; t < 50 && !ok; ++t) {
            Blob ib;
            for (int q = 2; q < 6; ++q) {
              ib.amp[q] = r.uniform(0.0, 0.15);
              ib.phase[q] = r.uniform(0.0, 2 * kPi);
            }
            const double ir = R * r.uniform(0.18, 0.28);
            const Vec2 ic = c + Vec2{r.uniform(-0.15, 0.15), r.uniform(-0.15, 0.15)} * R;
            Ring isl = ib.ring(ic, ir, 24, 0.0);
            ok = std::all_of(isl.begin(), isl.end(), [&](Vec2 p) {
              return point_in_ring(p, poly.outer) && point_ring_dist(p, poly.outer) > 6.0;
            });
            if (ok) poly.holes.push_back(std::move(isl));
          }
          if (!ok) continue;
        }
        grid_.add_ring(poly.outer, kLake, static_cast<int>(lakes_.size()));
        for (const Ring& h : poly.holes) grid_.add_ring(h, kLake, static_cast<int>(lakes_.size()));
        PolyFeature f;
        f.poly = poly;
        f.style = PolyStyle::Lake;
        f.tags = {{"natural", "water"}, {"water", "lake"}};
        if (k == 0) f.tags.push_back({"name", "Mapgen Lake"});
        f.centre = c;
        f.bbox = bbox_of(poly.outer);
        w_.water.push_back(std::move(f));
        lakes_.push_back(std::move(poly));
        break;
      }
    }
  }

  // ---------------------------------------------------------------- protected areas
  void make_restricted() {
    Rng r = rng(5);
    const int n = area_km2_ >= 0.9 ? 2 : 1;
    const double frac = r.uniform(0.06, 0.09);
    for (int k = 0; k < n; ++k) {
      const double target = W_ * H_ * frac * (n == 1 ? 1.0 : (k == 0 ? 0.6 : 0.4));
      for (int attempt = 0; attempt < 400; ++attempt) {
        Blob b;
        b.amp[2] = r.uniform(0.15, 0.28);
        b.amp[3] = r.uniform(0.1, 0.22);
        b.amp[4] = r.uniform(0.0, 0.08);
        b.amp[5] = r.uniform(0.0, 0.05);
        for (int q = 2; q < 6; ++q) b.phase[q] = r.uniform(0.0, 2 * kPi);
        const double rot = r.uniform(0.0, 2 * kPi);
        const double unit_area = std::fabs(ring_signed_area(b.ring({0, 0}, 1.0, 720, rot)));
        double R = std::sqrt(target / unit_area);
        const double fit = (std::min(W_, H_) / 2.0 - 12.0) / b.max_radius();
        if (R > fit) R = fit;
        if (R < 10.0) break;
        const double rmax = R * b.max_radius();
        const Vec2 c{r.uniform(rmax + 10.0, W_ - rmax - 10.0), r.uniform(rmax + 10.0, H_ - rmax - 10.0)};
        const int nv = std::clamp(static_cast<int>(2 * kPi * rmax / 6.0), 48, 600);
        Polygon poly;
        poly.outer = b.ring(c, R, nv, rot);
        if (!all_inside(poly.outer, 5.0)) continue;
        if (grid_.min_dist_ring(poly.outer, kRestricted, 40.0) < 40.0) continue;
        bool nested = false;
        for (const Polygon& o : restricted_)
          nested = nested || point_in_ring(o.outer[0], poly.outer) || point_in_ring(poly.outer[0], o.outer);
        if (nested) continue;
        grid_.add_ring(poly.outer, kRestricted, static_cast<int>(restricted_.size()));
        PolyFeature f;
        f.poly = poly;
        f.style = PolyStyle::Restricted;
        f.tags = {{"boundary", "protected_area"},
                  {"protect_class", "4"},
                  {"name", "Mapgen Nature Reserve " + std::to_string(k + 1)},
                  {"access", "no"}};
        f.centre = c;
        f.bbox = bbox_of(poly.outer);
        w_.restricted.push_back(std::move(f));
        restricted_.push_back(std::move(poly));
        break;
      }
    }
  }

  // ---------------------------------------------------------------- trail network
  std::optional<Polyline> make_curve(const TNode& na, const TNode& nb, Rng& r) const {
    const Vec2 d = nb.p - na.p;
    const double L = length(d);
    const Vec2 dir = d * (1.0 / L);
    const double ra = r.normal_clamped(0.0, 0.28, 0.5), rb = r.normal_clamped(0.0, 0.28, 0.5);
    auto tangent = [&](const TNode& n, Vec2 toward, double rnd) -> std::optional<Vec2> {
      if (n.kind == 0) return rotate(toward, rnd);
      Vec2 t = n.tangent;
      if (n.kind == 2 && dot(t, toward) < 0) t = t * -1.0;
      if (dot(t, toward) < 0.35) return std::nullopt;
      return t;
    };
    const auto ta = tangent(na, dir, ra);
    const auto tb = tangent(nb, dir * -1.0, rb);
    if (!ta || !tb) return std::nullopt;
    const Vec2 p1 = na.p + *ta * (0.38 * L), p2 = nb.p + *tb * (0.38 * L);
    Polyline pl;
    const int m = std::max(6, static_cast<int>(L / 1.5));
    for (int i = 0; i <= m; ++i) {
      const double t = static_cast<double>(i) / m, s = 1.0 - t;
      pl.push_back(na.p * (s * s * s) + p1 * (3 * s * s * t) + p2 * (3 * s * t * t) + nb.p * (t * t * t));
    }
    pl = resample(pl, kVertexStep);
    pl.front() = na.p;
    pl.back() = nb.p;
    return pl;
  }

  bool edge_clear(const Polyline& pl, const TNode& na, const TNode& nb) const {
    for (size_t i = 1; i < pl.size(); ++i) {
      const Vec2 p = pl[i - 1], q = pl[i];
      if (!inside(q, 3.0)) return false;
      if (grid_.min_dist(p, q, kRiver, kRiverClear) < kRiverClear) return false;
      if (grid_.min_dist(p, q, kStream, kStreamClear) < kStreamClear) return false;
      if (grid_.min_dist(p, q, kLake, kLakeClear) < kLakeClear) return false;
      const bool near_junction = (na.kind == 2 && std::min(dist(p, na.p), dist(q, na.p)) < 14.0) ||
                                 (nb.kind == 2 && std::min(dist(p, nb.p), dist(q, nb.p)) < 14.0);
      if (!near_junction && grid_.min_dist(p, q, kRoad, kRoadClear) < kRoadClear) return false;
    }
    return true;
  }

  static Vec2 leave_dir(const TEdge& e, int node) {
    const Polyline& p = e.pts;
    if (node == e.a) {
      for (size_t i = 1; i < p.size(); ++i)
        if (dist(p[i], p.front()) >= 10.0 || i + 1 == p.size()) return normalized(p[i] - p.front());
    } else {
      for (size_t i = p.size() - 1; i-- > 0;)
        if (dist(p[i], p.back()) >= 10.0 || i == 0) return normalized(p[i] - p.back());
    }
    return {1, 0};
  }

  void make_trails() {
    Rng r = rng(6);
    const double s = std::clamp(ax_.S / 4.0, 30.0, 75.0);
    const double R = 1.6 * s;
    std::vector<TNode> nodes;
    std::vector<TEdge> edges;

    auto add_bridge = [&](Vec2 q, Vec2 t, double half, bool stream) {
      const Vec2 n = perp(t);
      const Vec2 a = q + n * half, b = q - n * half;
      nodes.push_back({a, 1, n});
      nodes.push_back({b, 1, n * -1.0});
      TEdge e;
      e.a = static_cast<int>(nodes.size()) - 2;
      e.b = static_cast<int>(nodes.size()) - 1;
      e.pts = resample({a, b}, kVertexStep);
      e.len = 2 * half;
      e.bridge = true;
      e.stream_bridge = stream;
      edges.push_back(std::move(e));
    };
    auto crossings = [&](Vec2 a, Vec2 b, uint32_t mask) {
      int c = 0;
      grid_.query(std::min(a.x, b.x), std::min(a.y, b.y), std::max(a.x, b.x), std::max(a.y, b.y), mask,
                  [&](const Seg& sg) { c += seg_intersect(a, b, sg.a, sg.b) ? 1 : 0; });
      return c;
    };
    std::vector<Vec2> bridge_centres = road_bridges_;
    auto far_from_bridges = [&](Vec2 q, double d) {
      return std::all_of(bridge_centres.begin(), bridge_centres.end(), [&](Vec2 c) { return dist(c, q) >= d; });
    };

    // bridges over rivers
    for (const Polyline& rl : river_lines_) {
      const double lr = polyline_length(rl);
      const int nb = std::max(2, static_cast<int>(std::lround(lr / 320.0)));
      for (int b = 0; b < nb; ++b) {
        for (int attempt = 0; attempt < 60; ++attempt) {
          const double pos = lr * (b + 0.5) / nb + r.uniform(-0.3, 0.3) * lr / nb;
          Vec2 q, t;
          locate(rl, pos, 10.0, q, t);
          const Vec2 n = perp(t);
          const Vec2 a = q + n * kRiverBridgeHalf, e = q - n * kRiverBridgeHalf;
          if (!inside(a, 25.0) || !inside(e, 25.0)) continue;
          if (grid_.min_dist(a, kRiver, kRiverBridgeHalf - 1.0) < kRiverBridgeHalf - 1.0) continue;
          if (grid_.min_dist(e, kRiver, kRiverBridgeHalf - 1.0) < kRiverBridgeHalf - 1.0) continue;
          if (crossings(a, e, kRiver) != 1 || crossings(a, e, kStream) != 0) continue;
          if (!far_from_bridges(q, 70.0)) continue;
          bool bad = false;
          for (Vec2 c : confluences_) bad = bad || dist(c, q) < 45.0;
          if (bad) continue;
          if (grid_.min_dist(a, e, kRoad, 30.0) < 30.0) continue;
          if (grid_.min_dist(a, e, kLake, 25.0) < 25.0) continue;
          if (grid_.min_dist(a, e, kStream, 18.0) < 18.0) continue;
          add_bridge(q, t, kRiverBridgeHalf, false);
          bridge_centres.push_back(q);
          break;
        }
      }
    }
    // one bridge per long stream
    for (const Polyline& sl : stream_lines_) {
      const double ls = polyline_length(sl);
      if (ls < 120.0) continue;
      for (int attempt = 0; attempt < 40; ++attempt) {
        const double pos = ls * r.uniform(0.25, 0.65);
        if (ls - pos < 45.0) continue;
        Vec2 q, t;
        locate(sl, pos, 6.0, q, t);
        const Vec2 n = perp(t);
        const Vec2 a = q + n * kStreamBridgeHalf, e = q - n * kStreamBridgeHalf;
        if (!inside(a, 25.0) || !inside(e, 25.0)) continue;
        if (grid_.min_dist(a, kStream, kStreamBridgeHalf - 1.0) < kStreamBridgeHalf - 1.0) continue;
        if (grid_.min_dist(e, kStream, kStreamBridgeHalf - 1.0) < kStreamBridgeHalf - 1.0) continue;
        if (crossings(a, e, kStream) != 1) continue;
        if (grid_.min_dist(a, e, kRiver, 22.0) < 22.0) continue;
        if (grid_.min_dist(a, e, kRoad, 25.0) < 25.0) continue;
        if (grid_.min_dist(a, e, kLake, 18.0) < 18.0) continue;
        if (!far_from_bridges(q, 50.0)) continue;
        add_bridge(q, t, kStreamBridgeHalf, true);
        bridge_centres.push_back(q);
        break;
      }
    }
    const int n_bridge_nodes = static_cast<int>(nodes.size());
    // junctions on the roads
    for (const Polyline& rd : road_lines_) {
      double acc = 0.0, next = s * r.uniform(0.3, 1.0);
      for (size_t i = 1; i + 1 < rd.size(); ++i) {
        acc += dist(rd[i - 1], rd[i]);
        if (acc < next) continue;
        const Vec2 p = rd[i];
        if (!inside(p, 25.0) || grid_.min_dist(p, kRiver, 38.0) < 38.0 || grid_.min_dist(p, kStream, 22.0) < 22.0 ||
            grid_.min_dist(p, kLake, 22.0) < 22.0)
          continue;
        bool bad = false;
        for (int k = n_bridge_nodes; k < static_cast<int>(nodes.size()); ++k) bad = bad || dist(nodes[k].p, p) < 35.0;
        // keep junction nodes off the road-road crossing
        if (road_lines_.size() > 1) {
          for (const Polyline& other : road_lines_) {
            if (&other == &rd) continue;
            for (size_t j = 1; j < other.size(); ++j) bad = bad || point_seg_dist(p, other[j - 1], other[j]) < 30.0;
          }
        }
        if (bad) continue;
        const Vec2 t = normalized(rd[i + 1] - rd[i - 1]);
        nodes.push_back({p, 2, perp(t)});
        acc = 0.0;
        next = s * r.uniform(0.8, 1.25);
      }
    }
    const int n_special = static_cast<int>(nodes.size());
    // jittered grid
    const int nx = std::max(2, static_cast<int>(std::lround(W_ / s)));
    const int ny = std::max(2, static_cast<int>(std::lround(H_ / s)));
    const double sx = W_ / nx, sy = H_ / ny;
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const Vec2 p{(i + 0.5) * sx + r.uniform(-0.32, 0.32) * sx, (j + 0.5) * sy + r.uniform(-0.32, 0.32) * sy};
        if (r.chance(0.07)) continue;
        if (!inside(p, 8.0)) continue;
        if (grid_.min_dist(p, kRiver, 28.0) < 28.0 || grid_.min_dist(p, kStream, 16.0) < 16.0 ||
            grid_.min_dist(p, kLake, 18.0) < 18.0 || in_lake(p) || grid_.min_dist(p, kRoad, 22.0) < 22.0)
          continue;
        bool bad = false;
        for (int k = 0; k < n_special && !bad; ++k) bad = dist(nodes[k].p, p) < 28.0;
        if (!bad) nodes.push_back({p, 0, {}});
      }

    // candidate edges
    struct Cand {
      int a, b;
      Polyline pts;
      double len;
    };
    std::vector<Cand> cands;
    {
      const double cell = R;
      const int gx = std::max(1, static_cast<int>(std::ceil(W_ / cell))), gy = std::max(1, static_cast<int>(std::ceil(H_ / cell)));
      std::vector<std::vector<int>> buckets(static_cast<size_t>(gx) * gy);
      auto bucket_of = [&](Vec2 p, int& bx, int& by) {
        bx = std::clamp(static_cast<int>(p.x / cell), 0, gx - 1);
        by = std::clamp(static_cast<int>(p.y / cell), 0, gy - 1);
      };
      for (int k = 0; k < static_cast<int>(nodes.size()); ++k) {
        int bx, by;
        bucket_of(nodes[k].p, bx, by);
        buckets[static_cast<size_t>(by) * gx + bx].push_back(k);
      }
      for (int a = 0; a < static_cast<int>(nodes.size()); ++a) {
        int bx, by;
        bucket_of(nodes[a].p, bx, by);
        std::vector<int> near;
        for (int yy = std::max(0, by - 1); yy <= std::min(gy - 1, by + 1); ++yy)
          for (int xx = std::max(0, bx - 1); xx <= std::min(gx - 1, bx + 1); ++xx)
            for (int b : buckets[static_cast<size_t>(yy) * gx + xx])
              if (b > a) near.push_back(b);
        std::sort(near.begin(), near.end());
        for (int b : near) {
          const TNode &na = nodes[a], &nb = nodes[b];
          const double d = dist(na.p, nb.p);
          if (d > R || d < 22.0) continue;
          if (na.kind == 2 && nb.kind == 2) continue;
          if (na.kind == 1 && nb.kind == 1 && a < n_bridge_nodes && b == a + 1 && (a % 2) == 0) continue;
          auto pl = make_curve(na, nb, r);
          if (!pl || !edge_clear(*pl, na, nb)) continue;
          cands.push_back({a, b, std::move(*pl), d});
        }
      }
    }
    std::stable_sort(cands.begin(), cands.end(), [](const Cand& x, const Cand& y) { return x.len < y.len; });

    // greedy planar subset (shortest first), bridges are always in
    SegGrid tgrid(W_, H_, 20.0);
    std::vector<std::vector<int>> adj(nodes.size());
    auto accept = [&](TEdge e) {
      const int id = static_cast<int>(edges.size());
      tgrid.add_polyline(e.pts, kTrail, id);
      adj[e.a].push_back(id);
      adj[e.b].push_back(id);
      edges.push_back(std::move(e));
    };
    {
      std::vector<TEdge> br = std::move(edges);
      edges.clear();
      for (TEdge& e : br) accept(std::move(e));
    }
    for (Cand& c : cands) {
      TEdge e;
      e.a = c.a;
      e.b = c.b;
      e.pts = std::move(c.pts);
      e.len = c.len;
      bool ok = true;
      // angular separation at both ends
      for (int nd : {e.a, e.b}) {
        const Vec2 d0 = leave_dir(e, nd);
        for (int other : adj[nd])
          if (dot(d0, leave_dir(edges[other], nd)) > std::cos(32.0 * kPi / 180.0)) ok = false;
      }
      for (size_t i = 1; i < e.pts.size() && ok; ++i) {
        const Vec2 p = e.pts[i - 1], q = e.pts[i];
        tgrid.query(std::min(p.x, q.x) - kTrailMinSep, std::min(p.y, q.y) - kTrailMinSep,
                    std::max(p.x, q.x) + kTrailMinSep, std::max(p.y, q.y) + kTrailMinSep, kTrail, [&](const Seg& sg) {
                      if (!ok) return;
                      const TEdge& o = edges[sg.id];
                      for (int nd : {o.a, o.b}) {
                        if (nd != e.a && nd != e.b) continue;
                        const Vec2 np = nodes[nd].p;
                        const bool mine = std::min(dist(p, np), dist(q, np)) < 25.0;
                        const bool theirs = std::min(dist(sg.a, np), dist(sg.b, np)) < 25.0;
                        if (mine && theirs) return;
                      }
                      if (seg_seg_dist(p, q, sg.a, sg.b) < kTrailMinSep) ok = false;
                    });
      }
      if (ok) accept(std::move(e));
    }

    // random spanning tree (Kruskal on jittered lengths) plus some loops
    std::vector<int> parent(nodes.size());
    std::iota(parent.begin(), parent.end(), 0);
    auto find = [&](int x) {
      while (parent[x] != x) x = parent[x] = parent[parent[x]];
      return x;
    };
    std::vector<char> sel(edges.size(), 0);
    std::vector<std::pair<double, int>> order;
    for (int k = 0; k < static_cast<int>(edges.size()); ++k)
      order.emplace_back(edges[k].bridge ? -1.0 : edges[k].len * r.uniform(0.6, 1.6), k);
    std::stable_sort(order.begin(), order.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    std::vector<int> rest;
    for (auto [w, k] : order) {
      const int ra = find(edges[k].a), rb = find(edges[k].b);
      if (ra != rb) {
        parent[ra] = rb;
        sel[k] = 1;
      } else {
        rest.push_back(k);
      }
    }
    r.shuffle(rest);
    for (int k : rest)
      if (r.chance(0.2)) sel[k] = 1;

    // drop bridges that lead nowhere, then keep the largest connected component
    std::vector<int> deg(nodes.size(), 0);
    auto recount = [&] {
      std::fill(deg.begin(), deg.end(), 0);
      for (size_t k = 0; k < edges.size(); ++k)
        if (sel[k]) {
          ++deg[edges[k].a];
          ++deg[edges[k].b];
        }
    };
    for (bool changed = true; changed;) {
      changed = false;
      recount();
      for (size_t k = 0; k < edges.size(); ++k)
        if (sel[k] && edges[k].bridge && (deg[edges[k].a] == 1 || deg[edges[k].b] == 1)) {
          sel[k] = 0;
          changed = true;
        }
    }
    std::iota(parent.begin(), parent.end(), 0);
    for (size_t k = 0; k < edges.size(); ++k)
      if (sel[k]) parent[find(edges[k].a)] = find(edges[k].b);
    std::vector<int> comp_size(nodes.size(), 0);
    recount();
    for (size_t k = 0; k < nodes.size(); ++k)
      if (deg[k] > 0) ++comp_size[find(static_cast<int>(k))];
    const int main_comp = static_cast<int>(std::max_element(comp_size.begin(), comp_size.end()) - comp_size.begin());
    for (size_t k = 0; k < edges.size(); ++k)
      if (sel[k] && find(edges[k].a) != main_comp) sel[k] = 0;
    recount();
    int grid_nodes = 0, grid_used = 0;
    for (size_t k = 0; k < nodes.size(); ++k) {
      if (deg[k] > 0) ++w_.trail_nodes;
      if (deg[k] >= 3) ++w_.trail_junctions;
      if (deg[k] == 1 && nodes[k].kind != 2) ++w_.trail_dead_ends;
      if (nodes[k].kind == 0) {
        ++grid_nodes;
        grid_used += deg[k] > 0;
      }
    }
    if (grid_nodes > 0 && grid_used < 0.8 * grid_nodes)
      log_("warning: trail network reaches only " + std::to_string(grid_used) + " of " + std::to_string(grid_nodes) +
           " grid points");

    // merge chains of degree-2 grid nodes into ways; bridges stay separate ways
    std::vector<std::vector<int>> sadj(nodes.size());
    for (size_t k = 0; k < edges.size(); ++k)
      if (sel[k]) {
        sadj[edges[k].a].push_back(static_cast<int>(k));
        sadj[edges[k].b].push_back(static_cast<int>(k));
      }
    auto is_break = [&](int n) { return nodes[n].kind != 0 || sadj[n].size() != 2; };
    std::vector<char> done(edges.size(), 0);
    auto append = [&](Polyline& out, int k, int from) {
      const Polyline& p = edges[k].pts;
      if (edges[k].a == from) {
        for (size_t i = out.empty() ? 0 : 1; i < p.size(); ++i) out.push_back(p[i]);
      } else {
        for (size_t i = p.size() - (out.empty() ? 0 : 1); i-- > 0;) out.push_back(p[i]);
      }
      return edges[k].a == from ? edges[k].b : edges[k].a;
    };
    auto emit_way = [&](Polyline pl) {
      // smooth the joints at merged degree-2 nodes (end points stay exactly in place)
      for (int it = 0; it < 8 && pl.size() > 2; ++it) {
        Vec2 prev = pl[0];
        for (size_t i = 1; i + 1 < pl.size(); ++i) {
          const Vec2 cur = pl[i];
          pl[i] = cur * 0.5 + (prev + pl[i + 1]) * 0.25;
          prev = cur;
        }
      }
      LineFeature f;
      f.pts = std::move(pl);
      if (r.chance(0.6)) {
        f.style = LineStyle::Track;
        f.half_width = kTrackHalf;
        f.tags = {{"highway", "track"}};
        static const char* grades[] = {"grade2", "grade3", "grade4"};
        f.tags.push_back({"tracktype", grades[r.uniform_int(0, 2)]});
        if (r.chance(0.55)) f.tags.push_back({"width", "3"});
      } else {
        f.style = LineStyle::Path;
        f.half_width = kPathHalf;
        f.tags = {{"highway", "path"}};
        if (r.chance(0.45)) f.tags.push_back({"width", "1.5"});
      }
      if (r.chance(0.3)) f.tags.push_back({"surface", r.chance(0.5) ? "dirt" : "ground"});
      w_.trails.push_back(std::move(f));
    };
    auto walk = [&](int start, int k) {
      Polyline pl;
      int cur = append(pl, k, start);
      done[k] = 1;
      while (!is_break(cur) && cur != start) {
        int nk = -1;
        for (int e : sadj[cur])
          if (!done[e] && !edges[e].bridge) nk = e;
        if (nk < 0) break;
        done[nk] = 1;
        cur = append(pl, nk, cur);
      }
      emit_way(std::move(pl));
    };
    for (int n = 0; n < static_cast<int>(nodes.size()); ++n) {
      if (!is_break(n)) continue;
      for (int k : sadj[n])
        if (!done[k] && !edges[k].bridge) walk(n, k);
    }
    for (int k = 0; k < static_cast<int>(edges.size()); ++k)
      if (sel[k] && !done[k] && !edges[k].bridge) walk(edges[k].a, k);
    for (int k = 0; k < static_cast<int>(edges.size()); ++k) {
      if (!sel[k] || !edges[k].bridge) continue;
      LineFeature f;
      f.pts = edges[k].pts;
      f.style = LineStyle::TrailBridge;
      f.half_width = edges[k].stream_bridge ? kPathHalf + 0.5 : kTrackHalf + 0.5;
      if (edges[k].stream_bridge)
        f.tags = {{"highway", "path"}, {"bridge", "yes"}, {"width", "1.5"}};
      else
        f.tags = {{"highway", "track"}, {"bridge", "yes"}, {"layer", "1"}, {"width", "3"}};
      w_.trails.push_back(std::move(f));
      ++w_.bridges;
    }
    for (size_t k = 0; k < w_.trails.size(); ++k) grid_.add_polyline(w_.trails[k].pts, kTrail, static_cast<int>(k));
  }

  // ---------------------------------------------------------------- buildings
  void make_buildings() {
    Rng r = rng(7);
    std::vector<const LineFeature*> anchors;
    for (const LineFeature& f : w_.trails)
      if (f.style != LineStyle::TrailBridge && f.pts.size() >= 12) anchors.push_back(&f);
    std::vector<const LineFeature*> road_anchors;
    for (const LineFeature& f : w_.roads)
      if (f.style == LineStyle::Road && f.pts.size() >= 12) road_anchors.push_back(&f);
    if (anchors.empty() && road_anchors.empty()) return;
    const int clusters = std::max(3, static_cast<int>(std::lround(area_km2_ * 8.0)));
    for (int c = 0; c < clusters; ++c) {
      const bool use_road = !road_anchors.empty() && (anchors.empty() || r.chance(0.35));
      const auto& pool = use_road ? road_anchors : anchors;
      const LineFeature& f = *pool[r.uniform_int(0, static_cast<int>(pool.size()) - 1)];
      const size_t n = f.pts.size();
      const size_t i = static_cast<size_t>(r.uniform_int(static_cast<int>(n / 5), static_cast<int>(n - 1 - n / 5)));
      const Vec2 t = normalized(f.pts[std::min(i + 1, n - 1)] - f.pts[i > 0 ? i - 1 : 0]);
      const double side = r.chance(0.5) ? 1.0 : -1.0;
      const Vec2 nrm = perp(t) * side;
      const Vec2 centre = f.pts[i] + nrm * r.uniform(20.0, 30.0);
      const double base = std::atan2(t.y, t.x);
      const int count = r.uniform_int(4, 10);
      for (int b = 0; b < count; ++b) {
        for (int attempt = 0; attempt < 30; ++attempt) {
          const Vec2 pos = centre + t * r.normal_clamped(0.0, 22.0, 50.0) + nrm * r.normal_clamped(0.0, 7.0, 20.0);
          const double roll = r.uniform();
          std::string type;
          double a, bb;
          bool lshape = false;
          if (roll < 0.55) {
            type = "house";
            a = r.uniform(8.0, 14.0);
            bb = r.uniform(6.0, 10.0);
            if (r.chance(0.15)) {
              lshape = true;
              a = r.uniform(14.0, 20.0);
              bb = r.uniform(12.0, 16.0);
            }
          } else if (roll < 0.8) {
            type = "shed";
            a = r.uniform(6.0, 9.0);
            bb = r.uniform(6.0, 7.0);
          } else {
            type = "yes";
            a = r.uniform(12.0, 25.0);
            bb = r.uniform(8.0, 16.0);
            if (r.chance(0.2)) {
              lshape = true;
              a = r.uniform(16.0, 25.0);
              bb = r.uniform(14.0, 22.0);
            }
          }
          const double ang = base + (r.chance(0.3) ? kPi / 2 : 0.0) + r.normal_clamped(0.0, 0.08, 0.2);
          std::vector<Vec2> local;
          if (lshape) {
            const double ca = std::clamp(a * r.uniform(0.45, 0.6), 6.0, a - 6.0);
            const double cb = std::clamp(bb * r.uniform(0.4, 0.55), 6.0, bb - 6.0);
            local = {{0, 0}, {a, 0}, {a, cb}, {ca, cb}, {ca, bb}, {0, bb}};
          } else {
            local = {{0, 0}, {a, 0}, {a, bb}, {0, bb}};
          }
          Ring ring;
          for (Vec2 v : local) ring.push_back(pos + rotate(v - Vec2{a / 2, bb / 2}, ang));
          if (!all_inside(ring, 3.0)) continue;
          const Vec2 ctr = lshape ? pos + rotate(Vec2{a * 0.25 - a / 2, bb * 0.25 - bb / 2}, ang) : pos;
          if (grid_.min_dist_ring(ring, kTrail, kTrackHalf + 4.0) < kTrackHalf + 4.0) continue;
          if (grid_.min_dist_ring(ring, kRoad, kRoadHalf + 5.0) < kRoadHalf + 5.0) continue;
          if (grid_.min_dist_ring(ring, kRiver, 15.0) < 15.0) continue;
          if (grid_.min_dist_ring(ring, kStream, 8.0) < 8.0) continue;
          if (grid_.min_dist_ring(ring, kLake, 8.0) < 8.0 || in_lake(ctr)) continue;
          if (grid_.min_dist_ring(ring, kRestricted, 5.0) < 5.0 || in_restricted(ctr)) continue;
          if (grid_.min_dist_ring(ring, kBuilding, 3.0) < 3.0 || in_building(ctr, 0.0)) continue;
          bool contains_other = false;
          for (const PolyFeature& o : w_.buildings) contains_other = contains_other || point_in_ring(o.poly.outer[0], ring);
          if (contains_other) continue;
          grid_.add_ring(ring, kBuilding, static_cast<int>(w_.buildings.size()));
          PolyFeature pf;
          pf.poly.outer = ring;
          pf.style = PolyStyle::Building;
          pf.tags = {{"building", type}};
          if (type == "house" && r.chance(0.3)) pf.tags.push_back({"roof:shape", "gabled"});
          pf.bbox = bbox_of(ring);
          pf.centre = pos;
          pf.gable = !lshape && r.chance(0.8);
          pf.ridge_dir = rotate(Vec2{1, 0}, ang);
          if (r.chance(0.45)) {  // red-brown roof tiles
            const int rr = r.uniform_int(135, 170), gg = r.uniform_int(60, 85), b2 = r.uniform_int(45, 65);
            pf.colour = (static_cast<uint32_t>(rr) << 16) | (static_cast<uint32_t>(gg) << 8) | static_cast<uint32_t>(b2);
          } else {  // grey sheet metal / concrete
            const int g0 = r.uniform_int(120, 170);
            const int tint = r.uniform_int(-6, 6);
            pf.colour = (static_cast<uint32_t>(g0 + tint) << 16) | (static_cast<uint32_t>(g0) << 8) |
                        static_cast<uint32_t>(g0 - tint);
          }
          w_.buildings.push_back(std::move(pf));
          break;
        }
      }
    }
  }

  // ---------------------------------------------------------------- trees
  struct PointGrid {
    double cell;
    int nx, ny;
    std::vector<std::vector<int>> cells;
    PointGrid(double w, double h, double c)
        : cell(c),
          nx(std::max(1, static_cast<int>(std::ceil(w / c)))),
          ny(std::max(1, static_cast<int>(std::ceil(h / c)))),
          cells(static_cast<size_t>(nx) * ny) {}
    void add(Vec2 p, int id) {
      const int cx = std::clamp(static_cast<int>(p.x / cell), 0, nx - 1), cy = std::clamp(static_cast<int>(p.y / cell), 0, ny - 1);
      cells[static_cast<size_t>(cy) * nx + cx].push_back(id);
    }
    template <class F>
    void query(Vec2 p, double rad, F&& f) const {
      const int x0 = std::clamp(static_cast<int>((p.x - rad) / cell), 0, nx - 1);
      const int x1 = std::clamp(static_cast<int>((p.x + rad) / cell), 0, nx - 1);
      const int y0 = std::clamp(static_cast<int>((p.y - rad) / cell), 0, ny - 1);
      const int y1 = std::clamp(static_cast<int>((p.y + rad) / cell), 0, ny - 1);
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x)
          for (int id : cells[static_cast<size_t>(y) * nx + x]) f(id);
    }
  };

  void make_trees() {
    Rng r = rng(8);
    PointGrid pg(W_, H_, 10.0);
    const int target = std::max(20, static_cast<int>(std::lround(750.0 * area_km2_)));
    const int woods = std::max(3, static_cast<int>(std::lround(area_km2_ * 10.0)));
    auto try_tree = [&](Vec2 p, double rad, bool broadleaf) {
      if (!inside(p, rad + 1.0)) return false;
      if (grid_.min_dist(p, kTrail, kTrackHalf + rad + 1.0) < kTrackHalf + rad + 1.0) return false;
      if (grid_.min_dist(p, kRoad, kRoadHalf + rad + 1.5) < kRoadHalf + rad + 1.5) return false;
      if (grid_.min_dist(p, kRiver, kRiverHalfWidth + rad + 1.5) < kRiverHalfWidth + rad + 1.5) return false;
      if (grid_.min_dist(p, kStream, kStreamHalfWidth + rad + 1.0) < kStreamHalfWidth + rad + 1.0) return false;
      if (grid_.min_dist(p, kLake, rad + 1.5) < rad + 1.5 || in_water(p)) return false;
      if (grid_.min_dist(p, kBuilding, rad + 1.5) < rad + 1.5 || in_building(p, 0.0)) return false;
      bool clash = false;
      pg.query(p, rad + 5.0, [&](int id) {
        const TreeFeature& o = w_.trees[id];
        if (dist(o.p, p) < 0.75 * (o.radius + rad)) clash = true;
      });
      if (clash) return false;
      pg.add(p, static_cast<int>(w_.trees.size()));
      TreeFeature t;
      t.p = p;
      t.radius = rad;
      const int g = r.uniform_int(62, 92);
      const int rr = static_cast<int>(g * r.uniform(0.45, 0.7)), b = static_cast<int>(g * r.uniform(0.3, 0.5));
      t.colour = (static_cast<uint32_t>(rr) << 16) | (static_cast<uint32_t>(g) << 8) | static_cast<uint32_t>(b);
      t.tags = {{"natural", "tree"}, {"leaf_type", broadleaf ? "broadleaved" : "needleleaved"},
                {"diameter_crown", num(2.0 * rad, 1)}};
      w_.trees.push_back(std::move(t));
      return true;
    };
    const int woods_target = static_cast<int>(target * 0.75);
    for (int c = 0; c < woods; ++c) {
      const Vec2 centre{r.uniform(0.0, W_), r.uniform(0.0, H_)};
      const double rad = r.uniform(15.0, 45.0) * std::sqrt(scale_);
      const int want = std::max(3, static_cast<int>(woods_target / woods * r.uniform(0.5, 1.5)));
      const bool broadleaf = r.chance(0.6);
      int placed = 0;
      for (int attempt = 0; attempt < want * 4 && placed < want; ++attempt) {
        const double ang = r.uniform(0.0, 2 * kPi), rr = rad * std::sqrt(r.uniform());
        placed += try_tree(centre + Vec2{std::cos(ang), std::sin(ang)} * rr, r.uniform(1.8, 3.8), broadleaf);
      }
    }
    const int scattered = target - static_cast<int>(w_.trees.size());
    int placed = 0;
    for (int attempt = 0; attempt < scattered * 4 && placed < scattered; ++attempt)
      placed += try_tree({r.uniform(0.0, W_), r.uniform(0.0, H_)}, r.uniform(1.5, 3.5), r.chance(0.7));
  }

  // ---------------------------------------------------------------- benchmark pairs
  void make_pairs() {
    Rng r = rng(9);
    PointGrid pg(W_, H_, 10.0);
    for (int k = 0; k < static_cast<int>(w_.trees.size()); ++k) pg.add(w_.trees[k].p, k);
    auto free_at = [&](Vec2 p) {
      if (!inside(p, 10.0)) return false;
      if (grid_.min_dist(p, kLake, 5.0) < 5.0 || in_lake(p)) return false;
      if (grid_.min_dist(p, kRiver, 15.0) < 15.0 || grid_.min_dist(p, kStream, 8.0) < 8.0) return false;
      if (grid_.min_dist(p, kBuilding, 5.0) < 5.0 || in_building(p, 0.0)) return false;
      if (grid_.min_dist(p, kRestricted, 5.0) < 5.0 || in_restricted(p)) return false;
      bool clash = false;
      pg.query(p, 10.0, [&](int id) { clash = clash || dist(w_.trees[id].p, p) < w_.trees[id].radius + 5.25; });
      return !clash;
    };
    auto random_free = [&](Vec2& out) {
      for (int i = 0; i < 2000; ++i) {
        const Vec2 p{r.uniform(0.0, W_), r.uniform(0.0, H_)};
        if (free_at(p)) {
          out = p;
          return true;
        }
      }
      return false;
    };
    const double min_d = 0.3 * std::hypot(W_, H_);
    auto bearing = [&] { return std::floor(r.uniform() * 3600.0) / 10.0; };
    for (int attempt = 0; attempt < 2000 && w_.pairs.size() < 100; ++attempt) {
      Vec2 a, b;
      if (!random_free(a)) break;
      bool found = false;
      for (int i = 0; i < 200 && !found; ++i) {
        if (!random_free(b)) break;
        found = dist(a, b) >= min_d;
      }
      if (!found) continue;
      w_.pairs.push_back({{a, bearing()}, {b, bearing()}});
    }
  }

  MapSpec spec_;
  const Logger& log_;
  World w_;
  double W_, H_;
  Axes ax_;
  double area_km2_ = 0.0;
  double scale_ = 1.0;
  SegGrid grid_;
  std::vector<Polyline> river_lines_, stream_lines_, road_lines_;
  std::vector<Vec2> road_bridges_, confluences_;
  std::vector<Polygon> lakes_, restricted_;
};

}  // namespace

World generate_world(const MapSpec& spec, const Logger& log) {
  Generator g(spec, log);
  return g.run();
}

}  // namespace offroad::mapgen
