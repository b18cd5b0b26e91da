#!/usr/bin/env bash
# Builds with AddressSanitizer + UndefinedBehaviorSanitizer into build-sanitize/
# and runs the tests of the core (tiling, sampler, extreme cases, relaxation,
# metrics), the plotter order, the command line, and the robustness cases of numbers
# and limits (extreme pages and margins with --plotter: a NaN->int conversion in
# render/plotter_order.cpp once) under them, the binary they run sanitized too.
# Usage: scripts/sanitize.sh [ctest -R regex]
set -euo pipefail
cd "$(dirname "$0")/.."
filter=${1:-'Fibonacci|Tiling|Sampler|ExtremeCases|CorrectionTable|Metrics|Cli|PlotterOrder|Numbers|Limits|NamedPipes|ReadFile|PixelLimit'}
cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSTIPPLE_SANITIZE=ON -DSTIPPLE_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build build-sanitize -j2
# Leak checking is off: OpenCV and OpenImageIO keep caches alive until exit.
ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
  ctest --test-dir build-sanitize -j2 --output-on-failure -R "$filter"
