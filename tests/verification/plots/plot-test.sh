#!/usr/bin/env bash
# etc/plot/alpha_contours.py and cavity_profiles.py on real output.
#   plot-test.sh NUMELS SOURCE_DIR PYTHON
set -u
numels=$1 source=$2 python=$3
fail() { echo "FAIL: $*"; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/damBreak"
cp "$source/cases/damBreakObstacle/case.json" "$work/damBreak/"
"$numels" run "$work/damBreak" --set time.endTime=0.004 --set time.writeInterval=0.002 \
    --set output.progressInterval=0 >"$work/run.out" 2>&1 || fail "the dam break run failed: $(tail -5 "$work/run.out")"
out="$work/damBreak/output"
plot="$source/etc/plot/alpha_contours.py"

"$python" "$plot" "$out" "$work/alpha.png" >"$work/stdout" 2>"$work/stderr" ||
    fail "alpha_contours.py failed on the damBreak mesh: $(cat "$work/stderr")"
[ -s "$work/alpha.png" ] || fail "alpha_contours.py wrote no PNG"
"$python" "$plot" "$out" "$work/p.png" 0 -1 --field p >"$work/stdout" 2>"$work/stderr" ||
    fail "alpha_contours.py --field p failed: $(cat "$work/stderr")"

# expect_message STATUS REGEX COMMAND...: exit STATUS, one line on stderr matching REGEX, no traceback.
expect_message() {
    local status=$1 regex=$2
    shift 2
    "$@" >"$work/stdout" 2>"$work/stderr"
    local got=$?
    [ "$got" -eq "$status" ] || fail "$* exited $got, expected $status: $(cat "$work/stderr")"
    ! grep -q Traceback "$work/stderr" || fail "$* printed a traceback: $(cat "$work/stderr")"
    [ "$(wc -l <"$work/stderr")" -eq 1 ] || fail "$* printed more than one line: $(cat "$work/stderr")"
    grep -Eq "$regex" "$work/stderr" || fail "$* said \"$(cat "$work/stderr")\", not /$regex/"
}
expect_message 2 'no field "nosuch" in the file \(it has: .*alpha' "$python" "$plot" "$out" "$work/x.png" --field nosuch
expect_message 2 'case.pvd: no such file' "$python" "$plot" "$work/nowhere" "$work/x.png"
expect_message 2 'INDEX 9: .* lists 3 write times' "$python" "$plot" "$out" "$work/x.png" 9
expect_message 2 'verticalCentreline: no lineSample files' \
    "$python" "$source/etc/plot/cavity_profiles.py" 100 "$work/x.png" "$out"
echo "PASS: plots on the damBreak mesh ($(grep -c '<DataSet' "$out/case.pvd") write times)"
