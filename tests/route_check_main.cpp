// offroad-route-check: the test-only vector route checker as a command, for benchmarks:
//   offroad-route-check --dir D --pairs P.csv [--clearance M] [--tolerance M] [--epsg N]
//       [--obstacles F[:BUFFER_M] ...] [--waterways F ...] [--bridges F ...] [--map RASTER]
//       [--max-curvature K] [--dem DEM [--max-slope DEG [--slope-tolerance DEG]] [--ways F ...]]
//       [--grid GRID.tif --profile FILE.json|PRESET [--eta-tolerance FRACTION]] [--report CSV]
// Checks D/route_NNN.geojson for every pair NNN of P.csv (the planner writes one per routed
// pair; a pair without a file was not routed and is counted as such) against the original
// vector files, the terrain slope under the route (own gdalwarp + gdaldem slope of DEM in
// EPSG:N, sampled every 1 m; limit DEG + tolerance, default 1; --ways: not within half the width
// + 1 m of a car's mapped road or track of F, VectorRouteChecker::set_engineered_ways) and the
// route's eta_s
// (recomputed from GRID's class bytes, the profile's speeds and the grade from DEM or the
// route's Z; --max-slope also sets the profile's slope limit, as in offroad-plan; default
// tolerance 0.02 = 2 %); prints one line per failed route and "N passed,
// M failed, K not routed"; --report writes index,problem,max_slope_deg,eta_s,recomputed_eta_s
// per checked route.
//   offroad-route-check connected --grid GRID.tif --clearance M --pairs P.csv [--out CSV]
//       [--profile FILE.json|PRESET]
// Whether each pair's start and goal are connected on GRID through cells that are traversable
// (with a profile: of a speed > 0) and more than M from every blocked cell (test::
// GridConnectivity); writes index,connected,why per pair to CSV (default stdout) and
// "N connected, M not connected" (stdout with --out, else stderr).
// Exit status: 0 when every route checked passed and at least one was checked (connected: when
// every pair was answered); 1 when a route failed or none was checked; 2 on bad input (unknown
// option, missing value, a file or the directory that cannot be read, a malformed pairs file),
// with one line on stderr naming it.

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/route_checker.hpp"

