#!/usr/bin/env bash
# expect-success.sh REGEX COMMAND...: passes only when COMMAND exits with
# status 0, prints nothing on standard error and its standard output matches
# the extended regular expression REGEX.
if [ "$#" -lt 2 ]; then echo "usage: expect-success.sh REGEX COMMAND..."; exit 1; fi
regex=$1; shift
errFile=$(mktemp); trap 'rm -f "$errFile"' EXIT
out=$("$@" 2>"$errFile"); status=$?
if [ "$status" -ne 0 ]; then
  printf 'expected exit status 0, found %s, from: %s\nstderr:\n%s\n' "$status" "$*" "$(cat "$errFile")"; exit 1
fi
if [ -s "$errFile" ]; then printf 'expected no stderr, found:\n%s\n' "$(cat "$errFile")"; exit 1; fi
if ! grep -Eq -- "$regex" <<<"$out"; then printf 'stdout did not match /%s/:\n%s\n' "$regex" "$out"; exit 1; fi
exit 0
