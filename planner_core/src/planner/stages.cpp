#include "offroad/planner/stages.hpp"

#include <stdexcept>

namespace offroad::planner {

std::string_view to_string(PlanStage s) {
    switch (s) {
        case PlanStage::prepare:
            return "prepare";
        case PlanStage::snap:
            return "snap";
        case PlanStage::legs:
            return "legs";
        case PlanStage::trail_routing:
            return "trail_routing";
        case PlanStage::direct:
            return "direct";
        case PlanStage::drivable:
            return "drivable";
        case PlanStage::ground_replan:
            return "ground_replan";
    }
    return "?";
}

std::optional<PlanStage> parse_plan_stage(std::string_view name) {
    for (int i = 0; i < kPlanStageCount; ++i) {
        const auto s = static_cast<PlanStage>(i);
        if (to_string(s) == name) return s;
    }
    return std::nullopt;
}

std::string_view to_string(TimeKey k) {
    switch (k) {
        case TimeKey::clearance_grid:
            return "clearance_grid";
        case TimeKey::comfort_grid:
            return "comfort_grid";
        case TimeKey::trail_network:
            return "trail_network";
        case TimeKey::wavefront_raster:
            return "wavefront_raster";
        case TimeKey::cost_field:
            return "cost_field";
        case TimeKey::passages:
            return "passages";
        case TimeKey::grid_update:
            return "grid_update";
        case TimeKey::cost_field_update:
            return "cost_field_update";
        case TimeKey::trail_network_update:
            return "trail_network_update";
        case TimeKey::grid_parts:
            return "grid_parts";
        case TimeKey::snap:
            return "snap";
        case TimeKey::legs:
            return "legs";
        case TimeKey::trail_routing:
            return "trail_routing";
        case TimeKey::direct:
            return "direct";
        case TimeKey::corner_detection:
            return "corner_detection";
        case TimeKey::hybrid_astar:
            return "hybrid_astar";
        case TimeKey::assemble:
            return "assemble";
        case TimeKey::ground_check:
            return "ground_check";
        case TimeKey::first_try:
            return "first_try";
        case TimeKey::total:
            return "total";
    }
    return "?";
}

bool is_one_off(TimeKey k) {
    return k == TimeKey::clearance_grid || k == TimeKey::comfort_grid ||
           k == TimeKey::trail_network || k == TimeKey::wavefront_raster ||
           k == TimeKey::cost_field || k == TimeKey::passages || k == TimeKey::grid_update ||
           k == TimeKey::cost_field_update || k == TimeKey::trail_network_update ||
           k == TimeKey::grid_parts;
}

std::string time_key(TimeKey k, bool ground) {
    if (ground && !is_one_off(k))
        throw std::invalid_argument("time_key: only the one-off builds have a ground_ key, not " +
                                    std::string(to_string(k)));
    std::string out = ground ? "ground_" : "";
    out += to_string(k);
    return out;
}

}  // namespace offroad::planner
