#!/usr/bin/env bash
# numels against OpenFOAM's scalarTransportFoam on the oblique step
# (cases/obliqueStep): the unit square cut N x N x 1 by blockMesh, the same
# uniform velocity (1 m/s at 45 degrees), alpha (T) = 1 in through the left,
# 0 through the bottom, inletOutlet on the outlet, no diffusion, STEPS steps
# of a fixed DT. scalarTransportFoam uses vanLeer and TIME_SCHEME (Euler or
# CrankNicolson 1), T by PBiCGStab/DILU to 1e-6; numels runs the case as it
# is (CICSAM, Crank-Nicolson, alpha iterated to 1e-6) and with vanLeer. Each
# run is the whole process (start-up, mesh and the final write included;
# blockMesh is not counted); the median of RUNS runs taken in turn, and
# numels / scalarTransportFoam. OpenFOAM is a yardstick only: without
# scalarTransportFoam (etc/install-openfoam.sh) this says so and stops.
#   tests/benchmarks/scalartransport-compare.sh [BUILD_DIR] [N] [STEPS] [TIME_SCHEME] [RUNS]
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=${1:-$here/build}; n=${2:-512}; steps=${3:-500}; timeScheme=${4:-CrankNicolson}; runs=${5:-3}
dt=5e-4
if ! command -v scalarTransportFoam >/dev/null || ! command -v blockMesh >/dev/null; then
  echo "scalarTransportFoam (Debian package openfoam; etc/install-openfoam.sh) is not installed: no comparison"
  exit 0
fi
export FOAM_ETC=${FOAM_ETC:-/usr/share/openfoam/etc} WM_PROJECT_DIR=${WM_PROJECT_DIR:-/usr/share/openfoam}
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
end=$(python3 -c "print(repr($dt * $steps))")
case "$timeScheme" in
  Euler) ddt="Euler" ;;
  CrankNicolson) ddt="CrankNicolson 1" ;;  # off-centring 1: the plain Crank-Nicolson numels uses
  *) echo "TIME_SCHEME is Euler or CrankNicolson, found $timeScheme"; exit 2 ;;
esac

of=$work/scalarTransportFoam; mkdir -p "$of/system" "$of/constant" "$of/0"
header() { printf 'FoamFile\n{\n    version 2.0;\n    format ascii;\n    class %s;\n    object %s;\n}\n' "$1" "$2"; }
{ header dictionary blockMeshDict; cat <<DICT
convertToMeters 1;
vertices ((0 0 0) (1 0 0) (1 1 0) (0 1 0) (0 0 0.01) (1 0 0.01) (1 1 0.01) (0 1 0.01));
blocks (hex (0 1 2 3 4 5 6 7) ($n $n 1) simpleGrading (1 1 1));
edges ();
boundary
(
    inletLeft { type patch; faces ((0 4 7 3)); }
    inletBottom { type patch; faces ((0 1 5 4)); }
    outlet { type patch; faces ((1 2 6 5) (3 7 6 2)); }
    frontAndBack { type empty; faces ((0 3 2 1) (4 5 6 7)); }
);
mergePatchPairs ();
DICT
} > "$of/system/blockMeshDict"
{ header dictionary controlDict; cat <<DICT
application scalarTransportFoam;
startFrom startTime; startTime 0; stopAt endTime; endTime $end; deltaT $dt;
writeControl timeStep; writeInterval $steps; purgeWrite 0; writeFormat ascii; writePrecision 6;
writeCompression off; timeFormat general; timePrecision 6; runTimeModifiable false;
DICT
} > "$of/system/controlDict"
{ header dictionary fvSchemes; cat <<DICT
ddtSchemes { default $ddt; }
gradSchemes { default Gauss linear; }
divSchemes { default none; div(phi,T) Gauss vanLeer; }
laplacianSchemes { default none; laplacian(DT,T) Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes { default corrected; }
DICT
} > "$of/system/fvSchemes"
{ header dictionary fvSolution; cat <<DICT
solvers { T { solver PBiCGStab; preconditioner DILU; tolerance 1e-06; relTol 0; } }
SIMPLE { nNonOrthogonalCorrectors 0; }
DICT
} > "$of/system/fvSolution"
{ header dictionary transportProperties; echo "DT DT [0 2 -1 0 0 0 0] 0;"; } > "$of/constant/transportProperties"
{ header volVectorField U; cat <<DICT
dimensions [0 1 -1 0 0 0 0];
internalField uniform (0.7071067811865476 0.7071067811865476 0);
boundaryField
{
    inletLeft { type fixedValue; value \$internalField; }
    inletBottom { type fixedValue; value \$internalField; }
    outlet { type zeroGradient; }
    frontAndBack { type empty; }
}
DICT
} > "$of/0/U"
{ header volScalarField T; cat <<DICT
dimensions [0 0 0 0 0 0 0];
internalField uniform 0;
boundaryField
{
    inletLeft { type fixedValue; value uniform 1; }
    inletBottom { type fixedValue; value uniform 0; }
    outlet { type inletOutlet; inletValue uniform 0; value uniform 0; }
    frontAndBack { type empty; }
}
DICT
} > "$of/0/T"
(cd "$of" && blockMesh > log.blockMesh 2>&1)

numels_run() {  # SCHEME: the case as it is, with alpha's scheme SCHEME
  mkdir -p "$work/numels-$1"; cp "$here/cases/obliqueStep/case.json" "$work/numels-$1/"
  "$build/bin/numels" run "$work/numels-$1" \
    --set "mesh.blocks.0.cells=[$n,$n,1]" --set "schemes.convection.alpha=$1" --set time.adjustTimeStep=false \
    --set "time.deltaT=$dt" --set "time.endTime=$end" --set "time.writeInterval=$end" > "$work/log.numels-$1" 2>&1
}
now() { date +%s.%N; }
cicsam=(); vanleer=(); foam=()
for ((i = 0; i < runs; ++i)); do
  t0=$(now); numels_run CICSAM; t1=$(now); numels_run vanLeer; t2=$(now)
  (cd "$of" && scalarTransportFoam > log.scalarTransportFoam 2>&1); t3=$(now)
  cicsam+=("$(python3 -c "print($t1 - $t0)")"); vanleer+=("$(python3 -c "print($t2 - $t1)")")
  foam+=("$(python3 -c "print($t3 - $t2)")")
done
python3 - "$n" "$steps" "$timeScheme" "${cicsam[*]}" "${vanleer[*]}" "${foam[*]}" <<'PY'
import statistics, sys
n, steps, scheme = int(sys.argv[1]), int(sys.argv[2]), sys.argv[3]
runs = [[float(x) for x in a.split()] for a in sys.argv[4:7]]
foam = statistics.median(runs[2])
print(f"oblique step, {n}^2 cells, {steps} steps, whole-process wall time, median of {len(runs[2])} runs in turn")
print()
print("| solver | wall [s] | us/cell/step | / scalarTransportFoam |")
print("|---|---|---|---|")
for name, r in (("numels, CICSAM, CrankNicolson", runs[0]), ("numels, vanLeer, CrankNicolson", runs[1]),
                (f"scalarTransportFoam, vanLeer, {scheme}", runs[2])):
    t = statistics.median(r)
    print(f"| {name} | {t:.2f} | {t / (n * n * steps) * 1e6:.3f} | {t / foam:.2f} |")
PY
