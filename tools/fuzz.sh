#!/usr/bin/env bash
# Fuzzes every libFuzzer target of a build (BUILD_DIR/bin/fuzz_*) for SECONDS each (default 20), one job,
# starting from a copy of its seed corpus and kept crash inputs (tests/fuzz/corpus/NAME,
# tests/fuzz/regressions/NAME) in a temporary folder, so the repository is never modified.
# Prints one line per target; exits non-zero when any target crashed, saying where the input was saved.
#
#   tools/fuzz.sh BUILD_DIR [SECONDS_PER_TARGET]
#
# BUILD_DIR must be configured with clang and -DTOPOMAP_BUILD_FUZZERS=ON -DTOPOMAP_SANITIZE=ON and have the
# fuzz targets built (docs/reliability.md, "Fuzzing").
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

if [ $# -lt 1 ] || [ $# -gt 2 ]; then
  echo "usage: tools/fuzz.sh BUILD_DIR [SECONDS_PER_TARGET]" >&2
  exit 2
fi
build="$(cd "$1" && pwd)"
seconds="${2:-20}"

shopt -s nullglob
targets=("$build"/bin/fuzz_*)
if [ ${#targets[@]} -eq 0 ]; then
  echo "fuzz.sh: no fuzz_* programs in $build/bin (configure with clang and -DTOPOMAP_BUILD_FUZZERS=ON)" >&2
  exit 2
fi

work="$(mktemp -d "${TMPDIR:-/tmp}/topomap_fuzz.XXXXXX")"
trap 'rm -rf "$work"' EXIT
artifacts="$build/fuzz-artifacts"

# Inputs longer than a reader's largest seed by a good margin find nothing new, only run slower.
max_len_of() {
  case "$1" in
    map_file) echo 16384 ;;  # seeds are 2-5 KB
    kitti_bin) echo 4096 ;;  # 256 points
    ply | pcd) echo 4096 ;;  # seeds are 100-600 B: a header and a few points
    *) echo 4096 ;;          # text files: a few dozen lines
  esac
}

# The value after `key` in libFuzzer's output (last occurrence), or "?".
field() {
  local value
  value="$(grep -oE "$1 *[0-9]+" "$2" | tail -n 1 | grep -oE '[0-9]+$' || true)"
  echo "${value:-?}"
}

failed=0
for program in "${targets[@]}"; do
  name="${program##*/fuzz_}"
  corpus="$work/corpus/$name"
  mkdir -p "$corpus" "$artifacts/$name"
  for seeds in "$root/tests/fuzz/corpus/$name" "$root/tests/fuzz/regressions/$name"; do
    if [ -d "$seeds" ]; then cp -r "$seeds"/. "$corpus"/; fi
  done
  options=(-max_total_time="$seconds" -max_len="$(max_len_of "$name")" -timeout=10 -rss_limit_mb=2048
           -print_final_stats=1 -artifact_prefix="$artifacts/$name/")
  if [ -f "$root/tests/fuzz/dict/$name.dict" ]; then options+=(-dict="$root/tests/fuzz/dict/$name.dict"); fi
  log="$work/$name.log"
  start="$(date +%s)"
  status=0
  "$program" "${options[@]}" "$corpus" >"$log" 2>&1 || status=$?
  elapsed=$(($(date +%s) - start))
  summary="$(printf '%-11s %10s execs in %4ss  cov %6s  ft %6s  corpus %5s' "$name" \
    "$(field 'stat::number_of_executed_units:' "$log")" "$elapsed" "$(field 'cov:' "$log")" \
    "$(field 'ft:' "$log")" "$(field 'corp:' "$log")")"
  if [ "$status" -eq 0 ]; then
    echo "$summary  ok"
  else
    failed=1
    cp "$log" "$artifacts/$name/fuzz.log"
    saved="$(grep -oE '(Test unit|artifact) written to [^ ]+' "$log" | tail -n 1 | awk '{print $NF}' || true)"
    echo "$summary  FAILED (exit $status): input saved as ${saved:-?}, log $artifacts/$name/fuzz.log"
    grep -m 1 -E 'ERROR: |runtime error:|terminate called|==ERROR' "$log" | sed 's/^/    /' || true
  fi
done
if [ "$failed" -ne 0 ]; then
  echo "fuzz.sh: a target failed; replay with BUILD_DIR/bin/fuzz_NAME FILE, fix, then keep the input in" \
    "tests/fuzz/regressions/NAME/" >&2
fi
exit "$failed"
