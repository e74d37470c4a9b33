// Rendering of the base image: procedural ground texture plus the vector features, rendered in
// independent horizontal strips (one tile row high) by worker threads and written in order
// through GDAL, so memory stays bounded whatever the map size.
#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <climits>
#include <cmath>
#include <condition_variable>
#include <cstring>
#include <mutex>
#include <thread>

#include "output.hpp"
#include "random.hpp"

namespace offroad::mapgen {
namespace {

constexpr int kStripRows = 256;  // = GeoTIFF tile height

struct Rgbf {
  float r = 0, g = 0, b = 0;
};
inline Rgbf rgb(float r, float g, float b) { return {r, g, b}; }
inline Rgbf hex(uint32_t c) {
  return {static_cast<float>((c >> 16) & 255), static_cast<float>((c >> 8) & 255), static_cast<float>(c & 255)};
}
inline Rgbf mix(Rgbf a, Rgbf b, float t) { return {a.r + (b.r - a.r) * t, a.g + (b.g - a.g) * t, a.b + (b.b - a.b) * t}; }
inline Rgbf scale(Rgbf a, float s) { return {a.r * s, a.g * s, a.b * s}; }
inline float smoothstep(float e0, float e1, float x) {
  const float t = std::clamp((x - e0) / (e1 - e0), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}
inline uint8_t to_byte(float v) { return static_cast<uint8_t>(std::clamp(v + 0.5f, 0.0f, 255.0f)); }

struct P2 {
  float x, y;
};
struct StrokeSeg {
  float ax, ay, bx, by;
};
struct StrokeLayer {
  std::vector<StrokeSeg> segs;
  float hw = 1.0f, hwi = 0.5f;  // outer and inner half widths in pixels
  LineStyle style = LineStyle::Track;
};
struct Shape {
  std::vector<std::vector<P2>> rings;
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  float stroke_hw = 0.0f;  // > 0: ring outline into the second coverage buffer
  PolyStyle style = PolyStyle::Lake;
  Rgbf colour;
  bool gable = false;
  P2 ridge_n{0, 1};  // normal of the ridge line
  P2 centre{0, 0};
};
struct TreeItem {
  float x, y, r;
  Rgbf colour;
};

struct Scene {
  int W = 0, H = 0;
  float px = 1.0f;  // metres per pixel
  uint64_t seed = 0;
  std::vector<Shape> restricted, lakes, buildings, shadows;
  std::vector<StrokeLayer> lines;  // in painter order
  std::vector<TreeItem> trees;
  GradientNoise macro, patch, fine, leaf;
};

// A smooth noise field sampled every `step` pixels over one strip and interpolated bilinearly
// (exact at the samples; the grid is anchored at multiples of step, so strips agree).
struct CoarseField {
  int step = 1, y0 = 0, nx = 0, ny = 0;
  std::vector<float> v;
  void build(const GradientNoise& n, double wavelength_m, int octaves, double px, int step_px, int strip_y0, int rows,
             int W) {
    step = step_px;
    y0 = strip_y0;
    nx = W / step + 2;
    ny = rows / step + 2;
    v.resize(static_cast<size_t>(nx) * ny);
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const double xm = (i * step + 0.5) * px, ym = (y0 + j * step + 0.5) * px;
        v[static_cast<size_t>(j) * nx + i] = static_cast<float>(n.fbm(xm / wavelength_m, ym / wavelength_m, octaves));
      }
  }
  float at(int x, int y) const {
    const int gx = x / step, gy = (y - y0) / step;
    const float fx = static_cast<float>(x - gx * step) / step, fy = static_cast<float>(y - y0 - gy * step) / step;
    const float* r0 = &v[static_cast<size_t>(gy) * nx + gx];
    const float* r1 = r0 + nx;
    const float a = r0[0] + (r0[1] - r0[0]) * fx, b = r1[0] + (r1[1] - r1[0]) * fx;
    return a + (b - a) * fy;
  }
};

// largest power of two <= target_m / px (at least 1, at most 16)
int coarse_step(double target_m, double px) {
  int s = 1;
  while (s < 16 && (s * 2) * px <= target_m) s *= 2;
  return s;
}

// Per-thread scratch buffers for one strip.
struct Scratch {
  int W = 0, y0 = 0, rows = 0;
  std::vector<uint8_t> cov, cov2;
  std::vector<int> dx0, dx1;
  std::vector<float> acc;
  CoarseField macro, patch;
  explicit Scratch(int w) : W(w), cov(static_cast<size_t>(w) * kStripRows), cov2(cov.size()), dx0(kStripRows, INT_MAX),
                            dx1(kStripRows, -1), acc(static_cast<size_t>(w) + 2) {}
  void mark(int row, int x0, int x1) {
    dx0[row] = std::min(dx0[row], x0);
    dx1[row] = std::max(dx1[row], x1);
  }
  void reset() {
    for (int r = 0; r < rows; ++r) {
      if (dx0[r] <= dx1[r]) {
        const size_t o = static_cast<size_t>(r) * W + dx0[r];
        std::memset(&cov[o], 0, dx1[r] - dx0[r] + 1);
        std::memset(&cov2[o], 0, dx1[r] - dx0[r] + 1);
      }
      dx0[r] = INT_MAX;
      dx1[r] = -1;
    }
  }
};

// Thick anti-aliased segment: coverage of half width hw into cov, of hwi into cov2 (if hwi > 0).
// With only_cov2 the hw coverage goes into cov2.
void stroke(Scratch& s, const StrokeSeg& g, float hw, float hwi, bool only_cov2) {
  const float ext = hw + 1.0f;
  const int xa = std::max(0, static_cast<int>(std::floor(std::min(g.ax, g.bx) - ext)));
  const int xb = std::min(s.W - 1, static_cast<int>(std::ceil(std::max(g.ax, g.bx) + ext)));
  const int ya = std::max(s.y0, static_cast<int>(std::floor(std::min(g.ay, g.by) - ext)));
  const int yb = std::min(s.y0 + s.rows - 1, static_cast<int>(std::ceil(std::max(g.ay, g.by) + ext)));
  if (xa > xb || ya > yb) return;
  const float dx = g.bx - g.ax, dy = g.by - g.ay;
  const float l2 = dx * dx + dy * dy;
  const float inv = l2 > 0.0f ? 1.0f / l2 : 0.0f;
  for (int y = ya; y <= yb; ++y) {
    const int row = y - s.y0;
    const float py = y + 0.5f;
    uint8_t* c1 = &s.cov[static_cast<size_t>(row) * s.W];
    uint8_t* c2 = &s.cov2[static_cast<size_t>(row) * s.W];
    bool any = false;
    for (int x = xa; x <= xb; ++x) {
      const float pxf = x + 0.5f;
      const float t = std::clamp(((pxf - g.ax) * dx + (py - g.ay) * dy) * inv, 0.0f, 1.0f);
      const float ex = g.ax + t * dx - pxf, ey = g.ay + t * dy - py;
      const float d = std::sqrt(ex * ex + ey * ey);
      const float c = hw + 0.5f - d;
      if (c <= 0.0f) continue;
      any = true;
      const uint8_t v = c >= 1.0f ? 255 : static_cast<uint8_t>(c * 255.0f);
      if (only_cov2) {
        c2[x] = std::max(c2[x], v);
        continue;
      }
      c1[x] = std::max(c1[x], v);
      const float ci = hwi + 0.5f - d;
      if (hwi > 0.0f && ci > 0.0f) c2[x] = std::max(c2[x], ci >= 1.0f ? uint8_t{255} : static_cast<uint8_t>(ci * 255.0f));
    }
    if (any) s.mark(row, xa, xb);
  }
}

// Polygon (even-odd, with holes) coverage into cov, 4 sub-scanlines per row, exact in x.
void fill(Scratch& s, const Shape& sh, float ox = 0.0f, float oy = 0.0f) {
  const int ya = std::max(s.y0, static_cast<int>(std::floor(sh.y0 + oy)));
  const int yb = std::min(s.y0 + s.rows - 1, static_cast<int>(std::ceil(sh.y1 + oy)));
  const int xa = std::max(0, static_cast<int>(std::floor(sh.x0 + ox)));
  const int xb = std::min(s.W - 1, static_cast<int>(std::ceil(sh.x1 + ox)));
  if (xa > xb || ya > yb) return;
  std::vector<float> xs;
  for (int y = ya; y <= yb; ++y) {
    std::fill(s.acc.begin() + xa, s.acc.begin() + xb + 2, 0.0f);
    bool any = false;
    for (int sub = 0; sub < 4; ++sub) {
      const float yy = y + (sub + 0.5f) * 0.25f - oy;
      xs.clear();
      for (const auto& ring : sh.rings) {
        const size_t n = ring.size();
        for (size_t i = 0, j = n - 1; i < n; j = i++) {
          const P2 a = ring[j], b = ring[i];
          if ((a.y <= yy) != (b.y <= yy)) xs.push_back(a.x + (yy - a.y) * (b.x - a.x) / (b.y - a.y) + ox);
        }
      }
      std::sort(xs.begin(), xs.end());
      for (size_t k = 0; k + 1 < xs.size(); k += 2) {
        const float x0 = std::clamp(xs[k], static_cast<float>(xa), static_cast<float>(xb + 1));
        const float x1 = std::clamp(xs[k + 1], static_cast<float>(xa), static_cast<float>(xb + 1));
        if (x1 <= x0) continue;
        any = true;
        const int c0 = static_cast<int>(x0), c1 = static_cast<int>(x1);
        if (c0 == c1) {
          s.acc[c0] += x1 - x0;
        } else {
          s.acc[c0] += c0 + 1 - x0;
          for (int c = c0 + 1; c < c1; ++c) s.acc[c] += 1.0f;
          s.acc[c1] += x1 - c1;
        }
      }
    }
    if (!any) continue;
    const int row = y - s.y0;
    uint8_t* c1 = &s.cov[static_cast<size_t>(row) * s.W];
    for (int x = xa; x <= xb; ++x) {
      const float a = s.acc[x];
      if (a > 0.0f) c1[x] = std::max(c1[x], static_cast<uint8_t>(std::min(255.0f, a * 63.75f + 0.5f)));
    }
    s.mark(row, xa, xb);
  }
  if (sh.stroke_hw > 0.0f) {
    for (const auto& ring : sh.rings)
      for (size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++)
        stroke(s, {ring[j].x + ox, ring[j].y + oy, ring[i].x + ox, ring[i].y + oy}, sh.stroke_hw, 0.0f, true);
  }
}

// Blends colour(x, y, cov2) over the strip with alpha cov, then clears the coverage buffers.
template <class F>
void composite(Scratch& s, uint8_t* img, F&& colour) {
  for (int row = 0; row < s.rows; ++row) {
    if (s.dx0[row] > s.dx1[row]) continue;
    const int y = s.y0 + row;
    const uint8_t* c1 = &s.cov[static_cast<size_t>(row) * s.W];
    const uint8_t* c2 = &s.cov2[static_cast<size_t>(row) * s.W];
    uint8_t* out = img + static_cast<size_t>(row) * s.W * 3;
    for (int x = s.dx0[row]; x <= s.dx1[row]; ++x) {
      if (!c1[x]) continue;
      const float a = c1[x] * (1.0f / 255.0f);
      uint8_t* p = out + 3 * x;
      const Rgbf dst{static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2])};
      const Rgbf c = colour(x, y, c2[x] * (1.0f / 255.0f), dst);
      p[0] = to_byte(dst.r + (c.r - dst.r) * a);
      p[1] = to_byte(dst.g + (c.g - dst.g) * a);
      p[2] = to_byte(dst.b + (c.b - dst.b) * a);
    }
  }
  s.reset();
}

