#!/bin/sh
# Regenerates samples/gallery/: the same photo through three filter chains, and
# one synthetic HDR scene (5+ decades: a sun disc on a sky over a dark ground)
# through each tone-mapping operator, as stipple PNGs side by side.
# Usage: scripts/make-gallery-importance.sh [path/to/stipple]   (default build/stipple)
set -eu
cd "$(dirname "$0")/.."
STIPPLE=${1:-build/stipple}
PHOTO=/usr/lib/python3/dist-packages/skimage/data/chelsea.png   # python3-skimage
FONT=/usr/share/fonts/truetype/dejavu/DejaVuSansMono.ttf        # fonts-dejavu-core
OUT=samples/gallery
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
mkdir -p "$OUT"

# stipple INPUT NAME LABEL FILTER...: one 300-px panel with its chain written on it.
panel() {
  input=$1 name=$2 label=$3
  shift 3
  args=""
  for f in "$@"; do args="$args --filter $f"; done
  # shellcheck disable=SC2086  # $args is a list of words on purpose
  "$STIPPLE" -q "$input" -o "$WORK/$name.png" -n 4000 --width 300px $args
  # --ch 0,0,0: a grey PNG becomes three channels, so that the red label stays red.
  oiiotool "$WORK/$name.png" --ch 0,0,0 --chnames R,G,B --fill:color=1,1,1 300x18+0+0 \
    --text:x=4:y=14:size=13:color=0.8,0,0:font=$FONT "$label" -o "$WORK/$name.png"
}

# The photo: linear darkness (no filter), a perceptual gamma, contrast with edges, edges alone.
panel "$PHOTO" p0 "(no filter)"
panel "$PHOTO" p1 "gamma=2.2" gamma=2.2
panel "$PHOTO" p2 "levels=black:0.55 unsharp=2" levels=black:0.55 unsharp=2
panel "$PHOTO" p3 "dog=sigma:1.5,gain:10" dog=sigma:1.5,gain:10
oiiotool "$WORK"/p0.png "$WORK"/p1.png "$WORK"/p2.png "$WORK"/p3.png --mosaic:pad=4 2x2 \
  --attrib png:compressionLevel 9 -d uint8 -o "$OUT/photo-filter-chains.png"

# The HDR scene, written by OpenImageIO, in linear light: a sky of 1.5-12 (all of
# it above white), a ground of 0.02-0.3, a dark house (0.004) with a window at 60
# and a sun disc near 8000: six decades.
HDR="$WORK/sun.exr"
oiiotool --pattern fill:top=1.2,1.8,5:bottom=10,11,12 480x320 3 \
  --fill:top=0.3,0.25,0.2:bottom=0.02,0.02,0.02 480x120+0+200 \
  --fill:color=0.004,0.004,0.004 70x70+60+140 --fill:color=60,45,20 12x14+80+160 \
  --pattern constant:color=0,0,0 480x320 3 --fill:color=4000000,3800000,3000000 1x1+360+60 --blur:kernel=disk 25x25 \
  --pattern constant:color=0,0,0 480x320 3 --fill:color=4000,3800,3000 1x1+360+60 --blur:kernel=gaussian 61x61 \
  --add --add -d float -o "$HDR"
oiiotool "$HDR" --resize 300x0 --mulc 0.08 --clamp:min=0:max=1 --powc 0.4545 --fill:color=1,1,1 300x18+0+0 \
  --text:x=4:y=14:size=13:color=0.8,0,0:font=$FONT "the scene at -3.6 stops" -d uint8 -o "$WORK/h0.png"
panel "$HDR" h1 "none (raw darkness)" none
panel "$HDR" h2 "(automatic) tonemap=reinhard"
panel "$HDR" h3 "tonemap=drago" tonemap=drago
panel "$HDR" h4 "tonemap=mantiuk" tonemap=mantiuk
panel "$HDR" h5 "tonemap=log" tonemap=log
oiiotool "$WORK"/h0.png "$WORK"/h1.png "$WORK"/h2.png "$WORK"/h3.png "$WORK"/h4.png "$WORK"/h5.png \
  --mosaic:pad=4 3x2 --attrib png:compressionLevel 9 -d uint8 -o "$OUT/hdr-tone-mapping.png"
ls -l "$OUT"
