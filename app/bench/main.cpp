// offroad-bench: benchmark helpers. `pairs` samples seeded random start/goal pairs in free space
// on a map (CSV in the format of `offroad-plan plan --pairs`); `table` runs the paper's Table 2
// against the peers (table.hpp), each method in a child `run-method` (hidden, methods.hpp);
// `soak` plans many mixed queries in one process and checks RSS, threads and results (soak.hpp).

#include <cstdio>
#include <fstream>
#include <iostream>

#include <CLI/CLI.hpp>

#include "../cli/map_options.hpp"
#include "methods.hpp"
#include "offroad/common/error.hpp"
#include "offroad/planner/defaults.hpp"
#include "offroad/planner/pair_sampler.hpp"
#include "offroad/search/occupancy.hpp"
#include "soak.hpp"
#include "table.hpp"

int main(int argc, char** argv) {
    CLI::App app{"offroad-bench: benchmark helpers for offroad-planner"};
    app.require_subcommand(1);
    offroad::cli::MapOptions map;
    std::size_t count = 100;
    double min_distance_m = 1000.0;
    double clearance_m = offroad::planner::default_params().clearance_m;
    std::uint64_t seed = 1;
    std::string out;
    CLI::App* pairs = app.add_subcommand("pairs", "Sample start/goal pairs in free space");
    map.add_to(*pairs);
    pairs->add_option("--count", count, "Number of pairs (default 100)");
    pairs->add_option("--min-distance", min_distance_m,
                      "Minimum start-goal distance in metres (default 1000)");
    pairs->add_option("--clearance", clearance_m,
                      "Both ends at least this far from obstacles, metres (default " +
                          offroad::planner::format_default(clearance_m) + ")");
    pairs->add_option("--seed", seed, "Random seed (default 1)");
    double drivable_radius_m = 0.0;
    pairs->add_option(
        "--drivable-radius", drivable_radius_m,
        "Only bearings a forward-only vehicle with this turning radius can leave / arrive "
        "along (metres; default 0 = any bearing)");
    pairs->add_option("--out", out, "CSV file (default: stdout)");
    offroad::bench::TableOptions table_options;
    CLI::App* table = app.add_subcommand(
        "table", "The paper's Table 2 and its peers on one map, each method in its own process");
    table_options.add_to(*table);
    offroad::bench::TableOptions child_options;
    CLI::App* child = app.add_subcommand("run-method", "One method of `table` (internal)");
    child->group("");  // hidden
    child_options.add_to(*child);
    child->add_option("--method", child_options.method, "The method")->required();
    int status = 0;
    table->callback([&] {
        table_options.apply_quick(*table);
        // The children get this subcommand's arguments as given, the --quick defaults explicit.
        std::vector<std::string> args(argv + 2, argv + argc);
        for (const auto& [name, value] :
             {std::pair{"--count", std::to_string(table_options.count)},
              std::pair{"--time-limit-s",
                        offroad::planner::format_default(table_options.time_limit_s)},
              std::pair{"--min-distance",
                        offroad::planner::format_default(table_options.min_distance_m)}})
            if (table->count(name) == 0) args.insert(args.end(), {name, value});
        status = offroad::bench::run_table(table_options, args);
    });
    child->callback([&] { status = offroad::bench::run_method(child_options); });
    offroad::bench::SoakOptions soak_options;
    CLI::App* soak = app.add_subcommand(
        "soak", "Many random queries with mixed options in one process: RSS, threads, results");
    soak_options.add_to(*soak);
    soak->callback([&] {
        status =
            offroad::bench::run_soak(soak_options, std::vector<std::string>(argv + 2, argv + argc));
    });
    try {
        app.parse(argc, argv);
        if (!pairs->parsed()) return status;
        const auto loaded = offroad::cli::load_map(map);
        const auto& builder = *loaded.builder;
        const auto grid = offroad::search::OccupancyGrid::from_map(builder.map(), clearance_m);
        const auto sampled = offroad::planner::sample_pairs(
            grid, builder.frame().grid(), count, min_distance_m, seed, drivable_radius_m);
        if (sampled.size() < count)
            throw offroad::common::InputError("only " + std::to_string(sampled.size()) + " of " +
                                              std::to_string(count) + " pairs could be sampled");
        std::ofstream file;
        if (!out.empty()) {
            file.open(out);
            if (!file) throw offroad::common::InputError(out + ": cannot be written");
        }
        std::ostream& os = out.empty() ? std::cout : file;
        os << "start_lon,start_lat,start_bearing,goal_lon,goal_lat,goal_bearing\n";
        char line[160];
        for (const auto& p : sampled) {
            const auto s = builder.frame().planning_to_wgs84(p.start_m.x, p.start_m.y);
            const auto g = builder.frame().planning_to_wgs84(p.goal_m.x, p.goal_m.y);
            if (!s || !g)
                throw offroad::common::InputError("a sampled point cannot be projected to WGS 84");
            std::snprintf(line, sizeof line, "%.7f,%.7f,%.1f,%.7f,%.7f,%.1f\n", s->x, s->y,
                          p.start_bearing_deg, g->x, g->y, p.goal_bearing_deg);
            os << line;
        }
        return 0;
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    } catch (const offroad::common::InputError& e) {
        std::cerr << "offroad-bench: error: " << e.what() << "\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "offroad-bench: internal error: " << e.what() << "\n";
        return 1;
    }
}
