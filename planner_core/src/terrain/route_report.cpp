#include "offroad/terrain/route_report.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "offroad/terrain/travel_cost.hpp"

namespace offroad::terrain {

namespace {

using geo::XY;
using map::CellClass;

/// Points on a polyline at non-decreasing arc distances, found in one forward pass.
class PolylineWalker {
  public:
    explicit PolylineWalker(const std::vector<XY>& points) : pts_(points) {}

    /// The point at arc distance d (d no smaller than at the previous call).
    XY at(double d) {
        while (i_ + 1 < pts_.size()) {
            const XY& a = pts_[i_];
            const XY& b = pts_[i_ + 1];
            const double len = std::hypot(b.x - a.x, b.y - a.y);
            if (d <= start_ + len || i_ + 2 == pts_.size()) {
                const double t = len > 0.0 ? std::clamp((d - start_) / len, 0.0, 1.0) : 0.0;
                return {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
            }
            start_ += len;
            ++i_;
        }
        return pts_.back();
    }

  private:
    const std::vector<XY>& pts_;
    std::size_t i_ = 0;
    double start_ = 0.0;  ///< arc distance of pts_[i_]
};

/// The class of the map cell under a planning point; outside for points off the grid.
CellClass class_at(const map::IntermediateMap& map, XY p_m) {
    const XY g = map.grid().planning_to_grid(p_m.x, p_m.y);
    if (!(std::isfinite(g.x) && std::isfinite(g.y))) return CellClass::outside;
    const double c = std::floor(g.x);
    const double r = std::floor(g.y);
    if (c < 0.0 || r < 0.0 || c >= map.width() || r >= map.height()) return CellClass::outside;
    return map.at(static_cast<int>(c), static_cast<int>(r));
}

/// Sample distances: 0, step_m, 2 step_m, ... below the length, then the length itself.
std::vector<double> sample_distances(double length_m, double step_m) {
    std::vector<double> out;
    const double tolerance_m = 1e-9 * std::max(1.0, length_m);
    for (std::size_t k = 0;; ++k) {
        const double d = static_cast<double>(k) * step_m;
        if (d >= length_m - tolerance_m) break;
        out.push_back(d);
    }
    out.push_back(length_m);
    return out;
}

/// Adds the step from sample a to sample b (b's grade_pct is set here) to the report.
struct StepAccumulator {
    const VehicleProfile& profile;
    const TravelCost& pricer;  ///< the time objective's step pricer (with the report's terrain)
    RouteReport& report;
    std::array<double, map::kCellClassCount> by_class_m{};
    std::array<bool, map::kCellClassCount> seen{};

    void add(const ProfileSample& a, ProfileSample& b, CellClass mid_class) {
        const double len = b.distance_m - a.distance_m;
        if (!(len > 0.0)) return;
        double grade = 0.0;
        if (a.elevation_m && b.elevation_m) {
            const double dz = *b.elevation_m - *a.elevation_m;
            grade = dz / len;
            report.climb_m += std::max(dz, 0.0);
            report.descent_m += std::max(-dz, 0.0);
        }
        b.grade_pct = 100.0 * grade;
        report.max_grade_pct = std::max(report.max_grade_pct, std::abs(b.grade_pct));
        double v_kmh = profile.speed_kmh_of(mid_class);
        if (!(v_kmh > 0.0)) v_kmh = 1.0;  // impassable: counted at 1 km/h
        const double per = 3.6 / v_kmh;   // s/m on level ground
        constexpr double kUnknown = std::numeric_limits<double>::quiet_NaN();
        report.eta_s += pricer.step_between(per, per, len, a.elevation_m.value_or(kUnknown),
                                            b.elevation_m.value_or(kUnknown));
        const auto k = static_cast<std::size_t>(mid_class);
        by_class_m[k] += len;
        seen[k] = true;
    }

    void finish() {
        for (std::size_t k = 0; k < by_class_m.size(); ++k)
            if (seen[k])
                report.length_by_ground_m.emplace_back(
                    std::string(map::to_string(static_cast<CellClass>(k))), by_class_m[k]);
    }
};

ProfileSample make_sample(double d, XY p, const map::IntermediateMap& map, const Terrain* terrain,
                          RouteReport& report) {
    ProfileSample s;
    s.distance_m = d;
    s.position_m = p;
    s.cls = class_at(map, p);
    if (terrain != nullptr) {
        s.elevation_m = terrain->elevation_m(p);
        if (s.elevation_m && !std::isfinite(*s.elevation_m)) s.elevation_m.reset();
        if (s.elevation_m) report.has_elevation = true;
        if (const auto slope = terrain->slope_deg(p); slope && std::isfinite(*slope))
            report.max_slope_deg = std::max(report.max_slope_deg, *slope);
    }
    return s;
}

}  // namespace

RouteReport report_route(const route::Route& route, const map::IntermediateMap& map,
                         const Terrain* terrain, const VehicleProfile& profile, double step_m) {
    if (!(step_m > 0.0) || !std::isfinite(step_m))
        throw std::invalid_argument("report_route: step_m must be > 0");
    RouteReport report;
    const std::vector<XY> polyline = route.polyline_m();
    if (polyline.empty()) return report;
    const std::vector<double> distances =
        sample_distances(route::polyline_length(polyline), step_m);
    report.samples.reserve(distances.size());

    PolylineWalker walker(polyline);
    const TravelCost pricer(profile, Objective::time, terrain);
    StepAccumulator steps{profile, pricer, report, {}, {}};
    for (std::size_t k = 0; k < distances.size(); ++k) {
        CellClass mid_class = CellClass::free;
        if (k > 0) {
            const double mid_d = 0.5 * (distances[k - 1] + distances[k]);
            mid_class = class_at(map, walker.at(mid_d));
        }
        report.samples.push_back(
            make_sample(distances[k], walker.at(distances[k]), map, terrain, report));
        if (k > 0) steps.add(report.samples[k - 1], report.samples[k], mid_class);
    }
    steps.finish();
    return report;
}

std::vector<std::pair<std::string, double>> report_metrics(const RouteReport& report) {
    return {{"eta_s", report.eta_s},
            {"climb_m", report.climb_m},
            {"descent_m", report.descent_m},
            {"max_grade_pct", report.max_grade_pct},
            {"max_slope_deg", report.max_slope_deg}};
}

}  // namespace offroad::terrain
