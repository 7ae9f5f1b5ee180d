#!/usr/bin/env bash
# The paper's Table 2 experiment in the geometric world (Baxter, OMPL, Bullet): TMP-IDAN and the
# strongest PDDL configurations (lama: lazy greedy h_FF + landmarks with preferred operators;
# gbfs-ff; astar-lmcut, the optimal one) on the same seeded scenes, at the paper's sizes, with
# the execution-failure model off and on, 1 s per motion-planning attempt, then the report.
# Long: minutes per run at 30-64 objects (the paper's MP time reaches 100 s). Not part of CI.
#
#   bash scripts/geometric_sweep.sh                        # 4,8,15,20,30,42,49,64 objects, 5 seeds
#   bash scripts/geometric_sweep.sh --seeds 10             # more seeds per size
#   bash scripts/geometric_sweep.sh --objects 4,8 --seeds 2 --failures off
#   bash scripts/geometric_sweep.sh --shard 2/4            # the 2nd of 4 shards (job arrays)
#
# --objects, --seeds, --planners, --time-limit replace the defaults below; --failures off|on|both
# (default both) picks the failure settings; --shard k/n runs every n-th run of each setting
# (shards write their own record file; concatenate them, then run analysis/tamp_report.py).
# Other arguments go to `tamp compare`. Results go to $TAMP_RESULTS_DIR (default
# results/geometric).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
objects=4,8,15,20,30,42,49,64
seeds=5
planners=idan,lama,gbfs-ff,astar-lmcut
time_limit=60
failures=both
shard=
extra=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    --objects) objects=$2; shift 2 ;;
    --seeds) seeds=$2; shift 2 ;;
    --planners) planners=$2; shift 2 ;;
    --time-limit) time_limit=$2; shift 2 ;;
    --failures) failures=$2; shift 2 ;;
    --shard) shard=$2; shift 2 ;;
    *) extra+=("$1"); shift ;;
  esac
done
case "$failures" in
  off) settings=(off) ;;
  on) settings=(on) ;;
  both) settings=(off on) ;;
  *) echo "geometric_sweep.sh: --failures '$failures': expected off, on or both" >&2; exit 2 ;;
esac
bash "$root/scripts/install_deps.sh"
bash "$root/scripts/build.sh"
tamp="${TAMP_BUILD_DIR:-$root/build}/apps/tamp"
out=${TAMP_RESULTS_DIR:-$root/results/geometric}
mkdir -p "$out"
suffix=
[[ -n "$shard" ]] && suffix=".shard-${shard/\//-of-}"
records="$out/compare_clutter_geometric$suffix.jsonl"
rm -f "$records"
for setting in "${settings[@]}"; do
  args=(compare --domain clutter --world geometric --objects "$objects" --seeds "$seeds"
        --planners "$planners" --time-limit "$time_limit" --out "$records")
  [[ "$setting" == on ]] && args+=(--failures)
  [[ -n "$shard" ]] && args+=(--shard "$shard")
  "$tamp" "${args[@]}" "${extra[@]}"
done
echo
echo "Run records: $records"
if [[ -z "$shard" ]]; then
  /usr/bin/python3 "$root/analysis/tamp_report.py" "$records" --out "$out/report" \
    --paper "$root/analysis/paper_tables.json"
  echo "Report, tables and plots: $out/report/"
fi