float grain(const Scene& sc, int x, int y, uint64_t salt) { return static_cast<float>(hash_noise(x, y, sc.seed ^ salt)); }

Rgbf ground(const Scene& sc, const CoarseField& macro, const CoarseField& patch, int x, int y) {
  const double xm = (x + 0.5) * sc.px, ym = (y + 0.5) * sc.px;
  const float v1 = macro.at(x, y);
  const float v2 = patch.at(x, y);
  const float v3 = static_cast<float>(sc.fine.fbm(xm / 2.5, ym / 2.5, 2));
  const Rgbf lush = rgb(78, 108, 48), dry = rgb(150, 142, 88), soil = rgb(140, 117, 80), scrub = rgb(56, 76, 38);
  Rgbf c = mix(lush, dry, smoothstep(-0.35f, 0.45f, v1));
  c = mix(c, soil, 0.75f * smoothstep(0.2f, 0.5f, v2 + 0.25f * v1));
  c = mix(c, scrub, 0.7f * smoothstep(0.25f, 0.5f, -0.8f * v2 + 0.35f * v3 - 0.1f * v1));
  return scale(c, 1.0f + 0.07f * v3 + 0.035f * grain(sc, x, y, 1));
}

void render_strip(const Scene& sc, int y0, int rows, uint8_t* img, Scratch& s) {
  s.y0 = y0;
  s.rows = rows;
  const int W = sc.W;
  s.macro.build(sc.macro, 140.0, 4, sc.px, coarse_step(2.0, sc.px), y0, rows, W);
  s.patch.build(sc.patch, 22.0, 3, sc.px, coarse_step(0.8, sc.px), y0, rows, W);
  for (int row = 0; row < rows; ++row) {
    uint8_t* out = img + static_cast<size_t>(row) * W * 3;
    for (int x = 0; x < W; ++x) {
      const Rgbf c = ground(sc, s.macro, s.patch, x, y0 + row);
      out[3 * x] = to_byte(c.r);
      out[3 * x + 1] = to_byte(c.g);
      out[3 * x + 2] = to_byte(c.b);
    }
  }
  const float fy0 = static_cast<float>(y0) - 2.0f, fy1 = static_cast<float>(y0 + rows) + 2.0f;
  auto in_strip = [&](const Shape& sh, float oy = 0.0f) { return sh.y1 + oy >= fy0 && sh.y0 + oy <= fy1; };

  for (const Shape& sh : sc.restricted) {
    if (!in_strip(sh)) continue;
    fill(s, sh);
    composite(s, img, [&](int, int, float, Rgbf d) { return mix(d, rgb(180, 90, 170), 0.1f); });
  }
  for (const Shape& sh : sc.lakes) {
    if (!in_strip(sh)) continue;
    fill(s, sh);
    composite(s, img, [&](int x, int y, float shore, Rgbf) {
      const Rgbf deep = rgb(44, 92, 142), edge = rgb(34, 66, 92);
      return scale(mix(deep, edge, shore), 1.0f + 0.025f * grain(sc, x, y, 2));
    });
  }
  for (const StrokeLayer& L : sc.lines) {
    bool any = false;
    for (const StrokeSeg& g : L.segs) {
      if (std::max(g.ay, g.by) + L.hw + 2.0f < y0 || std::min(g.ay, g.by) - L.hw - 2.0f > y0 + rows) continue;
      stroke(s, g, L.hw, L.hwi, false);
      any = true;
    }
    if (!any) continue;
    Rgbf edge, centre;
    float noise = 0.04f;
    switch (L.style) {
      case LineStyle::River:
        edge = rgb(52, 78, 90);
        centre = rgb(46, 96, 146);
        noise = 0.02f;
        break;
      case LineStyle::Stream:
        edge = rgb(58, 84, 96);
        centre = rgb(52, 102, 148);
        noise = 0.02f;
        break;
      case LineStyle::Track:
        edge = rgb(168, 143, 104);
        centre = rgb(204, 182, 140);
        noise = 0.06f;
        break;
      case LineStyle::Path:
        edge = rgb(160, 136, 98);
        centre = rgb(190, 166, 124);
        noise = 0.06f;
        break;
      case LineStyle::Road:
        edge = rgb(108, 108, 106);
        centre = rgb(150, 150, 147);
        noise = 0.03f;
        break;
      case LineStyle::TrailBridge:
        edge = rgb(72, 56, 40);
        centre = rgb(128, 96, 64);
        noise = 0.05f;
        break;
      case LineStyle::RoadBridge:
        edge = rgb(90, 90, 90);
        centre = rgb(178, 178, 172);
        noise = 0.02f;
        break;
    }
    const uint64_t salt = 10 + static_cast<uint64_t>(L.style);
    composite(s, img, [&](int x, int y, float inner, Rgbf) {
      return scale(mix(edge, centre, inner), 1.0f + noise * grain(sc, x, y, salt));
    });
  }
  const float sh_off = 1.6f / sc.px;  // building shadows towards south-east
  for (const Shape& sh : sc.shadows) {
    if (!in_strip(sh, sh_off)) continue;
    fill(s, sh, sh_off, sh_off);
    composite(s, img, [&](int, int, float, Rgbf d) { return scale(d, 0.55f); });
  }
  for (const Shape& sh : sc.buildings) {
    if (!in_strip(sh)) continue;
    fill(s, sh);
    composite(s, img, [&](int x, int y, float outline, Rgbf) {
      Rgbf c = sh.colour;
      if (sh.gable) {
        const float side = (x + 0.5f - sh.centre.x) * sh.ridge_n.x + (y + 0.5f - sh.centre.y) * sh.ridge_n.y;
        c = scale(c, side < 0.0f ? 1.1f : 0.86f);
      }
      c = scale(c, 1.0f + 0.03f * grain(sc, x, y, 3));
      return mix(c, scale(sh.colour, 0.55f), outline);
    });
  }
  // trees: shadows first, then the crowns
  for (const TreeItem& t : sc.trees) {
    const float ox = t.x + 0.45f * t.r, oy = t.y + 0.45f * t.r;
    const int ya = std::max(y0, static_cast<int>(oy - t.r - 1)), yb = std::min(y0 + rows - 1, static_cast<int>(oy + t.r + 1));
    if (ya > yb) continue;
    const int xa = std::max(0, static_cast<int>(ox - t.r - 1)), xb = std::min(W - 1, static_cast<int>(ox + t.r + 1));
    for (int y = ya; y <= yb; ++y)
      for (int x = xa; x <= xb; ++x) {
        const float d = std::hypot(x + 0.5f - ox, y + 0.5f - oy);
        const float a = std::clamp(t.r - d + 0.5f, 0.0f, 1.0f);
        if (a <= 0.0f) continue;
        uint8_t* p = img + (static_cast<size_t>(y - y0) * W + x) * 3;
        const float f = 1.0f - 0.42f * a;
        for (int k = 0; k < 3; ++k) p[k] = to_byte(p[k] * f);
      }
  }
  for (const TreeItem& t : sc.trees) {
    const int ya = std::max(y0, static_cast<int>(t.y - t.r - 1)), yb = std::min(y0 + rows - 1, static_cast<int>(t.y + t.r + 1));
    if (ya > yb) continue;
    const int xa = std::max(0, static_cast<int>(t.x - t.r - 1)), xb = std::min(W - 1, static_cast<int>(t.x + t.r + 1));
    for (int y = ya; y <= yb; ++y)
      for (int x = xa; x <= xb; ++x) {
        const float dx = x + 0.5f - t.x, dy = y + 0.5f - t.y;
        const float d = std::sqrt(dx * dx + dy * dy);
        const float a = std::clamp(t.r - d + 0.5f, 0.0f, 1.0f);
        if (a <= 0.0f) continue;
        const double xm = (x + 0.5) * sc.px, ym = (y + 0.5) * sc.px;
        const float leaf = static_cast<float>(sc.leaf.fbm(xm / 0.9, ym / 0.9, 2));
        const float light = 1.0f - 0.32f * (dx + dy) / (t.r * 1.4142f) - 0.12f * (d / t.r);
        const Rgbf c = scale(t.colour, light * (1.0f + 0.16f * leaf + 0.04f * grain(sc, x, y, 4)));
        uint8_t* p = img + (static_cast<size_t>(y - y0) * W + x) * 3;
        p[0] = to_byte(p[0] + (c.r - p[0]) * a);
        p[1] = to_byte(p[1] + (c.g - p[1]) * a);
        p[2] = to_byte(p[2] + (c.b - p[2]) * a);
      }
  }
}

