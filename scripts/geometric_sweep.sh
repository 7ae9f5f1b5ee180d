#!/usr/bin/env bash
# The paper's geometric experiments, TMP-IDAN against the strongest PDDL configurations on the
# same seeded scenes, 1 s per motion-planning attempt, then the report:
# - clutter (default; Table 2: Baxter, OMPL, Bullet): 4-64 objects, 5 seeds, the
#   execution-failure model off and on; lama (lazy greedy h_FF + landmarks with preferred
#   operators), gbfs-ff and astar-lmcut, the optimal one;
# - multi_clutter (Tables "multi R1/R2": two Pandas, 2 targets): 6-64 objects, 3 seeds, failures
#   off (the paper's runs have none); the joint two-robot encoding (gbfs-ff, astar-lmcut) and
#   "allocate with the utility, then one problem per robot and task" (gbfs-ff+alloc,
#   astar-lmcut+alloc).
# Long: minutes per run at 30-64 objects (the paper's MP time reaches 100 s); each run stops at
# --wall-time-limit (default 600 s; counted and shown as time_limit, never dropped). Not part of
# CI.
#
#   bash scripts/geometric_sweep.sh                        # clutter, 4,8,15,20,30,42,49,64, 5 seeds
#   bash scripts/geometric_sweep.sh --seeds 10             # more seeds per size
#   bash scripts/geometric_sweep.sh --objects 4,8 --seeds 2 --failures off
#   bash scripts/geometric_sweep.sh --shard 2/4            # the 2nd of 4 shards (job arrays)
#   bash scripts/geometric_sweep.sh --domain multi_clutter # 6,8,9,12,16,20,30,49,64, 3 seeds
#   bash scripts/geometric_sweep.sh --domain multi_clutter --objects 49,64 --planners idan \
#     --grasp-angles plane                                 # other arguments go to tamp compare
#
# --domain, --objects, --seeds, --planners, --time-limit (task planning, s per run),
# --wall-time-limit (s per run) replace the defaults below; --failures off|on|both picks the
# failure settings; --shard k/n runs every n-th run of each setting (shards write their own
# record file; concatenate them, then run analysis/tamp_report.py). Other arguments go to
# `tamp compare`. Results go to $TAMP_RESULTS_DIR (default results/geometric).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
domain=clutter
objects=
seeds=
planners=
time_limit=60
wall_time_limit=600
failures=
shard=
extra=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    --domain) domain=$2; shift 2 ;;
    --wall-time-limit) wall_time_limit=$2; shift 2 ;;
    --objects) objects=$2; shift 2 ;;
    --seeds) seeds=$2; shift 2 ;;
    --planners) planners=$2; shift 2 ;;
    --time-limit) time_limit=$2; shift 2 ;;
    --failures) failures=$2; shift 2 ;;
    --shard) shard=$2; shift 2 ;;
    *) extra+=("$1"); shift ;;
  esac
done
case "$domain" in
  clutter)
    : "${objects:=4,8,15,20,30,42,49,64}" "${seeds:=5}" "${failures:=both}"
    : "${planners:=idan,lama,gbfs-ff,astar-lmcut}"
    domain_args=() ;;
  multi_clutter)
    : "${objects:=6,8,9,12,16,20,30,49,64}" "${seeds:=3}" "${failures:=off}"
    : "${planners:=idan,gbfs-ff+alloc,astar-lmcut+alloc,gbfs-ff,astar-lmcut}"
    domain_args=(--targets 2) ;;
  *) echo "geometric_sweep.sh: --domain '$domain': expected clutter or multi_clutter" >&2; exit 2 ;;
esac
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
records="$out/compare_${domain}_geometric$suffix.jsonl"
rm -f "$records"
for setting in "${settings[@]}"; do
  args=(compare --domain "$domain" --world geometric --objects "$objects" --seeds "$seeds"
        --planners "$planners" --time-limit "$time_limit" --wall-time-limit "$wall_time_limit"
        --out "$records" "${domain_args[@]}")
  [[ "$setting" == on ]] && args+=(--failures)
  [[ -n "$shard" ]] && args+=(--shard "$shard")
  "$tamp" "${args[@]}" "${extra[@]}"
done
echo
echo "Run records: $records"
if [[ -z "$shard" ]]; then
  report="$out/report"
  [[ "$domain" != clutter ]] && report="$out/report-$domain"
  /usr/bin/python3 "$root/analysis/tamp_report.py" "$records" --out "$report" \
    --paper "$root/analysis/paper_tables.json"
  echo "Report, tables and plots: $report/"
fi
