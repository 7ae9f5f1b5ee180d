#!/usr/bin/env bash
# A `tamp compare` sweep on a Slurm cluster: one job array, one shard per array task, and a job
# that waits for the whole array (afterany), merges the shards and writes the report.
# docs/cluster.md describes a real cluster (modules, partitions, where the build lives).
#
#   scripts/slurm_sweep.sh submit --records DIR [options] -- TAMP_COMPARE_OPTIONS...
#   scripts/slurm_sweep.sh resubmit DIR [options]   # only the missing or failed shards, and a merge
#   scripts/slurm_sweep.sh merge DIR                # what the merge job runs; by hand, any time
#
# e.g.  scripts/slurm_sweep.sh submit --records /scratch/$USER/sweep1 --partition short -- \
#         --domain clutter --world symbolic --objects 4,8,16,32,64 --seeds 3 \
#         --planners idan,lama,astar-lmcut --time-limit 60
#
# submit options (every one optional but --records):
#   --records DIR        the sweep's folder; created, must be empty or absent. Holds the shard
#                        files (shards/shard-K.jsonl, shard-K.jsonl.part while it runs), the task
#                        and merge logs (logs/), the generated job scripts and the sweep's
#                        settings (slurm/), and after the merge records.jsonl, missing.txt and
#                        report/ (tamp_report.py's tables, fits and plots)
#   --tamp PATH          the tamp binary the tasks run [build/apps/tamp of this checkout]. It reads
#                        the domain files of the source tree it was built from, so the checkout
#                        and the binary must be on a file system the compute nodes mount
#   --shards N           array tasks [the sweep's run count, at most 1000]
#   --time T             per task, any sbatch --time form [derived: 2 min for start-up plus the
#                        largest shard's runs x the allowance per run below, in minutes]
#   --time-per-run S     the allowance per run in seconds [2 x --time-limit + 30 in the symbolic
#                        world, 2 x --time-limit + 600 in the geometric one: the time limit
#                        bounds PDDL task planning only]
#   --mem M              per task, any sbatch --mem form [1G symbolic, 2G geometric]
#   --partition P, --account A   passed to sbatch for every job
#   --sbatch-option OPT  one more sbatch option for every job (repeatable), e.g. --qos=short
#   --merge-time T, --merge-mem M   the merge job's requests [30, 2G]
#   --python PATH        the Python with matplotlib for the merge job [/usr/bin/python3]
#   --report-option OPT  one more tamp_report.py option (repeatable), e.g. --no-plots
#   --hold               submit held: nothing starts before `scontrol release JOBID`
#   --dry-run            write the folder and job scripts, print the sbatch commands, submit none
# TAMP_COMPARE_OPTIONS are the sweep as `tamp compare` takes them; the script adds --shard and
# --out. Sizes, seeds, planners, world and time limit it does not find there are tamp compare's
# defaults, read from `tamp compare --help`.
#
# resubmit DIR takes --time, --time-per-run, --mem, --partition, --account, --sbatch-option,
# --merge-time, --merge-mem, --hold and --dry-run (unset: as submitted). It refuses while a job of
# the sweep is still queued or running; with every shard complete it submits nothing.
#
# Exit codes: 0 ok (merge: the sweep is complete); 2 bad command line; 3 a bad records folder or
# shard file; 4 (merge) runs are missing, listed on stderr and in DIR/missing.txt; other values:
# sbatch's.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
readonly EXIT_USAGE=2 EXIT_BAD_INPUT=3 MAX_SHARDS=1000

