#!/usr/bin/env bash
# numels against OpenFOAM's interFoam on the sloshingTank2D tutorial: the
# tutorial's mesh (blockMesh's, read by numels' `openfoam` mesh source), the
# tutorial's water (setFields' cells below z = 0, i.e. to the face at
# z = -0.3125 m) and its SDA motion (cases/sloshingTank2D), 40 s. Prints the
# whole-process wall time of each, the median of RUNS runs taken in turn,
# their ratio, and the pressure at the tutorial's two probes near the roof:
# the agreement of their difference (the air's head across the tank as it
# rolls) over the first 5 s, the time of the first roof impact (p above
# 1.1e5 Pa), the impacts counted and the largest pressure.
# numels runs the case as it is (HRIC, Crank-Nicolson); interFoam keeps the
# tutorial's settings (MULES with vanLeer and cAlpha 1.5, Euler, PIMPLE
# without a momentum predictor, 2 correctors). OpenFOAM is a yardstick only:
# without interFoam (etc/install-openfoam.sh) this says so and stops.
#   tests/benchmarks/sloshingtank-compare.sh [BUILD_DIR] [RUNS]
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=${1:-$here/build}; runs=${2:-1}
tutorial=/usr/share/doc/openfoam-examples/examples/multiphase/interFoam/laminar/sloshingTank2D
if ! command -v interFoam >/dev/null || [ ! -d "$tutorial" ]; then
  echo "interFoam (Debian packages openfoam, openfoam-examples; etc/install-openfoam.sh) is not installed: no comparison"
  exit 0
fi
export FOAM_ETC=${FOAM_ETC:-/usr/share/openfoam/etc} WM_PROJECT_DIR=${WM_PROJECT_DIR:-/usr/share/openfoam}
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
of=$work/interFoam; cp -r "$tutorial" "$of"
# numels reads uncompressed meshes only.
sed -i "s/^writeCompression .*/writeCompression off;/" "$of/system/controlDict"
(cd "$of" && zcat system/blockMeshDict.m4.gz > system/blockMeshDict.m4 && m4 system/blockMeshDict.m4 > system/blockMeshDict &&
 blockMesh > log.blockMesh 2>&1 && cp 0/alpha.water.orig 0/alpha.water && setFields > log.setFields 2>&1)
ours=$work/numels; mkdir -p "$ours"; cp "$here/cases/sloshingTank2D/case.json" "$ours/"
numels_args=(run "$ours" --set "mesh={\"type\":\"openfoam\",\"path\":\"$of/constant/polyMesh\"}")

now() { date +%s.%N; }
numels_times=(); foam_times=()
for ((i = 0; i < runs; ++i)); do
  t0=$(now); "$build/bin/numels" "${numels_args[@]}" > "$work/log.numels" 2>&1; t1=$(now)
  (cd "$of" && rm -rf postProcessing && foamListTimes -rm > /dev/null 2>&1; interFoam > log.interFoam 2>&1); t2=$(now)
  numels_times+=("$(python3 -c "print($t1 - $t0)")"); foam_times+=("$(python3 -c "print($t2 - $t1)")")
done
steps_numels=$(($(wc -l < "$ours/output/history/solver.csv") - 1))
steps_foam=$(grep -c "^Time = " "$of/log.interFoam")

python3 - "$ours/output/history/probes.csv" "$of/postProcessing/probes/0/p" "$steps_numels" "$steps_foam" \
  "${numels_times[*]}" "${foam_times[*]}" <<'PY'
import bisect, csv, statistics, sys
ours_file, foam_file, steps_numels, steps_foam = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4])
numels_times = [float(x) for x in sys.argv[5].split()]
foam_times = [float(x) for x in sys.argv[6].split()]
with open(ours_file) as f:
    ours = [[float(v) for v in r] for r in list(csv.reader(f))[1:]]
foam = [[float(v) for v in l.split()] for l in open(foam_file) if not l.startswith('#')]
t = [r[0] for r in ours]

def at(time, k):  # numels' probe k + 1 at a time of interFoam's
    i = bisect.bisect_left(t, time)
    i = min(max(i, 1), len(t) - 1)
    a = (time - t[i - 1]) / (t[i] - t[i - 1])
    return ours[i - 1][k] * (1 - a) + ours[i][k] * a

early = [r for r in foam if r[0] <= 5.0]
d_foam = [r[1] - r[2] for r in early]
d_ours = [at(r[0], 1) - at(r[0], 2) for r in early]
rms = (sum((a - b) ** 2 for a, b in zip(d_ours, d_foam)) / len(early)) ** 0.5
span = max(d_foam) - min(d_foam)

def impacts(rows, k, threshold=1.1e5):
    first, count, up = None, 0, False
    for r in rows:
        if r[k] > threshold and not up:
            count, up = count + 1, True
            first = r[0] if first is None else first
        elif r[k] <= threshold:
            up = False
    return first, count, max(r[k] for r in rows)

tn, tf = statistics.median(numels_times), statistics.median(foam_times)
print(f"sloshingTank2D, 1 360 cells, 40 s, whole-process wall time, median of {len(numels_times)} run(s) in turn")
print()
print("| solver | wall [s] | steps |")
print("|---|---|---|")
print(f"| numels | {tn:.2f} | {steps_numels} |")
print(f"| interFoam | {tf:.2f} | {steps_foam} |")
print(f"\nnumels / interFoam: {tn / tf:.2f}")
print(f"\nprobe difference p0 - p1 over 0-5 s: RMS of numels - interFoam {rms:.0f} Pa, "
      f"{rms / span:.3f} of interFoam's range ({span:.0f} Pa)")
print("\n| probe | solver | first roof impact [s] | impacts | largest p [Pa] |")
print("|---|---|---|---|---|")
for k in (1, 2):
    for name, rows in (("numels", ours), ("interFoam", foam)):
        first, count, peak = impacts(rows, k)
        print(f"| {k - 1} | {name} | {first} | {count} | {peak:.0f} |")
PY
