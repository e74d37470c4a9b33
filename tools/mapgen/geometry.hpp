// Planar geometry helpers for offroad-mapgen. All generator geometry lives in a local metric
// frame: x grows east, y grows south (like raster rows), origin at the top-left raster corner.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace offroad::mapgen {

constexpr double kPi = 3.14159265358979323846;

struct Vec2 {
  double x = 0.0;
  double y = 0.0;
};

inline Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
inline Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
inline Vec2 operator*(Vec2 a, double s) { return {a.x * s, a.y * s}; }
inline Vec2 operator*(double s, Vec2 a) { return {a.x * s, a.y * s}; }
inline bool operator==(Vec2 a, Vec2 b) { return a.x == b.x && a.y == b.y; }
inline double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
inline double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
inline double length(Vec2 a) { return std::sqrt(dot(a, a)); }
inline double dist(Vec2 a, Vec2 b) { return length(a - b); }
inline Vec2 perp(Vec2 a) { return {-a.y, a.x}; }
inline Vec2 normalized(Vec2 a) {
  const double l = length(a);
  return l > 0.0 ? a * (1.0 / l) : Vec2{1.0, 0.0};
}
inline Vec2 rotate(Vec2 a, double ang) {
  const double c = std::cos(ang), s = std::sin(ang);
  return {a.x * c - a.y * s, a.x * s + a.y * c};
}
inline Vec2 lerp(Vec2 a, Vec2 b, double t) { return a + (b - a) * t; }

using Polyline = std::vector<Vec2>;
using Ring = std::vector<Vec2>;  // open ring: first vertex is not repeated at the end

struct Polygon {
  Ring outer;
  std::vector<Ring> holes;
};

struct Box {
  double x0 = std::numeric_limits<double>::max();
  double y0 = std::numeric_limits<double>::max();
  double x1 = std::numeric_limits<double>::lowest();
  double y1 = std::numeric_limits<double>::lowest();
  void add(Vec2 p) {
    x0 = std::min(x0, p.x);
    y0 = std::min(y0, p.y);
    x1 = std::max(x1, p.x);
    y1 = std::max(y1, p.y);
  }
  bool contains(Vec2 p, double margin = 0.0) const {
    return p.x >= x0 - margin && p.x <= x1 + margin && p.y >= y0 - margin && p.y <= y1 + margin;
  }
  bool overlaps(const Box& o, double margin = 0.0) const {
    return x0 - margin <= o.x1 && o.x0 <= x1 + margin && y0 - margin <= o.y1 && o.y0 <= y1 + margin;
  }
};

template <class Pts>
Box bbox_of(const Pts& pts) {
  Box b;
  for (const Vec2& p : pts) b.add(p);
  return b;
}

inline double point_seg_dist(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double l2 = dot(ab, ab);
  double t = l2 > 0.0 ? dot(p - a, ab) / l2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return dist(p, a + ab * t);
}

// True when segments ab and cd intersect (touching included). On success *t, *u are the
// parameters along ab and cd of the intersection (for collinear overlaps: an arbitrary point).
inline bool seg_intersect(Vec2 a, Vec2 b, Vec2 c, Vec2 d, double* t = nullptr, double* u = nullptr) {
  const Vec2 r = b - a, s = d - c;
  const double den = cross(r, s);
  const Vec2 ca = c - a;
  if (den == 0.0) {
    if (cross(ca, r) != 0.0) return false;  // parallel, not collinear
    const double rr = dot(r, r);
    if (rr == 0.0) return false;
    const double t0 = dot(ca, r) / rr, t1 = dot(d - a, r) / rr;
    if (std::max(t0, t1) < 0.0 || std::min(t0, t1) > 1.0) return false;
    if (t) *t = std::clamp(t0, 0.0, 1.0);
    if (u) *u = 0.0;
    return true;
  }
  const double tt = cross(ca, s) / den, uu = cross(ca, r) / den;
  if (tt < 0.0 || tt > 1.0 || uu < 0.0 || uu > 1.0) return false;
  if (t) *t = tt;
  if (u) *u = uu;
  return true;
}

inline double seg_seg_dist(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  if (seg_intersect(a, b, c, d)) return 0.0;
  return std::min(std::min(point_seg_dist(a, c, d), point_seg_dist(b, c, d)),
                  std::min(point_seg_dist(c, a, b), point_seg_dist(d, a, b)));
}

