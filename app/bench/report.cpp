#include "report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <thread>

#include <ompl/config.h>

#include "offroad/common/error.hpp"

namespace offroad::bench {

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Statistics of one method over the pairs.
struct Stats {
    std::size_t n = 0;
    std::size_t found = 0;
    double median_s = kNaN, mean_s = kNaN, p95_s = kNaN;
    double prep_s = kNaN, peak_rss_mb = kNaN;
    double length_m = kNaN, ratio_jps = kNaN, ratio_straight = kNaN;
    double csd = kNaN, mod_m = kNaN, max_kappa = kNaN;
    double kappa_ok = kNaN;    ///< share of routes with max |kappa| <= 1.15 / rho_min
    double check_pass = kNaN;  ///< share of routes found that pass the route check
    std::size_t aborts = 0;
};

double mean(const std::vector<double>& v) {
    if (v.empty()) return kNaN;
    double s = 0.0;
    for (const double x : v) s += x;
    return s / static_cast<double>(v.size());
}

/// Nearest-rank quantile q in [0, 1].
double quantile(std::vector<double> v, double q) {
    if (v.empty()) return kNaN;
    std::sort(v.begin(), v.end());
    const auto k = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size())));
    return v[std::min(v.size() - 1, k == 0 ? 0 : k - 1)];
}

double num(const nlohmann::json& j, const char* key) {
    return j.contains(key) && j[key].is_number() ? j[key].get<double>() : kNaN;
}

const MethodRun* find_run(const std::vector<MethodRun>& runs, const std::string& name) {
    for (const auto& r : runs)
        if (r.name == name && r.exit_code == 0) return &r;
    return nullptr;
}

/// Per-pair length of `run`'s route (NaN where none).
std::vector<double> lengths(const MethodRun* run, std::size_t n) {
    std::vector<double> out(n, kNaN);
    if (!run) return out;
    for (const auto& q : run->queries) {
        const auto i = q["index"].get<std::size_t>();
        if (i < n && q["found"].get<bool>()) out[i] = num(q, "length_m");
    }
    return out;
}

Stats stats_of(const MethodRun& run, const std::vector<double>& jps_len, double kappa_limit) {
    Stats s;
    s.n = run.queries.size();
    std::vector<double> times, len, rj, rs, csd, mod, kap;
    std::size_t kappa_ok = 0, passed = 0;
    for (const auto& q : run.queries) {
        times.push_back(num(q, "time_s"));
        if (q.value("status", std::string()).starts_with("abort")) ++s.aborts;
        if (!q["found"].get<bool>()) continue;
        ++s.found;
        const auto i = q["index"].get<std::size_t>();
        const double l = num(q, "length_m");
        len.push_back(l);
        if (i < jps_len.size() && std::isfinite(jps_len[i]) && jps_len[i] > 0.0)
            rj.push_back(l / jps_len[i]);
        if (num(q, "straight_m") > 0.0) rs.push_back(l / num(q, "straight_m"));
        csd.push_back(num(q, "csd"));
        mod.push_back(num(q, "mod_m"));
        kap.push_back(num(q, "max_abs_curvature"));
        if (kap.back() <= kappa_limit) ++kappa_ok;
        const auto c = run.check.find(i);
        if (c != run.check.end() && c->second == "none") ++passed;
    }
    s.median_s = quantile(times, 0.5);
    s.mean_s = mean(times);
    s.p95_s = quantile(times, 0.95);
    s.prep_s = num(run.summary, "prep_s");
    s.peak_rss_mb =
        std::max(num(run.summary, "peak_rss_mb"), num(run.summary, "children_peak_rss_mb"));
    s.length_m = mean(len);
    s.ratio_jps = mean(rj);
    s.ratio_straight = mean(rs);
    s.csd = mean(csd);
    s.mod_m = mean(mod);
    s.max_kappa = kap.empty() ? kNaN : *std::max_element(kap.begin(), kap.end());
    if (s.found > 0) {
        s.kappa_ok = static_cast<double>(kappa_ok) / static_cast<double>(s.found);
        if (run.checked) s.check_pass = static_cast<double>(passed) / static_cast<double>(s.found);
    }
    return s;
}

