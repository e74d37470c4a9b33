#pragma once
// offroad-bench soak: many seeded random queries with mixed vehicles and options in one process on
// one prepared map (RSS, threads, a digest of the results), and the first N of them again, each
// in its own process, compared with the in-process results.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "../cli/map_options.hpp"

namespace offroad::bench {

/// What `offroad-bench soak` was asked for.
struct SoakOptions {
    cli::MapOptions map;
    std::size_t queries = 10000;     ///< --queries N
    std::uint64_t seed = 1;          ///< --seed S: pairs and options of every query
    double min_distance_m = 100.0;   ///< --min-distance M between start and goal
    std::size_t warmup = 100;        ///< --warmup N: queries before the first RSS reading
    std::size_t every = 1000;        ///< --every N: RSS read after every N queries
    std::size_t compare = 0;         ///< --compare N: the first N again, one process each
    double max_growth = 0.10;        ///< --max-growth F: allowed RSS growth from 1000 to the end
    std::string out = "soak.json";   ///< --out FILE
    bool default_malloc = false;     ///< --default-malloc: glibc's dynamic thresholds kept
    std::optional<std::size_t> one;  ///< hidden --one I: plan only query I, print its line

    void add_to(CLI::App& app);
};

/// Runs the soak (or, with --one, one query); args: the subcommand's arguments as given (passed
/// on to the --compare children). 0: every check passed; 1: one failed (RSS growth, threads left,
/// a compared result differs).
int run_soak(const SoakOptions& options, const std::vector<std::string>& args);

}  // namespace offroad::bench
