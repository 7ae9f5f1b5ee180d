#!/usr/bin/env bash
# The sanitizer stage: a Debug build (asserts on, -O1) with AddressSanitizer and UBSan in
# build-asan/, then every test not labelled `geometric` (those plan and simulate motions and take
# minutes under ASan, so they are not even built here; the Release suite runs them). Any sanitizer
# report fails the test.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build_dir=${TAMP_ASAN_BUILD_DIR:-$root/build-asan}
bash "$root/scripts/install_deps.sh"
cmake -S "$root" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-g -O1" \
  -DTAMP_SANITIZE=ON -DTAMP_BUILD_BENCH=OFF -DTAMP_GEOMETRIC_TESTS=OFF >/dev/null
cmake --build "$build_dir" -j "${TAMP_JOBS:-2}"
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
ctest --test-dir "$build_dir" --output-on-failure -j "${TAMP_JOBS:-2}" -LE geometric