die() { echo "slurm_sweep: $2" >&2; exit "$1"; }
need_value() { [ $# -ge 2 ] || die $EXIT_USAGE "$1: expected a value"; }
absolute() { (cd "$(dirname "$1")" 2>/dev/null && echo "$(pwd)/$(basename "$1")") ||
  die $EXIT_USAGE "$1: no such folder"; }

# The value of option $1 in the sweep's tamp compare options (forms: --x v, --x=v, --x a b c);
# values separated by spaces come back comma-separated. Empty when absent.
sweep_option() {
  local name=$1 i value=""
  for ((i = 0; i < ${#compare_args[@]}; ++i)); do
    case ${compare_args[i]} in
      "$name="*) value=${compare_args[i]#"$name="} ;;
      "$name")
        value=""
        while ((i + 1 < ${#compare_args[@]})) && [[ ${compare_args[i + 1]} != -* ]]; do
          ((++i))
          value+=${value:+,}${compare_args[i]}
        done ;;
    esac
  done
  echo "$value"
}

# tamp compare's default for option $1, from its --help line "--name TYPE=default" or "=[a,b]".
help_default() {
  "$tamp" compare --help > /dev/null 2>&1 ||
    die $EXIT_USAGE "$tamp compare --help failed: give $1 in the tamp compare options"
  "$tamp" compare --help | sed -n "s/^ *$1 [^ =]*=\[\{0,1\}\([^] ]*\)\]\{0,1\}.*/\1/p" | head -n 1
}

# The sweep's settings: everything resubmit and merge need, as bash assignments.
save_settings() {
  {
    declare -p tamp records shards total compare_args objects seeds planners world time_limit
    declare -p time_per_run task_time task_mem merge_time merge_mem python report_args
    declare -p common_sbatch
  } | sed "s/^declare /declare -g /" > "$records/slurm/sweep.env"
}

# slurm_merge.py's arguments after its action.
sweep_list() {
  sweep_list=("$records" --shards "$shards" --objects "$objects" --seeds "$seeds"
    --planners "$planners")
}

# The job scripts name the binary, the records folder and every option explicitly, so that what
# a task runs does not depend on the environment it starts in.
write_job_scripts() {
  local compare_quoted report_quoted sweep_quoted
  sweep_list
  sweep_quoted=$(printf ' %q' "${sweep_list[@]}")
  compare_quoted=$(printf ' %q' "${compare_args[@]}")
  report_quoted=$(printf ' %q' "${report_args[@]}")
  cat > "$records/slurm/shard_task.sh" <<EOF
#!/usr/bin/env bash
# One shard of the sweep per array task (generated by scripts/slurm_sweep.sh). The shard writes
# shards/shard-K.jsonl.part and renames it shard-K.jsonl once it holds every run it owes, so a
# task killed, timed out or out of memory leaves an incomplete shard that resubmit runs again.
set -u
tamp=$(printf %q "$tamp")
records=$(printf %q "$records")
shards=$shards
total=$total
k=\${SLURM_ARRAY_TASK_ID:?not run as a Slurm array task}
owed=\$(( (total + shards - k) / shards ))
final="\$records/shards/shard-\$k.jsonl"
rm -f "\$final" "\$final.part"
echo "shard \$k/\$shards: \$owed runs on \$(hostname) from \$(date -Is)"
"\$tamp" compare$compare_quoted --shard "\$k/\$shards" --out "\$final.part"
status=\$?
written=\$(grep -c '^{.*}\$' "\$final.part" 2>/dev/null || true)
if [ "\${written:-0}" -eq "\$owed" ]; then mv -f "\$final.part" "\$final"; fi
echo "shard \$k/\$shards: \${written:-0} of \$owed records, tamp compare exit \$status, \$(date -Is)"
exit \$status
EOF
  cat > "$records/slurm/merge_task.sh" <<EOF
#!/usr/bin/env bash
# Merges the shards and writes the report (generated by scripts/slurm_sweep.sh); runs after every
# array task ended, however it ended. Exit 4: runs are missing (missing.txt lists them).
set -u
python=$(printf %q "$python")
records=$(printf %q "$records")
"\$python" $(printf %q "$root/scripts/slurm_merge.py") merge$sweep_quoted
status=\$?
if { [ "\$status" -eq 0 ] || [ "\$status" -eq 4 ]; } && [ -s "\$records/records.jsonl" ]; then
  "\$python" $(printf %q "$root/analysis/tamp_report.py") "\$records/records.jsonl" \\
    --out "\$records/report"$report_quoted > "\$records/report.txt" || status=\$?
  echo "report: \$records/report/ (printed report: \$records/report.txt)"
fi
exit \$status
EOF
  chmod +x "$records/slurm/shard_task.sh" "$records/slurm/merge_task.sh"
}

# Submits the array (tasks $1: "1-N" or a list) and the merge job; prints both job ids.
submit_jobs() {
  local array=$1 array_job merge_job hold=()
  [ "$hold_jobs" = 1 ] && hold=(--hold)
  local array_cmd=(sbatch --parsable --job-name=tamp-sweep --array="$array" --time="$task_time"
    --mem="$task_mem" --ntasks=1 --cpus-per-task=1 --chdir="$records"
    --output="$records/logs/shard-%a-job%A.out" "${hold[@]}" "${common_sbatch[@]}"
    "$records/slurm/shard_task.sh")
  local merge_cmd=(sbatch --parsable --job-name=tamp-merge --time="$merge_time"
    --mem="$merge_mem" --ntasks=1 --cpus-per-task=1 --chdir="$records"
    --output="$records/logs/merge-job%j.out" "${common_sbatch[@]}")
  if [ "$dry_run" = 1 ]; then
    printf '%q ' "${array_cmd[@]}"; echo
    printf '%q ' "${merge_cmd[@]}" --dependency=afterany:ARRAY_JOB_ID "$records/slurm/merge_task.sh"
    echo
    return
  fi
  array_job=$("${array_cmd[@]}")
  array_job=${array_job%%;*}
  merge_job=$("${merge_cmd[@]}" --dependency=afterany:"$array_job" "$records/slurm/merge_task.sh")
  merge_job=${merge_job%%;*}
  echo "$(date -Is) array $array_job tasks $array, merge $merge_job" >> "$records/slurm/jobs.txt"
  echo "$array_job $merge_job" >> "$records/slurm/job_ids"
  echo "array job $array_job: tasks $array of $shards, each --time=$task_time --mem=$task_mem"
  echo "merge job $merge_job: after every task; writes $records/records.jsonl and $records/report/"
  [ "$hold_jobs" = 1 ] && echo "held: scontrol release $array_job starts it"
  return 0
}

derive_requests() {
  local per_shard=$(( (total + shards - 1) / shards ))
  if [ -z "$time_per_run" ]; then
    local extra=30
    [ "$world" = geometric ] && extra=600
    time_per_run=$(awk -v t="$time_limit" -v e="$extra" 'BEGIN { printf "%d", 2 * t + e + 0.999 }')
  fi
  [ -n "$task_time" ] || task_time=$(( (120 + per_shard * time_per_run + 59) / 60 ))
  if [ -z "$task_mem" ]; then
    task_mem=1G
    [ "$world" = geometric ] && task_mem=2G
  fi
  return 0
}

# Options submit and resubmit share; sets "consumed" to how many arguments it took (0: not ours).
parse_request_option() {
  consumed=2
  case $1 in
    --time) need_value "$@"; task_time=$2 ;;
    --time-per-run) need_value "$@"; [[ $2 =~ ^[0-9]+$ ]] ||
      die $EXIT_USAGE "--time-per-run $2: expected whole seconds"; time_per_run=$2 ;;
    --mem) need_value "$@"; task_mem=$2 ;;
    --partition) need_value "$@"; common_sbatch+=(--partition="$2") ;;
    --account) need_value "$@"; common_sbatch+=(--account="$2") ;;
    --sbatch-option) need_value "$@"; common_sbatch+=("$2") ;;
    --merge-time) need_value "$@"; merge_time=$2 ;;
    --merge-mem) need_value "$@"; merge_mem=$2 ;;
    --hold) consumed=1; hold_jobs=1 ;;
    --dry-run) consumed=1; dry_run=1 ;;
    *) consumed=0 ;;
  esac
}

