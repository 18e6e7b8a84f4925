#!/usr/bin/env bash
# numels run on a small case: it finishes with status 0, and the log lists
# each default filled in once (the checks before the mesh read the sections
# too), the solver modes' sections among them.
#   log-defaults-test.sh NUMELS CASE_DIR
set -u
numels=$1 source=$2
fail() { echo "FAIL: $*"; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/case"
cp "$source/case.json" "$work/case/"
"$numels" run "$work/case" "--set=solvers={\"alpha\":{}}" >"$work/stdout" 2>"$work/stderr" || fail "exit status $?: $(cat "$work/stderr")"
log="$work/case/output/log.txt"
grep -q '^default: time.maxCourant = ' "$log" || fail "log.txt lists no time defaults"
grep -q '^default: solvers.alpha.' "$log" || fail "log.txt lists no solvers.alpha defaults"
twice=$(grep '^default: ' "$log" | sort | uniq -d)
[ -z "$twice" ] || fail "defaults listed more than once: $twice"
echo "PASS: $(grep -c '^default: ' "$log") defaults, each once"
