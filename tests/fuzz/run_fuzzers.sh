#!/usr/bin/env bash
# Runs every libFuzzer harness (or the ones named) for SECONDS each, two at a time, niced, and
# prints executions and findings per harness.
#   bash tests/fuzz/run_fuzzers.sh SECONDS [HARNESS ...]
# Environment: FUZZ_BUILD (default build-fuzz-clang), FUZZ_JOBS (parallel harnesses, default 2),
# FUZZ_SKIP_BUILD=1 (use the binaries as they are).
# Work corpora and crash artifacts go to $FUZZ_BUILD/fuzz_work/<harness>/{corpus,artifacts}; copy a
# crash reproducer you fixed into tests/fuzz/corpus/<harness>/ so that ctest replays it. "findings"
# counts the artifacts written by this run only.
# The archive harness runs in fork mode past crashes, timeouts and OOMs, with leak checks off and
# malloc returning NULL as in production: its findings so far are all inside libhdf5 (a corrupt file
# makes HDF5 read out of bounds, allocate what the file claims, or leak on its error paths;
# tests/fuzz/findings/README.md), and stopping at the first would end the run in seconds. Every
# artifact it writes still has to be triaged: `build/bin/fuzz_replay_archive FILE` (gcc, no ASan)
# and valgrind tell whether steadymap's code is involved.
set -euo pipefail
seconds=${1:?usage: run_fuzzers.sh SECONDS [HARNESS ...]}
shift
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${FUZZ_BUILD:-$root/build-fuzz-clang}
jobs=${FUZZ_JOBS:-2}
all=(velodyne_bin velodyne_png timestamps ins_csv gps_csv radar_odometry vo_csv extrinsics semantickitti_bin
     semantickitti_label label_table experiment_config mapper_config localize_config tum archive)
harnesses=("$@")
[ ${#harnesses[@]} -gt 0 ] || harnesses=("${all[@]}")

if [ "${FUZZ_SKIP_BUILD:-0}" != 1 ]; then
  if [ ! -f "$build/CMakeCache.txt" ]; then
    CC=clang-14 CXX=clang++-14 cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DSTEADYMAP_MODULES="converters;simulator;mapper;localizer;inspectors;pipeline" -DSTEADYMAP_BUILD_BENCH=OFF -DSTEADYMAP_FUZZ=ON \
      -DSTEADYMAP_WERROR=OFF "-DCMAKE_CXX_FLAGS=-fsanitize=fuzzer-no-link,address,undefined" \
      "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined" "-DCMAKE_SHARED_LINKER_FLAGS=-fsanitize=address,undefined"
  fi
  targets=()
  for h in "${harnesses[@]}"; do targets+=("fuzz_$h"); done
  nice -n 10 cmake --build "$build" -j2 --target "${targets[@]}"
fi

run_one() {  # harness → $work/log, stats line on stdout
  local h=$1 work=$build/fuzz_work/$1
  mkdir -p "$work/corpus" "$work/artifacts"
  cp -n "$root/tests/fuzz/corpus/$h/"* "$work/corpus/" 2>/dev/null || true
  local start=$(date +%s)
  local asan=detect_leaks=1 mode=()
  if [ "$h" = archive ]; then
    asan=detect_leaks=0:allocator_may_return_null=1
    mode=(-fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1)
  fi
  touch "$work/run_started"
  set +e
  UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 ASAN_OPTIONS=$asan \
    nice -n 10 "$build/bin/fuzz_$h" "${mode[@]}" -max_total_time="$seconds" -timeout=20 -rss_limit_mb=2048 -max_len=65536 \
    -print_final_stats=1 -artifact_prefix="$work/artifacts/" "$work/corpus" >"$work/log" 2>&1
  local rc=$?
  set -e
  local took=$(( $(date +%s) - start ))
  local execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$work/log" | grep -o '[0-9]*$' | tail -n1)
  [ -n "$execs" ] || execs=$(grep -o '^#[0-9]*' "$work/log" | tr -d '#' | sort -n | tail -n1)  # fork mode
  local found=$(find "$work/artifacts" -type f -newer "$work/run_started" | wc -l)
  local size=$(find "$work/corpus" -type f | wc -l)
  printf '%-20s %6ss %12s execs  %3s findings  corpus %5s files  exit %s\n' "$h" "$took" "${execs:-?}" "$found" "$size" "$rc"
}
export -f run_one
export build root seconds
printf '%s\n' "${harnesses[@]}" | xargs -P "$jobs" -I{} bash -c 'run_one {}'
echo "logs and artifacts: $build/fuzz_work/<harness>/"
