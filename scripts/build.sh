#!/usr/bin/env bash
# Configures and builds the testbed out of source in build/ (Release by default).
# Usage: scripts/build.sh [extra cmake -D options...]   e.g. -DTAMP_SANITIZE=ON
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build_dir=${TAMP_BUILD_DIR:-$root/build}
cmake -S "$root" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE="${TAMP_BUILD_TYPE:-Release}" "$@" >/dev/null
cmake --build "$build_dir" -j "${TAMP_JOBS:-2}"
