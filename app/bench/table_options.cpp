#include "table_options.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "offroad/common/error.hpp"
#include "offroad/planner/defaults.hpp"
#include "offroad/route/pairs_csv.hpp"

namespace offroad::bench {

using common::InputError;

const std::vector<std::string>& all_methods() {
    static const std::vector<std::string> names{"proposed",
                                                "proposed-no-trails",
                                                "proposed+smooth",
                                                "jps",
                                                "astar",
                                                "rrtstar",
                                                "informed_rrtstar",
                                                "dubins_rrtstar",
                                                "hybrid_astar_whole",
                                                "straight"};
    return names;
}

void TableOptions::add_to(CLI::App& app) {
    app.add_option("--map", map_name, "Name of the map (the table's title)")->required();
    map.add_to(app);
    app.add_option("--pairs", pairs, "Start/goal pairs CSV (offroad-bench pairs); else sampled");
    app.add_option("--count", count, "Pairs to sample, or the first N rows of --pairs (100)");
    app.add_option("--seed", seed, "Random seed of the sampled pairs (1)");
    app.add_option("--min-distance", min_distance_m, "Sampled pairs this far apart, m (1000)");
    app.add_option("--methods", methods,
                   "Comma-separated methods, or all: proposed, proposed-no-trails, "
                   "proposed+smooth, jps, astar, rrtstar, informed_rrtstar, dubins_rrtstar, "
                   "hybrid_astar_whole, straight (default all)");
    app.add_option("--out", out, "Output directory")->required();
    app.add_option("--time-limit-s", time_limit_s, "Seconds per query for every method (10)");
    app.add_option("--clearance", clearance_m,
                   "Clearance from obstacles in metres, every method (default " +
                       planner::format_default(clearance_m) + ")");
    app.add_flag("--quick", quick,
                 "CI mode: 10 pairs >= 300 m apart, 0.3 s per query unless given");
    app.add_option("--check", check,
                   "Route checker command prefix; run as CMD --dir DIR/METHOD --pairs "
                   "DIR/pairs.csv --report DIR/METHOD/check.csv (e.g. offroad-route-check with "
                   "the map's obstacle options)");
    app.add_option("--jobs", jobs,
                   "Method processes run at the same time (1). The OMPL peers (fixed time per "
                   "query) are started last, so with N <= cores the timed methods run first, "
                   "each on a core of its own");
    app.add_option("--paper-map", paper_map,
                   "Which of the paper's maps' rows to show beside ours: map1 or map2 (map1)");
    app.add_option("--peer-grid", peer_grid,
                   "How the peers' clearance grid measures distance to obstacles: cell-squares "
                   "(every point of a free cell keeps the clearance: the planner's guaranteed "
                   "rule) or centres (centre to centre: the planner's first try, whose routes it "
                   "then checks against the vectors) (default cell-squares)");
}

search::CellDistance TableOptions::peer_rule() const {
    if (peer_grid == "cell-squares") return search::CellDistance::cell_squares;
    if (peer_grid == "centres") return search::CellDistance::centres;
    throw InputError("--peer-grid " + peer_grid + ": expected cell-squares or centres");
}

std::vector<std::string> TableOptions::method_list() const {
    if (methods == "all") return all_methods();
    std::vector<std::string> wanted;
    std::stringstream ss(methods);
    std::string item;
    while (std::getline(ss, item, ',')) {
        if (item.empty()) continue;
        if (std::find(all_methods().begin(), all_methods().end(), item) == all_methods().end())
            throw InputError("--methods " + methods + ": unknown method '" + item + "'");
        wanted.push_back(item);
    }
    if (wanted.empty()) throw InputError("--methods " + methods + ": no method named");
    std::vector<std::string> ordered;
    for (const auto& m : all_methods())
        if (std::find(wanted.begin(), wanted.end(), m) != wanted.end()) ordered.push_back(m);
    return ordered;
}

void TableOptions::apply_quick(const CLI::App& app) {
    if (!quick) return;
    if (app.count("--count") == 0) count = 10;
    if (app.count("--time-limit-s") == 0) time_limit_s = 0.3;
    if (app.count("--min-distance") == 0) min_distance_m = 300.0;
}

namespace {

BenchPair to_pair(const route::PairRow& row, const geo::PlanningFrame& frame,
                  const std::string& where) {
    BenchPair p;
    p.start = row.start;
    p.goal = row.goal;
    const auto s = frame.wgs84_to_planning(p.start.lon_deg, p.start.lat_deg);
    const auto g = frame.wgs84_to_planning(p.goal.lon_deg, p.goal.lat_deg);
    if (!s || !g) throw InputError(where + ": a point cannot be projected to the planning CRS");
    p.start_m = *s;
    p.goal_m = *g;
    const double dx = g->x - s->x;
    const double dy = g->y - s->y;
    const double towards = std::atan2(dy, dx);  // no bearing: face the other end
    p.start_heading_rad =
        p.start.bearing_deg
            ? frame.bearing_to_heading(s->x, s->y, *p.start.bearing_deg).value_or(towards)
            : towards;
    p.goal_heading_rad =
        p.goal.bearing_deg
            ? frame.bearing_to_heading(g->x, g->y, *p.goal.bearing_deg).value_or(towards)
            : towards;
    return p;
}

}  // namespace

std::vector<BenchPair> read_bench_pairs(const std::string& path, const geo::PlanningFrame& frame,
                                        std::size_t max_rows) {
    const auto rows = route::read_pairs_file(path);
    std::vector<BenchPair> pairs;
    for (std::size_t i = 0; i < rows.size() && pairs.size() < max_rows; ++i)
        pairs.push_back(to_pair(rows[i], frame, path + ": row " + std::to_string(i + 1)));
    if (pairs.empty()) throw InputError(path + ": no pairs");
    return pairs;
}

}  // namespace offroad::bench
