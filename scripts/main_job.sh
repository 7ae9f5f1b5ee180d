#!/usr/bin/env bash
# The main job from a fresh Debian 12 machine: install what is missing, build, compare TMP-IDAN
# with the grounded PDDL baseline on the clutter domain (symbolic world: the blocking structure
# of seeded scenes, the same instances and failure seeds for every planner), print the paper's
# Table 2 layout side by side and write plots. About three minutes on 2 cores.
#
# The PDDL side in its strongest configurations: lama (Fast Downward's lama-first), greedy
# best-first h_FF, and optimal A* with LM-cut, each on the plain encoding (every object written
# into each problem, blocker counts) and on the chain encoding with only the relevant objects.
# Sweep 1: 4..64 objects (the paper's range), 3 seeds, every planner, 3 s of task planning per
#          run (a run that hits it is recorded as time_limit and counted, never dropped).
# Sweep 2: 128..2048 objects, TMP-IDAN and the chain+rel configurations, to see each trend.
# Extra arguments go to both sweeps (e.g. --failures). The report links the pictures of one
# TMP-IDAN run per size up to 256 objects (traced again and rendered: a few seconds).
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
  --planners idan,lama,gbfs-ff,astar-lmcut,lama@chain+rel,gbfs-ff@chain+rel,astar-lmcut@chain+rel \
  --time-limit 3 --out "$records" "$@"
"$tamp" compare --domain clutter --world symbolic --objects 128,256,512,1024,2048 --seeds 3 \
  --planners idan,lama@chain+rel,gbfs-ff@chain+rel,astar-lmcut@chain+rel --time-limit 3 \
  --out "$records" "$@"
/usr/bin/python3 "$root/analysis/tamp_report.py" "$records" --out "$out/report" \
  --paper "$root/analysis/paper_tables.json" --pictures "$tamp"
echo
echo "Run records: $records"
echo "Report, tables and plots: $out/report/ (report.md, tp_vs_objects_clutter_symbolic.png, ...)"
