#!/bin/bash
# docs/cluster.md's recipes on localhost (ctest cluster_recipes): GNU parallel, 2 workers,
# over 2 shards of a folder and over 3 tiles of one image; the merged output equals the
# single run byte for byte (CSV and SVG), also after a failed tile is rerun and after a
# resumed run (--skip-existing). The Kubernetes manifest and Slurm scripts are parsed.
# Usage: cluster_recipes_test.sh STIPPLE_EXE SOURCE_DIR
set -euo pipefail
stipple=$1 src=$2
work=$(mktemp -d /tmp/stipple-cluster-XXXXXX)
trap 'rm -rf "$work"' EXIT
cd "$work"
fail() { echo "FAIL: $*" >&2; exit 1; }

# A folder run and a streamed run each load the image module (about 0.8 s of CPU here), so
# the runs are few: both formats go through one `parallel` call, 2 shards, 3 tiles.
# Folders: 4 distinct images (camera.png and three small made-up ones) over --shard K/2.
mkdir imgs
cp "$src/samples/camera.png" imgs/a.png
python3 - <<'PY'
import struct, zlib
def png(path, width, height, pixel):
    rows = b"".join(b"\0" + bytes(pixel(x, y) for x in range(width)) for y in range(height))
    chunk = lambda kind, data: (struct.pack(">I", len(data)) + kind + data
                                + struct.pack(">I", zlib.crc32(kind + data)))
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 0, 0, 0, 0))
                + chunk(b"IDAT", zlib.compress(rows)) + chunk(b"IEND", b""))
png("imgs/b.png", 160, 120, lambda x, y: (x * 255) // 159)
png("imgs/c.png", 120, 160, lambda x, y: (y * 255) // 159)
png("imgs/d.png", 140, 140, lambda x, y: min(255, ((x - 70) ** 2 + (y - 70) ** 2) // 20))
PY
for ext in csv svg; do
  "$stipple" imgs/ -o "single-$ext/" --format $ext -n 2000 -q
done
parallel -j2 "$stipple" imgs/ -o "par-{1}/" --format {1} -n 2000 -q --shard {2}/2 ::: csv svg ::: 1 2
for ext in csv svg; do
  [ "$(ls "single-$ext" | wc -l)" = 4 ] || fail "the single run did not draw 4 files ($ext)"
  diff -r "single-$ext" "par-$ext" || fail "shards differ from the single run ($ext)"
  rm "par-$ext/c.$ext"  # lost: the resumed run draws only it
  touch -d '2000-01-01' "par-$ext/a.$ext"
done
parallel -j2 "$stipple" imgs/ -o "par-{1}/" --format {1} -n 2000 -q --skip-existing --shard {2}/2 ::: csv svg ::: 1 2
for ext in csv svg; do
  diff -r "single-$ext" "par-$ext" || fail "resumed shards differ ($ext)"
  [ "$(stat -c %Y "par-$ext/a.$ext")" = "$(date -d 2000-01-01 +%s)" ] || fail "--skip-existing redrew a.$ext"
done

# One image: 3 tiles (a middle one with neighbours on both sides), the plan made by tile 1,
# the others in parallel.
request=(imgs/a.png -n 6000 --relax 0 --band-rows 24 -q)
for ext in csv svg; do
  "$stipple" "${request[@]}" -o "single.$ext"
  mkdir "tiles-$ext"
  "$stipple" "${request[@]}" --stream-plan "plan-$ext.txt" --tile 1/3 -o "tiles-$ext/t1.$ext"
  # Tile 2 fails (too little memory to load the image module) and leaves nothing.
  if (ulimit -v 60000; "$stipple" "${request[@]}" --stream-plan "plan-$ext.txt" --tile 2/3 -o "tiles-$ext/t2.$ext") 2>/dev/null; then
    fail "tile 2 under 60 MB of address space should fail"
  fi
  [ ! -e "tiles-$ext/t2.$ext" ] || fail "the failed tile left a file"
  [ -z "$(ls -A "tiles-$ext" | grep -v "^t1.$ext$")" ] || fail "the failed tile left a temporary: $(ls -A "tiles-$ext")"
done
parallel -j2 "$stipple" "${request[@]}" --stream-plan "plan-{1}.txt" --skip-existing --tile {2}/3 \
  -o "tiles-{1}/t{2}.{1}" ::: csv svg ::: 2 3
for ext in csv svg; do
  "$stipple" merge "tiles-$ext"/t1.$ext "tiles-$ext"/t2.$ext "tiles-$ext"/t3.$ext -o "merged.$ext"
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
