#!/usr/bin/env bash
# expect-success.sh REGEX COMMAND...: passes only when COMMAND exits with
# status 0, prints nothing on standard error and its standard output matches
# the extended regular expression REGEX
# (a REGEX of several lines: those lines in a row).
if [ "$#" -lt 2 ]; then echo "usage: expect-success.sh REGEX COMMAND..."; exit 1; fi
regex=$1; shift
errFile=$(mktemp); trap 'rm -f "$errFile"' EXIT
out=$("$@" 2>"$errFile"); status=$?
if [ "$status" -ne 0 ]; then
  printf 'expected exit status 0, found %s, from: %s\nstderr:\n%s\n' "$status" "$*" "$(cat "$errFile")"; exit 1
fi
if [ -s "$errFile" ]; then printf 'expected no stderr, found:\n%s\n' "$(cat "$errFile")"; exit 1; fi
# A REGEX of several lines must match them in a row (grep would take each line
# as a pattern of its own and pass when any one matched); one line matches any line.
matches() { if [[ $regex == *$'\n'* ]]; then [[ $1 =~ $regex ]]; else grep -Eq -- "$regex" <<<"$1"; fi; }
if ! matches "$out"; then printf 'stdout did not match /%s/:\n%s\n' "$regex" "$out"; exit 1; fi
exit 0