std::string fmt(double v, const char* f = "%.3g") {
    if (!std::isfinite(v)) return "Inf";
    char b[48];
    std::snprintf(b, sizeof b, f, v);
    return b;
}
std::string pct(double v) {
    return std::isfinite(v) ? fmt(100.0 * v, "%.0f %%") : "–";
}

Json stats_json(const MethodRun& r, const Stats& s) {
    const auto n = [](double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); };
    return {{"method", r.name},
            {"exit_code", r.exit_code},
            {"wall_s", r.wall_s},
            {"pairs", s.n},
            {"found", s.found},
            {"success_rate", s.n ? double(s.found) / double(s.n) : 0.0},
            {"time_median_s", n(s.median_s)},
            {"time_mean_s", n(s.mean_s)},
            {"time_p95_s", n(s.p95_s)},
            {"prep_s", n(s.prep_s)},
            {"peak_rss_mb", n(s.peak_rss_mb)},
            {"length_mean_m", n(s.length_m)},
            {"length_ratio_jps", n(s.ratio_jps)},
            {"length_ratio_straight", n(s.ratio_straight)},
            {"csd_mean", n(s.csd)},
            {"mod_mean_m", n(s.mod_m)},
            {"max_abs_curvature", n(s.max_kappa)},
            {"kappa_within_limit", n(s.kappa_ok)},
            {"check_pass", n(s.check_pass)},
            {"aborts", s.aborts}};
}

void write_queries_csv(const fs::path& path, const std::vector<MethodRun>& runs) {
    std::ofstream f(path);
    if (!f) throw common::InputError(path.string() + ": cannot be written");
    f << "method,index,found,time_s,first_solution_s,length_m,straight_m,csd,mod_m,"
         "max_abs_curvature,check,status\n";
    for (const auto& r : runs)
        for (const auto& q : r.queries) {
            const auto i = q["index"].get<std::size_t>();
            const auto c = r.check.find(i);
            std::string status = q.value("status", std::string());
            std::replace(status.begin(), status.end(), ',', ';');
            std::replace(status.begin(), status.end(), '\n', ' ');
            f << r.name << ',' << i << ',' << (q["found"].get<bool>() ? 1 : 0) << ','
              << num(q, "time_s") << ',' << num(q, "first_solution_s") << ',' << num(q, "length_m")
              << ',' << num(q, "straight_m") << ',' << num(q, "csd") << ',' << num(q, "mod_m")
              << ',' << num(q, "max_abs_curvature") << ',' << (c == r.check.end() ? "" : c->second)
              << ',' << status << "\n";
        }
}

/// The paper's Table 2 (§4): time s, memory GB, CSD 1/m, MOD m, without | with road network.
struct PaperRow {
    const char* method;
    double v[8];
};
const std::vector<PaperRow>& paper_rows(const std::string& map) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    static const std::vector<PaperRow> map1{
        {"A*", {1.35, 1.25, 0.25, 1.0, 0.74, 0.95, 0.16, 1.0}},
        {"JPS", {1.14, 1.12, 0.23, 1.0, 0.56, 0.85, 0.14, 1.0}},
        {"RRT*", {inf, inf, inf, inf, inf, inf, inf, inf}},
        {"Informed RRT*", {inf, inf, inf, inf, inf, inf, inf, inf}},
        {"Proposed", {1.69, 1.28, 0.09, 1.6, 0.89, 1.14, 0.08, 1.8}}};
    static const std::vector<PaperRow> map2{
        {"A*", {1.10, 0.81, 0.35, 1.0, 0.45, 0.23, 0.26, 1.0}},
        {"JPS", {0.90, 0.68, 0.31, 1.0, 0.32, 0.14, 0.20, 1.0}},
        {"RRT*", {inf, inf, inf, inf, inf, inf, inf, inf}},
        {"Informed RRT*", {inf, inf, inf, inf, inf, inf, inf, inf}},
        {"Proposed", {1.39, 0.90, 0.09, 1.4, 1.14, 0.56, 0.04, 1.3}}};
    return map == "map2" ? map2 : map1;
}

}  // namespace

