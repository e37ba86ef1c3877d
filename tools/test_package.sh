#!/usr/bin/env bash
# The installed package, as another project sees it (tools/test.sh, after the Release stage):
#   1. `cmake --install BUILD_DIR` into a temporary prefix;
#   2. every installed public header compiles on its own against that prefix (nothing internal is missing);
#   3. examples/ is configured as a separate project with find_package(topomap CONFIG REQUIRED), built,
#      and the examples run: a polytope from a simulated scan, a path query on a map built from it by the
#      program, and a map built through the library (MapBuilder, with a progress callback) then queried.
# Usage: tools/test_package.sh [BUILD_DIR]   (default build/)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$(cd "${1:-$root/build}" && pwd)"
work="$(mktemp -d "${TMPDIR:-/tmp}/topomap_package.XXXXXX")"
trap 'rm -rf "$work"' EXIT
prefix="$work/prefix"

cmake --install "$build" --prefix "$prefix" >"$work/install.log"
test -x "$prefix/bin/topomap" || { echo "test_package: the program was not installed" >&2; exit 1; }

# Each public header alone, as a user would include it: <topomap/MODULE/NAME.hpp>.
headers=0
while IFS= read -r header; do
  relative="${header#"$prefix/include/"}"
  printf '#include <%s>\nint main() { return 0; }\n' "$relative" >"$work/one_header.cpp"
  if ! c++ -std=c++17 -fsyntax-only -I"$prefix/include" -I"$prefix/include/topomap" -isystem /usr/include/eigen3 \
      "$work/one_header.cpp" 2>"$work/header.log"; then
    echo "test_package: installed header $relative does not compile on its own:" >&2
    cat "$work/header.log" >&2
    exit 1
  fi
  headers=$((headers + 1))
done < <(find "$prefix/include/topomap" -name '*.hpp' | sort)
echo "test_package: $headers installed headers compile on their own"

cmake -S "$root/examples" -B "$work/examples" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$prefix" -Wno-dev >"$work/examples_configure.log" ||
  { cat "$work/examples_configure.log" >&2; exit 1; }
cmake --build "$work/examples" >"$work/examples_build.log" || { cat "$work/examples_build.log" >&2; exit 1; }

# A small simulated sequence (80 frames, about 70 m) and its map, made by the installed program.
"$prefix/bin/topomap" simulate --out "$work/sequence" --frames 80 >/dev/null
"$prefix/bin/topomap" build "$work/sequence" --poses "$work/sequence/poses_odometry.txt" --out "$work/map" \
  --quiet >/dev/null
# The installed program carries the viewer (compiled in): its page holds the map's data and three.js.
"$prefix/bin/topomap" view "$work/map/map.topomap" --out "$work/map.html" >/dev/null
grep -q 'id="topomap-data"' "$work/map.html" && grep -q 'three' "$work/map.html" ||
  { echo "test_package: the installed topomap view wrote no complete page" >&2; exit 1; }
"$work/examples/polytope_from_cloud" "$work/sequence/velodyne/000000.bin" >"$work/polytope.txt"
planes=$(grep -vc '^#' "$work/polytope.txt")
[ "$planes" -ge 4 ] || { echo "test_package: polytope_from_cloud printed $planes halfspaces" >&2; exit 1; }
# From the start to a point on the trajectory 4 s later (lidar world frame, metres).
goal=$(awk 'NR == 41 { print $2, $3, $4 }' "$work/map/trajectory_optimized_tum.txt")
# shellcheck disable=SC2086
"$work/examples/map_path_query" "$work/map/map.topomap" 0 0 0 $goal >"$work/path.txt"
grep -q '^path of ' "$work/path.txt" || { cat "$work/path.txt" >&2; exit 1; }
# The same sequence through the API: progress lines, then a path from the first keyframe to the last.
"$work/examples/build_map_and_query" "$work/sequence" >"$work/api.txt" ||
  { echo "test_package: build_map_and_query failed:" >&2; cat "$work/api.txt" >&2; exit 1; }
grep -q '^progress: frame 80 of 80, ' "$work/api.txt" && grep -q '^path of ' "$work/api.txt" ||
  { echo "test_package: build_map_and_query printed no final progress or no path:" >&2; cat "$work/api.txt" >&2; exit 1; }
# The installed Python module, when this build made one (TOPOMAP_BUILD_PYTHON), loads the installed map.
python_dir="$prefix/lib/python3/dist-packages"
if [ -d "$python_dir/topomap" ]; then
  PYTHONPATH="$python_dir" /usr/bin/python3 -c "import sys, topomap; m = topomap.Map.load(sys.argv[1]);
assert m.info()['polytopes'] > 0, m.info()
metrics = topomap.build(sys.argv[2], sys.argv[3], poses=sys.argv[2] + '/poses_odometry.txt')
assert metrics['polytopes'] == m.info()['polytopes'], (metrics, m.info())" \
    "$work/map/map.topomap" "$work/sequence" "$work/python_map"
  echo "test_package: the installed Python module imports from $python_dir, loads the map and builds it again"
fi
echo "test_package: examples built against the installed package; polytope of $planes halfspaces;" \
  "$(grep '^path of ' "$work/path.txt"); through the API: $(grep '^path of ' "$work/api.txt")"
