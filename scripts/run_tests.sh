#!/usr/bin/env bash
# The whole test suite from a fresh Debian 12 machine: install what is missing, build, run ctest.
# Ends with ctest's summary line; the exit status is ctest's.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build_dir=${TAMP_BUILD_DIR:-$root/build}
bash "$root/scripts/install_deps.sh"
bash "$root/scripts/build.sh"
log=$(mktemp)
status=0
ctest --test-dir "$build_dir" --output-on-failure -j "${TAMP_JOBS:-2}" 2>&1 | tee "$log" || status=$?
echo
grep -E '^[0-9]+% tests passed' "$log" | tail -n 1 || echo "ctest printed no summary (status $status)"
rm -f "$log"
exit "$status"