Shape make_shape(const Polygon& poly, float inv_px) {
  Shape sh;
  auto conv = [&](const Ring& r) {
    std::vector<P2> out;
    out.reserve(r.size());
    for (Vec2 p : r) out.push_back({static_cast<float>(p.x * inv_px), static_cast<float>(p.y * inv_px)});
    return out;
  };
  sh.rings.push_back(conv(poly.outer));
  for (const Ring& h : poly.holes) sh.rings.push_back(conv(h));
  sh.x0 = sh.y0 = 1e30f;
  sh.x1 = sh.y1 = -1e30f;
  for (const P2& p : sh.rings[0]) {
    sh.x0 = std::min(sh.x0, p.x);
    sh.y0 = std::min(sh.y0, p.y);
    sh.x1 = std::max(sh.x1, p.x);
    sh.y1 = std::max(sh.y1, p.y);
  }
  return sh;
}

Scene build_scene(const World& w) {
  Scene sc;
  sc.W = w.spec.width;
  sc.H = w.spec.height;
  sc.px = static_cast<float>(w.spec.pixel_size);
  sc.seed = derive_seed(w.spec.seed, 100);
  sc.macro = GradientNoise(derive_seed(w.spec.seed, 101));
  sc.patch = GradientNoise(derive_seed(w.spec.seed, 102));
  sc.fine = GradientNoise(derive_seed(w.spec.seed, 103));
  sc.leaf = GradientNoise(derive_seed(w.spec.seed, 104));
  const float inv = 1.0f / sc.px;
  for (const PolyFeature& f : w.restricted) sc.restricted.push_back(make_shape(f.poly, inv));
  for (const PolyFeature& f : w.water) {
    Shape sh = make_shape(f.poly, inv);
    sh.stroke_hw = 3.0f * inv;
    sc.lakes.push_back(std::move(sh));
  }
  for (const PolyFeature& f : w.buildings) {
    Shape sh = make_shape(f.poly, inv);
    sc.shadows.push_back(sh);
    sh.stroke_hw = std::max(0.35f * inv, 0.5f);
    sh.colour = hex(f.colour);
    sh.gable = f.gable;
    sh.ridge_n = {static_cast<float>(-f.ridge_dir.y), static_cast<float>(f.ridge_dir.x)};
    sh.centre = {static_cast<float>(f.centre.x * inv), static_cast<float>(f.centre.y * inv)};
    sc.buildings.push_back(std::move(sh));
  }
  const LineStyle order[] = {LineStyle::River, LineStyle::Stream, LineStyle::Path, LineStyle::Track,
                             LineStyle::Road, LineStyle::TrailBridge, LineStyle::RoadBridge};
  for (LineStyle st : order) {
    // one layer per (style, half width)
    std::vector<const LineFeature*> feats;
    for (const auto* list : {&w.rivers, &w.trails, &w.roads})
      for (const LineFeature& f : *list)
        if (f.style == st) feats.push_back(&f);
    std::vector<double> widths;
    for (const LineFeature* f : feats)
      if (std::find(widths.begin(), widths.end(), f->half_width) == widths.end()) widths.push_back(f->half_width);
    std::sort(widths.begin(), widths.end());
    for (double hw : widths) {
      StrokeLayer L;
      L.style = st;
      L.hw = static_cast<float>(hw * inv);
      const double inner = st == LineStyle::River ? hw - 1.2
                           : st == LineStyle::Stream ? hw - 0.5
                           : (st == LineStyle::TrailBridge || st == LineStyle::RoadBridge) ? hw - 0.4
                                                                                          : hw * 0.65;
      L.hwi = static_cast<float>(std::max(0.0, inner) * inv);
      for (const LineFeature* f : feats) {
        if (f->half_width != hw) continue;
        for (size_t i = 1; i < f->pts.size(); ++i)
          L.segs.push_back({static_cast<float>(f->pts[i - 1].x * inv), static_cast<float>(f->pts[i - 1].y * inv),
                            static_cast<float>(f->pts[i].x * inv), static_cast<float>(f->pts[i].y * inv)});
      }
      sc.lines.push_back(std::move(L));
    }
  }
  for (const TreeFeature& t : w.trees)
    sc.trees.push_back({static_cast<float>(t.p.x * inv), static_cast<float>(t.p.y * inv),
                        static_cast<float>(t.radius * inv), hex(t.colour)});
  return sc;
}

