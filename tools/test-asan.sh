#!/usr/bin/env bash
# Builds the project under AddressSanitizer + UndefinedBehaviorSanitizer (CMake preset `asan`:
# RelWithDebInfo, -fsanitize=address,undefined -fno-sanitize-recover=all, in build/asan) and runs
# the whole test suite with it (test preset `asan`: leaks detected, a report aborts the test).
# .ci/run runs it after tools/test.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup-deps.sh
JOBS="${JOBS:-$(nproc)}"
cmake --preset asan -DOFFROAD_WERROR=ON
cmake --build --preset asan -j "$JOBS"
export QT_QPA_PLATFORM=offscreen
ctest --preset asan -j "$JOBS"
