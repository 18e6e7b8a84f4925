#!/usr/bin/env bash
# Installs OpenFOAM v1912 from Debian 12's own packages (openfoam, and
# openfoam-examples for the tutorials), as root or with sudo; only what is
# missing. OpenFOAM is a yardstick for the benchmark scripts in
# tests/benchmarks/, never needed by the build or the default tests.
#   etc/install-openfoam.sh
# Debian puts the programs in /usr/bin (interFoam, blockMesh, setFields, ...),
# the settings in /usr/share/openfoam/etc (its bashrc there) and the
# tutorials in /usr/share/doc/openfoam-examples/examples/. The programs need
# no bashrc, only FOAM_ETC and WM_PROJECT_DIR:
#   export FOAM_ETC=/usr/share/openfoam/etc WM_PROJECT_DIR=/usr/share/openfoam
set -euo pipefail
packages=(openfoam openfoam-examples)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "install-openfoam: installing ${missing[*]}"
  sudo=""; [ "$(id -u)" -ne 0 ] && sudo=sudo
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing[@]}" >/dev/null
fi
export FOAM_ETC=/usr/share/openfoam/etc WM_PROJECT_DIR=/usr/share/openfoam
for program in blockMesh setFields interFoam icoFoam; do
  command -v "$program" >/dev/null || { echo "install-openfoam: $program not found after installing" >&2; exit 1; }
done
echo "install-openfoam: OpenFOAM $(dpkg-query -W -f='${Version}' openfoam) in /usr/bin," \
     "settings in $FOAM_ETC, tutorials in /usr/share/doc/openfoam-examples/examples"
