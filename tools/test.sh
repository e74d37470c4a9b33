#!/usr/bin/env bash
# Installs the dependencies, builds (Release) and runs the whole test suite with ctest, then the
# same suite under AddressSanitizer + UBSan without its longest tests (tools/test-asan.sh --ci).
# This is the README's test command; .ci/run runs it verbatim.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup-deps.sh
JOBS="${JOBS:-$(nproc)}"
cmake --preset release -DOFFROAD_WERROR=ON -DOFFROAD_BUILD_TESTS=ON
cmake --build --preset release -j "$JOBS"
export QT_QPA_PLATFORM=offscreen
ctest --preset release -j "$JOBS"
bash tools/test-asan.sh --ci
