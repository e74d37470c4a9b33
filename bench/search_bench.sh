#!/usr/bin/env bash
# Grid search benchmark: `offroad-plan grid` on every MovingAI map in ../shared/data/movingai with
# A* and JPS (passed/failed, wall time, peak RSS), then the 87 M-cell planning-size benchmark
# (bench/offroad-search-bench: clearance inflation, JPS and A* on 1-5 km queries).
# Usage: bench/search_bench.sh [BUILD_DIR] [WORK_DIR]   (Release build expected)
# Exit status 1 when a grid scenario fails or JPS and A* disagree on a planning-size query.
set -euo pipefail
cd "$(dirname "$0")/.."
B=${1:-build/release}
W=${2:-/tmp/offroad-search-bench}
PLAN=$B/app/offroad-plan
SEARCH_BENCH=$B/bench/offroad-search-bench
D=${OFFROAD_SHARED_DATA:-../shared/data}/movingai  # the data: OFFROAD_SHARED_DATA or ../shared/data
mkdir -p "$W"
status=0
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"
if [ -d "$D" ]; then
  printf '%-22s %-6s %-22s %9s %10s\n' map search result wall_s peak_rss_mb
  for map in "$D"/*.map; do
    [ -f "$map.scen" ] || continue
    name=$(basename "$map" .map)
    for search in jps astar; do
      rc=0
      /usr/bin/time -f '%e %M' -o "$W/time.txt" "$PLAN" grid --map "$map" --scen "$map.scen" \
        --search "$search" --out "$W/$name.$search.csv" > "$W/$name.$search.txt" 2>&1 || rc=$?
      [ $rc -eq 0 ] || { echo "FAILED: $name $search: offroad-plan grid exited with status $rc"; status=1; }
      read -r wall rss < <(tail -n 1 "$W/time.txt")  # after "Command exited with ..." on failure
      printf '%-22s %-6s %-22s %9.2f %10.1f\n' "$name" "$search" "$(tail -n 1 "$W/$name.$search.txt")" \
        "$wall" "$(awk -v k="$rss" 'BEGIN { print k / 1024 }')"
    done
  done
else
  echo "$D is absent: MovingAI part skipped"
fi
"$SEARCH_BENCH" all || status=1
exit $status