cmd_submit() {
  records="" tamp="$root/build/apps/tamp" shards="" task_time="" time_per_run="" task_mem=""
  merge_time=30 merge_mem=2G python=/usr/bin/python3 hold_jobs=0 dry_run=0
  common_sbatch=() report_args=() compare_args=()
  local extra_report=()
  while [ $# -gt 0 ]; do
    parse_request_option "$@"
    if [ "$consumed" -gt 0 ]; then shift "$consumed"; continue; fi
    case $1 in
      --records) need_value "$@"; records=$2; shift 2 ;;
      --tamp) need_value "$@"; tamp=$2; shift 2 ;;
      --shards) need_value "$@"; [[ $2 =~ ^[1-9][0-9]*$ ]] ||
        die $EXIT_USAGE "--shards $2: expected a positive integer"; shards=$2; shift 2 ;;
      --python) need_value "$@"; python=$2; shift 2 ;;
      --report-option) need_value "$@"; extra_report+=("$2"); shift 2 ;;
      --) shift; compare_args=("$@"); break ;;
      *) die $EXIT_USAGE "$1: unknown option (submit --records DIR [options] -- TAMP_COMPARE_OPTIONS)" ;;
    esac
  done
  [ -n "$records" ] || die $EXIT_USAGE "submit: --records DIR is required"
  [ -x "$tamp" ] || die $EXIT_USAGE "--tamp $tamp: not an executable (build first: scripts/build.sh)"
  tamp=$(absolute "$tamp")
  [ -x "$python" ] || die $EXIT_USAGE "--python $python: not an executable"
  for option in --shard --out; do
    [ -z "$(sweep_option $option)" ] ||
      die $EXIT_USAGE "$option: slurm_sweep.sh sets it; leave it out of the tamp compare options"
  done
  objects=$(sweep_option --objects); [ -n "$objects" ] || objects=$(help_default --objects)
  seeds=$(sweep_option --seeds); [ -n "$seeds" ] || seeds=$(help_default --seeds)
  planners=$(sweep_option --planners); [ -n "$planners" ] || planners=$(help_default --planners)
  world=$(sweep_option --world); [ -n "$world" ] || world=$(help_default --world)
  time_limit=$(sweep_option --time-limit); [ -n "$time_limit" ] || time_limit=$(help_default --time-limit)
  [[ $objects =~ ^[0-9]+(,[0-9]+)*$ ]] || die $EXIT_USAGE "--objects '$objects': expected sizes like 4,8,16"
  [[ $seeds =~ ^[1-9][0-9]*$ ]] || die $EXIT_USAGE "--seeds '$seeds': expected a positive integer"
  [[ $planners =~ ^[^,]+(,[^,]+)*$ ]] || die $EXIT_USAGE "--planners '$planners': expected names like idan,lama"
  [[ $time_limit =~ ^[0-9]*\.?[0-9]+$ ]] || die $EXIT_USAGE "--time-limit '$time_limit': expected seconds"
  total=$(( $(tr ',' '\n' <<< "$objects" | wc -l) * seeds * $(tr ',' '\n' <<< "$planners" | wc -l) ))
  [ -n "$shards" ] || shards=$(( total < MAX_SHARDS ? total : MAX_SHARDS ))
  [ "$shards" -le "$total" ] || die $EXIT_USAGE "--shards $shards: the sweep has only $total runs"
  derive_requests
  report_args=(--paper "$root/analysis/paper_tables.json" "${extra_report[@]}")
  if [ -e "$records" ] && [ -n "$(ls -A "$records")" ]; then
    die $EXIT_USAGE "--records $records: not empty (resubmit $records continues a sweep there)"
  fi
  mkdir -p "$records/shards" "$records/logs" "$records/slurm"
  records=$(cd "$records" && pwd)
  save_settings
  write_job_scripts
  echo "sweep: $total runs ($objects objects x $seeds seeds x $planners, $world world) in $shards shards"
  submit_jobs "1-$shards"
}

