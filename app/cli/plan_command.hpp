#pragma once
// `offroad-plan plan`: builds the map once and plans one start/goal pair or a batch of them,
// printing JSON and writing GeoJSON/GPX routes.

#include <CLI/CLI.hpp>

namespace offroad::cli {

/// Registers the `plan` subcommand; the callback sets exit_code (0 route(s), 3 no route).
void register_plan_command(CLI::App& app, int& exit_code);

}  // namespace offroad::cli
