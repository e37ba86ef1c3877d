#!/usr/bin/env bash
# The main job on a fresh machine: install what is missing, build Release, make the default simulated
# sequence once (KITTI 00's first 1700 frames: one loop), build its map from the drifting odometry, and
# print where the results are, how long each step took and what to try next.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"

frames="${TOPOMAP_DEMO_FRAMES:-1700}"
sequence="build/demo/sim00_${frames}"
out="build/demo/map_${frames}"

# step NAME COMMAND...: runs COMMAND, then says how long it took (wall time, seconds).
timings=()
step() {
  local name="$1"
  shift
  echo "== $name"
  local start end
  start=$(date +%s.%N)
  "$@"
  end=$(date +%s.%N)
  local seconds
  seconds=$(awk -v a="$start" -v b="$end" 'BEGIN { printf "%.1f", b - a }')
  echo "== $name: ${seconds} s"
  timings+=("$(printf '%-34s %8s s' "$name" "$seconds")")
}

step "installing dependencies" tools/install_deps.sh
step "configuring" cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -Wno-dev >/dev/null
step "compiling topomap" cmake --build build -j "$(nproc)" --target topomap

if [ ! -f "$sequence/poses_odometry.txt" ]; then
  step "simulating $frames frames" build/bin/topomap simulate --out "$sequence" --frames "$frames"
fi

step "building the map" build/bin/topomap build "$sequence" --poses "$sequence/poses_odometry.txt" --out "$out"
step "the map (query info)" build/bin/topomap query "$out/map.topomap" info
step "exporting views" build/bin/topomap export "$out/map.topomap" --ply "$out/map.ply" --svg "$out/map.svg" \
  --png "$out/map.png"
step "writing the 3D viewer" build/bin/topomap view "$out/map.topomap" --out "$out/map.html"

echo
echo "Time per step (wall, this machine):"
printf '  %s\n' "${timings[@]}"

echo
echo "Results in $out:"
echo "  map.topomap                    the topological map (topomap query / export / view)"
echo "  metrics.json                   frames, keyframes, polytopes, loops, time, ATE, ground-truth checks"
echo "  config.yaml                    the configuration used, every key with its meaning (docs/config.md)"
echo "  trajectory_*_{kitti,tum}.txt   the trajectory before and after optimisation"
echo "  map.ply, map.svg, map.png      the polytopes as a mesh; a top view before/after deformation"
echo "  map.html                       the map in 3D: open it in a browser, from disk"

# A path query between the first and the last position of the optimised trajectory (x y z, metres; the
# sensor was there, so both lie in free space the map covers).
xyz='function r(v) { v = sprintf("%.1f", v); return v == "-0.0" ? "0.0" : v }
     { print r($2), r($3), r($4) }'
first=$(head -n 1 "$out/trajectory_optimized_tum.txt" | awk "$xyz")
last=$(tail -n 1 "$out/trajectory_optimized_tum.txt" | awk "$xyz")
echo
echo "Next:"
echo "  xdg-open $out/map.html                                  # the 3D viewer (any browser, no server)"
echo "  build/bin/topomap view $out/map.topomap --points 200000 --path $first $last"
echo "                                                          # the viewer with points and a path"
echo "  build/bin/topomap query $out/map.topomap path $first $last"
echo "                                                          # polytopes from the start to the end"
echo "  build/bin/topomap query $out/map.topomap contains $first"
