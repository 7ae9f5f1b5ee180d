#!/usr/bin/env bash
# The whole test suite from a fresh Debian 12 machine: install what is missing, build, run ctest.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bash "$root/scripts/install_deps.sh"
bash "$root/scripts/build.sh"
ctest --test-dir "${TAMP_BUILD_DIR:-$root/build}" --output-on-failure -j "${TAMP_JOBS:-2}"
