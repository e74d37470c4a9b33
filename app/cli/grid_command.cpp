#include "grid_command.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include <unistd.h>

#include "offroad/common/error.hpp"
#include "offroad/common/stats.hpp"
#include "offroad/planner/defaults.hpp"
#include "offroad/search/grid_search.hpp"
#include "offroad/search/movingai.hpp"

namespace offroad::cli {

namespace {

struct GridOptions {
    std::string map;
    std::string scen;
    std::string search = std::string(planner::to_string(planner::default_params().search));
    std::string out;
    double time_limit_s =
        search::SearchLimits{}.time_limit_s;  ///< per scenario: the search's own default
};

/// One scenario's outcome, as written to the CSV.
struct Row {
    const search::Scenario* scenario = nullptr;
    search::SearchStatus status = search::SearchStatus::no_path;
    double length = -1.0;  ///< -1 when no path was found
    std::size_t expanded = 0;
    double seconds = 0.0;
    bool passed = false;
};

/// Writes the CSV to a temporary file next to `path`, then renames it over `path`.
void write_csv(const std::string& path, const std::vector<Row>& rows) {
    const std::filesystem::path target(path);
    std::filesystem::path tmp = target;
    tmp += ".tmp-" + std::to_string(::getpid());
    {
        std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
        if (!f) throw common::InputError(path + ": cannot write results file");
        f << "index,start_x,start_y,goal_x,goal_y,optimal,length,expanded,micros\n";
        char buf[256];
        for (std::size_t i = 0; i < rows.size(); ++i) {
            const Row& r = rows[i];
            const search::Scenario& s = *r.scenario;
            std::snprintf(buf, sizeof buf, "%zu,%d,%d,%d,%d,%.8f,%.8f,%zu,%lld\n", i, s.start.x,
                          s.start.y, s.goal.x, s.goal.y, s.optimal_length, r.length, r.expanded,
                          static_cast<long long>(std::llround(r.seconds * 1e6)));
            f << buf;
        }
        f.flush();
        if (!f) {
            std::error_code ec;
            std::filesystem::remove(tmp, ec);
            throw common::InputError(path + ": cannot write results file");
        }
    }
    std::error_code ec;
    std::filesystem::rename(tmp, target, ec);
    if (ec) {
        std::filesystem::remove(tmp, ec);
        throw common::InputError(path + ": cannot write results file (" + ec.message() + ")");
    }
}

int run_grid(const GridOptions& opt) {
    common::Stopwatch total;
    const search::OccupancyGrid grid = search::load_movingai_map(opt.map);
    const std::vector<search::Scenario> scenarios = search::load_movingai_scenarios(opt.scen);
    for (const auto& s : scenarios) {
        if (s.map_width != grid.width() || s.map_height != grid.height())
            throw common::InputError(opt.scen + ":" + std::to_string(s.line) +
                                     ": scenario is for a " + std::to_string(s.map_width) + " x " +
                                     std::to_string(s.map_height) + " map, " + opt.map + " is " +
                                     std::to_string(grid.width()) + " x " +
                                     std::to_string(grid.height()));
    }
    const double load_s = total.elapsed_s();

    const bool use_jps = opt.search == "jps";
    search::SearchLimits limits;
    limits.time_limit_s = opt.time_limit_s;
    search::SearchWorkspace workspace;
    std::vector<Row> rows(scenarios.size());
    std::size_t passed = 0;
    std::size_t expanded = 0;
    double search_s = 0.0;
    for (std::size_t i = 0; i < scenarios.size(); ++i) {
        const auto& s = scenarios[i];
        const search::SearchResult r =
            use_jps
                ? search::jps(grid, {s.start.x, s.start.y}, {s.goal.x, s.goal.y}, workspace, limits)
                : search::astar(grid, {s.start.x, s.start.y}, {s.goal.x, s.goal.y}, workspace,
                                limits);
        Row& row = rows[i];
        row.scenario = &s;
        row.status = r.status;
        row.length = r.status == search::SearchStatus::found ? r.length_cells : -1.0;
        row.expanded = r.expanded;
        row.seconds = r.seconds;
        row.passed =
            r.status == search::SearchStatus::found &&
            std::abs(r.length_cells - s.optimal_length) <= 1e-4 * std::max(1.0, s.optimal_length);
        passed += row.passed ? 1 : 0;
        expanded += r.expanded;
        search_s += r.seconds;
    }
    if (!opt.out.empty()) write_csv(opt.out, rows);

    constexpr std::size_t kMaxReported = 10;
    std::size_t reported = 0;
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const Row& r = rows[i];
        if (r.passed) continue;
        if (reported++ == kMaxReported) break;
        std::fprintf(stderr, "offroad-plan: scenario %zu (%s:%d): %s, length %.8f, expected %.8f\n",
                     i, opt.scen.c_str(), r.scenario->line,
                     std::string(search::to_string(r.status)).c_str(), r.length,
                     r.scenario->optimal_length);
    }
    std::fflush(stderr);
    const std::size_t failed = rows.size() - passed;
    std::printf("map %s: %d x %d cells, %zu blocked; %zu scenarios; search %s\n", opt.map.c_str(),
                grid.width(), grid.height(), grid.blocked_count(), scenarios.size(),
                opt.search.c_str());
    std::printf("times (s)  load %.3f  search %.3f  total %.3f; expanded %zu\n", load_s, search_s,
                total.elapsed_s(), expanded);
    if (!opt.out.empty()) std::printf("results %s\n", opt.out.c_str());
    std::printf("%zu passed, %zu failed\n", passed, failed);
    std::fflush(stdout);
    return failed == 0 ? 0 : 1;
}

}  // namespace

void register_grid_command(CLI::App& app, int& exit_code) {
    auto opt = std::make_shared<GridOptions>();
    CLI::App* sub = app.add_subcommand(
        "grid",
        "Run a grid search on every scenario of a MovingAI benchmark and check the lengths");
    sub->add_option("--map", opt->map, "MovingAI .map file (type octile)")->required();
    sub->add_option("--scen", opt->scen, "MovingAI .map.scen scenario file (version 1)")
        ->required();
    sub->add_option("--search", opt->search, "Search: jps or astar (default " + opt->search + ")")
        ->check(CLI::IsMember({"astar", "jps"}));
    sub->add_option("--out", opt->out,
                    "Write per-scenario results as CSV (index,start_x,start_y,goal_x,goal_y,"
                    "optimal,length,expanded,micros; length -1 when no path)");
    sub->add_option("--time-limit", opt->time_limit_s,
                    "Time limit per scenario in seconds (default " +
                        planner::format_default(opt->time_limit_s) + ")")
        ->check(CLI::PositiveNumber);
    sub->callback([opt, &exit_code] { exit_code = run_grid(*opt); });
}

}  // namespace offroad::cli
