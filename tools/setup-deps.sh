#!/usr/bin/env bash
# Installs every build and test dependency of offroad-planner from Debian packages.
# Idempotent: packages already present are left alone. Uses sudo when not root.
# --fuzz also installs clang 14 and its runtime (libFuzzer, sanitizers) for tools/fuzz.sh.
set -euo pipefail

PACKAGES=(
  build-essential cmake ninja-build pkg-config git
  libgdal-dev gdal-bin python3-gdal  # python3-gdal: tests/osm_window_check.py
  libeigen3-dev libboost-dev libnanoflann-dev libompl-dev
  libboost-serialization-dev libboost-filesystem-dev libboost-system-dev  # named by ompl.pc
  libgtest-dev libgmock-dev nlohmann-json3-dev libcli11-dev
  qt6-base-dev qt6-base-dev-tools qt6-tools-dev qt6-tools-dev-tools qt6-l10n-tools
  qt6-svg-dev qt6-positioning-dev qt6-charts-dev libgl-dev
  xvfb xauth
  python3 universal-ctags  # tools/check_function_size.py (a ctest test)
  python3-matplotlib  # bench/table_plots.py (offroad-bench table plots)
)
if [ "${1:-}" = "--fuzz" ]; then PACKAGES+=(clang-14 libclang-rt-14-dev); fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then SUDO="sudo"; else
    echo "setup-deps: not root and sudo is missing; install: ${PACKAGES[*]}" >&2; exit 1
  fi
fi

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup-deps: all ${#PACKAGES[@]} packages already installed"
  exit 0
fi

echo "setup-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "setup-deps: done"
