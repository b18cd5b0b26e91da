#!/usr/bin/env bash
# Builds the libFuzzer targets of fuzz/ with clang++ (ASan + UBSan) into build-fuzz/
# and runs each for SECONDS (default 60), starting from fuzz/corpus/<target>/ if present.
# Usage: scripts/fuzz.sh [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSTIPPLE_FUZZ=ON -DSTIPPLE_BENCHMARKS=OFF >/dev/null
targets=$(ls fuzz/*_fuzz.cpp | xargs -n1 basename | sed 's/\.cpp$//')
cmake --build build-fuzz -j2 --target $targets
for t in $targets; do
  corpus=$(mktemp -d)
  [ -d "fuzz/corpus/$t" ] && cp fuzz/corpus/"$t"/* "$corpus"/ 2>/dev/null || true
  echo "fuzz: $t for ${seconds}s"
  log=$(mktemp)
  status=0
  ASAN_OPTIONS=detect_leaks=0 build-fuzz/"$t" -max_total_time="$seconds" -print_final_stats=1 \
    -artifact_prefix=build-fuzz/"$t"- "$corpus" >"$log" 2>&1 || status=$?
  grep -E "^(stat::number_of_executed_units|stat::peak_rss_mb)|ERROR|SUMMARY|Test unit written" "$log" || true
  rm -rf "$corpus" "$log"
  [ "$status" = 0 ] || { echo "fuzz: $t failed (exit $status)"; failed=1; }
done
exit ${failed:-0}