namespace {

/// A bad command line or input file: reported on one line, exit status 2.
struct InputError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct Options {
    std::string dir;
    std::string pairs;
    double clearance_m = 1.2;
    double tolerance_m = 0.5;
    double max_curvature = 0.0;
    int epsg = 32734;
    std::vector<offroad::test::ObstacleSource> sources;
    std::vector<std::string> bridges;
    std::vector<std::string> ways;  ///< --ways: mapped ways the slope check leaves out
    std::string map;
    std::string dem;
    std::optional<double> max_slope_deg;
    double slope_tolerance_deg = 1.0;
    std::string grid;
    std::string profile;
    double eta_tolerance = 0.02;
    std::string report;
};

/// Options of `offroad-route-check connected`.
struct ConnectedOptions {
    std::string grid;
    std::optional<double> clearance_m;
    std::string pairs;
    std::string out;
    std::string profile;
};

struct PairEnds {
    double start_lon, start_lat, goal_lon, goal_lat;
};

double number(const std::string& text, const std::string& what) {
    try {
        std::size_t used = 0;
        const double v = std::stod(text, &used);
        if (used == text.size()) return v;
    } catch (const std::exception&) {
    }
    throw InputError(what + ": '" + text + "' is not a number");
}

int epsg_code(const std::string& text) {
    const double v = number(text, "--epsg");
    if (v != std::floor(v) || v < 1.0 || v > 999999.0)
        throw InputError("--epsg: '" + text + "' is not an EPSG code");
    return static_cast<int>(v);
}

/// FILE or FILE:BUFFER_M.
offroad::test::ObstacleSource obstacle_source(const std::string& v) {
    const auto colon = v.rfind(':');
    if (colon == std::string::npos) return {v, 0.0, false};
    return {v.substr(0, colon), number(v.substr(colon + 1), "--obstacles " + v), false};
}

/// Sets the route check's option k to v; false when k is not one of them.
bool set_option(Options& o, const std::string& k, const std::string& v) {
    if (k == "--dir")
        o.dir = v;
    else if (k == "--pairs")
        o.pairs = v;
    else if (k == "--clearance")
        o.clearance_m = number(v, k);
    else if (k == "--tolerance")
        o.tolerance_m = number(v, k);
    else if (k == "--max-curvature")
        o.max_curvature = number(v, k);
    else if (k == "--epsg")
        o.epsg = epsg_code(v);
    else if (k == "--bridges")
        o.bridges.push_back(v);
    else if (k == "--ways")
        o.ways.push_back(v);
    else if (k == "--waterways")
        o.sources.push_back({v, 1.5, true});
    else if (k == "--obstacles")
        o.sources.push_back(obstacle_source(v));
    else if (k == "--map")
        o.map = v;
    else if (k == "--dem")
        o.dem = v;
    else if (k == "--max-slope")
        o.max_slope_deg = number(v, k);
    else if (k == "--slope-tolerance")
        o.slope_tolerance_deg = number(v, k);
    else if (k == "--grid")
        o.grid = v;
    else if (k == "--profile")
        o.profile = v;
    else if (k == "--eta-tolerance")
        o.eta_tolerance = number(v, k);
    else if (k == "--report")
        o.report = v;
    else
        return false;
    return true;
}

Options parse(int argc, char** argv) {
    Options o;
    for (int i = 1; i < argc; i += 2) {
        const std::string k = argv[i];
        if (i + 1 >= argc) throw InputError("option " + k + " needs a value");
        if (!set_option(o, k, argv[i + 1])) throw InputError("unknown option " + k);
    }
    if (o.dir.empty()) throw InputError("--dir DIR is required");
    if (o.pairs.empty()) throw InputError("--pairs FILE.csv is required");
    if (!std::filesystem::is_directory(o.dir)) throw InputError(o.dir + ": no such directory");
    if (o.max_slope_deg && o.dem.empty()) throw InputError("--max-slope needs --dem FILE");
    if (o.grid.empty() != o.profile.empty())
        throw InputError("--grid FILE.tif and --profile FILE|PRESET go together (the ETA check)");
    for (const auto& f : {o.dem, o.grid})
        if (!f.empty() && !std::filesystem::exists(f)) throw InputError(f + ": no such file");
    return o;
}

ConnectedOptions parse_connected(int argc, char** argv) {
    ConnectedOptions o;
    for (int i = 2; i < argc; i += 2) {
        const std::string k = argv[i];
        if (i + 1 >= argc) throw InputError("option " + k + " needs a value");
        const std::string v = argv[i + 1];
        if (k == "--grid")
            o.grid = v;
        else if (k == "--clearance")
            o.clearance_m = number(v, k);
        else if (k == "--pairs")
            o.pairs = v;
        else if (k == "--out")
            o.out = v;
        else if (k == "--profile")
            o.profile = v;
        else
            throw InputError("connected: unknown option " + k);
    }
    if (o.grid.empty()) throw InputError("connected: --grid FILE.tif is required");
    if (!o.clearance_m) throw InputError("connected: --clearance M is required");
    if (o.pairs.empty()) throw InputError("connected: --pairs FILE.csv is required");
    if (!std::filesystem::exists(o.grid)) throw InputError(o.grid + ": no such file");
    return o;
}

/// The pairs of a start_lon,start_lat,start_bearing,goal_lon,goal_lat,goal_bearing CSV file.
std::vector<PairEnds> read_pairs(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw InputError(path + ": pairs file cannot be opened");
    std::string line;
    const auto strip = [](std::string& s) {
        while (!s.empty() && (s.back() == '\r' || s.back() == ' ')) s.pop_back();
    };
    if (!std::getline(in, line)) throw InputError(path + ": pairs file is empty");
    strip(line);
    if (line != "start_lon,start_lat,start_bearing,goal_lon,goal_lat,goal_bearing")
        throw InputError(path + ": not a pairs file (header: " + line + ")");
    std::vector<PairEnds> pairs;
    for (int line_no = 2; std::getline(in, line); ++line_no) {
        strip(line);
        if (line.empty()) continue;
        std::vector<std::string> f;
        std::stringstream ss(line);
        for (std::string item; std::getline(ss, item, ',');) f.push_back(item);
        if (line.back() == ',') f.emplace_back();
        const std::string where = path + ": line " + std::to_string(line_no);
        if (f.size() != 6) throw InputError(where + ": expected 6 fields");
        pairs.push_back(
            {number(f[0], where), number(f[1], where), number(f[3], where), number(f[4], where)});
    }
    if (pairs.empty()) throw InputError(path + ": no pairs");
    return pairs;
}

/// The checker with every check the options ask for.
std::unique_ptr<offroad::test::VectorRouteChecker> make_checker(const Options& o) {
    auto checker =
        std::make_unique<offroad::test::VectorRouteChecker>(o.sources, o.bridges, o.epsg, o.map);
    if (!o.dem.empty()) checker->set_dem(o.dem);
    if (o.max_slope_deg) checker->set_slope_limit(o.dem, *o.max_slope_deg, o.slope_tolerance_deg);
    if (!o.ways.empty()) checker->set_engineered_ways(o.ways);
    if (!o.grid.empty()) {
        auto profile = offroad::test::EtaProfile::from_spec(o.profile);
        // As offroad-plan: --max-slope overrides the profile's (and so its default g_c).
        if (o.max_slope_deg) profile.max_slope_deg = *o.max_slope_deg;
        checker->set_eta_check(o.grid, profile, o.eta_tolerance);
    }
    return checker;
}

int run(const Options& o) {
    const auto pairs = read_pairs(o.pairs);
    const auto checker = make_checker(o);
    std::ofstream report;
    if (!o.report.empty()) {
        report.open(o.report);
        if (!report) throw InputError(o.report + ": cannot be written");
        report << "index,problem,max_slope_deg,eta_s,recomputed_eta_s\n";
    }
    int passed = 0;
    int failed = 0;
    int not_routed = 0;
    for (std::size_t index = 0; index < pairs.size(); ++index) {
        char name[48];
        std::snprintf(name, sizeof name, "route_%03zu.geojson", index);
        const auto path = std::filesystem::path(o.dir) / name;
        if (!std::filesystem::exists(path)) {
            ++not_routed;
            continue;
        }
        const auto& p = pairs[index];
        const auto v = checker->verdict(path.string(), o.clearance_m, o.tolerance_m, p.start_lon,
                                        p.start_lat, p.goal_lon, p.goal_lat, 1.0, o.max_curvature);
        if (v.ok()) {
            ++passed;
        } else {
            ++failed;
            std::cout << "pair " << index << ": " << to_string(v.problem) << ": " << v.message
                      << "\n";
        }
        if (report.is_open()) {
            const auto slope = checker->slope_along(path.string());
            const auto eta = checker->recompute_eta_s(path.string());
            report << index << "," << to_string(v.problem) << ","
                   << (slope ? slope->max_slope_deg : std::nan("")) << ","
                   << checker->route_eta_s(path.string()).value_or(std::nan("")) << ","
                   << eta.value_or(std::nan("")) << "\n";
        }
    }
    std::cout << passed << " passed, " << failed << " failed, " << not_routed << " not routed\n";
    if (passed + failed == 0) {
        std::cerr << "offroad-route-check: no route checked: " << o.dir
                  << " has no route_NNN.geojson for any of the " << pairs.size() << " pairs of "
                  << o.pairs << "\n";
        return 1;
    }
    return failed == 0 ? 0 : 1;
}

int run_connected(const ConnectedOptions& o) {
    const auto pairs = read_pairs(o.pairs);
    std::optional<offroad::test::EtaProfile> profile;
    if (!o.profile.empty()) profile = offroad::test::EtaProfile::from_spec(o.profile);
    const offroad::test::GridConnectivity grid(o.grid, *o.clearance_m,
                                               profile ? &*profile : nullptr);
    std::ofstream file;
    if (!o.out.empty()) {
        file.open(o.out);
        if (!file) throw InputError(o.out + ": cannot be written");
    }
    std::ostream& out = o.out.empty() ? std::cout : file;
    out << "index,connected,why\n";
    int connected = 0;
    for (std::size_t i = 0; i < pairs.size(); ++i) {
        const auto& p = pairs[i];
        const auto a = grid.connected(p.start_lon, p.start_lat, p.goal_lon, p.goal_lat);
        connected += a.connected ? 1 : 0;
        out << i << "," << (a.connected ? 1 : 0) << "," << a.why << "\n";
    }
    (o.out.empty() ? std::cerr : std::cout)
        << connected << " connected, " << pairs.size() - static_cast<std::size_t>(connected)
        << " not connected (" << grid.usable_cells() << " usable cells)\n";
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    try {
        if (argc > 1 && std::string(argv[1]) == "connected")
            return run_connected(parse_connected(argc, argv));
        return run(parse(argc, argv));
    } catch (const std::exception& e) {  // InputError, and the checker's errors on its inputs
        std::cerr << "offroad-route-check: error: " << e.what() << "\n";
        return 2;
    }
}
