#pragma once
// `offroad-plan grid`: runs a grid search on every scenario of a MovingAI benchmark and checks the
// lengths against the scenario's optimal lengths.

#include <CLI/CLI.hpp>

namespace offroad::cli {

/// Registers the `grid` subcommand; the callback sets exit_code (0: every scenario passed,
/// 1: some failed).
void register_grid_command(CLI::App& app, int& exit_code);

}  // namespace offroad::cli
