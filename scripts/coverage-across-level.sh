#!/bin/bash
# Coverage of equal dots near solid tone, for raw Penrose, the table and Lloyd, at
# point counts spread over one level of the tiling (a density ratio of phi^2): the
# figures of docs/relaxation.md, section 8, "Near solid tone: holes, not positions".
#   scripts/coverage-across-level.sh [build/stipple] [x ...]
# x is density x dot area; each run draws N dots of the one radius that gives x on a
# constant 800 x 800 map (style options min = max = r, border=0) and reads the PNG in
# linear light (oiiotool). Prints the least and the most coverage over the counts.
set -euo pipefail
stipple=${1:-build/stipple}
shift || true
xs=("$@")
[ ${#xs[@]} -gt 0 ] || xs=(1.2 1.4 1.8 2.4)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
printf 'P5 800 800 255\n' >"$work/grey.pgm"
head -c 640000 /dev/zero | tr '\0' '\200' >>"$work/grey.pgm"

coverage() {  # N x options...
  local n=$1 x=$2
  shift 2
  local r
  r=$(python3 -c "import math; print(math.sqrt($x / ($n / 640000 * math.pi)))")
  "$stipple" "$work/grey.pgm" -n "$n" "$@" --style-opt "min=$r" --style-opt "max=$r" --style-opt border=0 \
    -o "$work/dots.png" -q
  oiiotool "$work/dots.png" --colorconvert sRGB linear -d float -o "$work/dots.exr"
  oiiotool --stats "$work/dots.exr" | awk '/Stats Avg/ {printf "%.5f\n", 1 - $3}'
}

for set in "raw:--no-lut --relax 0" "table:--relax 0" "lloyd:--relax 3"; do
  name=${set%%:*}
  read -r -a options <<<"${set#*:}"
  for x in "${xs[@]}"; do
    values=()
    for k in $(seq 0 11); do
      n=$(python3 -c "print(int(40000 * 2.618 ** ($k / 12)))")
      values+=("$(coverage "$n" "$x" "${options[@]}")")
    done
    printf '%s x %s: %s .. %s\n' "$name" "$x" \
      "$(printf '%s\n' "${values[@]}" | sort -n | head -1)" "$(printf '%s\n' "${values[@]}" | sort -n | tail -1)"
  done
done
