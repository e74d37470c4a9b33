#include "plan_command.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include <nlohmann/json.hpp>

#include "map_options.hpp"
#include "offroad/common/error.hpp"
#include "offroad/common/stats.hpp"
#include "offroad/map/crossings.hpp"
#include "offroad/planner/defaults.hpp"
#include "offroad/planner/planner.hpp"
#include "offroad/route/export.hpp"
#include "offroad/route/pairs_csv.hpp"

namespace offroad::cli {

using common::InputError;
using route::PairRow;
using route::parse_endpoint;

namespace {

const planner::PlannerParams& defaults() {
    return planner::default_params();
}
const kinematics::Vehicle& default_vehicle() {
    return defaults().drivable_params.vehicle;
}

/// What `plan` was asked for; every default is the library's (planner::default_params()).
struct PlanOptions {
    MapOptions map;
    std::string start;
    std::string goal;
    std::string pairs;
    std::string out_dir;
    bool no_trails = !defaults().use_trails;
    std::string search = std::string(planner::to_string(defaults().search));
    std::string trail_method = std::string(planner::trail_method_name(defaults().trail_method));
    double time_limit_s = defaults().time_limit_s;
    double offroad_cost = defaults().offroad_cost_factor;
    double comfort_m = defaults().comfort_clearance_m;
    double comfort_detour = defaults().comfort_detour;
    std::optional<double> clearance_override;
    std::string vehicle = std::string(kinematics::to_string(default_vehicle().model));
    double wheelbase_m = default_vehicle().wheelbase_m;
    double max_steer_deg = planner::steer_deg(default_vehicle().max_steer_rad);
    double min_radius_m = default_vehicle().min_radius_m;
    double width_m = default_vehicle().width_m;
    double margin_m = default_vehicle().margin_m;
    bool reverse = default_vehicle().reverse;
    bool drivable = defaults().drivable;
    bool global_only = false;
    bool smooth = defaults().drivable_params.smooth;
    bool presmooth = defaults().drivable_params.presmooth;
    double w_obstacle = defaults().drivable_params.smoother.w_obstacle;
    double w_curvature = defaults().drivable_params.smoother.w_curvature;
    double w_smooth = defaults().drivable_params.smoother.w_smooth;
    std::string objective = std::string(terrain::to_string(defaults().objective));
    bool grade_in_search = defaults().grade_in_searches;
    bool exact_legs = defaults().exact_legs;
    std::string out;
    std::string gpx;
    bool json = false;
};

/// The pose of an endpoint; throws InputError (exit 2) when it does not project or lies outside
/// the raster's extent, naming the pose and the extent in lon/lat.
planner::Pose to_pose(const geo::PlanningFrame& frame, const route::Endpoint& e,
                      const std::string& what) {
    char pose[96];
    std::snprintf(pose, sizeof pose, "%s %.7f,%.7f", what.c_str(), e.lon_deg, e.lat_deg);
    const auto p = frame.wgs84_to_planning(e.lon_deg, e.lat_deg);
    if (!p) throw InputError(std::string(pose) + " cannot be projected to the planning CRS");
    const geo::GridSpec& g = frame.grid();
    const geo::XY uv = g.planning_to_grid(p->x, p->y);
    if (!(uv.x >= 0.0 && uv.y >= 0.0 && uv.x < g.width && uv.y < g.height)) {
        const auto nw = frame.planning_to_wgs84(g.origin_x, g.origin_y);
        const auto se = frame.planning_to_wgs84(g.origin_x + g.width * g.cell_size_m,
                                                g.origin_y - g.height * g.cell_size_m);
        char extent[160] = "";
        if (nw && se)
            std::snprintf(extent, sizeof extent, " (the map spans lon %.5f..%.5f, lat %.5f..%.5f)",
                          std::min(nw->x, se->x), std::max(nw->x, se->x), std::min(nw->y, se->y),
                          std::max(nw->y, se->y));
        throw InputError(std::string(pose) + " is outside the map" + extent);
    }
    return {*p, e.bearing_deg};
}

/// Every row's start and goal as poses: the whole input is checked before anything is planned.
std::vector<std::pair<planner::Pose, planner::Pose>> to_poses(const geo::PlanningFrame& frame,
                                                              const std::vector<PairRow>& rows,
                                                              bool batch) {
    std::vector<std::pair<planner::Pose, planner::Pose>> poses;
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const std::string pair = batch ? " of pair " + std::to_string(i + 1) : "";
        poses.emplace_back(to_pose(frame, rows[i].start, "start" + pair),
                           to_pose(frame, rows[i].goal, "goal" + pair));
    }
    return poses;
}

/// The route report's figures (PlanResult::report) as JSON members of j.
void report_json(nlohmann::ordered_json& j, const terrain::RouteReport& report) {
    j["eta_s"] = report.eta_s;
    nlohmann::ordered_json by_ground = nlohmann::ordered_json::object();
    for (const auto& [ground, m] : report.length_by_ground_m) by_ground[ground] = m;
    j["length_by_ground_m"] = by_ground;
    j["has_elevation"] = report.has_elevation;
    j["climb_m"] = report.climb_m;
    j["descent_m"] = report.descent_m;
    j["max_grade_pct"] = report.max_grade_pct;
    j["max_slope_deg"] = report.max_slope_deg;
}

/// "12 min 30 s", "1 h 05 min", "45 s".
std::string format_duration(double seconds) {
    const long s = std::lround(std::max(0.0, seconds));
    char text[48];
    const long minutes = (s + 30) / 60;  // hours and minutes, rounded to the minute
    if (s >= 3600)
        std::snprintf(text, sizeof text, "%ld h %02ld min", minutes / 60, minutes % 60);
    else if (s >= 60)
        std::snprintf(text, sizeof text, "%ld min %ld s", s / 60, s % 60);
    else
        std::snprintf(text, sizeof text, "%ld s", s);
    return text;
}

/// The passage that made a query unreachable (PlanResult::narrowest_passage), or null.
nlohmann::ordered_json passage_json(const planner::PlanResult& r, const geo::PlanningFrame& frame) {
    if (!r.narrowest_passage) return nullptr;
    const auto& p = *r.narrowest_passage;
    nlohmann::ordered_json j;
    j["kind"] = p.kind;
    if (const auto ll = frame.planning_to_wgs84(p.position_m.x, p.position_m.y)) {
        j["lon"] = ll->x;
        j["lat"] = ll->y;
    }
    j["width_m"] = p.width_m;
    j["need_m"] = p.need_m;
    return j;
}

/// The crossings the route uses (map::route_crossings): kind, lon, lat, metres from the start.
nlohmann::ordered_json crossings_json(const planner::PlanResult& r,
                                      const map::MapBuilder& builder) {
    nlohmann::ordered_json out = nlohmann::ordered_json::array();
    if (!r.ok()) return out;
    for (const auto& c : map::route_crossings(builder, r.route.polyline_m())) {
        nlohmann::ordered_json j;
        j["kind"] = c.kind;
        if (const auto ll = builder.frame().planning_to_wgs84(c.position_m.x, c.position_m.y)) {
            j["lon"] = ll->x;
            j["lat"] = ll->y;
        }
        j["along_m"] = c.along_m;
        out.push_back(j);
    }
    return out;
}

nlohmann::ordered_json result_json(const planner::PlanResult& r, const map::MapBuilder& builder,
                                   double map_build_s) {
    const geo::PlanningFrame& frame = builder.frame();
    nlohmann::ordered_json j;
    j["ok"] = r.ok();
    j["status"] = std::string(planner::to_string(r.status));
    j["error"] = r.ok() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(r.error);
    j["narrowest_passage"] = passage_json(r, frame);
    j["length_m"] = r.ok() ? r.route.length_m() : 0.0;
    nlohmann::ordered_json by_kind = nlohmann::ordered_json::object();
    for (const auto& [kind, m] : r.route.length_by_kind_m())
        by_kind[std::string(route::to_string(kind))] = m;
    j["length_by_kind_m"] = by_kind;
    j["used_trails"] = r.used_trails;
    j["ground_replanned"] = r.ground_replanned;
    j["grid_length_m"] = r.grid_length_m;
    nlohmann::ordered_json t;
    t["map_build"] = map_build_s;
    for (const auto& [stage, s] : r.times.stages()) t[stage] = s;
    j["times_s"] = t;
    j["expanded"] = r.expanded;
    j["csd"] = r.metrics.csd;
    j["mod_m"] = r.metrics.mod_m;
    j["max_abs_curvature"] = r.metrics.max_abs_curvature;
    j["cusps"] = r.metrics.cusps;
    j["hybrid_astar"] = {{"pieces", r.drivable.pieces},
                         {"solved", r.drivable.hybrid_pieces},
                         {"length_m", r.drivable.hybrid_length_m},
                         {"regrowths", r.drivable.regrowths},
                         {"extensions", r.drivable.extensions},
                         {"fillets", r.drivable.fillets},
                         {"slice_cells", r.drivable.slice_cells}};
    j["segments"] = r.route.segments.size();
    j["crossings"] = crossings_json(r, builder);
    report_json(j, r.report);
    return j;
}

/// Appends the entries of `more` whose key `to` does not have yet.
template <typename V>
void add_missing(std::vector<std::pair<std::string, V>>& to,
                 const std::vector<std::pair<std::string, V>>& more) {
    for (const auto& [key, value] : more) {
        const bool present =
            std::any_of(to.begin(), to.end(), [&key](const auto& kv) { return kv.first == key; });
        if (!present) to.emplace_back(key, value);
    }
}

/// What the exported files say of the route: ends, parameters, metrics and the route report
/// (eta_s, climb, ... as metrics, metres per ground class), elevations from the DEM when given.
route::RouteInfo route_info(const planner::PlannerParams& params, const route::Endpoint& s,
                            const route::Endpoint& g, const planner::PlanResult& r,
                            const LoadedMap& m) {
    route::RouteInfo info;
    info.start = s;
    info.goal = g;
    info.parameters = planner::export_parameters(params, m.builder->map().cell_size_m());
    info.metrics = planner::export_metrics(r);
    add_missing(info.metrics, terrain::report_metrics(r.report));
    add_missing(info.parameters,
                {{"objective", std::string(terrain::to_string(params.objective))},
                 {"profile", params.profile.name},
                 {"max_slope_deg", planner::format_default(m.profile.max_slope_deg)},
                 {"dem", m.terrain ? m.terrain->source() : std::string()},
                 {"landcover", m.landcover ? m.landcover->source() : std::string()}});
    const auto& dp = params.drivable_params;
    add_missing(info.parameters, {{"smooth", dp.smooth ? "true" : "false"},
                                  {"presmooth", dp.presmooth ? "true" : "false"},
                                  {"w_obstacle", planner::format_default(dp.smoother.w_obstacle)},
                                  {"w_curvature", planner::format_default(dp.smoother.w_curvature)},
                                  {"w_smooth", planner::format_default(dp.smoother.w_smooth)}});
    info.length_by_ground_m = r.report.length_by_ground_m;
    if (m.terrain) {
        info.elevation_m = [terrain = m.terrain](geo::XY p) { return terrain->elevation_m(p); };
        info.densify_step_m =
            1.0;  // elevations every metre: the ETA can be recomputed from the file
    }
    info.generator = "offroad-plan " OFFROAD_VERSION;
    return info;
}

/// The smoother's weights λo, λk, λs of --w-obstacle, --w-curvature, --w-smooth (each finite and
/// zero or more; throws InputError naming the first bad one).
void set_smoother_weights(const PlanOptions& o, smoothing::SmootherParams& smoother) {
    for (const auto& [name, value] :
         {std::pair{"--w-obstacle", o.w_obstacle}, std::pair{"--w-curvature", o.w_curvature},
          std::pair{"--w-smooth", o.w_smooth}})
        if (!(value >= 0.0 && std::isfinite(value)))
            throw InputError(std::string(name) + " " + planner::format_default(value) +
                             ": expected a finite weight of zero or more");
    smoother.w_obstacle = o.w_obstacle;
    smoother.w_curvature = o.w_curvature;
    smoother.w_smooth = o.w_smooth;
}

/// The planner's parameters for these options; throws InputError naming the first bad option.
planner::PlannerParams to_params(const PlanOptions& o) {
    planner::PlannerParams params;
    params.use_trails = !o.no_trails;
    auto& veh = params.drivable_params.vehicle;
    if (o.vehicle == "bicycle")
        veh.model = kinematics::VehicleModel::bicycle;
    else if (o.vehicle == "diff")
        veh.model = kinematics::VehicleModel::differential;
    else if (o.vehicle == "skid")
        veh.model = kinematics::VehicleModel::skid;
    else
        throw InputError("--vehicle " + o.vehicle + ": expected bicycle, diff or skid");
    if (!(o.wheelbase_m > 0.0)) throw InputError("--wheelbase must be positive metres");
    if (!(o.max_steer_deg > 0.0 && o.max_steer_deg < 89.0))
        throw InputError("--max-steer must be in (0, 89) degrees");
    if (!(o.min_radius_m >= 0.0)) throw InputError("--min-radius must be zero or more metres");
    if (!(o.width_m > 0.0)) throw InputError("--width must be positive metres");
    if (!(o.margin_m >= 0.0)) throw InputError("--margin must be zero or more metres");
    veh.wheelbase_m = o.wheelbase_m;
    veh.max_steer_rad = o.max_steer_deg * M_PI / 180.0;
    veh.min_radius_m = o.min_radius_m;
    veh.width_m = o.width_m;
    veh.margin_m = o.margin_m;
    veh.reverse = o.reverse;
    params.clearance_m = o.clearance_override.value_or(veh.clearance_m());
    params.drivable = o.drivable && !o.global_only;
    params.time_limit_s = o.time_limit_s;
    params.drivable_params.smooth = o.smooth;
    params.drivable_params.presmooth = o.presmooth;
    set_smoother_weights(o, params.drivable_params.smoother);
    params.offroad_cost_factor = o.offroad_cost;
    params.comfort_clearance_m = o.comfort_m;
    params.comfort_detour = o.comfort_detour;
    if (!(o.comfort_detour >= 0.0))
        throw InputError("--comfort-detour must be a fraction of zero or more");
    if (!(o.comfort_m >= 0.0)) throw InputError("--comfort-clearance must be zero or more metres");
    if (!(o.offroad_cost >= 1.0)) throw InputError("--offroad-cost must be 1 or more");
    if (!(params.clearance_m >= 0.0)) throw InputError("--clearance must be zero or more metres");
    if (!(o.time_limit_s > 0.0)) throw InputError("--time-limit must be positive seconds");
    if (o.search == "jps")
        params.search = planner::SearchMethod::jps;
    else if (o.search == "astar")
        params.search = planner::SearchMethod::astar;
    else
        throw InputError("--search " + o.search + ": expected jps or astar");
    if (o.trail_method == "graph")
        params.trail_method = trails::TrailMethod::graph;
    else if (o.trail_method == "wavefront")
        params.trail_method = trails::TrailMethod::wavefront;
    else
        throw InputError("--trail-method " + o.trail_method + ": expected graph or wavefront");
    if (o.objective == "time")
        params.objective = terrain::Objective::time;
    else if (o.objective == "length")
        params.objective = terrain::Objective::length;
    else
        throw InputError("--objective " + o.objective + ": expected time or length");
    params.grade_in_searches = o.grade_in_search;
    params.exact_legs = o.exact_legs;
    return params;
}

/// The pairs to plan: the --pairs file's rows (its --out-dir created), or --start/--goal.
std::vector<PairRow> input_rows(const PlanOptions& o) {
    const bool batch = !o.pairs.empty();
    if (batch == (!o.start.empty() || !o.goal.empty()))
        throw InputError(batch ? "--pairs cannot be combined with --start/--goal"
                               : "--start and --goal are required (or --pairs FILE.csv)");
    if (!batch && (o.start.empty() || o.goal.empty()))
        throw InputError("--start and --goal are both required");
    std::vector<PairRow> rows;
    if (batch) {
        rows = route::read_pairs_file(o.pairs);
        if (!o.out_dir.empty()) {
            std::error_code ec;
            std::filesystem::create_directories(o.out_dir, ec);
            if (ec)
                throw InputError(o.out_dir + ": cannot create directory (" + ec.message() + ")");
        }
    } else {
        rows.push_back({parse_endpoint(o.start, "start"), parse_endpoint(o.goal, "goal")});
    }
    return rows;
}

/// The text report's ETA, climb and ground lines.
void print_report(const planner::PlannerParams& params, const terrain::RouteReport& report) {
    std::printf("ETA %s", format_duration(report.eta_s).c_str());
    if (report.has_elevation)
        std::printf(", climb %.0f m, descent %.0f m, max grade %.0f %%, max slope %.1f deg",
                    report.climb_m, report.descent_m, report.max_grade_pct, report.max_slope_deg);
    else
        std::printf(" (no DEM: no climb or grade)");
    std::printf(" (%s, objective %s)\n", params.profile.name.c_str(),
                std::string(terrain::to_string(params.objective)).c_str());
    std::printf("ground   ");
    bool first = true;
    for (const auto& [ground, m] : report.length_by_ground_m) {
        std::printf("%s %s %.1f m", first ? "" : ",", ground.c_str(), m);
        first = false;
    }
    std::printf("\n");
}

/// The text report of one route found (without --json).
void print_route(const PlanOptions& o, const LoadedMap& m, const planner::PlannerParams& params,
                 const planner::PlanResult& r, double map_build_s) {
    std::printf("grid      %s\n", m.cell.reason.c_str());
    std::printf("route     %.1f m in %zu segments (", r.route.length_m(), r.route.segments.size());
    bool first = true;
    for (const auto& [kind, len] : r.route.length_by_kind_m()) {
        std::printf("%s%s %.1f m", first ? "" : ", ", std::string(route::to_string(kind)).c_str(),
                    len);
        first = false;
    }
    std::printf(")\n");
    const double rho = params.drivable_params.vehicle.min_turning_radius_m();
    char limit[48] = "none: turns on the spot";
    if (rho > 0.0) std::snprintf(limit, sizeof limit, "1/rho_min %.3f 1/m", 1.0 / rho);
    std::printf(
        "quality   max |curvature| %.3f 1/m at 1 m steps (vehicle: %s), CSD %.3f 1/m, "
        "min obstacle distance %.2f m",
        r.metrics.max_abs_curvature, limit, r.metrics.csd, r.metrics.mod_m);
    if (r.metrics.cusps > 0) std::printf(", %d stops to change direction", r.metrics.cusps);
    std::printf("%s\n", params.drivable ? "" : " (global route only)");
    print_report(params, r.report);
    std::printf("times (s)  map_build %.3f", map_build_s);
    for (const auto& [stage, s] : r.times.stages()) std::printf("  %s %.3f", stage.c_str(), s);
    std::printf("\nexpanded  %zu\npeak RSS  %.1f MB\n", r.expanded, common::peak_rss_mb());
    if (!o.out.empty()) std::printf("wrote     %s\n", o.out.c_str());
    if (!o.gpx.empty()) std::printf("wrote     %s\n", o.gpx.c_str());
}

/// One batch line (JSON) of pair i, and its GeoJSON in --out-dir when found.
void report_batch_pair(const PlanOptions& o, const LoadedMap& m, std::size_t i,
                       const planner::PlanResult& r, const route::RouteInfo& info,
                       double map_build_s) {
    if (r.ok() && !o.out_dir.empty()) {
        char name[48];
        std::snprintf(name, sizeof name, "route_%03zu.geojson", i);
        route::write_geojson(r.route, m.builder->frame(), info,
                             (std::filesystem::path(o.out_dir) / name).string());
    }
    auto j = result_json(r, *m.builder, i == 0 ? map_build_s : 0.0);
    nlohmann::ordered_json line;
    line["index"] = i;
    for (auto& [k, v] : j.items()) line[k] = v;
    line["peak_rss_mb"] = common::peak_rss_mb();
    std::cout << line.dump() << std::endl;
}

/// The report of a single --start/--goal query: its files, then JSON or text.
void report_single(const PlanOptions& o, const LoadedMap& m, const planner::PlannerParams& params,
                   const planner::PlanResult& r, const route::RouteInfo& info, double map_build_s) {
    const auto& frame = m.builder->frame();
    if (r.ok()) {
        if (!o.out.empty()) route::write_geojson(r.route, frame, info, o.out);
        if (!o.gpx.empty()) route::write_gpx(r.route, frame, info, o.gpx);
    }
    auto j = result_json(r, *m.builder, map_build_s);
    j["peak_rss_mb"] = common::peak_rss_mb();
    j["cell_size_m"] = m.builder->map().cell_size_m();
    if (o.json) {
        std::cout << j.dump(2) << "\n";
    } else if (r.ok()) {
        print_route(o, m, params, r, map_build_s);
    }
}

/// A batch builds the planner's structures (grids, cost fields, trail network) once before its
/// first pair, so each pair's times are its query's alone: one line on stderr says how long that
/// took, by stage, and the bytes the structures hold.
void report_preparation(planner::Planner& planner, const planner::PlannerParams& params) {
    common::StageTimes times;
    const common::Stopwatch clock;
    planner.prepare(params, &times);
    std::string stages;
    for (const auto& [stage, s] : times.stages()) {
        if (s < 0.005) continue;
        char buf[64];
        std::snprintf(buf, sizeof buf, "%s%s %.2f s", stages.empty() ? "" : ", ", stage.c_str(), s);
        stages += buf;
    }
    std::fprintf(
        stderr,
        "offroad-plan: prepared the map for planning in %.2f s (%s); %.0f MB of structures\n",
        clock.elapsed_s(), stages.empty() ? "nothing to build" : stages.c_str(),
        static_cast<double>(planner.memory_bytes()) / 1e6);
}

int run_plan(const PlanOptions& o) {
    planner::PlannerParams params = to_params(o);
    const std::vector<PairRow> rows = input_rows(o);
    const bool batch = !o.pairs.empty();
    MapOptions map_options = o.map;
    map_options.clearance_m = params.clearance_m;
    LoadedMap m = load_map(map_options);
    params.profile = m.profile;
    for (const auto& w : m.diagnostics.warnings)
        std::cerr << "offroad-plan: warning: " << w << "\n";
    const double map_build_s = m.times.total_s();
    planner::Planner planner(*m.builder);
    const auto& frame = m.builder->frame();
    const auto poses = to_poses(frame, rows, batch);
    if (batch) report_preparation(planner, params);
    int failures = 0;
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const planner::PlanResult r = planner.plan(poses[i].first, poses[i].second, params);
        if (!r.ok()) ++failures;
        const auto info = route_info(params, rows[i].start, rows[i].goal, r, m);
        if (batch) {
            report_batch_pair(o, m, i, r, info, map_build_s);
            continue;
        }
        report_single(o, m, params, r, info, map_build_s);
        if (!r.ok()) std::cerr << "offroad-plan: no route: " << r.error << "\n";
    }
    return failures == 0 ? 0 : 3;
}

}  // namespace

