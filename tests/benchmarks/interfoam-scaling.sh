#!/usr/bin/env bash
# The whole two-phase step of numels against OpenFOAM's interFoam on the 3-D
# dam break (cases/damBreak3D) at mesh.refinement FACTOR..., on the same
# cells: blockMesh meshes the case's 17 blocks (interfoam-scaling/make-cases.py
# writes the blockMeshDict from case.json), numels reads that polyMesh
# through its `openfoam` mesh source, and setFields' water cells are the
# numels water box moved to the cell faces. Both take the same fixed time
# step, 2e-3 s / FACTOR (the gravity-number limit of numels' adaptive step is
# about 2.2e-3 s at h = 0.04 m), so both take the same steps over the same
# simulated time.
#
# Each size runs each code for WARM + STEPS steps (WARM = 3) as a whole
# process, the two codes alternated (numels, interFoam, numels, ...) RUNS
# times. Every line either prints is stamped with the wall clock as it comes
# (both flush a line at a time; numels prints every step with
# output.progressInterval 0): the cost of a step is the time from the end of
# step WARM to the end of the last step over the steps between, per cell,
# start-up, mesh reading, AMG or GAMG set-up of the first steps and the final
# write left out; the whole process's wall / (cells * steps) is printed
# beside it. Medians over the RUNS, the ratio numels / interFoam of each
# alternated pair, and the exponent e of T ~ N^e between consecutive sizes.
#   tests/benchmarks/interfoam-scaling.sh [BUILD_DIR] [RUNS] [STEPS] [FACTOR]...   # default: build 3 10 1 2
#   tests/benchmarks/interfoam-scaling.sh build 3 10 1 2 2.7                         # 10^6 cells too (slow)
# numels: case.json's settings (Gamma for U, Crank-Nicolson, CICSAM, 2 outer
# correctors), p_rgh by pcg+AMG to 1e-7; interFoam: interfoam-scaling/template
# (PIMPLE 2 outer correctors with a momentum predictor and one pressure
# solve each, p_rgh by PCG with a GAMG preconditioner to 1e-7, MULES, Euler,
# sigma 0). OpenFOAM is a yardstick only: without interFoam
# (etc/install-openfoam.sh) this says so and stops.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=${1:-$here/build}; runs=${2:-3}; steps=${3:-10}
factors=("${@:4}"); [ ${#factors[@]} -eq 0 ] && factors=(1 2)
warm=3
if ! command -v interFoam >/dev/null || ! command -v blockMesh >/dev/null; then
  echo "interFoam (Debian package openfoam; etc/install-openfoam.sh) is not installed: no comparison"
  exit 0
fi
[ -x "$build/bin/numels" ] || { echo "no $build/bin/numels: ninja -C $build numels numels_all_plugins" >&2; exit 1; }
export FOAM_ETC=${FOAM_ETC:-/usr/share/openfoam/etc} WM_PROJECT_DIR=${WM_PROJECT_DIR:-/usr/share/openfoam}
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
case_json=$here/cases/damBreak3D/case.json
p_rgh='{"type": "pcg", "preconditioner": "AMG", "tolerance": 1e-7}'
now() { date +%s.%N; }
stamp() { python3 -uc 'import sys, time
for line in sys.stdin: sys.stdout.write("%.3f %s" % (time.time(), line))'; }

echo "interfoam-scaling: $(date -u '+%Y-%m-%d %H:%M UTC'), $(uptime | sed 's/.*load/load/'), $runs runs of $((warm + steps)) steps a size"
results=$work/results.txt; : > "$results"
for factor in "${factors[@]}"; do
  dir=$work/f$factor; mkdir -p "$dir"
  dt=$(python3 -c "print(repr(2e-3 / $factor))")
  read -r water_x water_z water_volume < <(python3 "$here/tests/benchmarks/interfoam-scaling/make-cases.py" \
    "$case_json" "$factor" "$dt" "$here/tests/benchmarks/interfoam-scaling/template" "$dir")
  of=$dir/interFoam
  (cd "$of" && cp 0/alpha.water.orig 0/alpha.water && blockMesh > log.blockMesh 2>&1 && setFields > log.setFields 2>&1) ||
    { echo "blockMesh or setFields failed in $of" >&2; tail -20 "$of"/log.* >&2; exit 1; }
  foam_cells=$(sed -n 's/.*nCells: *\([0-9]*\).*/\1/p' "$of/log.blockMesh" | head -1)
  ours=$dir/numels; mkdir -p "$ours"; cp "$case_json" "$ours/"
  numels_args=(run "$ours" --set "mesh={\"type\":\"openfoam\",\"path\":\"$of/constant/polyMesh\"}"
               --set "initial.alpha.regions.0.min=[$water_x,-1,-1]" --set "initial.alpha.regions.0.max=[4,2,$water_z]"
               --set "time.adjustTimeStep=false" --set "time.deltaT=$dt" --set "solvers.p_rgh=$p_rgh"
               --set "output.functions=[]" --set "output.progressInterval=0")
  n=$((warm + steps)); end=$(python3 -c "print(repr($n * $dt))")
  for ((i = 0; i < runs; ++i)); do
    t0=$(now); "$build/bin/numels" "${numels_args[@]}" --set "time.endTime=$end" --set "time.writeInterval=$end" \
      2>&1 | stamp > "$ours/log.$i" || { echo "numels failed:" >&2; tail -20 "$ours/log.$i" >&2; exit 1; }
    t1=$(now)
    (cd "$of" && foamListTimes -rm > /dev/null 2>&1
     sed -i "s/^endTime .*/endTime         $end;/" system/controlDict
     interFoam 2>&1 | stamp > "log.interFoam.$i") || { echo "interFoam failed:" >&2; tail -20 "$of/log.interFoam.$i" >&2; exit 1; }
    t2=$(now)
    # The stamps of the ends of steps WARM and the last: numels' "step N" lines, interFoam's ExecutionTime lines.
    read -r numels_steps numels_timed < <(awk -v w=$warm '$2 == "step" {k++; t[k] = $1} END {print k, t[k] - t[w]}' "$ours/log.$i")
    read -r foam_steps foam_timed < <(awk -v w=$warm '$2 == "ExecutionTime" {k++; t[k] = $1} END {print k, t[k] - t[w]}' "$of/log.interFoam.$i")
    echo "$factor $i numels $numels_steps $numels_timed $(python3 -c "print($t1 - $t0)")" >> "$results"
    echo "$factor $i interFoam $foam_steps $foam_timed $(python3 -c "print($t2 - $t1)")" >> "$results"
  done
  cp "$ours/output/history/solver.csv" "$ours/solver.csv"
  numels_cells=$(sed -n 's/.*twoPhase: \([0-9]*\) cells.*/\1/p' "$ours/log.0" | head -1)
  echo "$factor cells $foam_cells ${numels_cells:-?} $water_volume $dt" >> "$results"
  python3 - "$ours/solver.csv" "$of/log.interFoam.0" "$warm" "$factor" >> "$results" <<'PY'
import csv, re, sys
# Iterations over the timed steps (after the warm-up) of the first run.
rows = list(csv.DictReader(open(sys.argv[1])))[int(sys.argv[3]):]
mean = lambda xs: sum(xs) / len(xs) if xs else float('nan')
p = mean([float(r['p_rgh iterations']) for r in rows])
a = mean([float(r['alpha iterations']) for r in rows])
u = mean([float(r['U iterations']) for r in rows])
passes = mean([float(r['outer passes']) for r in rows]) if rows and 'outer passes' in rows[0] else 1
volume = float(rows[-1]['water volume change']) if rows else float('nan')
log = ''.join(l.split(' ', 1)[-1] for l in open(sys.argv[2])).split('\nTime = ')[1 + int(sys.argv[3]):]
solves = [int(m) for s in log for m in re.findall(r'Solving for p_rgh.*No Iterations (\d+)', s)]
print(sys.argv[4], 'iterations', f'{p:.1f}', f'{u:.1f}', f'{a:.1f}', f'{passes:.2f}', f'{volume:.1e}',
      f'{mean(solves):.1f}', f'{len(solves) / max(1, len(log)):.1f}')
PY
done

python3 - "$results" "$warm" <<'PY'
import math, statistics, sys
warm = int(sys.argv[2])
runs, cells, its = {}, {}, {}
for line in open(sys.argv[1]):
    w = line.split()
    if w[1] == 'cells': cells[w[0]] = w[2:]
    elif w[1] == 'iterations': its[w[0]] = w[2:]
    else: runs.setdefault((w[0], w[2]), []).append((int(w[3]), float(w[4]), float(w[5])))
print(f"\n| cells (blockMesh / numels) | dt [s] | code | steps | us/cell/step after {warm} steps (runs) | whole process "
      f"us/cell/step | numels / interFoam (pairs) | exponent | p_rgh iterations a solve | p_rgh solves a step |")
print("|---|---|---|---|---|---|---|---|---|---|")
last, notes = {}, []
for f in cells:
    foam_cells, numels_cells, volume, dt = cells[f]
    n = int(foam_cells)
    cost = {code: [t / (n * (k - warm)) * 1e6 for k, t, _ in runs[(f, code)]] for code in ('numels', 'interFoam')}
    whole = {code: [t / (n * k) * 1e6 for k, _, t in runs[(f, code)]] for code in ('numels', 'interFoam')}
    ratios = [a / b for a, b in zip(cost['numels'], cost['interFoam'])]
    it = its[f]
    for code in ('numels', 'interFoam'):
        c = statistics.median(cost[code])
        # A step costs T = c N, so T ~ N^e gives e = 1 + log(c / c_last) / log(N / N_last).
        e = f"{1 + math.log(c / last[code][0]) / math.log(n / last[code][1]):.2f}" if code in last else ""
        nsteps = '/'.join(sorted({str(k) for k, _, _ in runs[(f, code)]}))
        ratio = f"{statistics.median(ratios):.2f} ({', '.join(f'{r:.2f}' for r in ratios)})" if code == 'numels' else ""
        pits = f"{it[0]} (a step's last)" if code == 'numels' else it[5]
        solves = f"{it[3]} (outer passes)" if code == 'numels' else it[6]
        print(f"| {foam_cells} / {numels_cells} | {float(dt):.3g} | {code} | {nsteps} | {c:.2f} "
              f"({', '.join(f'{x:.2f}' for x in cost[code])}) | {statistics.median(whole[code]):.2f} | {ratio} | {e} "
              f"| {pits} | {solves} |")
        last[code] = (c, n)
    notes.append(f"{foam_cells} cells: water {float(volume):.6f} m3 set in both; over the timed steps numels' water "
                 f"volume change {it[4]}, U iterations {it[1]}, alpha iterations {it[2]} a step")
print()
print('\n'.join(notes))
PY
