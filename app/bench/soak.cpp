#include "soak.hpp"

#include <fcntl.h>
#include <malloc.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <string_view>

#include <nlohmann/json.hpp>

#include "offroad/common/error.hpp"
#include "offroad/common/stats.hpp"
#include "offroad/planner/pair_sampler.hpp"
#include "offroad/planner/planner.hpp"
#include "offroad/search/occupancy.hpp"
#include "offroad/terrain/profile.hpp"

namespace offroad::bench {

using common::InputError;

void SoakOptions::add_to(CLI::App& app) {
    map.add_to(app);
    app.add_option("--queries", queries, "Queries in the one process (default 10000)");
    app.add_option("--seed", seed, "Seed of the pairs and of each query's options (default 1)");
    app.add_option("--min-distance", min_distance_m,
                   "Minimum start-goal distance in metres (default 100)");
    app.add_option("--warmup", warmup, "Queries before the first RSS reading (default 100)");
    app.add_option("--every", every, "RSS read after every N queries (default 1000)");
    app.add_option("--compare", compare,
                   "Plan the first N queries again, each in its own process, and compare");
    app.add_option("--max-growth", max_growth,
                   "Allowed RSS growth from query 1000 to the end, a fraction (default 0.10)");
    app.add_option("--out", out, "JSON report (default soak.json)");
    app.add_flag("--default-malloc", default_malloc,
                 "Keep glibc's dynamic mmap/trim thresholds (RSS then ratchets up with the largest "
                 "queries; see bench/README.md)");
    app.add_option("--one", one, "Plan only query I and print its line (internal)")->group("");
}

namespace {

/// The vehicles of the mix: each profile with a body of its own (so its own clearance).
struct Vehicle {
    const char* profile;
    kinematics::Vehicle body;
};

std::array<Vehicle, 3> vehicles() {
    kinematics::Vehicle car;  // the default: bicycle, 2.5 m wheelbase, 1.8 m wide: 1.2 m
    kinematics::Vehicle tracked;
    tracked.model = kinematics::VehicleModel::skid;  // turns on the spot
    tracked.width_m = 2.2;                           // clearance 1.4 m
    kinematics::Vehicle atv;
    atv.wheelbase_m = 1.3;
    atv.max_steer_rad = 35.0 * M_PI / 180.0;
    atv.width_m = 1.2;  // clearance 0.9 m
    return {Vehicle{"car4x4", car}, Vehicle{"tracked", tracked}, Vehicle{"atv", atv}};
}

/// splitmix64: the query's option bits from the seed and its index (no shared generator, so a
/// child planning query I alone draws the same options).
std::uint64_t mix(std::uint64_t x) {
    x += 0x9e3779b97f4a7c15ULL;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
    return x ^ (x >> 31);
}

struct Query {
    planner::Pose start;
    planner::Pose goal;
    planner::PlannerParams params;
    std::string label;  ///< "car4x4/time/trails/drivable"
};

/// Query i's options: vehicle (profile + body + clearance), objective, trails or not, drivable
/// stage or global only (one in four). Time limits are generous (30 s a query, 10 s a Hybrid A*
/// search) so the wall clock does not decide results under load.
planner::PlannerParams query_params(std::uint64_t seed, std::size_t i, std::string& label) {
    const std::uint64_t bits = mix(seed * 0x100000001b3ULL + i);
    const auto v = vehicles()[bits % 3];
    planner::PlannerParams p;
    p.profile = terrain::preset(v.profile);
    p.drivable_params.vehicle = v.body;
    p.clearance_m = v.body.clearance_m();
    p.objective = ((bits >> 8) & 1U) != 0 ? terrain::Objective::length : terrain::Objective::time;
    p.use_trails = ((bits >> 9) & 1U) == 0;
    p.drivable = ((bits >> 10) & 3U) != 0;
    p.time_limit_s = 30.0;
    p.drivable_params.search_time_limit_s = 10.0;
    label = std::string(v.profile) + "/" + std::string(terrain::to_string(p.objective)) +
            (p.use_trails ? "/trails" : "/offroad") + (p.drivable ? "/drivable" : "/global");
    return p;
}

/// Every query: pairs sampled in cells free at the largest clearance of the mix (so free for
/// every vehicle), each with its options.
std::vector<Query> make_queries(const map::MapBuilder& builder, const SoakOptions& o) {
    double clearance_m = 0.0;
    for (const auto& v : vehicles()) clearance_m = std::max(clearance_m, v.body.clearance_m());
    const auto grid = search::OccupancyGrid::from_map(builder.map(), clearance_m);
    const auto pairs =
        planner::sample_pairs(grid, builder.frame().grid(), o.queries, o.min_distance_m, o.seed);
    if (pairs.size() < o.queries)
        throw InputError("only " + std::to_string(pairs.size()) + " of " +
                         std::to_string(o.queries) + " pairs could be sampled");
    std::vector<Query> out;
    for (std::size_t i = 0; i < pairs.size(); ++i) {
        Query q;
        q.params = query_params(o.seed, i, q.label);
        q.start = {pairs[i].start_m, std::nullopt};
        q.goal = {pairs[i].goal_m, std::nullopt};
        if (q.params.drivable) {
            q.start.bearing_deg = pairs[i].start_bearing_deg;
            q.goal.bearing_deg = pairs[i].goal_bearing_deg;
        }
        out.push_back(std::move(q));
    }
    return out;
}

/// FNV-1a over bytes.
std::uint64_t fnv(const void* data, std::size_t n, std::uint64_t h = 0xcbf29ce484222325ULL) {
    const auto* b = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 0x100000001b3ULL;
    return h;
}

/// A query's result as one line: index, status, length (1 mm), ETA (1 ms), point count, and an
/// FNV-1a hash of the route's points' bits (so equal lines mean bit-identical routes).
std::string result_line(std::size_t i, const planner::PlanResult& r) {
    const auto pts = r.route.polyline_m();
    std::uint64_t h = fnv(nullptr, 0);
    for (const auto& p : pts) {
        h = fnv(&p.x, sizeof p.x, h);
        h = fnv(&p.y, sizeof p.y, h);
    }
    char buf[160];
    std::snprintf(buf, sizeof buf, "%zu %s %.3f %.3f %zu %016llx", i,
                  std::string(planner::to_string(r.status)).c_str(),
                  r.ok() ? r.route.length_m() : 0.0, r.ok() ? r.report.eta_s : 0.0, pts.size(),
                  static_cast<unsigned long long>(h));
    return buf;
}

/// A field of /proc/self/status in MB (VmRSS, VmHWM).
double proc_status_mb(std::string_view key) {
    std::ifstream status("/proc/self/status");
    std::string line;
    while (std::getline(status, line))
        if (line.starts_with(key) && line.size() > key.size() && line[key.size()] == ':')
            return std::stod(line.substr(key.size() + 1)) / 1024.0;
    return std::nan("");
}

std::size_t thread_count() {
    std::size_t n = 0;
    for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator("/proc/self/task"))
        ++n;
    return n;
}

/// Runs this executable with `args`, returns (exit status, stdout).
std::pair<int, std::string> run_child(const std::vector<std::string>& args) {
    std::vector<std::string> argv{"offroad-bench"};
    argv.insert(argv.end(), args.begin(), args.end());
    std::vector<char*> cargv;
    for (auto& a : argv) cargv.push_back(a.data());
    cargv.push_back(nullptr);
    int fds[2];
    if (pipe(fds) != 0) throw InputError("pipe failed for a --compare child");
    std::fflush(nullptr);
    const pid_t pid = fork();
    if (pid < 0) throw InputError("fork failed for a --compare child");
    if (pid == 0) {
        dup2(fds[1], 1);
        close(fds[0]);
        close(fds[1]);
        execv("/proc/self/exe", cargv.data());
        _exit(127);
    }
    close(fds[1]);
    std::string out;
    char buf[4096];
    for (ssize_t n; (n = read(fds[0], buf, sizeof buf)) > 0;)
        out.append(buf, static_cast<std::size_t>(n));
    close(fds[0]);
    int status = 0;
    waitpid(pid, &status, 0);
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

/// Bytes malloc has handed out and not had back (heap chunks in use + mmapped chunks), MB: the
/// live heap, whatever the allocator keeps resident besides.
double heap_live_mb() {
    const struct mallinfo2 mi = mallinfo2();
    return static_cast<double>(mi.uordblks + mi.hblkhd) / 1048576.0;
}

/// Fixed glibc thresholds: blocks >= 1 MiB are mmapped (so returned when freed) and a free heap
/// top over 1 MiB is trimmed. glibc's default raises both thresholds after every larger free
/// (up to 32 / 64 MiB), so after a big query later big blocks come from the heap and freed ones
/// stay resident: RSS ratchets up with the largest query seen, with a flat live heap.
void fix_malloc_thresholds() {
    mallopt(M_MMAP_THRESHOLD, 1 << 20);
    mallopt(M_TRIM_THRESHOLD, 1 << 20);
}

/// One RSS reading.
struct Checkpoint {
    std::size_t after = 0;  ///< queries done
    double rss_mb = 0.0;
    double heap_live_mb = 0.0;  ///< mallinfo2: in use
    double cache_mb = 0.0;      ///< Planner::memory_bytes
    double elapsed_s = 0.0;
};

/// What the in-process run gave.
struct Run {
    std::vector<std::string> lines;
    std::map<std::string, int> statuses;
    std::map<std::string, int> ok_by_label;
    std::map<std::string, int> by_label;
    std::vector<Checkpoint> checkpoints;  ///< after warm-up, then after every `every`
    std::vector<double> times_s;          ///< per query, wall
    std::size_t threads_before = 0;
    std::size_t threads_during = 0;  ///< after the last query, the planner alive
    std::size_t threads_after = 0;   ///< after the planner is gone
};

Run run_queries(const map::MapBuilder& builder, const std::vector<Query>& qs,
                const SoakOptions& o) {
    Run run;
    run.threads_before = thread_count();
    common::Stopwatch clock;
    {
        planner::Planner planner(builder);
        const auto read = [&](std::size_t after) {
            run.checkpoints.push_back({after, proc_status_mb("VmRSS"), heap_live_mb(),
                                       static_cast<double>(planner.memory_bytes()) / 1048576.0,
                                       clock.elapsed_s()});
            const auto& c = run.checkpoints.back();
            std::fprintf(
                stderr,
                "soak: %zu queries, RSS %.1f MB, live heap %.1f MB, caches %.1f MB, %.0f s\n",
                after, c.rss_mb, c.heap_live_mb, c.cache_mb, c.elapsed_s);
        };
        for (std::size_t i = 0; i < qs.size(); ++i) {
            common::Stopwatch sw;
            const auto r = planner.plan(qs[i].start, qs[i].goal, qs[i].params);
            run.times_s.push_back(sw.elapsed_s());
            run.lines.push_back(result_line(i, r));
            ++run.statuses[std::string(planner::to_string(r.status))];
            ++run.by_label[qs[i].label];
            if (r.ok()) ++run.ok_by_label[qs[i].label];
            const std::size_t done = i + 1;
            if (done == o.warmup || (o.every > 0 && done % o.every == 0)) read(done);
        }
        run.threads_during = thread_count();
    }
    run.threads_after = thread_count();
    return run;
}

/// The first n queries, each in a child `soak --one I` with the same arguments; the indices
/// whose line differs, with both lines.
std::vector<std::string> compare_children(const Run& run, std::size_t n,
                                          const std::vector<std::string>& args) {
    std::vector<std::string> diffs;
    for (std::size_t i = 0; i < n && i < run.lines.size(); ++i) {
        std::vector<std::string> a{"soak"};
        a.insert(a.end(), args.begin(), args.end());
        a.insert(a.end(), {"--one", std::to_string(i)});
        auto [rc, out] = run_child(a);
        while (!out.empty() && out.back() == '\n') out.pop_back();
        if (rc != 0 || out != run.lines[i])
            diffs.push_back("query " + std::to_string(i) + ": in process '" + run.lines[i] +
                            "', own process '" + out + "' (exit " + std::to_string(rc) + ")");
    }
    return diffs;
}

double percentile(std::vector<double> v, double q) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

/// RSS at the reading after `after` queries (nan when there is none).
double rss_after(const Run& run, std::size_t after) {
    for (const auto& c : run.checkpoints)
        if (c.after == after) return c.rss_mb;
    return std::nan("");
}

nlohmann::ordered_json report(const Run& run, const SoakOptions& o, std::size_t compared,
                              const std::vector<std::string>& diffs, double load_rss_mb) {
    nlohmann::ordered_json j;
    j["queries"] = run.lines.size();
    j["seed"] = o.seed;
    j["min_distance_m"] = o.min_distance_m;
    j["malloc_thresholds"] = o.default_malloc ? "glibc default (dynamic)" : "fixed 1 MiB";
    j["rss_after_map_mb"] = load_rss_mb;
    j["rss_after_warmup_mb"] = rss_after(run, o.warmup);
    j["rss_after_1000_mb"] = rss_after(run, 1000);
    j["rss_end_mb"] = run.checkpoints.empty() ? 0.0 : run.checkpoints.back().rss_mb;
    j["peak_rss_mb"] = proc_status_mb("VmHWM");
    for (const auto& c : run.checkpoints)
        j["checkpoints"].push_back({{"after", c.after},
                                    {"rss_mb", c.rss_mb},
                                    {"heap_live_mb", c.heap_live_mb},
                                    {"planner_caches_mb", c.cache_mb},
                                    {"elapsed_s", c.elapsed_s}});
    j["threads"] = {{"before", run.threads_before},
                    {"after_last_query", run.threads_during},
                    {"after_planner", run.threads_after}};
    j["statuses"] = run.statuses;
    for (const auto& [label, n] : run.by_label)
        j["by_options"][label] = {
            {"queries", n}, {"ok", run.ok_by_label.count(label) ? run.ok_by_label.at(label) : 0}};
    j["query_time_s"] = {{"median", percentile(run.times_s, 0.5)},
                         {"p95", percentile(run.times_s, 0.95)},
                         {"max", percentile(run.times_s, 1.0)}};
    std::uint64_t h = fnv(nullptr, 0);
    for (const auto& l : run.lines) h = fnv(l.data(), l.size() + 1, h);  // with the NUL
    char hex[24];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
    j["digest"] = hex;
    j["compare"] = {{"queries", compared}, {"differences", diffs}};
    j["results"] = run.lines;
    return j;
}

}  // namespace

int run_soak(const SoakOptions& o, const std::vector<std::string>& args) {
    if (o.queries == 0) throw InputError("--queries must be at least 1");
    if (!(o.max_growth >= 0.0)) throw InputError("--max-growth must be a fraction of zero or more");
    if (!o.default_malloc) fix_malloc_thresholds();
    const auto loaded = cli::load_map(o.map);
    const auto queries = make_queries(*loaded.builder, o);
    if (o.one) {
        if (*o.one >= queries.size())
            throw InputError("--one " + std::to_string(*o.one) + ": beyond --queries");
        planner::Planner planner(*loaded.builder);
        const auto& q = queries[*o.one];
        std::printf("%s\n", result_line(*o.one, planner.plan(q.start, q.goal, q.params)).c_str());
        return 0;
    }
    const double load_rss_mb = proc_status_mb("VmRSS");
    const Run run = run_queries(*loaded.builder, queries, o);
    const std::size_t compared = std::min(o.compare, queries.size());
    const auto diffs = compare_children(run, compared, args);
    const auto j = report(run, o, compared, diffs, load_rss_mb);
    std::ofstream file(o.out);
    if (!file) throw InputError(o.out + ": cannot be written");
    file << j.dump(1) << "\n";
    auto summary = j;
    summary.erase("results");
    std::cout << summary.dump(1) << "\n";
    int status = 0;
    const double base = rss_after(run, 1000);
    const double end = j["rss_end_mb"].get<double>();
    if (queries.size() >= 2000 && std::isfinite(base) && end > base * (1.0 + o.max_growth)) {
        std::fprintf(stderr, "soak: RSS grew from %.1f MB after 1000 queries to %.1f MB\n", base,
                     end);
        status = 1;
    }
    if (run.threads_during != run.threads_before || run.threads_after != run.threads_before) {
        std::fprintf(stderr, "soak: %zu threads before, %zu after the queries, %zu after\n",
                     run.threads_before, run.threads_during, run.threads_after);
        status = 1;
    }
    for (const auto& d : diffs) std::fprintf(stderr, "soak: differs: %s\n", d.c_str());
    if (!diffs.empty()) status = 1;
    return status;
}

}  // namespace offroad::bench
