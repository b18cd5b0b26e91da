#!/usr/bin/env bash
# Builds the libFuzzer targets of fuzz/ with clang++ (ASan + UBSan) into build-fuzz/
# and runs each for SECONDS (default 60), one after another, starting from the seed
# corpus fuzz/corpus/<target>/ (remade by fuzz/make-seeds.sh). A crash, a sanitizer
# report, a leak-free timeout (-timeout, 25 s a unit) or running out of memory
# (-rss_limit_mb 2048) is a finding: the input is kept as build-fuzz/<target>-crash-...
# and the script exits 1. Per target it prints and appends to build-fuzz/fuzz-summary.txt
# libFuzzer's final coverage (cov: edges, ft: features), the corpus reached (units/bytes),
# the units executed and the peak memory.
# Usage: scripts/fuzz.sh [SECONDS] [TARGET...]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
shift || true
if ! command -v clang++ >/dev/null; then
  # The fuzz script's own dependency (Debian 12's clang 14 carries libFuzzer); not part of CI.
  [ "$(id -u)" = 0 ] || { echo "fuzz: needs clang++ (apt-get install clang)"; exit 1; }
  apt-get install -y clang >/dev/null
fi
CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSTIPPLE_FUZZ=ON -DSTIPPLE_BUILD_BENCHMARKS=OFF >/dev/null
targets=${*:-$(ls fuzz/*_fuzz.cpp | xargs -n1 basename | sed 's/\.cpp$//')}
cmake --build build-fuzz -j2 --target $targets
summary=build-fuzz/fuzz-summary.txt
failed=0
for t in $targets; do
  rm -f build-fuzz/"$t"-crash-* build-fuzz/"$t"-leak-* build-fuzz/"$t"-timeout-* build-fuzz/"$t"-oom-* build-fuzz/"$t"-slow-unit-*
  corpus=$(mktemp -d)
  seeds=0
  if [ -d "fuzz/corpus/$t" ]; then
    cp fuzz/corpus/"$t"/* "$corpus"/
    seeds=$(ls "$corpus" | wc -l)
  fi
  echo "fuzz: $t for ${seconds}s from $seeds seeds"
  log=build-fuzz/$t.log
  status=0
  ASAN_OPTIONS=detect_leaks=0 build-fuzz/"$t" -max_total_time="$seconds" -print_final_stats=1 -timeout=25 \
    -rss_limit_mb=2048 -artifact_prefix=build-fuzz/"$t"- "$corpus" >"$log" 2>&1 || status=$?
  grep -E "ERROR|SUMMARY|Test unit written|deadly signal" "$log" || true
  # The last status line, e.g. "#123456 DONE cov: 2171 ft: 8901 corp: 640/90Kb ...".
  final=$(grep -E '^#[0-9]+[[:space:]]+(DONE|pulse|NEW|REDUCE|RELOAD|INITED)' "$log" | tail -1 || true)
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
  rss=$(sed -n 's/^stat::peak_rss_mb: *//p' "$log")
  cov=$(sed -n 's/.* cov: \([0-9]*\).*/\1/p' <<<"$final")
  ft=$(sed -n 's/.* ft: \([0-9]*\).*/\1/p' <<<"$final")
  corp=$(sed -n 's/.* corp: \([^ ]*\).*/\1/p' <<<"$final")
  line="$t: ${seconds}s, seeds $seeds, executed ${runs:-?}, cov ${cov:-?}, ft ${ft:-?}, corpus ${corp:-?}, peak rss ${rss:-?} MB, exit $status"
  echo "fuzz: $line"
  echo "$(date -u +%FT%TZ) $line" >>"$summary"
  rm -rf "$corpus"
  if [ "$status" != 0 ] || ls build-fuzz/"$t"-* >/dev/null 2>&1; then
    echo "fuzz: $t FOUND a problem (exit $status; input and log: build-fuzz/$t-*, $log)"
    failed=1
  fi
done
exit $failed
