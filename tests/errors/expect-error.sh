#!/usr/bin/env bash
# expect-error.sh CODE REGEX COMMAND...: passes only when COMMAND exits with
# status CODE (numels: 2 for bad input, 3 for a failed run) and its standard
# error matches the extended regular expression REGEX
# (a REGEX of several lines: those lines in a row). Any other status (0, a
# different error, a crash) or a non-matching message fails the test.
if [ "$#" -lt 3 ]; then echo "usage: expect-error.sh CODE REGEX COMMAND..."; exit 1; fi
code=$1 regex=$2; shift 2
err=$("$@" 2>&1 >/dev/null); status=$?
if [ "$status" -ne "$code" ]; then
  printf 'expected exit status %s, found %s, from: %s\nstderr:\n%s\n' "$code" "$status" "$*" "$err"; exit 1
fi
# A REGEX of several lines must match them in a row (grep would take each line
# as a pattern of its own and pass when any one matched); one line matches any line.
matches() { if [[ $regex == *$'\n'* ]]; then [[ $1 =~ $regex ]]; else grep -Eq -- "$regex" <<<"$1"; fi; }
if ! matches "$err"; then
  printf 'stderr did not match /%s/:\n%s\n' "$regex" "$err"; exit 1
fi
exit 0
