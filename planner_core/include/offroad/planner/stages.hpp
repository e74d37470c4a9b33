#pragma once
// PlanStage and TimeKey: the names of the planner's stages as Planner::ProgressFn reports them and
// of the keys of PlanResult::times — one enum each, with the one to_string that the library, the
// CLI's JSON and the app's Route dock all use.

#include <optional>
#include <string>
#include <string_view>

namespace offroad::planner {

/// The stages Planner::plan reports to its ProgressFn as each begins, in the order of one query:
/// prepare (the derived structures), then the first try's stages (snap, legs and trail_routing
/// only with trails; direct when the purely off-road route is searched; drivable when on), then,
/// when the first try's route fails the ground check, ground_replan and the second try's stages
/// (snap ... drivable again, without prepare).
enum class PlanStage { prepare, snap, legs, trail_routing, direct, drivable, ground_replan };
inline constexpr int kPlanStageCount = 7;
/// The stages one try runs (prepare .. drivable): ground_replan and what follows it repeat them.
inline constexpr int kTryStageCount = static_cast<int>(PlanStage::ground_replan);

std::string_view to_string(PlanStage s);
/// The stage of a name to_string gives; nullopt for any other text.
std::optional<PlanStage> parse_plan_stage(std::string_view name);

/// The keys of PlanResult::times (seconds; a key recorded twice accumulates):
/// - clearance_grid, comfort_grid, trail_network, wavefront_raster, cost_field (cost_search's
///   block summary, for a query whose off-road cost is not uniform), passages (the narrow
///   passages of the clearance grid and its search grid, collision/passages.hpp): one-off builds of
///   the planner's caches, present only when this query built them; those of the ground rule's
///   cache (built for every route's ground check, and for a second try) carry the prefix "ground_"
///   (time_key(k, true)). grid_update, cost_field_update and trail_network_update: the same for
///   a grid (clearance or comfort) and a cost field updated from the previous generation's after
///   an area edit (PreparedMap: only the edited window recomputed), and a network re-checked on
///   the new grid with the previous one's noded lines, instead of built. grid_parts: the
///   connected parts of the search grid (search::GridComponents), by which a query whose ends no
///   path joins is answered without a search. There is no "prepare" key: the prepare stage is
///   these builds.
/// - snap, legs, trail_routing: with trails (trail_routing also when no leg was found);
/// - direct: the purely off-road search, when run (the drivable stage's fallback adds to it);
/// - corner_detection, hybrid_astar, assemble: the drivable stage (DrivableStats' times);
/// - ground_check: the first try's route measured on the ground;
/// - first_try: after a second try, the first try's total and its ground check;
/// - total: the query (the map build not included).
/// A result lists them in the order they were recorded: a try's own keys, then the one-off builds
/// and ground_check that Planner::plan adds.
enum class TimeKey {
    clearance_grid,
    comfort_grid,
    trail_network,
    wavefront_raster,
    cost_field,
    passages,
    grid_update,
    cost_field_update,
    trail_network_update,
    grid_parts,
    snap,
    legs,
    trail_routing,
    direct,
    corner_detection,
    hybrid_astar,
    assemble,
    ground_check,
    first_try,
    total,
};
inline constexpr int kTimeKeyCount = 20;

std::string_view to_string(TimeKey k);
/// True for the one-off builds (clearance_grid .. grid_parts).
bool is_one_off(TimeKey k);
/// The key as stored in PlanResult::times: to_string(k), prefixed "ground_" when ground is true
/// (the ground rule's cache); throws std::invalid_argument for ground with a key that is not a
/// one-off build.
std::string time_key(TimeKey k, bool ground = false);

}  // namespace offroad::planner
