#!/bin/bash
# Throughput of a streamed run on a 1.2-gigapixel image (docs/cluster.md): writes a
# 40000 x 30000 8-bit tiled TIFF (zip) with the tests' writer (stipple_write_large_tiff), then stipples it
# with --band-rows under /usr/bin/time: wall time, pixels/s, points/s, peak RSS.
# Usage: scripts/bench-streamed.sh [BUILD_DIR] [WORK_DIR]   (needs ~1.5 GB in WORK_DIR)
set -euo pipefail
build=${1:-build} work=${2:-/tmp/stipple-bench-streamed}
size=${STIPPLE_BENCH_SIZE:-40000x30000} points=${STIPPLE_BENCH_POINTS:-2000000} rows=${STIPPLE_BENCH_ROWS:-1024}
mkdir -p "$work"
image="$work/large-$size.tif"
if [ ! -e "$image" ]; then
  "$build/stipple_write_large_tiff" "$image" "$size"
fi
pixels=$(( ${size%x*} * ${size#*x} ))
run() {  # run NAME ARGS...: one streamed run, timed
  local name=$1; shift
  /usr/bin/time -f "%e %M" -o "$work/time.txt" "$build/stipple" "$image" "$@" --relax 0 --band-rows "$rows" \
    -j 2 -o "$work/out.csv" -q
  read -r wall rss < "$work/time.txt"
  local n=$(( $(wc -l < "$work/out.csv") - 1 ))
  python3 -c "w=$wall; print(f'$size ($pixels px) $name --band-rows $rows -j 2: {w:.1f} s, {$pixels/w/1e6:.1f} Mpx/s, '
                f'{$n/w/1e3:.1f} k points/s ({$n} points), peak RSS {$rss/1024:.0f} MB')"
}
rm -f "$work/plan.txt"
run "-n $points (3 passes)" -n "$points" --stream-plan "$work/plan.txt"
# -m at the magnitude -n found: about as many points, 2 passes.
run "-m (2 passes)" -m "$(awk '$1 == "cut_ratio" {print $2}' "$work/plan.txt")"
rm -f "$work/out.csv"
