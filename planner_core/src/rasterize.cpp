#include "offroad/map/rasterize.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

namespace offroad::map {

using geo::XY;

CellWindow CellWindow::intersect(const CellWindow& o) const {
    CellWindow w{std::max(c0, o.c0), std::max(r0, o.r0), std::min(c1, o.c1), std::min(r1, o.r1)};
    if (w.empty()) return {};
    return w;
}

CellWindow CellWindow::unite(const CellWindow& o) const {
    if (empty()) return o;
    if (o.empty()) return *this;
    return {std::min(c0, o.c0), std::min(r0, o.r0), std::max(c1, o.c1), std::max(r1, o.r1)};
}

double signed_area(const std::vector<XY>& ring) {
    double a = 0.0;
    const std::size_t n = ring.size();
    for (std::size_t i = 0; i < n; ++i) {
        const XY& p = ring[i];
        const XY& q = ring[(i + 1) % n];
        a += p.x * q.y - q.x * p.y;
    }
    return 0.5 * a;
}

LineMiddle line_middle(const std::vector<XY>& line) {
    double total = 0.0;
    for (std::size_t i = 1; i < line.size(); ++i)
        total += std::hypot(line[i].x - line[i - 1].x, line[i].y - line[i - 1].y);
    double s = 0.0;
    for (std::size_t i = 1; i < line.size(); ++i) {
        const double len = std::hypot(line[i].x - line[i - 1].x, line[i].y - line[i - 1].y);
        if (s + len >= total / 2.0 && len > 0.0) {
            const double t = (total / 2.0 - s) / len;
            return {{line[i - 1].x + t * (line[i].x - line[i - 1].x),
                     line[i - 1].y + t * (line[i].y - line[i - 1].y)},
                    {(line[i].x - line[i - 1].x) / len, (line[i].y - line[i - 1].y) / len}};
        }
        s += len;
    }
    return {line.empty() ? XY{} : line.front(), {1.0, 0.0}};
}

int winding_number(const std::vector<XY>& ring, XY p) {
    int wn = 0;
    const std::size_t n = ring.size();
    for (std::size_t i = 0; i < n; ++i) {
        const XY& a = ring[i];
        const XY& b = ring[(i + 1) % n];
        const double is_left = (b.x - a.x) * (p.y - a.y) - (p.x - a.x) * (b.y - a.y);
        if (a.y <= p.y) {
            if (b.y > p.y && is_left > 0) ++wn;
        } else {
            if (b.y <= p.y && is_left < 0) --wn;
        }
    }
    return wn;
}

namespace {

struct Edge {
    double vmin, vmax;  // half-open [vmin, vmax) in v
    double u_at_vmin;
    double dudv;
    int dir;   // +1 when the edge runs towards increasing v
    int ring;  // index of its ring: 0 outer, > 0 holes
};

/// Cell column range [begin, end) whose centres c+0.5 lie in [lo, hi], clipped to the window.
inline bool centre_range(double lo, double hi, const CellWindow& w, int& begin, int& end) {
    if (!(lo <= hi)) return false;
    const double b = std::ceil(lo - 0.5);
    const double e = std::floor(hi - 0.5) + 1.0;
    begin = static_cast<int>(std::max<double>(b, w.c0));
    end = static_cast<int>(std::min<double>(e, w.c1));
    return begin < end;
}

}  // namespace

void fill_polygon(const std::vector<std::vector<XY>>& rings, const CellWindow& window,
                  const SpanSink& sink) {
    if (window.empty() || rings.empty() || rings.front().size() < 3) return;
    // Inside = winding number of the outer ring != 0 and of every hole == 0. Each ring keeps its
    // own winding count, so orientation does not matter and overlapping or self-crossing holes
    // still cut out exactly what they cover.
    std::vector<Edge> edges;
    double vmin_all = std::numeric_limits<double>::max();
    double vmax_all = std::numeric_limits<double>::lowest();
    for (std::size_t k = 0; k < rings.size(); ++k) {
        const auto& ring = rings[k];
        if (ring.size() < 3) continue;
        const std::size_t n = ring.size();
        for (std::size_t i = 0; i < n; ++i) {
            const XY& a = ring[i];
            const XY& b = ring[(i + 1) % n];
            if (a.y == b.y) continue;
            const int dir = b.y > a.y ? 1 : -1;
            const XY& lo = a.y < b.y ? a : b;
            const XY& hi = a.y < b.y ? b : a;
            edges.push_back(
                {lo.y, hi.y, lo.x, (hi.x - lo.x) / (hi.y - lo.y), dir, static_cast<int>(k)});
            vmin_all = std::min(vmin_all, lo.y);
            vmax_all = std::max(vmax_all, hi.y);
        }
    }
    if (edges.empty()) return;
    std::sort(edges.begin(), edges.end(),
              [](const Edge& x, const Edge& y) { return x.vmin < y.vmin; });
    // Rows whose centre lies in [vmin_all, vmax_all).
    const int r_begin = std::max(window.r0, static_cast<int>(std::ceil(vmin_all - 0.5)));
    const int r_end = std::min(window.r1, static_cast<int>(std::ceil(vmax_all - 0.5)));
    struct Crossing {
        double u;
        int dir;
        int ring;
        bool operator<(const Crossing& o) const { return u < o.u; }
    };
    std::vector<const Edge*> active;
    std::vector<Crossing> crossings;
    std::vector<int> winding(rings.size(), 0);
    std::size_t next = 0;
    for (int r = r_begin; r < r_end; ++r) {
        const double yc = r + 0.5;
        while (next < edges.size() && edges[next].vmin <= yc) active.push_back(&edges[next++]);
        active.erase(std::remove_if(active.begin(), active.end(),
                                    [yc](const Edge* e) { return e->vmax <= yc; }),
                     active.end());
        crossings.clear();
        for (const Edge* e : active)
            crossings.push_back({e->u_at_vmin + (yc - e->vmin) * e->dudv, e->dir, e->ring});
        if (crossings.size() < 2) continue;
        std::sort(crossings.begin(), crossings.end());
        std::fill(winding.begin(), winding.end(), 0);
        int holes_inside = 0;
        bool in_span = false;
        double span_lo = 0.0;
        for (const Crossing& x : crossings) {
            int& w = winding[static_cast<std::size_t>(x.ring)];
            const bool was_nonzero = w != 0;
            w += x.dir;
            if (x.ring > 0 && was_nonzero != (w != 0)) holes_inside += w != 0 ? 1 : -1;
            const bool inside = winding[0] != 0 && holes_inside == 0;
            if (inside && !in_span) {
                span_lo = x.u;
                in_span = true;
            } else if (!inside && in_span) {
                // Centres c+0.5 in [lo, hi): begin = ceil(lo-0.5), end = ceil(hi-0.5).
                const int b =
                    static_cast<int>(std::max<double>(std::ceil(span_lo - 0.5), window.c0));
                const int e = static_cast<int>(std::min<double>(std::ceil(x.u - 0.5), window.c1));
                if (b < e) sink(r, b, e);
                in_span = false;
            }
        }
    }
}

void fill_capsule(XY a, XY b, double radius, const CellWindow& window, const SpanSink& sink) {
    if (window.empty() || !(radius >= 0.0)) return;
    const double r2 = radius * radius;
    const double dx = b.x - a.x;
    const double dy = b.y - a.y;
    const double len2 = dx * dx + dy * dy;
    const double len = std::sqrt(len2);
    const double vlo = std::min(a.y, b.y) - radius;
    const double vhi = std::max(a.y, b.y) + radius;
    const int r_begin = std::max(window.r0, static_cast<int>(std::ceil(vlo - 0.5)));
    const int r_end = std::min(window.r1, static_cast<int>(std::floor(vhi - 0.5)) + 1);
    constexpr double kInf = std::numeric_limits<double>::infinity();
    for (int r = r_begin; r < r_end; ++r) {
        const double y = r + 0.5;
        double lo = kInf;
        double hi = -kInf;
        auto disk = [&](const XY& p) {
            const double ey = y - p.y;
            const double rem = r2 - ey * ey;
            if (rem < 0.0) return;
            const double h = std::sqrt(rem);
            lo = std::min(lo, p.x - h);
            hi = std::max(hi, p.x + h);
        };
        disk(a);
        disk(b);
        if (len2 > 0.0) {
            // Rectangle part: 0 <= (u-a.x)dx + (y-a.y)dy <= len2 and |(u-a.x)dy - (y-a.y)dx| <=
            // r*len.
            double ilo = -kInf;
            double ihi = kInf;
            auto constrain = [&](double k, double m, double cmin, double cmax) {
                // cmin <= k*u + m <= cmax
                if (k == 0.0) {
                    if (m < cmin || m > cmax) {
                        ilo = kInf;
                        ihi = -kInf;
                    }
                    return;
                }
                double u1 = (cmin - m) / k;
                double u2 = (cmax - m) / k;
                if (u1 > u2) std::swap(u1, u2);
                ilo = std::max(ilo, u1);
                ihi = std::min(ihi, u2);
            };
            const double ey = y - a.y;
            constrain(dx, -a.x * dx + ey * dy, 0.0, len2);
            constrain(dy, -a.x * dy - ey * dx, -radius * len, radius * len);
            if (ilo <= ihi) {
                lo = std::min(lo, ilo);
                hi = std::max(hi, ihi);
            }
        }
        int cb = 0;
        int ce = 0;
        if (centre_range(lo, hi, window, cb, ce)) sink(r, cb, ce);
    }
}

void fill_supercover(XY a, XY b, const CellWindow& window, const SpanSink& sink) {
    if (window.empty()) return;
    constexpr double kEps = 1e-9;
    if (a.y > b.y) std::swap(a, b);
    const int r_first = static_cast<int>(std::floor(a.y - kEps));
    const int r_last = static_cast<int>(std::floor(b.y + kEps));
    const int r_begin = std::max(window.r0, r_first);
    const int r_end = std::min(window.r1 - 1, r_last);
    const double dy = b.y - a.y;
    for (int r = r_begin; r <= r_end; ++r) {
        double u_lo;
        double u_hi;
        if (dy <= kEps) {
            u_lo = std::min(a.x, b.x);
            u_hi = std::max(a.x, b.x);
        } else {
            const double t0 = std::clamp((r - a.y) / dy, 0.0, 1.0);
            const double t1 = std::clamp((r + 1 - a.y) / dy, 0.0, 1.0);
            const double x0 = a.x + (b.x - a.x) * t0;
            const double x1 = a.x + (b.x - a.x) * t1;
            u_lo = std::min(x0, x1);
            u_hi = std::max(x0, x1);
        }
        const int cb = std::max(window.c0, static_cast<int>(std::floor(u_lo - kEps)));
        const int ce = std::min(window.c1, static_cast<int>(std::floor(u_hi + kEps)) + 1);
        if (cb < ce) sink(r, cb, ce);
    }
}

void fill_polygon_inside(const std::vector<std::vector<XY>>& rings, const CellWindow& window,
                         const SpanSink& sink) {
    if (window.empty()) return;
    // The cells the outline touches, sorted by (row, column).
    std::vector<std::pair<int, int>> outline;
    for (const auto& ring : rings)
        for (std::size_t i = 0; i < ring.size(); ++i)
            fill_supercover(ring[i], ring[(i + 1) % ring.size()], window, [&](int r, int b, int e) {
                for (int c = b; c < e; ++c) outline.emplace_back(r, c);
            });
    std::sort(outline.begin(), outline.end());
    outline.erase(std::unique(outline.begin(), outline.end()), outline.end());
    fill_polygon(rings, window, [&](int r, int b, int e) {
        auto it = std::lower_bound(outline.begin(), outline.end(), std::pair{r, b});
        int c = b;
        for (; it != outline.end() && it->first == r && it->second < e; ++it) {
            if (c < it->second) sink(r, c, it->second);
            c = it->second + 1;
        }
        if (c < e) sink(r, c, e);
    });
}

}  // namespace offroad::map
