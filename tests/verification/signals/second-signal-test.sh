#!/usr/bin/env bash
# A second SIGINT ends a run at once: the first says on stderr that the run
# stops after the step under way; one sent while that step still runs takes
# SIGINT's default action, so the process dies by the signal without the
# clean stop's message (a step that never ends can still be stopped).
#   second-signal-test.sh NUMELS CASE_DIR
set -u
numels=$1 source=$2
fail() { echo "FAIL: $*"; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/case"
cp "$source/case.json" "$work/case/"
history="$work/case/output/history/solver.csv"
# Steps of about a second (a 768^2 cavity with a tight U solve): the first
# signal goes just after a step's row is written, the second as soon as the
# first is acknowledged, both well inside the next step.
"$numels" run "$work/case" --set 'mesh.blocks.0.cells=[768,768,1]' --set time.endTime=100 \
    --set solvers.steadyTolerance=0 --set solvers.U.tolerance=1e-14 --set output.progressInterval=0 \
    --set 'output.functions=[]' >"$work/stdout" 2>"$work/stderr" &
pid=$!
for _ in $(seq 1 6000); do
    [ -f "$history" ] && [ "$(wc -l <"$history")" -ge 2 ] && break
    kill -0 "$pid" 2>/dev/null || break
    sleep 0.02
done
kill -s INT "$pid" 2>/dev/null || fail "the run ended before the first signal: $(cat "$work/stderr")"
for _ in $(seq 1 500); do
    grep -q "the signal again stops at once" "$work/stderr" && break
    sleep 0.01
done
grep -q "the signal again stops at once" "$work/stderr" || fail "the first signal was not acknowledged: $(cat "$work/stderr")"
kill -s INT "$pid" 2>/dev/null || fail "the run ended before the second signal: $(cat "$work/stderr")"
wait "$pid"
status=$?
[ "$status" -eq 130 ] || fail "exit status $status, expected 130 (SIGINT); stderr: $(cat "$work/stderr")"
grep -q "run stopped by SIGINT at step" "$work/stderr" && fail "the run waited for the step to end"
echo "PASS: the second SIGINT ended the run at once"
