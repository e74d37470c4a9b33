#pragma once
// PlannerSettings: every planner and vehicle parameter the operator can set (the CLI's options),
// in user units (metres, degrees), with conversion to planner::PlannerParams and QSettings storage.

#include <optional>

#include <QString>

#include "offroad/kinematics/vehicle.hpp"
#include "offroad/planner/planner.hpp"

class QSettings;

namespace offroad::gui {

struct PlannerSettings {
    kinematics::VehicleModel model = kinematics::VehicleModel::bicycle;
    double wheelbase_m = 2.5;
    double max_steer_deg = 30.0;
    double min_radius_m = 0.0;  ///< diff/skid only
    double width_m = 1.8;
    double margin_m = 0.3;
    bool reverse = false;
    std::optional<double> clearance_override_m;  ///< nullopt: width/2 + margin
    /// Preferred distance from obstacles where it costs at most comfort_detour_pct more length;
    /// 0 or <= the clearance: off (--comfort-clearance).
    double comfort_clearance_m = 2.0;
    double comfort_detour_pct = 10.0;  ///< length the comfort clearance may add, % (--comfort-detour / 100)
    bool use_trails = true;
    trails::TrailMethod trail_method = trails::TrailMethod::graph;
    planner::SearchMethod search = planner::SearchMethod::jps;
    double offroad_cost_factor = 1.5;
    double time_limit_s = 10.0;
    std::optional<double> cell_size_m;  ///< nullopt: planner::choose_cell_size for the clearance
    bool drivable = true;               ///< Hybrid A* and smoothing (the GUI's default)
    bool smooth = true;
    double w_obstacle = 0.3;
    double w_curvature = 0.4;
    double w_smooth = 0.3;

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

}  // namespace offroad::gui
