#!/usr/bin/env bash
# Installs what is missing, builds everything (Release, with tests) into build/, runs the whole suite.
# Exits non-zero on any failure.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"

tools/install_deps.sh

jobs="${TOPOMAP_JOBS:-$(nproc)}"
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DTOPOMAP_BUILD_TESTS=ON -Wno-dev
cmake --build build -j "$jobs"
ctest --test-dir build --output-on-failure -j "$jobs" --timeout 900
