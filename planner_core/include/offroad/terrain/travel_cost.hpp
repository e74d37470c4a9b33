#pragma once
// TravelCost: what every stage of the planner minimises — travel time by the vehicle profile
// (ground speed x grade factor along the direction of travel), or plain length.

#include <array>
#include <string_view>

#include "offroad/geo/frame.hpp"
#include "offroad/map/classes.hpp"
#include "offroad/terrain/profile.hpp"
#include "offroad/terrain/terrain.hpp"

namespace offroad::terrain {

enum class Objective { time, length };
std::string_view to_string(Objective o);

/// Cost of travel, in seconds for the time objective and in metres for the length objective.
/// The length objective keeps the old rule: a metre on the network costs 1, a metre off the
/// network offroad_factor. Under both objectives a class the profile gives 0 km/h (and every
/// blocked class) is impassable: infinite cost. Cheap to copy; holds a non-owning pointer to the
/// terrain (may be null).
class TravelCost {
  public:
    TravelCost(const VehicleProfile& profile, Objective objective, const Terrain* terrain,
               double offroad_factor = 1.5);

    Objective objective() const { return objective_; }
    /// Cost of one metre on a cell of this class on level ground (infinity when impassable):
    /// time: 3.6 / speed_kmh seconds; length: 1 on trail/road, max(1, offroad_factor) off-road.
    double per_m(map::CellClass c) const { return per_m_[static_cast<std::size_t>(c)]; }
    /// Cost of a straight step from a to b (planning metres) over ground of class c, including
    /// the grade factor from the terrain's elevations at a and b (time objective with terrain):
    /// per_m(c) x |ab| / grade_factor((z_b - z_a) / |ab|), |ab| the horizontal length; no grade
    /// where a or b has no elevation. 0 for a zero-length step, infinity on an impassable class.
    double step(map::CellClass c, geo::XY a_m, geo::XY b_m) const;
    /// The one step pricer, which step(), the grid searches (their cells' costs and centre
    /// elevations), straightening, segment_cost, Hybrid A*'s cost model (through step()) and the
    /// route report use: a straight step of horizontal length len_m from ground costing
    /// per_a_per_m (elevation za_m; NaN: unknown) to ground costing per_b_per_m (zb_m) costs half
    /// the length at each end's per-metre cost, divided by the profile's grade factor of the rise
    /// (zb_m - za_m) / len_m under the time objective with a terrain (no factor otherwise or when
    /// an elevation is NaN). Per-metre costs as per_m's (infinity: impassable), metres.
    double step_between(double per_a_per_m, double per_b_per_m, double len_m, double za_m,
                        double zb_m) const;
    /// A lower bound of the cost of one metre anywhere (for admissible heuristics).
    double min_per_m() const { return min_per_m_; }
    /// Whether every traversable off-road class costs the same per metre and no grade applies:
    /// then the shortest off-road path is also the cheapest, and JPS may be used. False when an
    /// off-road class is impassable for the profile, or under the time objective with terrain
    /// (unless grade.min_factor is 1, which makes the grade factor 1 everywhere).
    bool uniform_offroad() const { return uniform_offroad_; }
    const Terrain* terrain() const { return terrain_; }
    const VehicleProfile& profile() const { return profile_; }

  private:
    VehicleProfile profile_;
    Objective objective_;
    const Terrain* terrain_;
    double critical_grade_;  ///< profile_.critical_grade(), once (a tan per step otherwise)
    std::array<double, map::kCellClassCount> per_m_{};
    double min_per_m_ = 1.0;
    bool uniform_offroad_ = true;
};

}  // namespace offroad::terrain
