#!/usr/bin/env bash
# Fuzzes every input-file reader with libFuzzer (ASan + UBSan): the PDDL parser + grounder, the
# YAML graph-spec loader, the legacy graph importer and the scene JSON reader.
# Installs clang-14 and libfuzzer-14-dev if they are missing, builds fuzz/ into build-fuzz/ (not
# the main build), seeds each target's corpus from the project's own files plus fuzz/corpus/,
# and runs each target for a given time. Exits non-zero when a target finds a crash, a leak, a
# sanitizer report or a time-out (one input running past 60 s: a loaded machine can starve a
# process for seconds, so it is not set lower); the input is left in build-fuzz/artifacts/.
# Usage: scripts/fuzz.sh [--smoke] [--time SECONDS] [TARGET...]
#   --smoke      about 20 s per target (for CI)
#   --time S     seconds per target (default 600)
#   TARGET       pddl yaml_spec legacy scene_json (default: all)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${TAMP_FUZZ_BUILD_DIR:-$root/build-fuzz}
seconds=600
targets=()
while [ $# -gt 0 ]; do
  case "$1" in
    --smoke) seconds=20 ;;
    --time) seconds=$2; shift ;;
    -h|--help) sed -n '2,12p' "$0"; exit 0 ;;
    pddl|yaml_spec|legacy|scene_json) targets+=("$1") ;;
    *) echo "fuzz.sh: unknown argument '$1'" >&2; exit 2 ;;
  esac
  shift
done
[ ${#targets[@]} -gt 0 ] || targets=(pddl yaml_spec legacy scene_json)

if ! command -v clang++-14 >/dev/null 2>&1 ||
   ! compgen -G "/usr/lib/llvm-14/lib/clang/*/lib/linux/libclang_rt.fuzzer-x86_64.a" >/dev/null; then
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo=sudo
  $sudo apt-get update -qq
  $sudo apt-get install -y -qq clang-14 libfuzzer-14-dev
fi

launcher=()
command -v ccache >/dev/null 2>&1 && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S "$root/fuzz" -B "$build" -G Ninja -DCMAKE_CXX_COMPILER=clang++-14 "${launcher[@]}" >/dev/null
cmake --build "$build" -j "${TAMP_JOBS:-2}"

# Seeds: the project's own files, copied fresh (libFuzzer adds what it finds to the first corpus
# folder, so the checked-in seeds in fuzz/corpus/ stay as they are).
seed() {
  local target=$1
  local dir=$build/corpus/$target
  mkdir -p "$dir"
  case "$target" in
    pddl)
      local d p stem
      for d in "$root"/tests/pddl/data/*-domain.pddl "$root"/domains/*/pddl/*.pddl; do
        cp "$d" "$dir/$(basename "$(dirname "$d")")-$(basename "$d")"
        stem=${d%-domain.pddl}
        for p in "$stem"-*.pddl; do
          [ "$p" = "$d" ] || [ ! -f "$p" ] ||
            { cat "$d"; printf '\n;;;; problem\n'; cat "$p"; } >"$dir/pair-$(basename "$p")"
        done
      done ;;
    yaml_spec) cp "$root"/domains/*/*.graph.yaml "$root"/tests/idan/data/fuzz_regressions/*.yaml "$dir"/ ;;
    legacy) cp "$root"/tests/idan/data/legacy/* "$dir"/ ;;
    scene_json) : ;;  # no scene files in the tree: fuzz/corpus/scene_json holds the seeds
  esac
}

mkdir -p "$build/artifacts" "$build/logs"
status=0
printf '%-11s %12s %8s %s\n' target executions seconds result
for t in "${targets[@]}"; do
  seed "$t"
  log=$build/logs/$t.log
  set +e
  # The checked-in seeds, where a target has any (git keeps no empty folder).
  extra=()
  [ -d "$root/fuzz/corpus/$t" ] && extra=("$root/fuzz/corpus/$t")
  "$build/fuzz_$t" "$build/corpus/$t" "${extra[@]}" -max_total_time="$seconds" \
    -timeout=60 -rss_limit_mb=2560 -max_len=8192 -print_final_stats=1 \
    -artifact_prefix="$build/artifacts/$t-" >"$log" 2>&1
  rc=$?
  set -e
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo "?")
  if [ $rc -eq 0 ]; then result=ok; else result="FAILED (exit $rc, see $log)"; status=1; fi
  printf '%-11s %12s %8s %s\n' "$t" "$runs" "$seconds" "$result"
done
exit $status
