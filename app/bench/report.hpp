#pragma once
// The aggregate of `offroad-bench table`: per-method statistics from the children's
// queries.jsonl / summary.json / check.csv, written as OUT/queries.csv, OUT/results.json,
// OUT/table.md (laid out like the paper's Table 2, the paper's own rows beside ours, ratio
// columns) and OUT/machine.json.

#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "table_options.hpp"

namespace offroad::bench {

/// What one method's child left behind.
struct MethodRun {
    std::string name;
    int exit_code = -1;  ///< the child's exit status (-1: killed by a signal)
    double wall_s = 0.0;
    nlohmann::json summary;                    ///< summary.json (null when missing)
    std::vector<nlohmann::json> queries;       ///< queries.jsonl lines
    std::map<std::size_t, std::string> check;  ///< index -> route check problem ("none" = pass)
    bool checked = false;
};

/// Reads OUT/METHOD/{summary.json,queries.jsonl,check.csv}.
MethodRun read_method_run(const std::string& out_dir, const std::string& method, int exit_code,
                          double wall_s, bool checked);

/// CPU model, cores, RAM, build type, OMPL version.
nlohmann::ordered_json machine_description();

/// Writes the four output files into o.out.
void write_report(const TableOptions& o, const std::vector<MethodRun>& runs, double rho_min_m);

}  // namespace offroad::bench
