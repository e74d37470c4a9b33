#pragma once
// Defaults: the one source of the planner's default parameters for the library, the CLI and the
// desktop app. The library's defaults are PlannerParams{} itself (its initialisers and those of
// DrivableParams, kinematics::Vehicle and the search/smoother parameters in it); the app's
// deliberate difference is app_default_params(); the helpers give the same values in the units
// and words the CLI's options and the app's settings use, for their help texts and tooltips.

#include <string>
#include <string_view>

#include "offroad/planner/planner.hpp"
#include "offroad/trails/router.hpp"

namespace offroad::planner {

/// PlannerParams{}: the library's defaults, which the CLI uses as they are.
const PlannerParams& default_params();

/// What the desktop app starts from: default_params() with the app's one deliberate difference,
/// drivable_params.smooth = true — the app runs the Voronoi-field smoother on the stretches
/// between the Hybrid A* pieces (each kept only when verified), the library and the CLI do not
/// (offroad-plan --smooth does; the CLI's routes, the benchmarks and most tests are unsmoothed).
const PlannerParams& app_default_params();

/// The steering angle in degrees, as the CLI and the app take it: rad x 180 / pi rounded to
/// 1e-9 degree, so that the default is 30 exactly (and 30 x pi / 180 is Vehicle{}.max_steer_rad).
double steer_deg(double rad);
/// A default as help texts print it ("%g": "10", "1.5", "0.1").
std::string format_default(double value);
/// "jps" or "astar": the CLI's --search words.
std::string_view to_string(SearchMethod m);
/// "graph" or "wavefront": the CLI's --trail-method words.
std::string_view trail_method_name(trails::TrailMethod m);

}  // namespace offroad::planner
