#!/usr/bin/env bash
# Builds the libFuzzer targets (CMake preset `fuzz`: clang 14, ASan + UBSan) and runs each for
# SECONDS (default 60), seeded from tests/data and fuzz/seeds (only the targets named are built). New inputs the fuzzer keeps go to
# build/fuzz/corpus/TARGET/ (not committed); a crash, leak or sanitizer report is stored as
# fuzz/crashes/TARGET/crash-* (commit it with its regression test) and makes the script exit 1.
# Usage: tools/fuzz.sh [SECONDS] [TARGET...]   (targets: fuzz_profile fuzz_movingai fuzz_vector
# fuzz_raster fuzz_pairs fuzz_route fuzz_dem fuzz_landcover fuzz_project; default all). Installs what it needs first
# (tools/setup-deps.sh --fuzz: the project's packages and clang-14, libclang-rt-14-dev).
set -euo pipefail
cd "$(dirname "$0")/.."
SECONDS_EACH=${1:-60}; shift || true
TARGETS=("$@")
[ ${#TARGETS[@]} -gt 0 ] || TARGETS=(fuzz_profile fuzz_movingai fuzz_vector fuzz_raster fuzz_pairs fuzz_route fuzz_dem fuzz_landcover fuzz_project)
bash tools/setup-deps.sh --fuzz
cmake --preset fuzz > /dev/null
cmake --build --preset fuzz -j "${JOBS:-$(nproc)}" --target "${TARGETS[@]}"
seeds() {  # the committed inputs of each target's format
  case $1 in
    fuzz_profile) ls fuzz/seeds/profile_*.json tests/data/bad/profile_*.json ;;
    fuzz_movingai) ls tests/data/movingai/* tests/data/bad/movingai_* ;;
    fuzz_vector) ls tests/data/*.geojson tests/data/bad/vector_*.geojson ;;
    fuzz_raster) ls tests/data/bad/raster_*.tif tests/data/bad/dem_*.tif ;;
    fuzz_pairs) ls tests/data/bad/pairs_*.csv bench/results/*/pairs.csv ;;
    fuzz_route) ;;  # bytes drive a FuzzedDataProvider: no file format to seed from
    # FuzzedDataProvider inputs that decode to well-formed rasters (fuzz/seeds/make_terrain_seeds.py)
    fuzz_dem|fuzz_landcover) ls fuzz/seeds/terrain_*.bin ;;
    fuzz_project) ls tests/data/projects/*.offroad ;;
  esac
}
status=0
for t in "${TARGETS[@]}"; do
  corpus=build/fuzz/corpus/$t; crashes=fuzz/crashes/$t
  mkdir -p "$corpus" "$crashes"
  for f in $(seeds "$t"); do cp -n "$f" "$corpus/" 2>/dev/null || true; done
  echo "== $t: $SECONDS_EACH s"
  if ! ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
      "build/fuzz/fuzz/$t" -max_total_time="$SECONDS_EACH" -rss_limit_mb=2048 -timeout=20 \
      -artifact_prefix="$crashes/" -print_final_stats=1 "$corpus" 2>&1 | tee "build/fuzz/$t.log" |
      grep -E "^#[0-9]+[[:space:]]+(INITED|DONE)|stat::|ERROR|SUMMARY|artifact"; then
    :
  fi
  if [ -n "$(ls -A "$crashes" 2>/dev/null)" ]; then echo "== $t: findings in $crashes"; status=1; fi
  rmdir "$crashes" 2>/dev/null || true
done
exit $status