inline bool point_in_ring(Vec2 p, const Ring& r) {
  bool in = false;
  const size_t n = r.size();
  for (size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec2 a = r[i], b = r[j];
    if ((a.y > p.y) != (b.y > p.y)) {
      const double x = a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y);
      if (p.x < x) in = !in;
    }
  }
  return in;
}

inline bool point_in_polygon(Vec2 p, const Polygon& poly) {
  if (!point_in_ring(p, poly.outer)) return false;
  for (const Ring& h : poly.holes)
    if (point_in_ring(p, h)) return false;
  return true;
}

inline double ring_signed_area(const Ring& r) {
  double a = 0.0;
  for (size_t i = 0, j = r.size() - 1; i < r.size(); j = i++) a += cross(r[j], r[i]);
  return 0.5 * a;
}

inline double point_ring_dist(Vec2 p, const Ring& r) {
  double d = std::numeric_limits<double>::max();
  for (size_t i = 0, j = r.size() - 1; i < r.size(); j = i++) d = std::min(d, point_seg_dist(p, r[j], r[i]));
  return d;
}

inline double polyline_length(const Polyline& pl) {
  double l = 0.0;
  for (size_t i = 1; i < pl.size(); ++i) l += dist(pl[i - 1], pl[i]);
  return l;
}

// Resamples a polyline at (nearly) constant arc-length spacing <= step; keeps both end points.
inline Polyline resample(const Polyline& pl, double step) {
  if (pl.size() < 2) return pl;
  const double total = polyline_length(pl);
  const int n = std::max(1, static_cast<int>(std::ceil(total / step)));
  const double ds = total / n;
  Polyline out;
  out.reserve(n + 1);
  out.push_back(pl.front());
  size_t seg = 1;
  double seg_start = 0.0;
  double seg_len = dist(pl[0], pl[1]);
  for (int k = 1; k < n; ++k) {
    const double s = k * ds;
    while (seg + 1 < pl.size() && seg_start + seg_len < s) {
      seg_start += seg_len;
      ++seg;
      seg_len = dist(pl[seg - 1], pl[seg]);
    }
    const double t = seg_len > 0.0 ? std::clamp((s - seg_start) / seg_len, 0.0, 1.0) : 0.0;
    out.push_back(lerp(pl[seg - 1], pl[seg], t));
  }
  out.push_back(pl.back());
  return out;
}

// Clips a polyline to the rectangle [x0,x1]x[y0,y1]; returns the inside pieces (>= 2 points).
inline std::vector<Polyline> clip_polyline(const Polyline& pl, double x0, double y0, double x1, double y1) {
  std::vector<Polyline> out;
  Polyline cur;
  auto inside = [&](Vec2 p) { return p.x >= x0 && p.x <= x1 && p.y >= y0 && p.y <= y1; };
  for (size_t i = 1; i < pl.size(); ++i) {
    const Vec2 a = pl[i - 1], b = pl[i];
    // Liang-Barsky
    double t0 = 0.0, t1 = 1.0;
    const double dx = b.x - a.x, dy = b.y - a.y;
    const double p[4] = {-dx, dx, -dy, dy};
    const double q[4] = {a.x - x0, x1 - a.x, a.y - y0, y1 - a.y};
    bool visible = true;
    for (int k = 0; k < 4 && visible; ++k) {
      if (p[k] == 0.0) {
        if (q[k] < 0.0) visible = false;
      } else {
        const double r = q[k] / p[k];
        if (p[k] < 0.0) {
          if (r > t1) visible = false;
          else if (r > t0) t0 = r;
        } else {
          if (r < t0) visible = false;
          else if (r < t1) t1 = r;
        }
      }
    }
    if (!visible) {
      if (cur.size() >= 2) out.push_back(cur);
      cur.clear();
      continue;
    }
    const Vec2 ca = t0 > 0.0 ? a + Vec2{dx, dy} * t0 : a;
    const Vec2 cb = t1 < 1.0 ? a + Vec2{dx, dy} * t1 : b;
    if (cur.empty()) cur.push_back(ca);
    cur.push_back(cb);
    if (t1 < 1.0 || !inside(b)) {
      if (cur.size() >= 2) out.push_back(cur);
      cur.clear();
    }
  }
  if (cur.size() >= 2) out.push_back(cur);
  return out;
}

