#!/usr/bin/env bash
# Grid search benchmark: `offroad-plan grid` on every MovingAI map in ../shared/data/movingai with
# A* and JPS (passed/failed, wall time, peak RSS), then the 87 M-cell planning-size benchmark
# (SearchBenchmark.* in planner_core_tests: clearance inflation, JPS and A* on 1-5 km queries).
# Usage: bench/search_bench.sh [BUILD_DIR] [WORK_DIR]   (Release build expected)
set -euo pipefail
cd "$(dirname "$0")/.."
B=${1:-build/release}
W=${2:-/tmp/offroad-search-bench}
PLAN=$B/app/offroad-plan
TESTS=$B/tests/planner_core_tests
D=../shared/data/movingai
mkdir -p "$W"
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"
if [ -d "$D" ]; then
  printf '%-22s %-6s %-22s %9s %10s\n' map search result wall_s peak_rss_mb
  for map in "$D"/*.map; do
    [ -f "$map.scen" ] || continue
    name=$(basename "$map" .map)
    for search in jps astar; do
      set +e
      /usr/bin/time -f '%e %M' -o "$W/time.txt" "$PLAN" grid --map "$map" --scen "$map.scen" \
        --search "$search" --out "$W/$name.$search.csv" > "$W/$name.$search.txt" 2>&1
      set -e
      read -r wall rss < "$W/time.txt"
      printf '%-22s %-6s %-22s %9.2f %10.1f\n' "$name" "$search" "$(tail -n 1 "$W/$name.$search.txt")" \
        "$wall" "$(awk -v k="$rss" 'BEGIN { print k / 1024 }')"
    done
  done
else
  echo "$D is absent: MovingAI part skipped"
fi
"$TESTS" --gtest_also_run_disabled_tests --gtest_filter='SearchBenchmark.*' | grep -E '^\[(trees|noise)\]'
