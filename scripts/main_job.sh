#!/usr/bin/env bash
# The main job from a fresh Debian 12 machine: install what is missing, build, compare TMP-IDAN
# with the grounded PDDL A* baseline on the clutter domain (symbolic world: the blocking
# structure of seeded scenes, the same instances and failure seeds for every planner), print the
# paper's Table 2 layout side by side and write plots. About two minutes on 2 cores.
#
# Sweep 1: 4..64 objects (the paper's range), 3 seeds, four planners, 3 s of task planning per
#          PDDL run (runs that hit it are reported as time_limit, not dropped).
# Sweep 2: 128..2048 objects, TMP-IDAN and the strongest PDDL configuration found
#          (A* + h_FF, chain encoding, relevant objects only), to see the trend of each.
# Extra arguments go to both sweeps (e.g. --failures).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bash "$root/scripts/install_deps.sh"
bash "$root/scripts/build.sh"
tamp="${TAMP_BUILD_DIR:-$root/build}/apps/tamp"
out=${TAMP_RESULTS_DIR:-$root/results}
mkdir -p "$out"
records="$out/compare_clutter.jsonl"
rm -f "$records"
"$tamp" compare --domain clutter --world symbolic --objects 4,8,16,32,64 --seeds 3 \
  --planners idan,astar-ff,astar-blind,astar-ff@chain+rel --time-limit 3 --out "$records" "$@"
"$tamp" compare --domain clutter --world symbolic --objects 128,256,512,1024,2048 --seeds 3 \
  --planners idan,astar-ff@chain+rel --time-limit 3 --out "$records" "$@"
/usr/bin/python3 "$root/analysis/tamp_report.py" "$records" --out "$out/report" \
  --paper "$root/analysis/paper_tables.json"
echo
echo "Run records: $records"
echo "Report, tables and plots: $out/report/ (report.md, tp_vs_objects_clutter_symbolic.png, ...)"
