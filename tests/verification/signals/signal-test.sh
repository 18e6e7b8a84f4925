#!/usr/bin/env bash
# A run sent SIGINT or SIGTERM mid-run (a real child process): it ends after
# the step under way with exit status 128 + signal, says so on stderr and in
# log.txt, leaves every history with whole rows and a checkpoint, and
# --restart then continues it with no row written twice.
#   signal-test.sh NUMELS CASE_DIR SIGNAL(INT|TERM) EXPECTED_STATUS
set -u
numels=$1 source=$2 sig=$3 expected=$4
fail() { echo "FAIL: $*"; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/case"
cp "$source/case.json" "$work/case/"
history="$work/case/output/history/solver.csv"
set_args=(--set 'mesh.blocks.0.cells=[96,96,1]' --set time.endTime=100 --set time.writeInterval=50
          --set solvers.steadyTolerance=0 --set output.progressInterval=0)

"$numels" run "$work/case" "${set_args[@]}" >"$work/stdout" 2>"$work/stderr" &
pid=$!
for _ in $(seq 1 600); do
    [ -f "$history" ] && [ "$(wc -l <"$history")" -ge 15 ] && break
    kill -0 "$pid" 2>/dev/null || break
    sleep 0.1
done
kill -s "$sig" "$pid" 2>/dev/null || fail "the run ended before the signal"
wait "$pid"
status=$?
[ "$status" -eq "$expected" ] || fail "exit status $status, expected $expected; stderr: $(cat "$work/stderr")"
grep -q "run stopped by SIG$sig at step" "$work/stderr" || fail "stderr does not say so: $(cat "$work/stderr")"
grep -q "run stopped: SIG$sig at step" "$work/case/output/log.txt" || fail "log.txt does not say so"
[ -f "$work/case/checkpoint/state.bin" ] || fail "no checkpoint written"
grep -q "^numels [0-9.]* (git" "$work/case/output/log.txt" || fail "log.txt has no version header"
grep -q "^command: .*numels run $work/case" "$work/case/output/log.txt" || fail "log.txt has no command line"
for csv in "$work"/case/output/history/*.csv; do
    columns=$(head -1 "$csv" | awk -F, '{print NF}')
    awk -F, -v n="$columns" 'NF != n { bad = 1 } END { exit bad }' "$csv" || fail "$(basename "$csv") has a cut row"
done
rows=$(($(wc -l <"$history") - 1))
last=$(tail -1 "$history" | cut -d, -f1)
# The fields of the step it stopped after are written and listed in case.pvd.
pvd="$work/case/output/case.pvd"
vtu=$(grep -o 'file="[^"]*"' "$pvd" | tail -1 | cut -d'"' -f2)
written=$(grep -o 'timestep="[^"]*"' "$pvd" | tail -1 | cut -d'"' -f2)
[ -n "$vtu" ] && [ -f "$work/case/output/$vtu" ] || fail "case.pvd's last file \"$vtu\" is missing"
awk -v a="$written" -v b="$last" 'BEGIN { d = a - b; exit !(b > 0 && d * d <= 1e-16 * b * b) }' ||
    fail "the last fields written are of t = $written, not of the stop at t = $last"

# Continue for a few steps more: rows follow on, none twice.
end=$(awk -v t="$last" 'BEGIN { printf "%.17g", t + 0.02 }')
"$numels" run "$work/case" "${set_args[@]}" --set time.endTime="$end" --restart >"$work/stdout2" 2>"$work/stderr2" ||
    fail "the restart failed: $(cat "$work/stderr2")"
grep -q "restart from" "$work/case/output/log.txt" || fail "the restart is not in the log"
[ "$(($(wc -l <"$history") - 1))" -gt "$rows" ] || fail "the restart added no rows"
awk -F, 'NR > 2 && $1 <= prev { bad = 1 } NR > 1 { prev = $1 } END { exit bad }' "$history" ||
    fail "times in solver.csv do not increase (a row written twice)"
echo "PASS: SIG$sig -> status $status, $rows whole rows, restart continued from t = $last"
