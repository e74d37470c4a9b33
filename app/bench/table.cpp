#include "table.hpp"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>

#include "offroad/common/error.hpp"
#include "offroad/common/input_file.hpp"
#include "offroad/common/stats.hpp"
#include "offroad/planner/defaults.hpp"
#include "offroad/planner/pair_sampler.hpp"
#include "offroad/search/occupancy.hpp"
#include "report.hpp"

namespace offroad::bench {

namespace {

using common::InputError;
namespace fs = std::filesystem;

/// OUT/pairs.csv: the first o.count rows of --pairs, or o.count sampled pairs (bearings a
/// forward-only vehicle of rho_min can use), so every child reads the same pairs.
void write_pairs(const TableOptions& o, double rho_min_m) {
    const fs::path out = fs::path(o.out) / "pairs.csv";
    std::ofstream file(out);
    if (!file) throw InputError(out.string() + ": cannot be written");
    file << "start_lon,start_lat,start_bearing,goal_lon,goal_lat,goal_bearing\n";
    if (!o.pairs.empty()) {
        if (const auto problem = common::input_file_problem(o.pairs))
            throw InputError(o.pairs + ": pairs file " + *problem);
        std::ifstream in(o.pairs);
        if (!in) throw InputError(o.pairs + ": pairs file cannot be opened");
        std::string line;
        std::getline(in, line);
        for (std::size_t n = 0; n < o.count && std::getline(in, line);)
            if (!line.empty()) {
                file << line << "\n";
                ++n;
            }
        return;
    }
    cli::MapOptions map_options = o.map;
    map_options.clearance_m = o.clearance_m;
    const auto m = cli::load_map(map_options);
    const auto grid = search::OccupancyGrid::from_map(m.builder->map(), o.clearance_m);
    const auto& frame = m.builder->frame();
    const auto pairs =
        planner::sample_pairs(grid, frame.grid(), o.count, o.min_distance_m, o.seed, rho_min_m);
    if (pairs.size() < o.count)
        throw InputError("only " + std::to_string(pairs.size()) + " of " + std::to_string(o.count) +
                         " pairs >= " + planner::format_default(o.min_distance_m) +
                         " m apart could be sampled");
    char line[160];
    for (const auto& p : pairs) {
        const auto s = frame.planning_to_wgs84(p.start_m.x, p.start_m.y);
        const auto g = frame.planning_to_wgs84(p.goal_m.x, p.goal_m.y);
        if (!s || !g) throw InputError("a sampled point cannot be projected to WGS 84");
        std::snprintf(line, sizeof line, "%.7f,%.7f,%.1f,%.7f,%.7f,%.1f\n", s->x, s->y,
                      p.start_bearing_deg, g->x, g->y, p.goal_bearing_deg);
        file << line;
    }
}

/// fork + exec of this executable's `run-method` for one method, stdout and stderr to
/// OUT/METHOD/log.txt; returns the child's pid.
pid_t start_child(const TableOptions& o, const std::vector<std::string>& args,
                  const std::string& method) {
    const fs::path dir = fs::path(o.out) / method;
    fs::create_directories(dir);
    std::vector<std::string> argv{"offroad-bench", "run-method"};
    argv.insert(argv.end(), args.begin(), args.end());
    argv.insert(argv.end(), {"--method", method});
    std::vector<char*> cargv;
    for (auto& a : argv) cargv.push_back(a.data());
    cargv.push_back(nullptr);
    const std::string log = (dir / "log.txt").string();
    std::fflush(nullptr);
    const pid_t pid = fork();
    if (pid < 0) throw InputError("fork failed for method " + method);
    if (pid == 0) {
        const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (fd >= 0) {
            dup2(fd, 1);
            dup2(fd, 2);
            close(fd);
        }
        execv("/proc/self/exe", cargv.data());
        _exit(127);
    }
    return pid;
}

/// The order the methods are started in: the OMPL peers, which use their whole time limit
/// whatever the load, after the timed ones, so that with --jobs N the timed methods run first.
std::vector<std::size_t> start_order(const std::vector<std::string>& methods) {
    const auto fixed_time = [](const std::string& m) {
        return m == "rrtstar" || m == "informed_rrtstar" || m == "dubins_rrtstar";
    };
    std::vector<std::size_t> order;
    for (int pass = 0; pass < 2; ++pass)
        for (std::size_t i = 0; i < methods.size(); ++i)
            if (fixed_time(methods[i]) == (pass == 1)) order.push_back(i);
    return order;
}

/// Runs the --check command on one method's routes; false when it could not run at all.
bool run_check(const TableOptions& o, const std::string& method) {
    const fs::path dir = fs::path(o.out) / method;
    const auto quote = [](const fs::path& p) { return "'" + p.string() + "'"; };
    const std::string cmd = o.check + " --dir " + quote(dir) + " --pairs " +
                            quote(fs::path(o.out) / "pairs.csv") + " --report " +
                            quote(dir / "check.csv") + " > " + quote(dir / "check.log") + " 2>&1";
    const int rc = std::system(cmd.c_str());
    // 0: all passed; 1: some failed or none routed (a result); anything else: the check broke.
    return WIFEXITED(rc) && (WEXITSTATUS(rc) == 0 || WEXITSTATUS(rc) == 1);
}

void run_plots(const TableOptions& o) {
    const fs::path script = fs::path(OFFROAD_SOURCE_DIR) / "bench" / "table_plots.py";
    if (!fs::exists(script)) return;
    const std::string cmd = "python3 '" + script.string() + "' '" + o.out + "'";
    std::cout << std::flush;
    if (std::system(cmd.c_str()) != 0)
        std::cerr << "offroad-bench: warning: " << script.string() << " failed (table kept)\n";
}

}  // namespace

int run_table(const TableOptions& o, const std::vector<std::string>& child_args) {
    const auto methods = o.method_list();
    if (o.paper_map != "map1" && o.paper_map != "map2")
        throw InputError("--paper-map " + o.paper_map + ": expected map1 or map2");
    o.peer_rule();  // refuses an unknown --peer-grid before any child starts
    if (!(o.time_limit_s > 0.0)) throw InputError("--time-limit-s must be positive seconds");
    if (!(o.clearance_m >= 0.0)) throw InputError("--clearance must be zero or more metres");
    if (o.count == 0) throw InputError("--count must be at least 1");
    if (o.jobs == 0) throw InputError("--jobs 0: must be at least 1");
    std::error_code ec;
    fs::create_directories(o.out, ec);
    if (ec) throw InputError(o.out + ": cannot create directory (" + ec.message() + ")");
    const double rho = planner::default_params().drivable_params.vehicle.min_turning_radius_m();
    write_pairs(o, rho);
    struct Running {
        std::size_t index;
        common::Stopwatch clock;
    };
    std::map<pid_t, Running> running;
    std::vector<MethodRun> runs(methods.size());
    int status = 0;
    const auto order = start_order(methods);
    for (std::size_t next = 0; next < order.size() || !running.empty();) {
        if (next < order.size() && running.size() < o.jobs) {
            const auto& method = methods[order[next]];
            std::cout << "offroad-bench table: " << method << " started\n" << std::flush;
            running.emplace(start_child(o, child_args, method), Running{order[next++], {}});
            continue;
        }
        int wstatus = 0;
        const pid_t pid = waitpid(-1, &wstatus, 0);
        const auto it = running.find(pid);
        if (it == running.end()) continue;  // not a method child (none are expected)
        const auto& method = methods[it->second.index];
        const double wall = it->second.clock.elapsed_s();
        const int rc = WIFEXITED(wstatus) ? WEXITSTATUS(wstatus) : -1;
        const bool checked = rc == 0 && !o.check.empty() && run_check(o, method);
        if (rc != 0) status = 1;
        runs[it->second.index] = read_method_run(o.out, method, rc, wall, checked);
        std::cout << "offroad-bench table: " << method << " "
                  << (rc == 0 ? "done" : "FAILED (exit " + std::to_string(rc) + ")") << " in "
                  << planner::format_default(wall) << " s\n";
        running.erase(it);
    }
    write_report(o, runs, rho);
    std::cout << "offroad-bench table: wrote " << (fs::path(o.out) / "table.md").string() << "\n";
    run_plots(o);
    return status;
}

}  // namespace offroad::bench
