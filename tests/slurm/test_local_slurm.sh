#!/usr/bin/env bash
# scripts/slurm_sweep.sh on a real Slurm: a one-node cluster on this machine (munged, slurmctld
# and slurmd on localhost, from a slurm.conf generated in a temporary folder, on free ports, with
# its own munge key and socket), a small sweep submitted as a job array and merged by the
# dependent job. Checks that
#   - the merged records equal a local `tamp compare` of the same sweep, every field but the
#     timing fields and host (analysis/compare_records.py), and hold each run once;
#   - an array task cancelled while it runs (scancel) leaves its shard incomplete, the merge job
#     ends with exit 4 and names exactly the runs the shard did not write;
#   - a resubmission while the sweep still runs is refused; one after it ended runs only that shard and the merge then finds the sweep complete and equal
#     to the local one; a further resubmission submits nothing.
# Every daemon it started is stopped by its process id on every exit path (trap), after the
# jobs it submitted are cancelled.
#
#   TAMP_SLURM_TEST=1 bash tests/slurm/test_local_slurm.sh [build/apps/tamp]
#   TAMP_SLURM_TEST=1 ctest --test-dir build -L slurm --output-on-failure
#
# It runs as root (slurmd starts the jobs) and installs Debian's slurm-wlm and munge when missing,
# so it runs only when TAMP_SLURM_TEST=1 is set; otherwise, or not root, it exits 77 (skipped). TAMP_SLURM_KEEP=1 keeps the
# temporary folder (logs, slurm.conf, records) for a look afterwards.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
tamp=$(cd "$(dirname "${1:-$root/build/apps/tamp}")" && pwd)/$(basename "${1:-$root/build/apps/tamp}")
readonly SKIP=77
start_time=$(date +%s)
say() { echo "[$(($(date +%s) - start_time)) s] $*"; }
fail() { echo "test_local_slurm: FAILED: $*" >&2; exit 1; }

if [ "${TAMP_SLURM_TEST:-0}" != 1 ]; then
  echo "test_local_slurm: skipped (it installs slurm-wlm and starts daemons: set TAMP_SLURM_TEST=1)"
  exit $SKIP
fi
[ -x "$tamp" ] || fail "$tamp: not built (scripts/build.sh)"
if [ "$(id -u)" -ne 0 ]; then
  echo "test_local_slurm: skipped (needs root: slurmd starts the jobs, apt-get installs slurm-wlm)"
  exit $SKIP
fi

# --- packages (idempotent: installs only what is missing) -------------------------------------
missing=()
for p in slurm-wlm munge; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  say "installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" > /dev/null
fi
for command in munged mungekey slurmctld slurmd sbatch squeue scancel scontrol sinfo; do
  command -v "$command" > /dev/null || [ -x "/usr/sbin/$command" ] || fail "$command not found after installing"
done
export PATH="$PATH:/usr/sbin"

# --- the cluster, torn down on every exit path ---------------------------------------------------
tmp=$(mktemp -d /tmp/tamp-slurm-test.XXXXXX)
chmod 711 "$tmp"  # munged needs its socket's folders searchable by everyone
pids=()           # munged, slurmctld, slurmd: started here, stopped here
export SLURM_CONF="$tmp/slurm.conf"

