#!/usr/bin/env bash
# `mpirun -np 2 numels run CASE` (real child processes, the user's command)
# runs distributed, says so in log.txt's header, writes the file names one
# process writes (rank 0 writes the whole mesh: no per-rank files), and its
# checkpoint continues on another number of ranks: `numels run --restart` on
# one process after the 2-rank run, and 2 ranks after a 1-process run, reach
# the end time. A solver that does not run distributed is an input error, said once.
#   mpirun-cli-test.sh NUMELS MPIEXEC CASE_DIR
set -u
numels=$1 mpiexec=$2 source=$3
fail() { echo "FAIL: $*"; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
set_args=(--set 'mesh.blocks.0.cells=[24,24,1]' --set time.endTime=0.1 --set time.writeInterval=0.05
          --set 'solvers.p={"type":"pcg","preconditioner":"DIC","tolerance":1e-10}')
for n in 1 2; do
    mkdir -p "$work/$n"
    cp "$source/case.json" "$work/$n/"
done
"$numels" run "$work/1" "${set_args[@]}" >"$work/1.stdout" 2>"$work/1.stderr" ||
    fail "the one-process run failed: $(cat "$work/1.stderr")"
"$mpiexec" --oversubscribe -np 2 "$numels" run "$work/2" "${set_args[@]}" >"$work/2.stdout" 2>"$work/2.stderr" ||
    fail "the 2-rank run failed: $(cat "$work/2.stderr")"
grep -q "^MPI ranks: 2, decomposition metis$" "$work/2/output/log.txt" || fail "log.txt does not say MPI ranks: 2"
grep -q "^MPI ranks" "$work/1/output/log.txt" && fail "a one-process run logs MPI ranks"
[ "$(grep -c '^step ' "$work/2.stdout")" -ge 1 ] || fail "no progress line on the terminal"
[ "$(grep -c 'incompressible: 576 cells' "$work/2.stdout")" -eq 1 ] || fail "the summary is not printed once, for the whole mesh"
one=$(cd "$work/1/output" && find . -type f | sort) two=$(cd "$work/2/output" && find . -type f | sort)
[ "$one" = "$two" ] || fail "the 2-rank run writes other files: $(diff <(echo "$one") <(echo "$two"))"
# The checkpoint of 2 ranks on 1 process, and of 1 process on 2 ranks.
"$numels" run "$work/2" "${set_args[@]}" --set time.endTime=0.15 --restart >"$work/r1.stdout" 2>&1 ||
    fail "--restart on one process from the 2-rank checkpoint failed: $(cat "$work/r1.stdout")"
"$mpiexec" --oversubscribe -np 2 "$numels" run "$work/1" "${set_args[@]}" --set time.endTime=0.15 --restart \
    >"$work/r2.stdout" 2>&1 || fail "--restart on 2 ranks from the one-process checkpoint failed: $(cat "$work/r2.stdout")"
for d in 1 2; do
    last=$(tail -n 1 "$work/$d/output/history/solver.csv" | cut -d, -f1)
    awk -v t="$last" 'BEGIN { exit !(t > 0.1499 && t < 0.1501) }' || fail "run $d restarted ends at t = $last, not 0.15"
done
# A solver of one process (the case's cholmod) on 2 ranks: an input error, said once, before the run.
"$mpiexec" --oversubscribe -np 2 "$numels" run "$work/1" --set time.endTime=0.01 >"$work/c.stdout" 2>"$work/c.stderr"
[ $? -eq 2 ] || fail "cholmod on 2 ranks does not stop with an input error"
[ "$(grep -c 'solvers.p.type: the cholmod solver works on one process only' "$work/c.stderr")" -eq 1 ] ||
    fail "the cholmod error is not said once: $(cat "$work/c.stderr")"
echo "PASS: 2 ranks logged, the files of one process written, checkpoints continue on 1 and 2 ranks"
