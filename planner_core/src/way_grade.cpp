#include "offroad/map/way_grade.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

namespace offroad::map {

namespace {

using geo::XY;

/// The line in planning metres with the arc length at each vertex.
struct Measured {
    std::vector<XY> pts;
    std::vector<double> s;
};

Measured measure(const std::vector<XY>& line, const geo::GridSpec& grid) {
    Measured m;
    for (const auto& p : line) {
        const XY q = grid.grid_to_planning(p.x, p.y);
        m.s.push_back(m.pts.empty()
                          ? 0.0
                          : m.s.back() + std::hypot(q.x - m.pts.back().x, q.y - m.pts.back().y));
        m.pts.push_back(q);
    }
    return m;
}

/// Where arc length s (clamped to the line) lies: segment j-1..j at parameter t.
struct Loc {
    std::size_t j;
    double t;
};
Loc locate(const Measured& m, double s) {
    s = std::clamp(s, 0.0, m.s.back());
    const auto it = std::upper_bound(m.s.begin(), m.s.end(), s);
    const std::size_t j =
        std::min<std::size_t>(std::max<std::ptrdiff_t>(it - m.s.begin(), 1), m.s.size() - 1);
    const double len = m.s[j] - m.s[j - 1];
    return {j, len > 0.0 ? (s - m.s[j - 1]) / len : 0.0};
}
XY lerp(const std::vector<XY>& pts, const Loc& l) {
    const XY& a = pts[l.j - 1];
    const XY& b = pts[l.j];
    return {a.x + l.t * (b.x - a.x), a.y + l.t * (b.y - a.y)};
}

/// The point at arc length s, planning metres.
XY at_length(const Measured& m, double s) {
    return lerp(m.pts, locate(m, s));
}

/// The sub-line between arc lengths a < b, in grid coordinates (the same parameters on the grid
/// line as in metres).
std::vector<XY> piece(const Measured& m, const std::vector<XY>& line, double a, double b) {
    std::vector<XY> out{lerp(line, locate(m, a))};
    for (std::size_t i = 0; i < m.s.size(); ++i)
        if (m.s[i] > a && m.s[i] < b) out.push_back(line[i]);
    out.push_back(lerp(line, locate(m, b)));
    return out;
}

double window_m(double total_m, const terrain::Terrain& dem, const WayGradeParams& params) {
    return std::min(total_m, std::max(params.min_window_m, params.window_pixels * dem.pixel_m()));
}

}  // namespace

std::vector<GradeSample> sustained_grades(const std::vector<XY>& line, const geo::GridSpec& grid,
                                          const terrain::Terrain& dem,
                                          const WayGradeParams& params) {
    std::vector<GradeSample> out;
    if (line.size() < 2) return out;
    const Measured m = measure(line, grid);
    const double total = m.s.back();
    if (!(total > 0.0)) return out;
    const double window = window_m(total, dem, params);
    const double step = std::max(0.5, dem.pixel_m() / 2.0);
    const int n = std::max(1, static_cast<int>(std::ceil(total / step)));
    for (int i = 0; i <= n; ++i) {
        const double s = total * i / n;
        // The window, shifted inside the line at its ends.
        const double a = std::clamp(s - window / 2.0, 0.0, total - window);
        const auto za = dem.elevation_m(at_length(m, a));
        const auto zb = dem.elevation_m(at_length(m, a + window));
        if (!za || !zb) continue;
        out.push_back({s, std::abs(*zb - *za) / window});
    }
    return out;
}

GradeSplit split_by_grade(const std::vector<XY>& line, const geo::GridSpec& grid,
                          const terrain::Terrain& dem, double max_slope_deg,
                          const WayGradeParams& params) {
    GradeSplit split;
    if (line.size() < 2) return split;
    const Measured m = measure(line, grid);
    const double total = m.s.back();
    // Too short to sustain a grade: a junction's connector on a hillside measures the hillside.
    const auto grades = total >= params.min_window_m ? sustained_grades(line, grid, dem, params)
                                                     : std::vector<GradeSample>{};
    const double limit = std::tan(max_slope_deg * std::numbers::pi / 180.0);
    const double window = window_m(total, dem, params);
    std::optional<std::pair<double, double>> open;
    double gentle_from = 0.0;  // arc length where the current gentle stretch began
    const auto flush = [&] {
        if (!open) return;
        if (open->first > gentle_from)
            split.gentle.push_back(piece(m, line, gentle_from, open->first));
        split.steep.push_back(piece(m, line, open->first, open->second));
        gentle_from = open->second;
        open.reset();
    };
    for (const auto& g : grades) {
        if (!(g.grade > limit)) continue;
        const double a = std::clamp(g.s_m - window / 2.0, 0.0, total - window);
        const double b = a + window;
        if (open && a <= open->second) {
            open->second = std::max(open->second, b);
        } else {
            flush();
            open = std::make_pair(a, b);
        }
    }
    flush();
    if (split.steep.empty())
        split.gentle.push_back(line);
    else if (gentle_from < total)
        split.gentle.push_back(piece(m, line, gentle_from, total));
    return split;
}

std::vector<std::vector<XY>> steep_pieces(const std::vector<XY>& line, const geo::GridSpec& grid,
                                          const terrain::Terrain& dem, double max_slope_deg,
                                          const WayGradeParams& params) {
    return split_by_grade(line, grid, dem, max_slope_deg, params).steep;
}

}  // namespace offroad::map
