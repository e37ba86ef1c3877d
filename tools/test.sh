#!/usr/bin/env bash
# Installs what is missing, then runs three stages; exits non-zero on any failure:
#   1. Release build into build/ and the whole suite; then the installed package (tools/test_package.sh:
#      install into a temporary prefix, every public header on its own, examples/ built against it and run);
#   2. the whole suite again under AddressSanitizer and UndefinedBehaviorSanitizer, clang, in
#      build-sanitize/ (tools/sanitize.sh; this tree also holds the libFuzzer targets and replays their
#      seed corpora and crash regressions as tests);
#   3. a short fuzz run of each reader (tools/fuzz.sh, TOPOMAP_FUZZ_SECONDS per target, default 20).
# TOPOMAP_QUICK=1 runs stage 1 only (for a fast check while working; CI runs all three).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"

tools/install_deps.sh

jobs="${TOPOMAP_JOBS:-$(nproc)}"
stage_start=$SECONDS
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DTOPOMAP_BUILD_TESTS=ON -Wno-dev
cmake --build build -j "$jobs"
# TOPOMAP_SLOW_TESTS: the Release stage also runs the slow real-data tests (torus3D, about 30 s);
# the sanitizer stage leaves them out (ten times slower there, and they test numbers, not memory).
TOPOMAP_SLOW_TESTS=1 ctest --test-dir build --output-on-failure -j "$jobs" --timeout 900
echo "test.sh: release stage passed in $((SECONDS - stage_start)) s"
[ "${TOPOMAP_QUICK:-0}" = 1 ] && exit 0

stage_start=$SECONDS
tools/test_package.sh build
echo "test.sh: package stage passed in $((SECONDS - stage_start)) s"

stage_start=$SECONDS
tools/sanitize.sh "$root/build-sanitize"
echo "test.sh: sanitizer stage passed in $((SECONDS - stage_start)) s"

stage_start=$SECONDS
tools/fuzz.sh "$root/build-sanitize" "${TOPOMAP_FUZZ_SECONDS:-20}"
echo "test.sh: fuzz stage passed in $((SECONDS - stage_start)) s"
