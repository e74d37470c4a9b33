#pragma once
// AnalyticExpansion: Hybrid A*'s shot to the goal — the shortest Dubins or Reeds–Shepp curve
// (choosing by the search's reverse and switch costs), its collision check with the shot berth,
// and how often the search tries it (Nav2 Smac's AnalyticExpansion is the model).

#include <optional>

#include "offroad/hybrid/footprint_checker.hpp"
#include "offroad/hybrid/params.hpp"
#include "offroad/kinematics/curves.hpp"

namespace offroad::hybrid {

/// The berth an analytic curve must keep (metres; 0 = the clearance alone): with a proximity
/// preference (proximity_m > clearance_m) and a requested berth above the clearance,
/// min(proximity_m, berth_m) less 1e-6 m (so a curve exactly at the requested distance passes).
double shot_berth_m(const HybridParams& params, double clearance_m, double berth_m);

class AnalyticExpansion {
  public:
    /// Shots to `goal` at turning radius rho_m (> 0), Reeds–Shepp allowed when `reverse`,
    /// checked by `checker` (not owned) with the berth berth_m (see shot_berth_m).
    AnalyticExpansion(const HybridParams& params, const FootprintChecker& checker,
                      const kinematics::Pose2& goal, double rho_m, bool reverse, double berth_m);

    /// The curve a shot from `from` takes: the shortest Dubins curve for a forward-only vehicle;
    /// with reverse the shortest Reeds–Shepp curve, or the Dubins one when it costs no more by
    /// the search's own penalties (|length| x reverse_penalty backwards, plus
    /// direction_switch_penalty per change of direction): a driver does not back up to save a
    /// few metres.
    kinematics::Curve shortest(const kinematics::Pose2& from) const;
    /// Cost of a curve by those penalties (+infinity when invalid).
    double cost(const kinematics::Curve& c) const;
    /// Whether the curve is valid, clear (every sample) and keeps the berth.
    bool clear(const kinematics::Curve& c) const { return checker_.curve_free(c, berth_m_); }
    /// The shot from `from`: shortest(from) when it is clear, else nothing.
    std::optional<kinematics::Curve> shoot(const kinematics::Pose2& from) const;

    /// Schedule: after a shot from a state of heuristic h, the next one comes after
    /// max(1, min(analytic_every, floor(h / (analytic_expansion_ratio * rho)))) expansions.
    void schedule(double h);
    /// Counts one expansion; true when a shot is due (the caller then shoots and, when it
    /// fails, calls schedule()).
    bool due();

  private:
    const HybridParams& params_;
    const FootprintChecker& checker_;
    kinematics::Pose2 goal_;
    double rho_m_;
    bool reverse_;
    double berth_m_;
    double countdown_ = 1.0;
};

}  // namespace offroad::hybrid