MethodRun read_method_run(const std::string& out_dir, const std::string& method, int exit_code,
                          double wall_s, bool checked) {
    MethodRun r;
    r.name = method;
    r.exit_code = exit_code;
    r.wall_s = wall_s;
    r.checked = checked;
    const fs::path dir = fs::path(out_dir) / method;
    std::ifstream s(dir / "summary.json");
    if (s) r.summary = nlohmann::json::parse(s, nullptr, false);
    std::ifstream q(dir / "queries.jsonl");
    std::string line;
    while (std::getline(q, line))
        if (!line.empty()) r.queries.push_back(nlohmann::json::parse(line));
    std::ifstream c(dir / "check.csv");
    std::getline(c, line);  // header index,problem,...
    while (checked && std::getline(c, line)) {
        const auto comma = line.find(',');
        const auto end = line.find(',', comma + 1);
        if (comma == std::string::npos) continue;
        r.check[std::stoul(line.substr(0, comma))] = line.substr(comma + 1, end - comma - 1);
    }
    return r;
}

nlohmann::ordered_json machine_description() {
    Json m;
    std::ifstream cpu("/proc/cpuinfo");
    std::string line;
    while (std::getline(cpu, line))
        if (line.starts_with("model name")) {
            m["cpu"] = line.substr(line.find(':') + 2);
            break;
        }
    m["cores"] = std::thread::hardware_concurrency();
    std::ifstream mem("/proc/meminfo");
    while (std::getline(mem, line))
        if (line.starts_with("MemTotal:")) {
            m["ram_gb"] = std::stod(line.substr(9)) / (1024.0 * 1024.0);
            break;
        }
    m["build_type"] = OFFROAD_BUILD_TYPE;
    m["ompl"] = std::to_string(OMPL_MAJOR_VERSION) + "." + std::to_string(OMPL_MINOR_VERSION) +
                "." + std::to_string(OMPL_PATCH_VERSION);
    std::ifstream load("/proc/loadavg");  // 1, 5 and 15 min load when the table was written
    if (std::getline(load, line)) m["loadavg_at_end"] = line.substr(0, line.find(" ", 15));
    return m;
}

