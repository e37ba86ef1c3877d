#!/usr/bin/env bash
# Installs every Debian package topomap needs to build, test and run, and the viewer's npm packages
# (three.js, esbuild, playwright-core: the versions of viewer/package-lock.json, into viewer/node_modules).
# Returns at once when all of them are already installed.
set -euo pipefail

PACKAGES=(
  build-essential cmake ninja-build pkg-config
  clang-14 libclang-rt-14-dev clang-format
  libeigen3-dev libceres-dev libpcl-dev libcgal-dev libqhull-dev libtbb-dev libomp-dev
  nlohmann-json3-dev libcli11-dev libyaml-cpp-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  librsvg2-bin libpng-dev libboost-dev
  python3-dev python3-numpy python3-pytest pybind11-dev
  nodejs chromium
)
# Debian's npm; a nodejs from elsewhere (NodeSource) brings its own npm and conflicts with it.
if ! command -v npm >/dev/null; then PACKAGES+=(npm); fi

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

# `npm ci` when viewer/node_modules is missing or older than the lockfile (npm records what it
# installed in node_modules/.package-lock.json).
install_viewer() {
  local installed="$root/viewer/node_modules/.package-lock.json"
  if [ ! -f "$installed" ] || [ "$root/viewer/package-lock.json" -nt "$installed" ]; then
    echo "install_deps: npm ci --prefix viewer (three.js, esbuild, playwright-core)"
    npm ci --prefix "$root/viewer" --no-audit --no-fund --loglevel=error >/dev/null
  fi
}

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  install_viewer
  exit 0
fi

echo "install_deps: installing ${#missing[@]} package(s): ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
install_viewer
echo "install_deps: done"
