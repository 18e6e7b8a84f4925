#!/usr/bin/env bash
# numels against OpenFOAM's interFoam on the damBreak tutorial (the dam break
# with an obstacle, cases/damBreakObstacle): the same mesh (blockMesh's, read
# by numels' `openfoam` mesh source), the same initial water (setFields' cells),
# end time and Courant limits (maxCourant and maxInterfaceCourant of the numels
# case as interFoam's maxCo and maxAlphaCo). Prints the wall time of each
# whole process (start-up and writes included; both write every 0.05 s), the
# median of RUNS runs taken in turn, the ratio numels / interFoam, and the
# surge front along the floor and the water volume at a few times.
# OpenFOAM is a yardstick only: without interFoam (etc/install-openfoam.sh)
# this says so and stops.
#   tests/benchmarks/interfoam-compare.sh [BUILD_DIR] [END_TIME] [RUNS]
# interFoam keeps the tutorial's settings otherwise: PIMPLE without a momentum
# predictor, 1 outer and 3 pressure correctors, PCG/DIC at relTol 0.05 (0 on
# the last), MULES with vanLeer and cAlpha 1, Euler in time, surface tension
# 0.07 N/m (numels has none; at this scale the Weber number is about 1e3).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=${1:-$here/build}; end=${2:-1}; runs=${3:-3}
tutorial=/usr/share/doc/openfoam-examples/examples/multiphase/interFoam/laminar/damBreak/damBreak
if ! command -v interFoam >/dev/null || [ ! -d "$tutorial" ]; then
  echo "interFoam (Debian packages openfoam, openfoam-examples; etc/install-openfoam.sh) is not installed: no comparison"
  exit 0
fi
export FOAM_ETC=${FOAM_ETC:-/usr/share/openfoam/etc} WM_PROJECT_DIR=${WM_PROJECT_DIR:-/usr/share/openfoam}
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
case_json=$here/cases/damBreakObstacle/case.json
read -r maxCo maxAlphaCo < <(python3 -c "
import json, sys
t = json.load(open(sys.argv[1]))['time']
print(t['maxCourant'], t.get('maxInterfaceCourant', t['maxCourant']))" "$case_json")

of=$work/interFoam; cp -r "$tutorial" "$of"; cp "$of/0/alpha.water.orig" "$of/0/alpha.water"
sed -i "s/^endTime .*/endTime         $end;/; s/^maxCo .*/maxCo           $maxCo;/; s/^maxAlphaCo .*/maxAlphaCo      $maxAlphaCo;/" \
  "$of/system/controlDict"
(cd "$of" && blockMesh > log.blockMesh 2>&1 && setFields > log.setFields 2>&1 &&
 postProcess -func writeCellCentres -time 0 > log.centres 2>&1 && postProcess -func writeCellVolumes -time 0 > log.volumes 2>&1)

# setFields fills the cells whose centre lies in its box: 12 x (8 + 19) cells,
# 0.15235 m x 0.29048 m; numels gets that rectangle, which its box region fills exactly.
water_x=$(python3 -c "print(repr(12 * 2 / 23 * 0.146))")
water_y=$(python3 -c "print(repr((0.32876 + 19 * (4 - 0.32876) / 42) * 0.146))")
ours=$work/numels; mkdir -p "$ours"; cp "$case_json" "$ours/"
numels_args=(run "$ours" --set "mesh={\"type\":\"openfoam\",\"path\":\"$of/constant/polyMesh\"}"
             --set "initial.alpha.regions.0.max=[$water_x,$water_y,1]" --set "time.endTime=$end")

now() { date +%s.%N; }
numels_times=(); foam_times=()
for ((i = 0; i < runs; ++i)); do
  t0=$(now); "$build/bin/numels" "${numels_args[@]}" > "$work/log.numels" 2>&1; t1=$(now)
  (cd "$of" && foamListTimes -rm > /dev/null 2>&1; interFoam > log.interFoam 2>&1); t2=$(now)
  numels_times+=("$(python3 -c "print($t1 - $t0)")"); foam_times+=("$(python3 -c "print($t2 - $t1)")")
done
steps_numels=$(($(wc -l < "$ours/output/history/solver.csv") - 1))
steps_foam=$(grep -c "^Time = " "$of/log.interFoam")

python3 - "$ours" "$of" "$steps_numels" "$steps_foam" "${numels_times[*]}" "${foam_times[*]}" <<'PY'
import csv, math, os, re, statistics, sys
ours, of, steps_numels, steps_foam = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4])
numels_times = [float(x) for x in sys.argv[5].split()]
foam_times = [float(x) for x in sys.argv[6].split()]

