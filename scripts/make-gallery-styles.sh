#!/bin/sh
# Renders samples/camera.png in every drawing style (and each shipped preset)
# to samples/gallery/styles-*.png, plus a montage of them all.
# Usage: scripts/make-gallery-styles.sh [path/to/stipple]   (default: build/stipple)
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
stipple=${1:-"$root/build/stipple"}
input="$root/samples/camera.png"
colour_input=/usr/lib/python3/dist-packages/skimage/data/astronaut.png
out="$root/samples/gallery"
points=7000
mkdir -p "$out"

render() {  # name, then stipple options
  name=$1
  shift
  "$stipple" "$input" -q -n "$points" -o "$out/styles-$name.png" "$@"
  echo "samples/gallery/styles-$name.png"
}

# The colour modes need a colour photo: skimage's astronaut, where installed.
render_colour() {
  [ -f "$colour_input" ] || return 0
  input_saved=$input
  input=$colour_input
  render "$@"
  input=$input_saved
}


render dots
render dots-modulated --style-opt modulate=1
render squares --style squares
render squares-oriented --style squares --style-opt orient=edge
render ellipses --style ellipses
render strokes --style strokes
render glyph --style glyph
render glyph-letter --style glyph --style-opt char=s --style-opt modulate=0.3
render dots-ink --style-opt ink=navy
render dots-invert --invert
points=5000  # per ink layer
render_colour colour-cmyk --color cmyk
render_colour colour-rgb --color rgb
points=7000
render plotter --plotter --width 135mm --style-opt pen=0.25
for preset in "$root"/styles/presets/*.txt; do
  render "preset-$(basename "$preset" .txt)" --style "$preset"
done


# The StippleGen look, beside styles-dots.png in the README (not in the montage).
"$stipple" "$input" -q -n "$points" --tone perceptual -o "$out/tone-perceptual.png"
echo "samples/gallery/tone-perceptual.png"

# Grey (one-channel) renderings are widened to RGB so that the montage can mix them with the colour ones.
tiles=""
for file in "$out"/styles-*.png; do
  case $(oiiotool --info "$file") in
    *"1 channel"*) tiles="$tiles $file --ch 0,0,0" ;;
    *) tiles="$tiles $file" ;;
  esac
done
# shellcheck disable=SC2086  # the tile list is meant to split
oiiotool $tiles --mosaic:pad=8 6x3 --resize 720x0 -o:quality=65 "$out/styles-montage.jpg"
echo "samples/gallery/styles-montage.jpg"


