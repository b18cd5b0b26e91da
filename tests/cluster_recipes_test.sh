#!/bin/bash
# docs/cluster.md's recipes on localhost (ctest cluster_recipes): GNU parallel, 2 workers,
# over shards of a folder and over tiles of one image; the merged output equals the
# single run byte for byte (CSV and SVG), also after a failed tile is rerun and after a
# resumed run (--skip-existing). The Kubernetes manifest and Slurm scripts are parsed.
# Usage: cluster_recipes_test.sh STIPPLE_EXE SOURCE_DIR
set -euo pipefail
stipple=$1 src=$2
work=$(mktemp -d /tmp/stipple-cluster-XXXXXX)
trap 'rm -rf "$work"' EXIT
cd "$work"
fail() { echo "FAIL: $*" >&2; exit 1; }

# Folders: --shard K/N over 3 shards.
mkdir imgs
cp "$src/samples/camera.png" imgs/a.png
oiiotool "$src/samples/camera.png" --flip -o imgs/b.png
oiiotool "$src/samples/camera.png" --flop -o imgs/c.png
oiiotool "$src/samples/camera.png" --rotate90 -o imgs/d.png
for ext in csv svg; do
  "$stipple" imgs/ -o "single-$ext/" --format $ext -n 2000 -q
  parallel -j2 "$stipple" imgs/ -o "par-$ext/" --format $ext -n 2000 -q --shard {}/3 ::: 1 2 3
  diff -r "single-$ext" "par-$ext" || fail "shards differ from the single run ($ext)"
  rm "par-$ext/c.$ext"  # lost: the resumed run draws only it
  touch -d '2000-01-01' "par-$ext/a.$ext"
  parallel -j2 "$stipple" imgs/ -o "par-$ext/" --format $ext -n 2000 -q --skip-existing --shard {}/3 ::: 1 2 3
  diff -r "single-$ext" "par-$ext" || fail "resumed shards differ ($ext)"
  [ "$(stat -c %Y "par-$ext/a.$ext")" = "$(date -d 2000-01-01 +%s)" ] || fail "--skip-existing redrew a.$ext"
done

# One image: 5 tiles, the plan made by tile 1, the others in parallel.
request=(imgs/a.png -n 6000 --relax 0 --band-rows 24 -q)
for ext in csv svg; do
  "$stipple" "${request[@]}" -o "single.$ext"
  mkdir "tiles-$ext"
  "$stipple" "${request[@]}" --stream-plan "plan-$ext.txt" --tile 1/5 -o "tiles-$ext/t1.$ext"
  # Tile 3 fails (too little memory to load the image module) and leaves nothing.
  if (ulimit -v 60000; "$stipple" "${request[@]}" --stream-plan "plan-$ext.txt" --tile 3/5 -o "tiles-$ext/t3.$ext") 2>/dev/null; then
    fail "tile 3 under 60 MB of address space should fail"
  fi
  [ ! -e "tiles-$ext/t3.$ext" ] || fail "the failed tile left a file"
  [ -z "$(ls -A "tiles-$ext" | grep -v "^t1.$ext$")" ] || fail "the failed tile left a temporary: $(ls -A "tiles-$ext")"
  parallel -j2 "$stipple" "${request[@]}" --stream-plan "plan-$ext.txt" --skip-existing --tile {}/5 \
    -o "tiles-$ext/t{}.$ext" ::: 2 3 4 5
  "$stipple" merge "tiles-$ext"/t1.$ext "tiles-$ext"/t2.$ext "tiles-$ext"/t3.$ext "tiles-$ext"/t4.$ext \
    "tiles-$ext"/t5.$ext -o "merged.$ext"
  cmp "single.$ext" "merged.$ext" || fail "merged tiles differ from the single run ($ext)"
done

# The recipes themselves.
python3 - "$src/docs/cluster/indexed-job.yaml" <<'PY'
import sys, yaml
job = yaml.safe_load(open(sys.argv[1]))
assert job["kind"] == "Job" and job["apiVersion"] == "batch/v1", job
spec = job["spec"]
assert spec["completionMode"] == "Indexed" and spec["completions"] >= 1
args = " ".join(spec["template"]["spec"]["containers"][0]["args"])
assert "--tile" in args and "JOB_COMPLETION_INDEX" in args, args
PY
bash -n "$src/docs/cluster/slurm-folder.sh"
bash -n "$src/docs/cluster/slurm-tiles.sh"
echo "cluster recipes: ok"
