#!/usr/bin/env bash
# Set-up and build on Debian 12, as root or with sudo: installs the Debian
# packages numels needs (only those missing), configures and builds into
# build/. Idempotent: run it as often as you like.
#   etc/setup.sh [BUILD_DIR]
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${1:-$here/build}

# g++ brings OpenMP (libgomp) for numels run --threads N; nothing else to install for it.
packages=(cmake ninja-build g++ git
          libeigen3-dev libsuitesparse-dev libhypre-dev nlohmann-json3-dev libboost-dev
          libgtest-dev libgmock-dev
          libopenmpi-dev openmpi-bin libmetis-dev
          python3 python3-vtk9 python3-numpy python3-matplotlib)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "numels setup: installing ${missing[*]}"
  sudo=""; [ "$(id -u)" -ne 0 ] && sudo=sudo
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
jobs=$(nproc 2>/dev/null || echo 2)
cmake --build "$build" --parallel "$jobs"
