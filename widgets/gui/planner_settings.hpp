#pragma once
// PlannerSettings: every planner and vehicle parameter the operator can set (the CLI's options),
// in user units (metres, degrees), with conversion to planner::PlannerParams and QSettings storage.

#include <optional>

#include <QString>

#include "offroad/kinematics/vehicle.hpp"
#include "offroad/planner/defaults.hpp"
#include "offroad/planner/planner.hpp"
#include "offroad/terrain/profile.hpp"
#include "offroad/terrain/travel_cost.hpp"

class QSettings;

namespace offroad::gui {

/// The app's defaults: planner::app_default_params() (the library's defaults with the app's one
/// deliberate difference, said there), in the units below.
const planner::PlannerParams& appDefaults();

struct PlannerSettings {
    kinematics::VehicleModel model = appDefaults().drivable_params.vehicle.model;
    double wheelbase_m = appDefaults().drivable_params.vehicle.wheelbase_m;
    double max_steer_deg = planner::steer_deg(appDefaults().drivable_params.vehicle.max_steer_rad);
    double min_radius_m = appDefaults().drivable_params.vehicle.min_radius_m;  ///< diff/skid only
    double width_m = appDefaults().drivable_params.vehicle.width_m;
    double margin_m = appDefaults().drivable_params.vehicle.margin_m;
    bool reverse = appDefaults().drivable_params.vehicle.reverse;
    std::optional<double> clearance_override_m;  ///< nullopt: width/2 + margin
    /// Preferred distance from obstacles where it costs at most comfort_detour_pct more length;
    /// 0 or <= the clearance: off (--comfort-clearance).
    double comfort_clearance_m = appDefaults().comfort_clearance_m;
    /// Length the comfort clearance may add, % (--comfort-detour x 100)
    double comfort_detour_pct = appDefaults().comfort_detour * 100.0;
    bool use_trails = appDefaults().use_trails;
    trails::TrailMethod trail_method = appDefaults().trail_method;
    planner::SearchMethod search = appDefaults().search;
    double offroad_cost_factor = appDefaults().offroad_cost_factor;
    double time_limit_s = appDefaults().time_limit_s;
    std::optional<double> cell_size_m;  ///< nullopt: planner::choose_cell_size for the clearance
    bool drivable = appDefaults().drivable;  ///< the drivable stage (Hybrid A*, fillets)
    bool smooth = appDefaults().drivable_params.smooth;  ///< smoothing between the Hybrid A* pieces
    double w_obstacle = appDefaults().drivable_params.smoother.w_obstacle;
    double w_curvature = appDefaults().drivable_params.smoother.w_curvature;
    double w_smooth = appDefaults().drivable_params.smoother.w_smooth;
    /// What every stage minimises (--objective): travel time by the profile, or length.
    terrain::Objective objective = appDefaults().objective;
    /// Speeds per ground class, the slope limit and the grade function (--profile); the slope
    /// limit also decides which cells of a DEM's map are too steep.
    terrain::VehicleProfile profile = appDefaults().profile;

    kinematics::Vehicle vehicle() const;
    double clearance_m() const;
    /// Minimum turning radius of the vehicle described, metres (0: turns on the spot).
    double min_turning_radius_m() const { return vehicle().min_turning_radius_m(); }
    planner::PlannerParams toParams() const;
    /// Empty when valid, else one line naming the bad parameter.
    QString validate() const;

    void save(QSettings& settings) const;
    static PlannerSettings load(const QSettings& settings);

    bool operator==(const PlannerSettings&) const = default;
};

QString toString(kinematics::VehicleModel m);
/// The profile as the JSON text of terrain::to_json / parse_profile (QSettings and projects).
QString profileJson(const terrain::VehicleProfile& profile);
/// The profile of that text; nullopt and *error (one line) when it does not parse.
std::optional<terrain::VehicleProfile> profileFromJson(const QString& json, const QString& what,
                                                       QString* error = nullptr);

}  // namespace offroad::gui
