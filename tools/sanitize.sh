#!/usr/bin/env bash
# The whole suite under AddressSanitizer (with leak detection) and UndefinedBehaviorSanitizer.
#   tools/sanitize.sh [BUILD_DIR]      (default: build-sanitize/ in the repository root)
# Configures with clang 14 (the libFuzzer targets share this build tree and need clang), builds, runs
# ctest. Exits non-zero when a test fails or when any process of the suite (a test program or a
# `topomap` it started) wrote a sanitizer report, whatever its exit code.
# TOPOMAP_JOBS: parallel jobs (default nproc). TOPOMAP_SANITIZE_OPT: optimisation and debug flags, default
# -O2 -gline-tables-only: line tables are all a sanitizer's stack trace needs, and building them instead
# of full -g halves the build; -O1 builds as fast but tests twice as slowly (docs/reliability.md).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# Absolute (a relative BUILD_DIR is the caller's): the sanitizers' log_path is resolved in each test's folder.
build="$(realpath -m "${1:-$root/build-sanitize}")"
cd "$root"

jobs="${TOPOMAP_JOBS:-$(nproc)}"
opt="${TOPOMAP_SANITIZE_OPT:--O2 -gline-tables-only}"

cmake -S . -B "$build" -G Ninja -Wno-dev \
  -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_FLAGS_RELWITHDEBINFO="$opt -DNDEBUG" -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="$opt -DNDEBUG" \
  -DTOPOMAP_SANITIZE=ON -DTOPOMAP_BUILD_TESTS=ON -DTOPOMAP_BUILD_BENCHMARKS=OFF -DTOPOMAP_BUILD_FUZZERS=ON
start=$SECONDS
cmake --build "$build" -j "$jobs"
echo "sanitize: built in $((SECONDS - start)) s"

# Reports go to files (one per process), so that a report in a child whose exit code a test does not
# check still fails this stage; every report is printed below.
reports="$build/sanitizer-reports"
rm -rf "$reports"
mkdir -p "$reports"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:check_initialization_order=1:strict_init_order=1:log_path=$reports/asan"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:log_path=$reports/ubsan"

status=0
start=$SECONDS
ctest --test-dir "$build" --output-on-failure -j "$jobs" --timeout 900 || status=$?
echo "sanitize: tests ran in $((SECONDS - start)) s"

if [ -n "$(ls -A "$reports")" ]; then
  echo "sanitize: sanitizer reports in $reports:" >&2
  for f in "$reports"/*; do
    echo "==== $f" >&2
    cat "$f" >&2
  done
  [ "$status" -ne 0 ] || status=1
fi
exit "$status"
