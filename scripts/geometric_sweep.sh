#!/usr/bin/env bash
# The paper's Table 2 experiment in the geometric world (Baxter, OMPL, Bullet): TMP-IDAN and the
# PDDL baseline on the same seeded scenes, 1 s per motion-planning attempt, then the report.
# Long: minutes per run at 32-64 objects (the paper's MP time reaches 100 s). Not part of CI.
#
#   bash scripts/geometric_sweep.sh                      # 4,8,16,32,64 objects, 3 seeds
#   bash scripts/geometric_sweep.sh --objects 4,8 --seeds 2 --failures
#
# Extra arguments go to `tamp compare`; --objects, --seeds, --planners and --time-limit given there
# replace the defaults below. Results go to
# $TAMP_RESULTS_DIR (default results/geometric); shard with --shard k/n across machines and
# concatenate the .jsonl files.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bash "$root/scripts/install_deps.sh"
bash "$root/scripts/build.sh"
tamp="${TAMP_BUILD_DIR:-$root/build}/apps/tamp"
out=${TAMP_RESULTS_DIR:-$root/results/geometric}
mkdir -p "$out"
records="$out/compare_clutter_geometric.jsonl"
rm -f "$records"
defaults=()
for option in "--objects 4,8,16,32,64" "--seeds 3" "--planners idan,astar-ff@chain+rel" \
              "--time-limit 60"; do
  name=${option%% *}
  [[ " $* " == *" $name "* || " $* " == *" $name="* ]] || defaults+=($option)
done
"$tamp" compare --domain clutter --world geometric "${defaults[@]}" --out "$records" "$@"
/usr/bin/python3 "$root/analysis/tamp_report.py" "$records" --out "$out/report" \
  --paper "$root/analysis/paper_tables.json"
echo
echo "Run records: $records"
echo "Report, tables and plots: $out/report/"
