#pragma once
// Options of `offroad-bench table` (and of its hidden per-method child `run-method`, which takes
// the same options plus --method), the method names, and the pairs file both read.

#include <cstdint>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "../cli/map_options.hpp"
#include "offroad/geo/frame.hpp"
#include "offroad/route/route.hpp"
#include "offroad/search/occupancy.hpp"

namespace offroad::bench {

/// Every method the table knows, in table order.
const std::vector<std::string>& all_methods();

/// What `offroad-bench table` was asked for.
struct TableOptions {
    std::string map_name;  ///< --map NAME: the table's title and the results' label
    cli::MapOptions map;
    std::string pairs;               ///< --pairs CSV (else sampled: --count, --seed)
    std::size_t count = 100;         ///< --count N (also caps the rows of --pairs)
    std::uint64_t seed = 1;          ///< --seed S
    double min_distance_m = 1000.0;  ///< --min-distance M
    std::string methods = "all";     ///< --methods LIST (comma separated) or all
    std::string out;                 ///< --out DIR
    double time_limit_s = 10.0;      ///< --time-limit-s: per query, every method
    double clearance_m = 1.2;        ///< --clearance M (default: the vehicle's)
    bool quick = false;              ///< --quick: 10 pairs, 0.3 s limit, 300 m apart
    std::string check;               ///< --check "CMD": route checker prefix (see table.hpp)
    std::string paper_map = "map1";  ///< --paper-map map1|map2: the paper's rows shown
    std::string method;              ///< run-method only: the one method to run
    unsigned jobs = 1;               ///< --jobs N: method processes run at once
    /// --peer-grid cell-squares|centres: how the clearance grid of the peers (grid, OMPL,
    /// whole-map Hybrid A*, straight) measures obstacle distance (see peer_rule()); the planner's
    /// rules and the sampled pairs stay.
    std::string peer_grid = "cell-squares";

    /// Registers every option on `app` (both subcommands).
    void add_to(CLI::App& app);
    /// The methods of --methods (all_methods() order kept); throws InputError naming an unknown
    /// one.
    std::vector<std::string> method_list() const;
    /// The rule of --peer-grid; throws InputError naming an unknown value.
    search::CellDistance peer_rule() const;
    /// --quick's defaults applied where the option was not given.
    void apply_quick(const CLI::App& app);
};

/// One start/goal pair as written to DIR/pairs.csv (WGS 84, bearings) and in planning metres.
struct BenchPair {
    route::Endpoint start;
    route::Endpoint goal;
    geo::XY start_m;
    geo::XY goal_m;
    double start_heading_rad = 0.0;  ///< planning-frame heading (counter-clockwise from +x)
    double goal_heading_rad = 0.0;
};

/// Reads a pairs CSV (the header of `offroad-bench pairs`), at most max_rows rows, projected
/// into `frame` (route::read_pairs_file); throws InputError naming the file and the line, or
/// the data row whose point does not project.
std::vector<BenchPair> read_bench_pairs(const std::string& path, const geo::PlanningFrame& frame,
                                        std::size_t max_rows);

}  // namespace offroad::bench
