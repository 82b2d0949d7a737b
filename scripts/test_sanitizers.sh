#!/usr/bin/env bash
# The sanitizer suite: configures build-asan with ASan+UBSan (STEADYMAP_SANITIZE=ON),
# builds it and runs the documented subset under LeakSanitizer:
#   formats, converters and inspectors unit tests, the fuzz replay of every seed and crash
#   reproducer (tests/fuzz/corpus), the limits tests and the CLI bad-input corpus (tests/bad_inputs).
# Modules: converters;inspectors;experiment (mapper, localizer and simulator are not part of the subset; the
# bad-input cases of commands that are not built are skipped).
#   bash scripts/test_sanitizers.sh            # from a clean folder: see tests/fuzz/README.md for timings
# Environment: SAN_BUILD (default build-asan), SAN_JOBS (default nproc).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${SAN_BUILD:-$root/build-asan}
jobs=${SAN_JOBS:-$(nproc)}
start=$(date +%s)
# -O1 -g1 (line tables): ASan's recommended optimisation, readable stack traces, and about half the
# compile time of RelWithDebInfo.
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Sanitize "-DCMAKE_CXX_FLAGS_SANITIZE=-O1 -g1" "-DCMAKE_C_FLAGS_SANITIZE=-O1 -g1" \
  -DSTEADYMAP_SANITIZE=ON -DSTEADYMAP_BUILD_BENCH=OFF -DSTEADYMAP_MODULES="converters;inspectors;experiment"
cmake --build "$build" -j"$jobs"
built=$(date +%s)
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:strict_string_checks=1
# Leaks made inside libhdf5 on corrupt files are the library's (tests/fuzz/lsan_libhdf5.supp).
export LSAN_OPTIONS=suppressions=$root/tests/fuzz/lsan_libhdf5.supp
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# Every test of this configuration is in the subset (formats, converters, inspectors, fuzz_*,
# Limits.*, bad_inputs.cli*).
# fuzz_findings_isolate_cli and bad_inputs.cli_isolate are left out: they check that isolation
# turns a crash of libhdf5 (a signal) into exit 2, and under ASan the crash is ASan's report and
# exit 1 instead of a signal.
ctest --test-dir "$build" --output-on-failure -j"$jobs" --timeout 900 -E '^(fuzz_findings_isolate_cli|bad_inputs\.cli_isolate)$'
end=$(date +%s)
echo "sanitizer suite: build $((built - start)) s, tests $((end - built)) s"
