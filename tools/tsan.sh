#!/usr/bin/env bash
# ThreadSanitizer check of the GUI tests and the planner's threading (cancellation) tests: the
# tsan preset (build/tsan, RelWithDebInfo, -fsanitize=thread), only the targets it needs, then
# ctest --preset tsan (TSAN_OPTIONS=halt_on_error=1: a report fails its test). Also fails when a
# ThreadSanitizer report appears in the output. Usage: tools/tsan.sh [more ctest arguments]
set -euo pipefail
cd "$(dirname "$0")/.."
# OFFROAD_SHARED_DATA=dir: where ../shared/data is (else the cached or default value).
# ccache when the machine has it (it is not among the dependencies tools/setup-deps.sh installs).
launcher=""
command -v ccache >/dev/null && launcher=ccache
cmake --preset tsan -DOFFROAD_WERROR=ON -DCMAKE_CXX_COMPILER_LAUNCHER="$launcher" \
    ${OFFROAD_SHARED_DATA:+-DOFFROAD_SHARED_DATA="$OFFROAD_SHARED_DATA"} >/dev/null
cmake --build --preset tsan -j "${JOBS:-2}"
log=build/tsan/tsan-ctest.log
ctest --preset tsan --output-on-failure "$@" 2>&1 | tee "$log"
if grep -q "WARNING: ThreadSanitizer" "$log"; then
    echo "tools/tsan.sh: ThreadSanitizer reports, see $log" >&2
    exit 1
fi
echo "tools/tsan.sh: no ThreadSanitizer report"
