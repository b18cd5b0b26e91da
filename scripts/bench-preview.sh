#!/bin/bash
# The preview's latency in headless chromium (docs/preview.md, Latency): from the
# point-count slider's input event (the draft) and its change event (the full picture)
# to the new picture painted, at 20 000 and 200 000 points on samples/camera.png
# (512 x 512), PNG and SVG pictures (a draft is always a PNG); medians of RUNS changes. Prints the machine's
# load before and after, then the browser test's latency lines; JSON in WORK_DIR.
# Usage: scripts/bench-preview.sh [BUILD_DIR] [RUNS] [WORK_DIR]   (loopback only)
set -euo pipefail
build=${1:-build} runs=${2:-9} work=${3:-/tmp/stipple-bench-preview}
here=$(cd "$(dirname "$0")/.." && pwd)
mkdir -p "$work"
echo "before: $(uptime)"
/usr/bin/python3 "$here/tests/preview_browser_test.py" --stipple "$build/stipple" --image "$here/samples/camera.png" \
  --latency-runs "$runs" --svg-200k-runs "${STIPPLE_SVG_200K_RUNS:-3}" --latency-out "$work/latency.json" |
  grep '^latency'
echo "after: $(uptime)"
