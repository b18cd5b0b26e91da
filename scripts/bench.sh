#!/usr/bin/env bash
# Runs the benchmarks (Google Benchmark) with repetitions and prints medians.
# Usage: scripts/bench.sh [regex]   e.g. scripts/bench.sh 'Sample|Traverse'
# The build must exist (see README). The machine is shared and noisy: medians of 5.
set -euo pipefail
cd "$(dirname "$0")/.."
filter=${1:-.}
build/stipple_bench --benchmark_filter="$filter" --benchmark_repetitions=5 \
  --benchmark_report_aggregates_only=true --benchmark_display_aggregates_only=true 2>/dev/null |
  grep -E "^(Benchmark|-|BM_.*_median)" 