load_settings() {
  local dir=$1
  [ -f "$dir/slurm/sweep.env" ] || die $EXIT_BAD_INPUT "$dir/slurm/sweep.env: no sweep submitted there"
  # shellcheck disable=SC1091
  source "$dir/slurm/sweep.env"
  hold_jobs=0 dry_run=0
}

cmd_resubmit() {
  [ $# -ge 1 ] && [[ $1 != -* ]] || die $EXIT_USAGE "resubmit: expected the records folder first"
  load_settings "$1"
  shift
  local saved_time=$task_time saved_per_run=$time_per_run
  task_time="" time_per_run=""
  while [ $# -gt 0 ]; do
    parse_request_option "$@"
    [ "$consumed" -gt 0 ] || die $EXIT_USAGE "$1: not a resubmit option"
    shift "$consumed"
  done
  # A new allowance per run derives a new time; neither given keeps the submitted one.
  if [ -z "$task_time" ] && [ -z "$time_per_run" ]; then
    task_time=$saved_time time_per_run=$saved_per_run
  fi
  derive_requests
  local queued job
  queued=$(squeue -h --user="$(id -un)" -o "%F %i") || die $EXIT_USAGE "squeue failed: cannot tell whether the sweep still runs"
  for job in $(cat "$records/slurm/job_ids" 2>/dev/null); do
    if grep -qwF -- "$job" <<< "$queued"; then
      die $EXIT_USAGE "job $job of this sweep is still queued or running (squeue -j $job); resubmit after it ended"
    fi
  done
  local todo
  sweep_list
  todo=$("$python" "$root/scripts/slurm_merge.py" incomplete "${sweep_list[@]}")
  if [ -z "$todo" ]; then
    echo "every shard of $records is complete: nothing to resubmit (merge: $0 merge $records)"
    return 0
  fi
  [ "$dry_run" = 1 ] || save_settings  # the new requests become the sweep's
  echo "resubmitting shards $todo of $shards"
  submit_jobs "$todo"
}

cmd_merge() {
  [ $# -eq 1 ] || die $EXIT_USAGE "merge: expected the records folder"
  load_settings "$1"
  bash "$records/slurm/merge_task.sh"
}

[ $# -ge 1 ] || die $EXIT_USAGE "expected submit, resubmit or merge (see the top of $0)"
action=$1
shift
case $action in
  submit) cmd_submit "$@" ;;
  resubmit) cmd_resubmit "$@" ;;
  merge) cmd_merge "$@" ;;
  -h|--help) sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//' ;;
  *) die $EXIT_USAGE "$action: expected submit, resubmit or merge" ;;
esac
