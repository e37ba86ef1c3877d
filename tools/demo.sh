#!/usr/bin/env bash
# The main job on a fresh machine: install what is missing, build Release, make the default simulated
# sequence once (KITTI 00's first 1700 frames: one loop), build its map from the drifting odometry, and
# print where the results are.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"

frames="${TOPOMAP_DEMO_FRAMES:-1700}"
sequence="build/demo/sim00_${frames}"
out="build/demo/map_${frames}"

tools/install_deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -Wno-dev >/dev/null
cmake --build build -j "$(nproc)" --target topomap

if [ ! -f "$sequence/poses_odometry.txt" ]; then
  echo "== simulating $frames frames into $sequence"
  build/bin/topomap simulate --out "$sequence" --frames "$frames"
fi

echo "== building the map"
build/bin/topomap build "$sequence" --poses "$sequence/poses_odometry.txt" --out "$out"

echo "== the map"
build/bin/topomap query "$out/map.topomap" info
build/bin/topomap export "$out/map.topomap" --ply "$out/map.ply" --svg "$out/map.svg" --png "$out/map.png"

echo
echo "Results in $out:"
echo "  map.topomap                    the topological map (topomap query / export)"
echo "  metrics.json                   frames, keyframes, polytopes, loops, time, ATE, ground-truth checks"
echo "  trajectory_*_{kitti,tum}.txt   the trajectory before and after optimisation"
echo "  map.ply, map.svg, map.png      the polytopes as a mesh; a top view before/after deformation"
