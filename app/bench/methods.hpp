#pragma once
// The per-method child of `offroad-bench table` (hidden subcommand `run-method`): loads the map,
// reads OUT/pairs.csv, prepares the method once (timed), runs every query and writes
// OUT/METHOD/queries.jsonl (one JSON line per query: found, time, length, CSD, MOD, max |kappa|),
// OUT/METHOD/route_NNN.geojson per route found and OUT/METHOD/summary.json (preparation time,
// map build time, peak RSS of this process and of its query children).

#include "table_options.hpp"

namespace offroad::bench {

/// Runs o.method on every pair; returns the exit status (0). Throws InputError on bad input.
int run_method(const TableOptions& o);

}  // namespace offroad::bench
