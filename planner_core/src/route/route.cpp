#include "offroad/route/route.hpp"

#include <array>
#include <chrono>
#include <cmath>
#include <ctime>

namespace offroad::route {

std::string_view to_string(SegmentKind kind) {
    switch (kind) {
        case SegmentKind::trail:
            return "trail";
        case SegmentKind::offroad:
            return "offroad";
        case SegmentKind::hybrid_astar:
            return "hybrid_astar";
        case SegmentKind::smoothed:
            return "smoothed";
    }
    return "unknown";
}

double polyline_length(const std::vector<geo::XY>& points) {
    double total = 0.0;
    for (std::size_t i = 1; i < points.size(); ++i)
        total += std::hypot(points[i].x - points[i - 1].x, points[i].y - points[i - 1].y);
    return total;
}

double Segment::length_m() const {
    return polyline_length(points_m);
}

namespace {
/// Appends a segment's points; its first point is the join with the previous segment: kept once.
/// (A segment that does not start where the previous ended keeps all its points.)
void append_points(std::vector<geo::XY>& out, const Segment& segment) {
    for (std::size_t i = 0; i < segment.points_m.size(); ++i) {
        const geo::XY& p = segment.points_m[i];
        if (i == 0 && !out.empty() && out.back().x == p.x && out.back().y == p.y) continue;
        out.push_back(p);
    }
}
}  // namespace

double Route::length_m() const {
    double total_m = 0.0;
    for (const Segment& segment : segments) total_m += segment.length_m();
    return total_m;
}

std::vector<std::pair<SegmentKind, double>> Route::length_by_kind_m() const {
    std::array<double, kSegmentKindCount> sum_m{};
    std::array<bool, kSegmentKindCount> seen{};
    for (const Segment& segment : segments) {
        const auto k = static_cast<std::size_t>(segment.kind);
        if (k >= sum_m.size()) continue;  // not a declared kind
        sum_m[k] += segment.length_m();
        seen[k] = true;
    }
    std::vector<std::pair<SegmentKind, double>> out;
    for (std::size_t k = 0; k < sum_m.size(); ++k)
        if (seen[k]) out.emplace_back(static_cast<SegmentKind>(k), sum_m[k]);
    return out;
}

std::vector<std::vector<geo::XY>> Route::direction_runs_m() const {
    std::vector<std::vector<geo::XY>> runs;
    for (std::size_t i = 0; i < segments.size(); ++i) {
        if (i == 0 || segments[i].reverse != segments[i - 1].reverse) runs.emplace_back();
        append_points(runs.back(), segments[i]);
    }
    return runs;
}

int Route::cusps() const {
    int n = 0;
    for (std::size_t i = 1; i < segments.size(); ++i)
        n += segments[i].reverse != segments[i - 1].reverse ? 1 : 0;
    return n;
}

std::vector<geo::XY> Route::polyline_m() const {
    std::vector<geo::XY> out;
    std::size_t count = 0;
    for (const Segment& segment : segments) count += segment.points_m.size();
    out.reserve(count);
    for (const Segment& segment : segments) append_points(out, segment);
    return out;
}

std::string now_utc_iso8601() {
    const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    std::tm utc{};
    if (::gmtime_r(&now, &utc) == nullptr) return "1970-01-01T00:00:00Z";
    std::array<char, 32> text{};
    const std::size_t n = std::strftime(text.data(), text.size(), "%Y-%m-%dT%H:%M:%SZ", &utc);
    return std::string(text.data(), n);
}

}  // namespace offroad::route