// Uniform grid of segments for proximity queries during generation (single-threaded use).
struct Seg {
  Vec2 a, b;
  uint32_t kind = 0;
  int id = -1;
};

class SegGrid {
 public:
  SegGrid(double width, double height, double cell)
      : cell_(cell),
        nx_(std::max(1, static_cast<int>(std::ceil(width / cell)))),
        ny_(std::max(1, static_cast<int>(std::ceil(height / cell)))),
        cells_(static_cast<size_t>(nx_) * ny_) {}

  int add(Vec2 a, Vec2 b, uint32_t kind, int id) {
    const int idx = static_cast<int>(segs_.size());
    segs_.push_back({a, b, kind, id});
    stamp_.push_back(0);
    int cx0, cy0, cx1, cy1;
    cell_range(std::min(a.x, b.x), std::min(a.y, b.y), std::max(a.x, b.x), std::max(a.y, b.y), cx0, cy0, cx1,
               cy1);
    for (int cy = cy0; cy <= cy1; ++cy)
      for (int cx = cx0; cx <= cx1; ++cx) cells_[static_cast<size_t>(cy) * nx_ + cx].push_back(idx);
    return idx;
  }
  void add_polyline(const Polyline& pl, uint32_t kind, int id) {
    for (size_t i = 1; i < pl.size(); ++i) add(pl[i - 1], pl[i], kind, id);
  }
  void add_ring(const Ring& r, uint32_t kind, int id) {
    for (size_t i = 0, j = r.size() - 1; i < r.size(); j = i++) add(r[j], r[i], kind, id);
  }

  // Calls f(const Seg&) once for each segment of a kind in mask whose cell overlaps the box.
  template <class F>
  void query(double x0, double y0, double x1, double y1, uint32_t mask, F&& f) const {
    ++epoch_;
    int cx0, cy0, cx1, cy1;
    cell_range(x0, y0, x1, y1, cx0, cy0, cx1, cy1);
    for (int cy = cy0; cy <= cy1; ++cy)
      for (int cx = cx0; cx <= cx1; ++cx)
        for (int idx : cells_[static_cast<size_t>(cy) * nx_ + cx]) {
          if (stamp_[idx] == epoch_) continue;
          stamp_[idx] = epoch_;
          const Seg& s = segs_[idx];
          if (s.kind & mask) f(s);
        }
  }

  // Minimum distance from segment pq to segments of the kinds in mask; returns maxd when none is
  // closer than maxd.
  double min_dist(Vec2 p, Vec2 q, uint32_t mask, double maxd) const {
    double best = maxd;
    query(std::min(p.x, q.x) - maxd, std::min(p.y, q.y) - maxd, std::max(p.x, q.x) + maxd,
          std::max(p.y, q.y) + maxd, mask, [&](const Seg& s) { best = std::min(best, seg_seg_dist(p, q, s.a, s.b)); });
    return best;
  }
  double min_dist(Vec2 p, uint32_t mask, double maxd) const { return min_dist(p, p, mask, maxd); }
  double min_dist(const Polyline& pl, uint32_t mask, double maxd) const {
    double best = maxd;
    if (pl.size() == 1) return min_dist(pl[0], mask, maxd);
    for (size_t i = 1; i < pl.size(); ++i) best = std::min(best, min_dist(pl[i - 1], pl[i], mask, best));
    return best;
  }
  double min_dist_ring(const Ring& r, uint32_t mask, double maxd) const {
    double best = maxd;
    for (size_t i = 0, j = r.size() - 1; i < r.size(); j = i++) best = std::min(best, min_dist(r[j], r[i], mask, best));
    return best;
  }

 private:
  void cell_range(double x0, double y0, double x1, double y1, int& cx0, int& cy0, int& cx1, int& cy1) const {
    auto cl = [](double v, int n) { return std::clamp(static_cast<int>(std::floor(v)), 0, n - 1); };
    cx0 = cl(x0 / cell_, nx_);
    cx1 = cl(x1 / cell_, nx_);
    cy0 = cl(y0 / cell_, ny_);
    cy1 = cl(y1 / cell_, ny_);
  }

  double cell_;
  int nx_, ny_;
  std::vector<std::vector<int>> cells_;
  std::vector<Seg> segs_;
  mutable std::vector<uint32_t> stamp_;
  mutable uint32_t epoch_ = 0;
};

}  // namespace offroad::mapgen
