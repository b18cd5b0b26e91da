#!/bin/bash
# A folder of images over a Slurm array: task K of N takes every N-th image from the K-th
# (--shard K/N: the list is sorted, so every task sees the same one). Rerun the array
# after a failure: --skip-existing leaves the images already drawn.
#SBATCH --job-name=stipple-folder
#SBATCH --array=1-16
#SBATCH --cpus-per-task=2
#SBATCH --mem=2G
#SBATCH --time=01:00:00
set -euo pipefail
stipple photos/ -o drawings/ --format svg -n 20000 -j "$SLURM_CPUS_PER_TASK" \
  --shard "$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT" --skip-existing
