#!/usr/bin/env bash
# Meshes the DTC container ship (the hull surface of Debian's openfoam-examples,
# tutorial multiphase/interFoam/RAS/DTCHull) with snappyHexMesh as the tutorial
# does, reduced to the first 3 of its 6 box refinements, and puts the mesh
# where cases/dtc reads it: cases/dtc/constant/polyMesh (not in git). Needs
# OpenFOAM v1912 (etc/install-openfoam.sh). About 2.5 minutes on one core:
# 316 650 cells, of which snappyHexMesh's polyhedra where it cut the hull.
#   bash etc/dtc-mesh.sh [REFINEMENTS]        # 1 to 6, default 3
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
passes="${1:-3}"
tutorial=/usr/share/doc/openfoam-examples/examples/multiphase/interFoam/RAS/DTCHull
surface=/usr/share/doc/openfoam-examples/examples/resources/geometry/DTC-scaled.stl.gz
if ! command -v snappyHexMesh > /dev/null || [ ! -d "$tutorial" ]; then
  echo "dtc-mesh: needs OpenFOAM and its tutorials: bash etc/install-openfoam.sh" >&2
  exit 2
fi
export FOAM_ETC=/usr/share/openfoam/etc WM_PROJECT_DIR=/usr/share/openfoam
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cp -r "$tutorial"/. "$work"
cd "$work"
[ -f system/snappyHexMeshDict.gz ] && gunzip -f system/snappyHexMeshDict.gz
mkdir -p constant/triSurface
cp "$surface" constant/triSurface/
surfaceFeatureExtract > log.surfaceFeatureExtract 2>&1
blockMesh > log.blockMesh 2>&1
for i in $(seq 1 "$passes"); do
  topoSet -dict "system/topoSetDict.$i" > "log.topoSet.$i" 2>&1
  refineMesh -dict system/refineMeshDict -overwrite > "log.refineMesh.$i" 2>&1
done
snappyHexMesh -overwrite > log.snappyHexMesh 2>&1
grep -E "^Snapped mesh|^Layer mesh|Finished meshing in" log.snappyHexMesh || true
rm -rf "$here/cases/dtc/constant/polyMesh"
mkdir -p "$here/cases/dtc/constant"
cp -r constant/polyMesh "$here/cases/dtc/constant/"
echo "dtc-mesh: wrote $here/cases/dtc/constant/polyMesh"
