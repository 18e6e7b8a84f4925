#!/usr/bin/env bash
# `numels run CASE --threads 2` (a real child process) runs on two threads,
# says so in log.txt's header, and writes the histories and fields of
# `--threads 1` byte for byte; a run without --threads is a 1-thread run.
#   threads-cli-test.sh NUMELS CASE_DIR
set -u
numels=$1 source=$2
fail() { echo "FAIL: $*"; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
set_args=(--set 'mesh.blocks.0.cells=[80,80,1]' --set time.endTime=0.1 --set time.writeInterval=0.05)
for n in default 1 2; do
    mkdir -p "$work/$n"
    cp "$source/case.json" "$work/$n/"
    threads=(); [ "$n" = default ] || threads=(--threads "$n")
    "$numels" run "$work/$n" "${set_args[@]}" "${threads[@]}" >"$work/$n.stdout" 2>"$work/$n.stderr" ||
        fail "run with --threads $n failed: $(cat "$work/$n.stderr")"
done
grep -q "^threads: 1$" "$work/default/output/log.txt" || fail "a run without --threads does not log threads: 1"
grep -q "^threads: 1$" "$work/1/output/log.txt" || fail "--threads 1 does not log threads: 1"
grep -q "^threads: 2$" "$work/2/output/log.txt" || fail "--threads 2 does not log threads: 2"
compared=0
for f in $(cd "$work/1/output" && find . -type f ! -name 'log*' | sort); do
    cmp -s "$work/1/output/$f" "$work/2/output/$f" || fail "$f differs between 1 and 2 threads"
    compared=$((compared + 1))
done
[ "$compared" -ge 3 ] || fail "only $compared files compared"
cmp -s "$work/1/checkpoint/state.bin" "$work/2/checkpoint/state.bin" || fail "the checkpoints differ"
echo "PASS: --threads 2 logged, $compared files identical to --threads 1"
