#include "gui/planner_settings.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <numbers>

#include <QSettings>

namespace offroad::gui {

const planner::PlannerParams& appDefaults() {
    return planner::app_default_params();
}

kinematics::Vehicle PlannerSettings::vehicle() const {
    kinematics::Vehicle v;
    v.model = model;
    v.wheelbase_m = wheelbase_m;
    v.max_steer_rad = max_steer_deg * std::numbers::pi / 180.0;
    v.min_radius_m = min_radius_m;
    v.width_m = width_m;
    v.margin_m = margin_m;
    v.reverse = reverse;
    return v;
}

double PlannerSettings::clearance_m() const {
    return clearance_override_m.value_or(vehicle().clearance_m());
}

planner::PlannerParams PlannerSettings::toParams() const {
    planner::PlannerParams p = appDefaults();  // what the settings below do not hold
    p.clearance_m = clearance_m();
    p.comfort_clearance_m = comfort_clearance_m;
    p.comfort_detour = comfort_detour_pct / 100.0;
    p.use_trails = use_trails;
    p.trail_method = trail_method;
    p.search = search;
    p.offroad_cost_factor = offroad_cost_factor;
    p.time_limit_s = time_limit_s;
    p.drivable = drivable;
    p.drivable_params.vehicle = vehicle();
    p.drivable_params.smooth = smooth;
    p.drivable_params.smoother.w_obstacle = w_obstacle;
    p.drivable_params.smoother.w_curvature = w_curvature;
    p.drivable_params.smoother.w_smooth = w_smooth;
    p.objective = objective;
    p.profile = profile;
    return p;
}

QString PlannerSettings::validate() const {
    if (!(wheelbase_m > 0.0)) return QObject::tr("Wheelbase must be positive metres");
    if (!(max_steer_deg > 0.0 && max_steer_deg < 89.0))
        return QObject::tr("Maximum steering angle must be in (0, 89) degrees");
    if (!(min_radius_m >= 0.0)) return QObject::tr("Minimum radius must be zero or more metres");
    if (!(width_m > 0.0)) return QObject::tr("Vehicle width must be positive metres");
    if (!(margin_m >= 0.0)) return QObject::tr("Margin must be zero or more metres");
    if (clearance_override_m && !(*clearance_override_m >= 0.0))
        return QObject::tr("Clearance must be zero or more metres");
    if (!(comfort_clearance_m >= 0.0))
        return QObject::tr("Comfort clearance must be zero or more metres");
    if (!(comfort_detour_pct >= 0.0))
        return QObject::tr("Comfort detour must be zero or more per cent");
    if (!(offroad_cost_factor >= 1.0)) return QObject::tr("Off-road cost must be 1 or more");
    if (!(time_limit_s > 0.0)) return QObject::tr("Time limit must be positive seconds");
    if (cell_size_m && !(*cell_size_m > 0.0))
        return QObject::tr("Cell size must be positive metres");
    if (!(w_obstacle >= 0.0 && w_curvature >= 0.0 && w_smooth >= 0.0))
        return QObject::tr("Smoothing weights must be zero or more");
    if (!(profile.max_slope_deg > 0.0 && profile.max_slope_deg < 90.0))
        return QObject::tr("Slope limit must be in (0, 90) degrees");
    for (const double v : profile.speed_kmh)
        if (!(v >= 0.0 && std::isfinite(v)))
            return QObject::tr("Speeds must be zero (impassable) or more km/h");
    // The ground and way classes (speed_kmh; a ford's speed alone goes nowhere).
    if (std::none_of(profile.speed_kmh.begin(), profile.speed_kmh.end(),
                     [](double v) { return v > 0.0; }))
        return QObject::tr("At least one ground class needs a speed above 0 km/h");
    return {};
}

QString toString(kinematics::VehicleModel m) {
    switch (m) {
        case kinematics::VehicleModel::bicycle:
            return QStringLiteral("bicycle");
        case kinematics::VehicleModel::differential:
            return QStringLiteral("diff");
        case kinematics::VehicleModel::skid:
            return QStringLiteral("skid");
    }
    return QStringLiteral("bicycle");
}

QString profileJson(const terrain::VehicleProfile& profile) {
    return QString::fromStdString(terrain::to_json(profile));
}

std::optional<terrain::VehicleProfile> profileFromJson(const QString& json, const QString& what,
                                                       QString* error) {
    try {
        return terrain::parse_profile(json.toStdString(), what.toStdString());
    } catch (const std::exception& e) {
        if (error) *error = QString::fromUtf8(e.what()).section('\n', 0, 0);
        return std::nullopt;
    }
}

void PlannerSettings::save(QSettings& s) const {
    s.beginGroup(QStringLiteral("planner"));
    s.setValue("vehicle", toString(model));
    s.setValue("wheelbase_m", wheelbase_m);
    s.setValue("max_steer_deg", max_steer_deg);
    s.setValue("min_radius_m", min_radius_m);
    s.setValue("width_m", width_m);
    s.setValue("margin_m", margin_m);
    s.setValue("reverse", reverse);
    s.setValue("clearance_m", clearance_override_m ? *clearance_override_m : -1.0);
    s.setValue("comfort_clearance_m", comfort_clearance_m);
    s.setValue("comfort_detour_pct", comfort_detour_pct);
    s.setValue("use_trails", use_trails);
    s.setValue("trail_method", QString::fromUtf8(planner::trail_method_name(trail_method)));
    s.setValue("search", QString::fromUtf8(planner::to_string(search)));
    s.setValue("offroad_cost", offroad_cost_factor);
    s.setValue("time_limit_s", time_limit_s);
    s.setValue("cell_size_m", cell_size_m ? *cell_size_m : 0.0);
    s.setValue("drivable", drivable);
    s.setValue("smooth", smooth);
    s.setValue("w_obstacle", w_obstacle);
    s.setValue("w_curvature", w_curvature);
    s.setValue("w_smooth", w_smooth);
    s.setValue("objective", QString::fromUtf8(terrain::to_string(objective)));
    s.setValue("profile", profileJson(profile));
    s.endGroup();
}

PlannerSettings PlannerSettings::load(const QSettings& s) {
    PlannerSettings p;
    const QString g = QStringLiteral("planner/");
    auto num = [&](const char* key, double fallback) {
        bool ok = false;
        const double v = s.value(g + key, fallback).toDouble(&ok);
        return ok && std::isfinite(v) ? v : fallback;
    };
    const QString veh = s.value(g + "vehicle", toString(p.model)).toString();
    p.model = veh == "diff"   ? kinematics::VehicleModel::differential
              : veh == "skid" ? kinematics::VehicleModel::skid
                              : kinematics::VehicleModel::bicycle;
    p.wheelbase_m = num("wheelbase_m", p.wheelbase_m);
    p.max_steer_deg = num("max_steer_deg", p.max_steer_deg);
    p.min_radius_m = num("min_radius_m", p.min_radius_m);
    p.width_m = num("width_m", p.width_m);
    p.margin_m = num("margin_m", p.margin_m);
    p.reverse = s.value(g + "reverse", p.reverse).toBool();
    const double c = num("clearance_m", -1.0);
    if (c >= 0.0) p.clearance_override_m = c;
    p.comfort_clearance_m = num("comfort_clearance_m", p.comfort_clearance_m);
    p.comfort_detour_pct = num("comfort_detour_pct", p.comfort_detour_pct);
    p.use_trails = s.value(g + "use_trails", p.use_trails).toBool();
    p.trail_method =
        s.value(g + "trail_method", QString::fromUtf8(planner::trail_method_name(p.trail_method)))
                    .toString() == "wavefront"
            ? trails::TrailMethod::wavefront
            : trails::TrailMethod::graph;
    p.search =
        s.value(g + "search", QString::fromUtf8(planner::to_string(p.search))).toString() == "astar"
            ? planner::SearchMethod::astar
            : planner::SearchMethod::jps;
    p.offroad_cost_factor = num("offroad_cost", p.offroad_cost_factor);
    p.time_limit_s = num("time_limit_s", p.time_limit_s);
    const double cs = num("cell_size_m", 0.0);
    if (cs > 0.0) p.cell_size_m = cs;
    p.drivable = s.value(g + "drivable", p.drivable).toBool();
    p.smooth = s.value(g + "smooth", p.smooth).toBool();
    p.w_obstacle = num("w_obstacle", p.w_obstacle);
    p.w_curvature = num("w_curvature", p.w_curvature);
    p.w_smooth = num("w_smooth", p.w_smooth);
    p.objective = s.value(g + "objective").toString() == "length" ? terrain::Objective::length
                                                                  : terrain::Objective::time;
    if (const QString json = s.value(g + "profile").toString(); !json.isEmpty())
        if (const auto profile = profileFromJson(json, QStringLiteral("settings profile")))
            p.profile = *profile;
    if (!p.validate().isEmpty()) return PlannerSettings{};
    return p;
}

}  // namespace offroad::gui