void register_plan_command(CLI::App& app, int& exit_code) {
    auto opt = std::make_shared<PlanOptions>();
    const auto dflt = [](double v) { return " (default " + planner::format_default(v) + ")"; };
    const auto& veh = default_vehicle();
    CLI::App* sub = app.add_subcommand("plan", "Plan a route (or a batch of routes) on a map");
    opt->map.add_to(*sub);
    sub->add_option("--start", opt->start,
                    "Start LON,LAT[,BEARING] (degrees; bearing clockwise from north)");
    sub->add_option("--goal", opt->goal, "Goal LON,LAT[,BEARING]");
    sub->add_option(
        "--pairs", opt->pairs,
        "Batch: CSV with header start_lon,start_lat,start_bearing,goal_lon,goal_lat,goal_bearing");
    sub->add_option("--out-dir", opt->out_dir,
                    "Batch: write DIR/route_NNN.geojson per routed pair");
    sub->add_flag("--no-trails", opt->no_trails, "Purely off-road: ignore the trail network");
    sub->add_option("--search", opt->search,
                    "Off-road search: jps or astar (default " + opt->search + ")");
    sub->add_option("--trail-method", opt->trail_method,
                    "Trail routing: graph or wavefront (default " + opt->trail_method + ")");
    sub->add_option("--clearance", opt->clearance_override,
                    "Required clearance from obstacles in metres (default: width/2 + margin = " +
                        planner::format_default(veh.clearance_m()) + ")");
    sub->add_option("--vehicle", opt->vehicle,
                    "Vehicle model: bicycle, diff or skid (default " + opt->vehicle + ")");
    sub->add_option("--wheelbase", opt->wheelbase_m,
                    "Bicycle wheelbase in metres" + dflt(opt->wheelbase_m));
    sub->add_option("--max-steer", opt->max_steer_deg,
                    "Bicycle maximum steering angle in degrees" + dflt(opt->max_steer_deg));
    sub->add_option("--min-radius", opt->min_radius_m,
                    "diff/skid minimum turning radius in metres (default " +
                        planner::format_default(opt->min_radius_m) +
                        (opt->min_radius_m == 0.0 ? ": on the spot)" : ")"));
    sub->add_option("--width", opt->width_m, "Vehicle width in metres" + dflt(opt->width_m));
    sub->add_option("--margin", opt->margin_m,
                    "Safety margin each side in metres" + dflt(opt->margin_m));
    sub->add_flag("--reverse", opt->reverse, "The vehicle may drive backwards (Reeds-Shepp)");
    sub->add_flag(
        "--drivable", opt->drivable,
        std::string(
            "Make the route kinematically feasible: corner detection, Hybrid A* on map slices, "
            "fillets") +
            (opt->drivable ? " (the default; kept for scripts)" : ""));
    sub->add_flag("--global-only", opt->global_only,
                  "Skip the drivable stage: export the global route (string-pulled grid path and "
                  "trails) as it is");
    sub->add_flag(
        "--smooth", opt->smooth,
        std::string(
            "Voronoi-field smoothing of the stretches between Hybrid A* pieces, kept only when "
            "verified") +
            (planner::app_default_params().drivable_params.smooth && !opt->smooth
                 ? " (the desktop app's default)"
                 : ""));
    sub->add_flag("--presmooth", opt->presmooth,
                  "Voronoi-field smoothing of the off-road stretches before corner detection");
    sub->add_option("--w-obstacle", opt->w_obstacle,
                    "Smoothing weight of the Voronoi-field obstacle term (lambda_o, paper 0.3)" +
                        dflt(opt->w_obstacle));
    sub->add_option(
        "--w-curvature", opt->w_curvature,
        "Smoothing weight of the curvature penalty (lambda_k, paper 0.4)" + dflt(opt->w_curvature));
    sub->add_option(
        "--w-smooth", opt->w_smooth,
        "Smoothing weight of the smoothness term (lambda_s, paper 0.3)" + dflt(opt->w_smooth));
    sub->add_option(
        "--time-limit", opt->time_limit_s,
        "Seconds shared by one query's searches and drivable stage, building the grids not "
        "counted" +
            dflt(opt->time_limit_s));
    sub->add_option("--offroad-cost", opt->offroad_cost,
                    "Cost of an off-road metre relative to a trail metre (default " +
                        planner::format_default(opt->offroad_cost) + "; 1 = shortest)");
    sub->add_option(
        "--comfort-clearance", opt->comfort_m,
        "Preferred distance from obstacles in metres where it costs at most --comfort-detour more "
        "length (default " +
            planner::format_default(opt->comfort_m) + "; 0 or <= the clearance: off)");
    sub->add_option("--comfort-detour", opt->comfort_detour,
                    "Length the comfort clearance may add, as a fraction of the shortest route" +
                        dflt(opt->comfort_detour));
    sub->add_flag("--grade-in-search,!--no-grade-in-search", opt->grade_in_search,
                  "With --dem and the time objective, whether the grade steers the searches "
                  "(default on; --no-grade-in-search: ground speed alone steers them and the "
                  "grade is only in the ETA)");
    sub->add_flag("--exact-legs", opt->exact_legs,
                  "Search off-road legs under a non-uniform cost exactly (optimal on the grid, "
                  "far slower: the reference for measuring the default search)");
    sub->add_option("--objective", opt->objective,
                    "What the route minimises: time (travel time by the --profile's speeds and "
                    "grade function) or length (trail metres + --offroad-cost x off-road metres) "
                    "(default " +
                        opt->objective + ")");
    sub->add_option("--out", opt->out, "Write the route as GeoJSON");
    sub->add_option("--gpx", opt->gpx, "Write the route as GPX 1.1");
    sub->add_flag("--json", opt->json, "Print one JSON object");
    sub->callback([opt, &exit_code] { exit_code = run_plan(*opt); });
}

}  // namespace offroad::cli