cleanup() {
  local status=$? pid i
  trap - EXIT INT TERM
  # Cancel this cluster's jobs (SLURM_CONF) so that no job step outlives slurmd; bounded waits,
  # since a controller that died must not hang the exit path.
  if [ ${#pids[@]} -ge 2 ] && kill -0 "${pids[1]}" 2>/dev/null; then
    timeout 15 scancel --user="$(id -un)" 2>/dev/null || true
    local queued
    for ((i = 0; i < 50; ++i)); do
      queued=$(timeout 5 squeue -h -o %i 2>/dev/null) || break
      [ -z "$queued" ] && break
      sleep 0.2
    done
  fi
  for ((i = ${#pids[@]} - 1; i >= 0; --i)); do kill "${pids[i]}" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do
    for ((i = 0; i < 50; ++i)); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -0 "$pid" 2>/dev/null && { echo "test_local_slurm: $pid did not stop, killing" >&2; kill -9 "$pid" 2>/dev/null || true; }
  done
  if [ "$status" -ne 0 ]; then
    for log in "$tmp"/*.log "$tmp"/sweep/logs/*; do
      [ -f "$log" ] && { echo "--- $log"; tail -n 20 "$log"; }
    done
  fi
  if [ "${TAMP_SLURM_KEEP:-0}" = 1 ]; then echo "kept $tmp"; else rm -rf "$tmp"; fi
  say "daemons stopped (${pids[*]:-none}), exit $status"
  exit "$status"
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

free_port() {
  local port
  for ((;;)); do
    port=$((20000 + RANDOM % 20000))
    # Free when nothing listens there (ss from iproute2; without it, /proc's TCP tables).
    if command -v ss > /dev/null; then
      ss -ltnH "sport = :$port" | grep -q . || { echo "$port"; return; }
    else
      grep -qi ":$(printf %04X "$port") [0-9A-F:]* 0A " /proc/net/tcp /proc/net/tcp6 2>/dev/null ||
        { echo "$port"; return; }
    fi
  done
}

mkdir -p "$tmp/munge" "$tmp/state" "$tmp/spool"
chmod 711 "$tmp/munge"
mungekey --create --keyfile="$tmp/munge/munge.key" 2> /dev/null ||
  dd if=/dev/urandom of="$tmp/munge/munge.key" bs=1024 count=1 status=none
chmod 600 "$tmp/munge/munge.key"
munged --foreground --socket="$tmp/munge/socket" --key-file="$tmp/munge/munge.key" \
  --log-file="$tmp/munged.log" --pid-file="$tmp/munge/munged.pid" \
  --seed-file="$tmp/munge/munged.seed" 2> "$tmp/munged.out" &
pids+=($!)
for ((i = 0; i < 50; ++i)); do [ -S "$tmp/munge/socket" ] && break; sleep 0.1; done
[ -S "$tmp/munge/socket" ] || fail "munged did not start ($tmp/munged.log)"

host=$(hostname -s)
ctld_port=$(free_port)
slurmd_port=$(free_port)
while [ "$slurmd_port" = "$ctld_port" ]; do slurmd_port=$(free_port); done
memory_mb=$(awk '/MemTotal/ { printf "%d", $2 / 1024 * 0.8 }' /proc/meminfo)
cat > "$SLURM_CONF" <<EOF
# A one-node cluster for tests/slurm/test_local_slurm.sh: nothing outside $tmp.
ClusterName=tamptest
SlurmctldHost=$host(127.0.0.1)
SlurmUser=$(id -un)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
AuthType=auth/munge
AuthInfo=socket=$tmp/munge/socket
CredType=cred/munge
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
MailProg=/bin/true
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
ReturnToService=2
MinJobAge=600
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) RealMemory=$memory_mb State=UNKNOWN
PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP
EOF
slurmctld -D -f "$SLURM_CONF" > "$tmp/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" > "$tmp/slurmd.out" 2>&1 &
pids+=($!)
for ((i = 0; i < 150; ++i)); do
  [ "$(sinfo -h -o %t 2>/dev/null)" = idle ] && break
  sleep 0.2
done
[ "$(sinfo -h -o %t 2>/dev/null)" = idle ] || fail "the node did not come up idle: $(sinfo 2>&1)"
say "cluster up: munged ${pids[0]}, slurmctld ${pids[1]}, slurmd ${pids[2]} (ports $ctld_port, $slurmd_port)"

# --- the sweep -----------------------------------------------------------------------------------
# 12 runs in 4 shards of 3. Shard 2 owns lama on 4, 16 and 192 objects, seed 1 (tamp compare's
# order: sizes, seeds, planners; every 4th run from the 2nd); the 192-object run takes seconds
# (about 3 s on an idle core, 12 s on a loaded one), long enough to cancel the task in the middle
# of it.
sweep=(--domain clutter --world symbolic --objects 4,16,192 --seeds 2 --planners idan,lama
  --time-limit 60)
"$tamp" compare "${sweep[@]}" --out "$tmp/local.jsonl" 2> "$tmp/local.log"
local_runs=$(grep -c . "$tmp/local.jsonl")
[ "$local_runs" -eq 12 ] || fail "the local sweep wrote $local_runs records, expected 12"
say "local sweep: $local_runs runs"

records="$tmp/sweep"
# Waits until none of the given jobs is queued or running.
wait_jobs() {
  local i
  for ((i = 0; i < 1500; ++i)); do
    [ -z "$(squeue -h -j "$(IFS=,; echo "$*")" -o %i 2>/dev/null)" ] && return 0
    sleep 0.2
  done
  fail "jobs $* still queued after 300 s: $(squeue 2>&1)"
}
job_field() { scontrol show job "$1" | tr ' ' '\n' | sed -n "s/^$2=//p" | head -n 1; }

# Held, so that the requests can be read before anything runs; the derived time (2 min + 3 runs
# x (2 x 60 s + 30 s) = 10 min), the memory and partition flags as given.
bash "$root/scripts/slurm_sweep.sh" submit --records "$records" --tamp "$tamp" --shards 4 \
  --mem 500M --partition test --hold -- "${sweep[@]}"
read -r array_job merge_job < "$records/slurm/job_ids"
[ "$(job_field "$array_job" TimeLimit)" = 00:10:00 ] || fail "task time $(job_field "$array_job" TimeLimit), expected the derived 10 min"
[ "$(job_field "$array_job" MinMemoryNode)" = 500M ] || fail "task memory $(job_field "$array_job" MinMemoryNode), expected 500M"
[ "$(job_field "$array_job" Partition)" = test ] || fail "partition $(job_field "$array_job" Partition)"
[ "$(job_field "$array_job" Priority)" = 0 ] || fail "the array is not held"
[ "$(job_field "$merge_job" Dependency)" = "afterany:${array_job}_*(unfulfilled)" ] ||
  fail "merge job dependency $(job_field "$merge_job" Dependency)"
if bash "$root/scripts/slurm_sweep.sh" resubmit "$records" 2> "$tmp/refused.txt"; then
  fail "resubmit ran while the sweep was still queued"
fi
grep -q "still queued or running" "$tmp/refused.txt" || fail "resubmit while queued: $(cat "$tmp/refused.txt")"
scontrol release "$array_job"

part="$records/shards/shard-2.jsonl.part"
for ((i = 0; i < 1500; ++i)); do
  [ -f "$part" ] && [ "$(grep -c . "$part")" -ge 2 ] && break
  [ -f "$records/shards/shard-2.jsonl" ] && fail "shard 2 finished before it could be cancelled"
  sleep 0.1
done
[ "$(job_field "${array_job}_2" JobState)" = RUNNING ] || fail "task ${array_job}_2 not running: $(job_field "${array_job}_2" JobState)"
scancel "${array_job}_2"
say "cancelled task ${array_job}_2 after $(grep -c . "$part") of its 3 runs"
wait_jobs "$array_job" "$merge_job"

[ "$(job_field "${array_job}_2" JobState)" = CANCELLED ] || fail "task 2: $(job_field "${array_job}_2" JobState), expected CANCELLED"
for k in 1 3 4; do
  [ "$(job_field "${array_job}_$k" JobState)" = COMPLETED ] || fail "task $k: $(job_field "${array_job}_$k" JobState)"
done
[ "$(job_field "$merge_job" ExitCode)" = 4:0 ] || fail "merge job exit $(job_field "$merge_job" ExitCode), expected 4:0 (runs missing)"
[ "$(cat "$records/missing.txt")" = "shard 2 lama objects 192 seed 1" ] ||
  fail "missing.txt: '$(cat "$records/missing.txt")', expected shard 2's lama on 192 objects, seed 1"
[ "$(grep -c . "$records/records.jsonl")" -eq 9 ] || fail "merged records of shards 1, 3, 4: expected 9"
say "merge job: exit 4, missing: $(cat "$records/missing.txt")"

bash "$root/scripts/slurm_sweep.sh" resubmit "$records"
read -r array_job merge_job < <(tail -n 1 "$records/slurm/job_ids")
wait_jobs "$array_job" "$merge_job"
[ "$(job_field "${array_job}_2" JobState)" = COMPLETED ] || fail "resubmitted task 2: $(job_field "${array_job}_2" JobState)"
tasks=$(scontrol show job "$array_job" | grep -o 'ArrayTaskId=[^ ]*' | sort -u | tr '\n' ' ')
[ "$tasks" = "ArrayTaskId=2 " ] || fail "the resubmission ran tasks $tasks, expected only 2"
[ "$(job_field "$merge_job" ExitCode)" = 0:0 ] || fail "second merge job exit $(job_field "$merge_job" ExitCode)"
[ ! -s "$records/missing.txt" ] || fail "still missing after the resubmission: $(cat "$records/missing.txt")"
merged_runs=$(grep -c . "$records/records.jsonl")
[ "$merged_runs" -eq "$local_runs" ] || fail "merged $merged_runs records, the local sweep $local_runs"
/usr/bin/python3 "$root/analysis/compare_records.py" --ignore host "$tmp/local.jsonl" \
  "$records/records.jsonl" || fail "merged records differ from the local sweep's"
[ -s "$records/report/report.md" ] || fail "the merge job wrote no report"
[[ $(bash "$root/scripts/slurm_sweep.sh" resubmit "$records") == *"nothing to resubmit"* ]] ||
  fail "a resubmission of a complete sweep submitted something"
say "resubmitted shard 2 (job $array_job); merged $merged_runs runs equal the local sweep's; passed"
