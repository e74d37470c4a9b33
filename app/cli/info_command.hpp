#pragma once
// `offroad-plan info`: builds the intermediate map and reports its size, classes, times, memory.

#include <CLI/CLI.hpp>

namespace offroad::cli {

/// Registers the `info` subcommand; the callback sets exit_code.
void register_info_command(CLI::App& app, int& exit_code);

}  // namespace offroad::cli
