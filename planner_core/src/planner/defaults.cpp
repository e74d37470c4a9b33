#include "offroad/planner/defaults.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>

namespace offroad::planner {

const PlannerParams& default_params() {
    static const PlannerParams defaults{};
    return defaults;
}

const PlannerParams& app_default_params() {
    static const PlannerParams app = [] {
        PlannerParams p = default_params();
        p.drivable_params.smooth = true;
        return p;
    }();
    return app;
}

double steer_deg(double rad) {
    return std::round(rad * 180.0 / std::numbers::pi * 1e9) / 1e9;
}

std::string format_default(double value) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", value);
    return buf;
}

std::string_view to_string(SearchMethod m) {
    return m == SearchMethod::jps ? "jps" : "astar";
}

std::string_view trail_method_name(trails::TrailMethod m) {
    return m == trails::TrailMethod::graph ? "graph" : "wavefront";
}

}  // namespace offroad::planner