namespace {

void write_markdown(const TableOptions& o, const std::vector<MethodRun>& runs,
                    const std::vector<Stats>& stats, const Json& machine, double rho) {
    std::ofstream f(fs::path(o.out) / "table.md");
    f << "# offroad-bench table: " << o.map_name << "\n\n";
    const auto& s0 = runs.front().summary;
    f << stats.front().n << " pairs, clearance " << fmt(o.clearance_m) << " m, time limit "
      << fmt(o.time_limit_s) << " s per query, cell " << fmt(num(s0, "cell_size_m")) << " m, "
      << fmt(num(s0, "cells") / 1e6) << " M cells" << (o.quick ? " (quick mode)" : "")
      << ", peers' clearance grid: "
      << (o.peer_rule() == search::CellDistance::centres ? "cell centres" : "cell squares") << ". "
      << "Machine: " << machine.value("cpu", std::string("?")) << ", " << machine["cores"]
      << " cores, " << fmt(machine.value("ram_gb", 0.0)) << " GB RAM, " << OFFROAD_BUILD_TYPE
      << " build, OMPL " << machine.value("ompl", std::string()) << ". "
      << (o.jobs > 1 ? std::to_string(o.jobs) +
                           " method processes ran at once (--jobs), the OMPL peers last.\n\n"
                     : std::string("One method process at a time.\n\n"));
    const MethodRun* proposed = find_run(runs, "proposed");
    const Stats* ps = nullptr;
    for (std::size_t i = 0; i < runs.size(); ++i)
        if (&runs[i] == proposed) ps = &stats[i];
    f << "| Method | Success | Time mean (s) | median | p95 | Prep (s) | Memory (GB) | CSD (1/m) "
         "| MOD (m) | Length / JPS | Length / straight | max abs kappa (1/m) | kappa <= 1.15/rho "
         "| Drivable (check) | proposed / this: p95 time, memory |\n";
    f << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (std::size_t i = 0; i < runs.size(); ++i) {
        const auto& s = stats[i];
        const bool ok = runs[i].exit_code == 0;
        f << "| " << runs[i].name << (ok ? "" : " (child failed)") << " | "
          << fmt(100.0 * double(s.found) / double(std::max<std::size_t>(1, s.n)), "%.0f %%")
          << " | " << fmt(s.mean_s) << " | " << fmt(s.median_s) << " | " << fmt(s.p95_s) << " | "
          << fmt(s.prep_s) << " | " << fmt(s.peak_rss_mb / 1024.0) << " | " << fmt(s.csd) << " | "
          << fmt(s.mod_m) << " | " << fmt(s.ratio_jps, "%.3f") << " | "
          << fmt(s.ratio_straight, "%.3f") << " | " << fmt(s.max_kappa) << " | " << pct(s.kappa_ok)
          << " | " << (runs[i].checked ? pct(s.check_pass) : "not checked") << " | "
          << (ps ? fmt(ps->p95_s / s.p95_s) + ", " + fmt(ps->peak_rss_mb / s.peak_rss_mb) : "–")
          << " |\n";
    }
    f << "\nTimes are over all queries (a failed one counts with the time it took; the OMPL "
         "planners are anytime and use the whole limit, their first-solution times are in "
         "queries.csv). Memory is the method process's peak RSS (map included; Dubins RRT*: the "
         "largest of it and its per-query children). CSD, MOD, lengths over the routes found. "
         "Vehicle limit 1/rho_min = "
      << fmt(1.0 / rho) << " 1/m (rho_min " << fmt(rho) << " m).\n\n";
    f << "## The paper's Table 2, " << (o.paper_map == "map2" ? "Map 2" : "Map 1")
      << " (i5-8265U, 16 GB; their map, not this one)\n\n"
      << "| Method | Time (s) | Memory (GB) | CSD | MOD (m) | Time (s), roads | Memory (GB), roads "
         "| CSD, roads | MOD (m), roads |\n|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& row : paper_rows(o.paper_map)) {
        f << "| paper: " << row.method;
        for (const double v : row.v) f << " | " << fmt(v);
        f << " |\n";
    }
    const auto& pp = paper_rows(o.paper_map).back().v;
    const auto ratio_line = [&](const char* name, const char* paper, double time, double mem_gb) {
        const MethodRun* r = find_run(runs, name);
        for (std::size_t i = 0; r && i < runs.size(); ++i)
            if (&runs[i] == r)
                f << "| ours " << name << " / " << paper << " | " << fmt(stats[i].mean_s / time)
                  << " (time) | " << fmt(stats[i].peak_rss_mb / 1024.0 / mem_gb) << " (memory) |\n";
    };
    f << "\n| ratio | time mean | memory |\n|---|---|---|\n";
    // With trails against the paper's run with roads; without against its run without.
    ratio_line("proposed", "paper proposed, roads", pp[4], pp[5]);
    ratio_line("proposed-no-trails", "paper proposed, no roads", pp[0], pp[1]);
}

}  // namespace

void write_report(const TableOptions& o, const std::vector<MethodRun>& runs, double rho_min_m) {
    if (runs.empty()) return;
    const fs::path out(o.out);
    const std::size_t n = runs.front().queries.size();
    const auto jps_len = lengths(find_run(runs, "jps"), n);
    std::vector<Stats> stats;
    Json methods = Json::array();
    for (const auto& r : runs) {
        stats.push_back(stats_of(r, jps_len, 1.15 / rho_min_m));
        methods.push_back(stats_json(r, stats.back()));
    }
    const Json machine = machine_description();
    std::ofstream(out / "machine.json") << machine.dump(2) << "\n";
    write_queries_csv(out / "queries.csv", runs);
    Json all;
    all["map"] = o.map_name;
    all["pairs"] = n;
    all["clearance_m"] = o.clearance_m;
    all["time_limit_s"] = o.time_limit_s;
    all["quick"] = o.quick;
    all["rho_min_m"] = rho_min_m;
    all["machine"] = machine;
    all["methods"] = methods;
    Json queries = Json::object();
    for (const auto& r : runs) queries[r.name] = r.queries;
    all["queries"] = queries;
    std::ofstream(out / "results.json") << all.dump(1) << "\n";
    write_markdown(o, runs, stats, machine, rho_min_m);
}

}  // namespace offroad::bench