int progress_cb(double done, const char*, void* data) {
  auto* st = static_cast<std::pair<const Logger*, int>*>(data);
  const int pct = static_cast<int>(done * 100.0);
  if (pct >= st->second + 25) {
    st->second = pct - pct % 25;
    (*st->first)("overviews " + std::to_string(st->second) + "%");
  }
  return TRUE;
}

}  // namespace

GeoRef make_georef(const MapSpec& spec) {
  constexpr double a = 6378137.0, f = 1.0 / 298.257223563;
  const double e2 = f * (2.0 - f);
  const double phi = spec.lat * kPi / 180.0;
  const double s2 = std::sin(phi) * std::sin(phi);
  const double M = a * (1.0 - e2) / std::pow(1.0 - e2 * s2, 1.5);
  const double N = a / std::sqrt(1.0 - e2 * s2);
  GeoRef g;
  g.dlat = spec.pixel_size / M * 180.0 / kPi;
  g.dlon = spec.pixel_size / (N * std::cos(phi)) * 180.0 / kPi;
  g.lon0 = spec.lon - 0.5 * spec.width * g.dlon;
  g.lat0 = spec.lat + 0.5 * spec.height * g.dlat;
  return g;
}

std::string write_geotiff(const World& world, const GeoRef& geo, const std::string& path, const RasterOptions& opt,
                          const Logger& log) {
  const Scene sc = build_scene(world);
  GDALDriver* drv = GetGDALDriverManager()->GetDriverByName("GTiff");
  if (!drv) return "GDAL GTiff driver not available";
  CPLStringList co;
  co.SetNameValue("TILED", "YES");
  co.SetNameValue("BLOCKXSIZE", "256");
  co.SetNameValue("BLOCKYSIZE", "256");
  co.SetNameValue("COMPRESS", "DEFLATE");
  co.SetNameValue("PREDICTOR", "2");
  co.SetNameValue("BIGTIFF", "IF_SAFER");
  co.SetNameValue("PHOTOMETRIC", "RGB");
  co.SetNameValue("INTERLEAVE", "PIXEL");
  // a fixed number of compression threads, so that the file layout does not depend on the machine
  co.SetNameValue("NUM_THREADS", "2");
  VSIUnlink(path.c_str());
  CPLErrorReset();
  GDALDataset* ds = drv->Create(path.c_str(), sc.W, sc.H, 3, GDT_Byte, co.List());
  if (!ds) return "cannot create " + path + ": " + CPLGetLastErrorMsg();
  double gt[6] = {geo.lon0, geo.dlon, 0.0, geo.lat0, 0.0, -geo.dlat};
  ds->SetGeoTransform(gt);
  OGRSpatialReference srs;
  srs.importFromEPSG(4326);
  srs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  ds->SetSpatialRef(&srs);
  ds->GetRasterBand(1)->SetColorInterpretation(GCI_RedBand);
  ds->GetRasterBand(2)->SetColorInterpretation(GCI_GreenBand);
  ds->GetRasterBand(3)->SetColorInterpretation(GCI_BlueBand);
  ds->SetMetadataItem("TIFFTAG_SOFTWARE", "offroad-mapgen");

  const int strips = (sc.H + kStripRows - 1) / kStripRows;
  const int nthreads = std::max(1, opt.threads);
  const int window = 2 * nthreads;  // strips rendered ahead of the writer
  std::mutex mu;
  std::condition_variable cv;
  std::vector<std::vector<uint8_t>> slots(strips);
  std::vector<char> ready(strips, 0);
  int next = 0, written = 0;
  bool failed = false;
  auto worker = [&] {
    Scratch scratch(sc.W);
    for (;;) {
      int s;
      {
        std::unique_lock lk(mu);
        cv.wait(lk, [&] { return failed || next >= strips || next < written + window; });
        if (failed || next >= strips) return;
        s = next++;
      }
      const int y0 = s * kStripRows, rows = std::min(kStripRows, sc.H - y0);
      std::vector<uint8_t> buf(static_cast<size_t>(sc.W) * rows * 3);
      render_strip(sc, y0, rows, buf.data(), scratch);
      {
        std::lock_guard lk(mu);
        slots[s] = std::move(buf);
        ready[s] = 1;
      }
      cv.notify_all();
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < nthreads; ++t) pool.emplace_back(worker);
  std::string err;
  int last_pct = -1;
  double wait_s = 0.0, write_s = 0.0;
  for (int s = 0; s < strips; ++s) {
    std::vector<uint8_t> buf;
    const auto tw0 = std::chrono::steady_clock::now();
    {
      std::unique_lock lk(mu);
      cv.wait(lk, [&] { return ready[s] != 0; });
      buf = std::move(slots[s]);
    }
    const auto tw1 = std::chrono::steady_clock::now();
    wait_s += std::chrono::duration<double>(tw1 - tw0).count();
    const int y0 = s * kStripRows, rows = std::min(kStripRows, sc.H - y0);
    if (err.empty() &&
        ds->RasterIO(GF_Write, 0, y0, sc.W, rows, buf.data(), sc.W, rows, GDT_Byte, 3, nullptr, 3, 3 * sc.W, 1,
                     nullptr) != CE_None)
      err = std::string("writing ") + path + " failed: " + CPLGetLastErrorMsg();
    // compress the finished tile row now, while the workers render the next strips
    if (err.empty()) {
      CPLErrorReset();
      ds->FlushCache(false);
      if (CPLGetLastErrorType() == CE_Failure) err = std::string("writing ") + path + " failed: " + CPLGetLastErrorMsg();
    }
    write_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - tw1).count();
    {
      std::lock_guard lk(mu);
      ++written;
      if (!err.empty()) failed = true;
    }
    cv.notify_all();
    const int pct = (s + 1) * 100 / strips;
    if (pct / 10 != last_pct / 10 && strips > 4) {
      log("raster " + std::to_string(pct) + "% (" + std::to_string(s + 1) + "/" + std::to_string(strips) + " strips)");
      last_pct = pct;
    }
    if (failed) {
      // let the remaining strips be skipped by the workers
      std::lock_guard lk(mu);
      std::fill(ready.begin(), ready.end(), 1);
      break;
    }
  }
  for (auto& t : pool) t.join();
  {
    const auto tf = std::chrono::steady_clock::now();
    ds->FlushCache();
    write_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - tf).count();
  }
  log("raster written (writer waited " + std::to_string(wait_s).substr(0, 5) + " s for rendering, spent " +
      std::to_string(write_s).substr(0, 5) + " s compressing/writing)");
  if (err.empty() && opt.overviews) {
    std::vector<int> levels;
    for (int l = 2; l <= 32; l *= 2)
      if (std::min(sc.W, sc.H) / l >= 64) levels.push_back(l);
    if (!levels.empty()) {
      ds->FlushCache();
      std::pair<const Logger*, int> st{&log, 0};
      if (ds->BuildOverviews("AVERAGE", static_cast<int>(levels.size()), levels.data(), 0, nullptr, progress_cb, &st) !=
          CE_None)
        err = std::string("building overviews failed: ") + CPLGetLastErrorMsg();
    }
  }
  GDALClose(ds);
  if (err.empty() && CPLGetLastErrorType() == CE_Failure) err = std::string("GDAL: ") + CPLGetLastErrorMsg();
  return err;
}

}  // namespace offroad::mapgen
