#!/usr/bin/env bash
# Line coverage that the fuzz corpora reach: builds the named libFuzzer targets with clang's
# source-based coverage (-fprofile-instr-generate -fcoverage-mapping, no sanitizers) in
# build/fuzz-cov, runs each once over its corpus (build/fuzz/corpus/TARGET, as tools/fuzz.sh left
# it, plus its seeds), merges the profiles and prints llvm-cov's report for the given source
# files (default: the terrain loaders, planner_core/src/terrain/{gdal_warp,landcover,terrain}.cpp).
# Usage: tools/fuzz-coverage.sh [TARGET...] [-- FILE...]   (default targets: fuzz_dem fuzz_landcover)
set -euo pipefail
cd "$(dirname "$0")/.."
TARGETS=(); FILES=()
while [ $# -gt 0 ] && [ "$1" != "--" ]; do TARGETS+=("$1"); shift; done
[ "${1:-}" = "--" ] && shift
FILES=("$@")
[ ${#TARGETS[@]} -gt 0 ] || TARGETS=(fuzz_dem fuzz_landcover)
[ ${#FILES[@]} -gt 0 ] || FILES=(planner_core/src/terrain/gdal_warp.cpp planner_core/src/terrain/landcover.cpp planner_core/src/terrain/terrain.cpp)
bash tools/setup-deps.sh --fuzz
B=build/fuzz-cov
cmake -S . -B "$B" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++-14 \
  -DCMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link -fprofile-instr-generate -fcoverage-mapping" \
  -DCMAKE_EXE_LINKER_FLAGS="-fprofile-instr-generate" -DOFFROAD_BUILD_FUZZERS=ON \
  -DOFFROAD_BUILD_TESTS=OFF -DOFFROAD_BUILD_GUI=OFF > /dev/null
cmake --build "$B" -j "${JOBS:-$(nproc)}" --target "${TARGETS[@]}"
rm -f "$B"/*.profraw
objects=()
for t in "${TARGETS[@]}"; do
  inputs=(fuzz/seeds)
  [ -d "build/fuzz/corpus/$t" ] && inputs+=("build/fuzz/corpus/$t")
  LLVM_PROFILE_FILE="$B/$t.profraw" "$B/fuzz/$t" -runs=0 "${inputs[@]}" > "$B/$t.cov.log" 2>&1 || true
  echo "$t: $(grep -cE '^#[0-9]+' "$B/$t.cov.log" || true) progress lines, $(grep -oE 'INITED cov: [0-9]+' "$B/$t.cov.log" | head -1)"
  objects+=(-object "$B/fuzz/$t")
done
llvm-profdata-14 merge -sparse "$B"/*.profraw -o "$B/merged.profdata"
llvm-cov-14 report "${objects[@]:1}" -instr-profile="$B/merged.profdata" "${FILES[@]}"
