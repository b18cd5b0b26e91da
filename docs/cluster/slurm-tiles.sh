#!/bin/bash
# One huge image over a Slurm array: submit with
#   first=$(sbatch --parsable --array=1 slurm-tiles.sh)       # the shared first pass, and tile 1
#   rest=$(sbatch --parsable --dependency=afterok:$first --array=2-32 slurm-tiles.sh)
#   sbatch --dependency=afterok:$rest --array=1 --export=ALL,MERGE=1 slurm-tiles.sh
# Task 1 writes plan.txt (integral, magnitude, count) and draws tile 1; tasks 2..N read
# the plan and draw tile K/N; the last step joins the tiles into exactly what one
# streamed run writes. A failed task is rerun alone (sbatch --array=K): its tile appears
# whole or not at all, and --skip-existing leaves the tiles already drawn.
#SBATCH --job-name=stipple-tiles
#SBATCH --cpus-per-task=2
#SBATCH --mem=1G
#SBATCH --time=02:00:00
set -euo pipefail
IMAGE=mural.tif TILES=32 REQUEST="-n 2000000 --relax 0 --band-rows 2048"
mkdir -p tiles
if [ "${MERGE:-0}" = 1 ]; then
  stipple merge tiles/tile-*.svg -o mural.svg
else
  out=$(printf 'tiles/tile-%05d.svg' "$SLURM_ARRAY_TASK_ID")
  stipple "$IMAGE" $REQUEST --stream-plan plan.txt --tile "$SLURM_ARRAY_TASK_ID/$TILES" \
    --skip-existing -o "$out"
fi
