#!/usr/bin/env bash
# The main job from a fresh Debian 12 machine: install what is missing, build, run the demo.
# Until both planners are complete the main job is the AND/OR graph network demo (README).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bash "$root/scripts/install_deps.sh"
bash "$root/scripts/build.sh"
out=${TAMP_RESULTS_DIR:-$root/results}
mkdir -p "$out"
"${TAMP_BUILD_DIR:-$root/build}/apps/tamp" demo --out "$out/clutter_network.dot" "$@"
