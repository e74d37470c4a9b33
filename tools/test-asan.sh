#!/usr/bin/env bash
# Builds the project under AddressSanitizer + UndefinedBehaviorSanitizer (CMake preset `asan`,
# in build/asan: -fsanitize=address,undefined -fno-sanitize-recover=all at -O1 -g1, which keeps
# line numbers in the reports and builds from scratch in 15 min on 2 cores, against 21.5 min at
# -O2 -g) and runs the test suite with it (test preset `asan`: leaks detected, a report aborts
# the test; time limits 4x the Release ones).
# Usage: tools/test-asan.sh [--ci] [more ctest arguments]
#   --ci: leave out the longest tests, which repeat under ASan what shorter ones already cover on
#   larger data (22 of the suite's 32 test minutes, summed, measured at -O2 -g; 16 min of wall
#   time on 2 cores for the whole suite): every MovingAI benchmark file, the hundred demo and
#   Swellendam pairs, and the Swellendam clearance sweep. tools/test.sh (and so
#   .ci/run) runs this mode after the Release suite; without --ci the whole suite runs.
set -euo pipefail
cd "$(dirname "$0")/.."
CTEST_ARGS=()
if [ "${1:-}" = "--ci" ]; then
  shift
  CTEST_ARGS=(-E '^(MovingAi\.SharedBenchmarksAllOptimal|PlannerDemo\.EveryPairRoutedAndCheckedAgainstTheVectors|SwellendamRoutes\.HundredPairsRoutedAndClearOfTheRealObstacles|SwellendamRoutes\.ClearanceHoldsOnTheGroundAtEveryCellSize)$')
fi
bash tools/setup-deps.sh
JOBS="${JOBS:-$(nproc)}"
cmake --preset asan -DOFFROAD_WERROR=ON
cmake --build --preset asan -j "$JOBS"
export QT_QPA_PLATFORM=offscreen
ctest --preset asan -j "$JOBS" "${CTEST_ARGS[@]}" "$@"
