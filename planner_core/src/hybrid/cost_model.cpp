#include "offroad/hybrid/cost_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace offroad::hybrid {

using kinematics::Pose2;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Arc length over chord length of an arc turning by dtheta (1 for a straight chord).
double arc_over_chord(double dtheta_rad) {
    const double half = 0.5 * std::abs(dtheta_rad);
    return half < 1e-9 ? 1.0 : half / std::sin(half);
}

/// Bit c set when class c occurs in the grid (every cell open ground when cls is empty).
unsigned classes_present(const local::LocalGrid& grid) {
    if (grid.cls.empty()) return 1u << static_cast<unsigned>(map::CellClass::free);
    std::array<bool, 256> seen{};
    for (const std::uint8_t c : grid.cls) seen[c] = true;
    unsigned mask = 0;
    for (int c = 0; c < map::kCellClassCount; ++c)
        if (seen[static_cast<std::size_t>(c)]) mask |= 1u << static_cast<unsigned>(c);
    return mask;
}

}  // namespace

CostModel::CostModel(const local::LocalGrid& grid, const terrain::TravelCost& cost,
                     NetworkPricing network)
    : grid_(grid), cost_(cost), network_as_open_(network == NetworkPricing::as_open) {
    const unsigned mask = classes_present(grid);
    double least = kInf;
    double first = -1.0;
    for (int c = 0; c < map::kCellClassCount; ++c) {
        const auto cc = static_cast<map::CellClass>(c);
        const double p = map::is_traversable(cc) ? cost.per_m(priced_class(cc)) : kInf;
        per_m_[static_cast<std::size_t>(c)] = p;
        per_m_f_[static_cast<std::size_t>(c)] = static_cast<float>(p);
        if ((mask & (1u << static_cast<unsigned>(c))) == 0 || !map::is_traversable(cc)) continue;
        if (!std::isfinite(p)) {
            uniform_ = false;  // an impassable ground class (speed 0) among passable ones
            continue;
        }
        least = std::min(least, p);
        if (first < 0.0)
            first = p;
        else if (p != first)
            uniform_ = false;
    }
    min_per_m_ = std::isfinite(least) ? std::max(least, cost.min_per_m()) : cost.min_per_m();
    if (cost.objective() == terrain::Objective::time && cost.terrain() != nullptr) uniform_ = false;
}

double CostModel::chord_cost(double ax, double ay, double bx, double by) const {
    const map::CellClass c = grid_.class_at(0.5 * (ax + bx), 0.5 * (ay + by));
    if (!map::is_traversable(c) || !std::isfinite(per_m_[static_cast<std::size_t>(c)])) return kInf;
    return cost_.step(priced_class(c), grid_.to_planning({ax, ay}), grid_.to_planning({bx, by}));
}

double CostModel::arc_cost(const Pose2& from, double kappa, double s_m) const {
    const double len = std::abs(s_m);
    if (len <= 0.0) return 0.0;
    const int n = std::max(1, static_cast<int>(std::ceil(len / (0.5 * grid_.cell_m) - 1e-9)));
    const double ratio = arc_over_chord(kappa * len / n);
    double total = 0.0;
    Pose2 a = from;
    for (int i = 1; i <= n; ++i) {
        const Pose2 b = kinematics::advance(from, kappa, s_m * i / n);
        total += chord_cost(a.x_m, a.y_m, b.x_m, b.y_m) * ratio;
        a = b;
    }
    return total;
}

double CostModel::path_cost(const std::vector<kinematics::PathPoint>& path) const {
    double total = 0.0;
    for (std::size_t k = 1; k < path.size(); ++k) {
        const auto& a = path[k - 1];
        const auto& b = path[k];
        if (a.x_m == b.x_m && a.y_m == b.y_m) continue;
        total += chord_cost(a.x_m, a.y_m, b.x_m, b.y_m) *
                 arc_over_chord(kinematics::wrap_angle(b.theta_rad - a.theta_rad));
    }
    return total;
}

double CostModel::polyline_cost(const std::vector<geo::XY>& pts) const {
    double total = 0.0;
    for (std::size_t k = 1; k < pts.size(); ++k) {
        const geo::XY a = pts[k - 1];
        const geo::XY b = pts[k];
        const double len = std::hypot(b.x - a.x, b.y - a.y);
        const int n = std::max(1, static_cast<int>(std::ceil(len / (0.5 * grid_.cell_m) - 1e-9)));
        for (int i = 0; i < n; ++i) {
            const double t0 = static_cast<double>(i) / n;
            const double t1 = static_cast<double>(i + 1) / n;
            total += chord_cost(a.x + t0 * (b.x - a.x), a.y + t0 * (b.y - a.y),
                                a.x + t1 * (b.x - a.x), a.y + t1 * (b.y - a.y));
        }
    }
    return total;
}

CostModel::CurveSums CostModel::curve_sums(const kinematics::Curve& c) const {
    CurveSums sums;
    bool first = true;
    kinematics::PathPoint prev;
    c.visit(0.5 * grid_.cell_m, [&](const kinematics::PathPoint& p) {
        if (!first) {
            const double ratio =
                arc_over_chord(kinematics::wrap_angle(p.theta_rad - prev.theta_rad));
            const double len = std::hypot(p.x_m - prev.x_m, p.y_m - prev.y_m) * ratio;
            const double k = chord_cost(prev.x_m, prev.y_m, p.x_m, p.y_m);
            if (std::isfinite(k)) {
                sums.cost += k * ratio;
                sums.costed_m += len;
            } else {
                sums.blocked_m += len;
            }
        }
        first = false;
        prev = p;
        return true;
    });
    return sums;
}

double CostModel::curve_cost(const kinematics::Curve& c) const {
    if (!c.valid) return kInf;
    const CurveSums s = curve_sums(c);
    return s.blocked_m > 0.0 ? kInf : s.cost;
}

double CostModel::curve_cost_ignoring_obstacles(const kinematics::Curve& c) const {
    if (!c.valid) return kInf;
    const CurveSums s = curve_sums(c);
    const double mean = s.costed_m > 0.0 ? s.cost / s.costed_m : min_per_m_;
    return s.cost + mean * s.blocked_m;
}

bool cost_applies(const local::LocalGrid& grid, const terrain::TravelCost* cost) {
    return cost != nullptr && !CostModel(grid, *cost, NetworkPricing::as_open).uniform();
}

}  // namespace offroad::hybrid
