#!/usr/bin/env bash
# Makes a topomap sequence folder from the KITTI odometry download, with symbolic links (no copy):
#   data_scripts/prepare_kitti_sequence.sh KITTI_ROOT SEQ OUT
# KITTI_ROOT is the folder holding dataset/sequences/SEQ/{velodyne,calib.txt,times.txt} (the
# "velodyne laser data" and "calibration files" archives) and, for sequences 00-10, dataset/poses/SEQ.txt
# (the "ground truth poses" archive). OUT gets velodyne/, calib.txt, times.txt and poses.txt when they exist.
set -euo pipefail
if [ $# -ne 3 ]; then
  echo "usage: $0 KITTI_ROOT SEQ OUT   (e.g. $0 ~/kitti 00 data/kitti00)" >&2
  exit 2
fi
root="$(cd "$1" && pwd)"
seq="$2"
out="$3"
src="$root/dataset/sequences/$seq"
[ -d "$src/velodyne" ] || { echo "$src/velodyne: missing (is KITTI_ROOT the folder holding dataset/?)" >&2; exit 1; }
mkdir -p "$out"
ln -sfn "$src/velodyne" "$out/velodyne"
for f in calib.txt times.txt; do
  if [ -f "$src/$f" ]; then ln -sfn "$src/$f" "$out/$f"; else echo "note: no $src/$f" >&2; fi
done
if [ -f "$root/dataset/poses/$seq.txt" ]; then
  ln -sfn "$root/dataset/poses/$seq.txt" "$out/poses.txt"
else
  echo "note: no ground-truth poses for sequence $seq: topomap build will estimate odometry by registration" >&2
fi
scans=$(find -L "$out/velodyne" -maxdepth 1 -name '*.bin' | wc -l)
echo "$out: $scans scans; run: build/bin/topomap build $out --out out/kitti$seq"
