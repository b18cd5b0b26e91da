#!/usr/bin/env bash
# Writes the seed corpora that fuzz/corpus/ holds (committed; this script remakes them):
# tiny images of every format and layout the input reader handles, and small
# importance maps in the sampler target's encoding. Needs oiiotool and python3.
set -euo pipefail
cd "$(dirname "$0")/corpus"
mkdir -p image_input_fuzz sampler_fuzz
img=image_input_fuzz
ramp() { local size=$1 channels=$2; shift 2; oiiotool --pattern fill:topleft=0,0,0:topright=1,0.5,0:bottomleft=0,0.5,1:bottomright=1,1,1 "$size" "$channels" "$@"; }
ramp 8x6 3 -d uint8 -o $img/rgb8.png
ramp 8x6 1 --ch 0 -d uint16 -o $img/grey16.png
ramp 7x5 4 -d uint8 -o $img/rgba8.png
ramp 8x8 3 -d uint8 --compression jpeg:50 -o $img/rgb.jpg
ramp 8x8 3 --attrib Orientation 6 -d uint8 -o $img/oriented.jpg
ramp 20x18 3 -d uint16 --tile 16 16 -o $img/tiled16.tif
ramp 9x7 1 --ch 0 -d uint8 -o $img/strip8.tif
ramp 9x7 4 -d half --tile 4 4 -o $img/tiled-half.exr
ramp 6x4 3 -d float -o $img/float.exr
ramp 8x4 3 -d float -o $img/radiance.hdr
python3 - <<'PY'
# sampler_fuzz input: width-1, height-1 (mod 48), count, count multiplier-1 (mod 8), then
# one byte a pixel (below 16: zero importance; else 2^(b % 48 - 24) * (b % 7 + 1)).
import math
def seed(name, w, h, count, mult, pixel):
    body = bytes(pixel(x, y) for y in range(h) for x in range(w))
    open("sampler_fuzz/" + name, "wb").write(bytes([w - 1, h - 1, count, mult - 1]) + body)
seed("flat", 16, 16, 200, 1, lambda x, y: 40)
seed("ramp", 24, 12, 255, 4, lambda x, y: 16 + 10 * x)
seed("spike", 20, 20, 100, 8, lambda x, y: 90 if (x, y) == (7, 11) else 0)
seed("half-empty", 16, 16, 150, 2, lambda x, y: 0 if x < 8 else 30)
seed("decades", 32, 8, 255, 8, lambda x, y: 16 + (x * 7 + y * 13) % 240)
seed("line", 47, 1, 60, 1, lambda x, y: 20 + x)
PY
