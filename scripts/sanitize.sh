#!/usr/bin/env bash
# Builds with AddressSanitizer + UndefinedBehaviorSanitizer into build-sanitize/
# and runs the tests of the core (tiling, sampler, extreme cases, relaxation,
# metrics), the plotter order, the command line, and the robustness cases of numbers
# and limits (extreme pages and margins with --plotter: a NaN->int conversion in
# render/plotter_order.cpp once) under them, the binary they run sanitized too.
# Usage: scripts/sanitize.sh [suite names, '|'-separated]
# The test binary is run directly with a GoogleTest filter, in two shards at once:
# ctest's entries are shards of the whole suite (cmake/discover_test_suites.cmake),
# so a name filter on them would select nothing or everything. A filter that selects
# no test is an error, so a renamed suite cannot silently turn this stage into a no-op.
set -euo pipefail
cd "$(dirname "$0")/.."
suites=${1:-'Fibonacci|Tiling|Sampler|ExtremeCases|CorrectionTable|Metrics|Cli|PlotterOrder|Numbers|Limits|NamedPipes|ReadFile|PixelLimit'}
cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSTIPPLE_SANITIZE=ON -DSTIPPLE_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build build-sanitize -j2 --target stipple_tests  # and the binary and module it runs
cd build-sanitize  # the working directory ctest gives the tests
tests=./stipple_tests
filter="*${suites//|/*.*:*}*.*"
selected=$("$tests" --gtest_list_tests --gtest_filter="$filter" | grep -c '^  ' || true)
if [ "$selected" -eq 0 ]; then
  echo "sanitize.sh: no test matches the suites '$suites'" >&2
  exit 1
fi
echo "sanitize.sh: $selected tests under ASan+UBSan"
# Leak checking is off: OpenCV and OpenImageIO keep caches alive until exit.
export ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
export GTEST_TOTAL_SHARDS=2
log0=$(mktemp) log1=$(mktemp)
trap 'rm -f "$log0" "$log1"' EXIT
GTEST_SHARD_INDEX=0 "$tests" --gtest_filter="$filter" --gtest_brief=1 >"$log0" 2>&1 & first=$!
GTEST_SHARD_INDEX=1 "$tests" --gtest_filter="$filter" --gtest_brief=1 >"$log1" 2>&1 & second=$!
status=0
wait "$first" || status=1
wait "$second" || status=1
cat "$log0" "$log1"
exit "$status"
