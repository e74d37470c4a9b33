#include "offroad/hybrid/analytic_expansion.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace offroad::hybrid {

using kinematics::Curve;
using kinematics::Pose2;

namespace {
/// Slack under the requested berth: a curve at exactly that distance passes the ">=" test.
constexpr double kBerthSlack_m = 1e-6;
}  // namespace

double shot_berth_m(const HybridParams& params, double clearance_m, double berth_m) {
    // With a proximity preference the analytic curve must also keep the berth the search is
    // asked for, as far as the two end poses allow (else it would hug what the search avoids).
    if (params.proximity_m > clearance_m && berth_m > clearance_m)
        return std::min(params.proximity_m, berth_m) - kBerthSlack_m;
    return 0.0;
}

AnalyticExpansion::AnalyticExpansion(const HybridParams& params, const FootprintChecker& checker,
                                     const Pose2& goal, double rho_m, bool reverse, double berth_m)
    : params_(params),
      checker_(checker),
      goal_(goal),
      rho_m_(rho_m),
      reverse_(reverse),
      berth_m_(berth_m) {}

double AnalyticExpansion::cost(const Curve& c) const {
    double total = 0.0;
    int last = 0;
    for (int k = 0; k < c.segment_count; ++k) {
        const double l = c.segments[static_cast<std::size_t>(k)].length_m;
        if (l == 0.0) continue;
        const int dir = l > 0.0 ? 1 : -1;
        total += std::abs(l) * (dir < 0 ? params_.reverse_penalty : 1.0);
        if (last != 0 && dir != last) total += params_.direction_switch_penalty;
        last = dir;
    }
    return c.valid ? total : std::numeric_limits<double>::infinity();
}

Curve AnalyticExpansion::shortest(const Pose2& from) const {
    if (!reverse_) return kinematics::dubins_shortest(from, goal_, rho_m_);
    const Curve rs = kinematics::reeds_shepp_shortest(from, goal_, rho_m_);
    const Curve db = kinematics::dubins_shortest(from, goal_, rho_m_);
    return cost(db) <= cost(rs) ? db : rs;
}

std::optional<Curve> AnalyticExpansion::shoot(const Pose2& from) const {
    Curve c = shortest(from);
    if (!clear(c)) return std::nullopt;
    return c;
}

void AnalyticExpansion::schedule(double h) {
    countdown_ =
        std::max(1.0, std::min(params_.analytic_every,
                               std::floor(h / (params_.analytic_expansion_ratio * rho_m_))));
}

bool AnalyticExpansion::due() {
    countdown_ -= 1.0;
    return countdown_ <= 0.0;
}

}  // namespace offroad::hybrid
