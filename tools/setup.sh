#!/usr/bin/env bash
# Installs the Debian 12 packages the project needs (only those missing) and builds it.
# Usage: tools/setup.sh [BUILD_DIR] [extra cmake args...]
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(cmake ninja-build g++ pkg-config qt6-base-dev libqt6opengl6-dev qt6-charts-dev qt6-svg-dev
  nlohmann-json3-dev libeigen3-dev libgtest-dev libgmock-dev libbenchmark-dev libcli11-dev
  libsdformat-dev libexpat1-dev libsimdjson-dev fonts-dejavu-core clang libclang-rt-14-dev
  libsqlite3-dev libzstd-dev liblz4-dev zlib1g-dev libdeflate-dev libyaml-cpp-dev libassimp-dev
  ccache lz4 python3 dpkg-dev file qt6-websockets-dev
  pybind11-dev pybind11-json-dev python3-dev python3-numpy python3-pytest python3-dask
  python3-distributed python3-matplotlib jupyter-nbconvert python3-ipykernel libboost-dev)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# Node.js and npm (the tests' reference checks) may come from elsewhere than Debian: a working
# command is enough, and Debian's packages would conflict with it.
command -v node >/dev/null 2>&1 || missing+=(nodejs)
command -v npm >/dev/null 2>&1 || missing+=(npm)
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}" >&2
  SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

# shellcheck source=tools/ccache.sh
. tools/ccache.sh
build_dir="${1:-build}"
shift || true
cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DAPFM_WERROR=ON "$@" >/dev/null
cmake --build "$build_dir" -j "$(nproc)"

# The tests' reference implementations (MCAP, ROS 2 CDR), pinned by tests/npm/package-lock.json;
# the programs never use them.
if [ ! -d tests/npm/node_modules ] || [ tests/npm/package-lock.json -nt tests/npm/node_modules ]; then
  (cd tests/npm && npm ci --no-audit --no-fund --loglevel=error >/dev/null)
fi
