#pragma once
// `offroad-bench table`: the paper's Table 2 on our maps, every method in its own child process
// (this executable's hidden `run-method`, so each has its own peak RSS) on the same map,
// clearance and pairs; then the optional route check per method (--check CMD, run as
// `CMD --dir OUT/METHOD --pairs OUT/pairs.csv --report OUT/METHOD/check.csv`), the aggregate
// (report.hpp) and bench/table_plots.py when it is found.

#include <string>
#include <vector>

#include "table_options.hpp"

namespace offroad::bench {

/// Runs the table. child_args: this subcommand's own arguments (after "table"), passed on to
/// every `run-method` child. Returns 0 when every method's child ran to the end, 1 otherwise
/// (the table is written either way). Throws InputError on bad input.
int run_table(const TableOptions& o, const std::vector<std::string>& child_args);

}  // namespace offroad::bench