def foam_list(path):
    text = open(path).read()
    m = re.search(r'internalField\s+nonuniform\s+List<(\w+)>\s*(\d+)\s*\((.*?)\n\)\s*;', text, re.S)
    if not m:
        value = float(re.search(r'internalField\s+uniform\s+([-0-9.e+]+)', text).group(1))
        return None, value
    body = m.group(3)
    if m.group(1) == 'vector':
        return [tuple(float(v) for v in t.split()) for t in re.findall(r'\(([^()]*)\)', body)], None
    return [float(v) for v in body.split()], None

C, _ = foam_list(os.path.join(of, '0', 'C'))
V, _ = foam_list(os.path.join(of, '0', 'V'))

def floor_front(alpha, band=0.006):  # band=1: every row, the leading edge
    # cases/damBreakObstacle's interfaceFront: cells within 6 mm of the floor;
    # from each cell with alpha >= 0.5, interpolated to 0.5 towards the next cell
    # of its row when that one holds less; a wall ahead (the obstacle, the right
    # wall) stops at the centre.
    rows = {}
    for c, (x, y, _) in enumerate(C):
        if abs(y) <= band: rows.setdefault(round(y, 9), []).append((x, alpha[c]))
    front = float('nan')
    for row in rows.values():
        row.sort()
        for i, (x, a) in enumerate(row):
            if a < 0.5: continue
            reach = x
            if i + 1 < len(row):
                xn, an = row[i + 1]
                if xn - x < 0.02 and an < 0.5: reach = x + (a - 0.5) / (a - an) * (xn - x)
            front = reach if math.isnan(front) else max(front, reach)
    return front

def history(path, column):
    with open(path) as f:
        rows = [r for r in csv.reader(f)]
    i = rows[0].index(column)
    return [(float(r[0]), float(r[i])) for r in rows[1:]]

def at(hist, t):
    for (t0, v0), (t1, v1) in zip(hist, hist[1:]):
        if t0 <= t <= t1: return v0 + (v1 - v0) * (t - t0) / (t1 - t0) if t1 > t0 else v1
    return float('nan')

front = history(os.path.join(ours, 'output', 'history', 'floorFront.csv'), 'front [m]')
edge = history(os.path.join(ours, 'output', 'history', 'leadingEdge.csv'), 'front [m]')
volume = history(os.path.join(ours, 'output', 'history', 'solver.csv'), 'water volume change')
alpha0, _ = foam_list(os.path.join(of, '0', 'alpha.water'))
volume0 = sum(a * v for a, v in zip(alpha0, V))

tn, tf = statistics.median(numels_times), statistics.median(foam_times)
ratios = [n / f for n, f in zip(numels_times, foam_times)]
print(f"dam break with an obstacle, 2 268 cells, whole-process wall time, median of {len(ratios)} runs in turn")
print()
print("| solver | wall [s] | steps | us/cell/step |")
print("|---|---|---|---|")
print(f"| numels | {tn:.2f} | {steps_numels} | {tn / 2268 / steps_numels * 1e6:.2f} |")
print(f"| interFoam | {tf:.2f} | {steps_foam} | {tf / 2268 / steps_foam * 1e6:.2f} |")
print(f"\nnumels / interFoam wall time: {statistics.median(ratios):.2f} (pairs: {', '.join(f'{r:.2f}' for r in ratios)})\n")
print("front: along the floor (cells within 6 mm of it); leading edge: the largest x of alpha >= 0.5 anywhere")
print()
print("| t [s] | front numels [m] | front interFoam [m] | leading edge numels [m] | leading edge interFoam [m] | "
      "volume change numels | volume change interFoam |")
print("|---|---|---|---|---|---|---|")
times = sorted((float(d), d) for d in os.listdir(of) if re.fullmatch(r'[0-9.e-]+', d) and float(d) > 0)
for t, d in times:
    alpha, _ = foam_list(os.path.join(of, d, 'alpha.water'))
    vf = sum(a * v for a, v in zip(alpha, V)) / volume0 - 1
    print(f"| {t:g} | {at(front, t):.4f} | {floor_front(alpha):.4f} | {at(edge, t):.4f} | {floor_front(alpha, 1.0):.4f} | "
          f"{at(volume, t):.1e} | {vf:.1e} |")
PY
