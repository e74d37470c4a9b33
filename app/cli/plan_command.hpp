#pragma once
// `offroad-plan plan`: builds the map once and plans one start/goal pair (a text report or
// --json, GeoJSON/GPX files) or a batch of them (one JSON line and GeoJSON file per pair).

#include <CLI/CLI.hpp>

namespace offroad::cli {

/// Registers the `plan` subcommand; the callback sets exit_code (0: every route found, 3: some
/// pair without a route); bad options and inputs throw common::InputError (main: exit 2).
void register_plan_command(CLI::App& app, int& exit_code);

}  // namespace offroad::cli
