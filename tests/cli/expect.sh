#!/usr/bin/env bash
# Usage: expect.sh CODE PATTERN -- COMMAND...
# Runs COMMAND; passes if it exits with CODE, and for CODE 2 its stderr is exactly one line matching PATTERN
# (an extended regex) and it wrote nothing to stdout.
set -u
code=$1 pattern=$2
shift 3
out=$("$@" 2>/tmp/roughcool-expect.$$.err)
rc=$?
err=$(cat /tmp/roughcool-expect.$$.err)
rm -f /tmp/roughcool-expect.$$.err
if [ "$rc" -ne "$code" ]; then
  echo "expected exit code $code, got $rc"; echo "stderr: $err"; exit 1
fi
if [ "$code" -eq 2 ]; then
  lines=$(printf '%s\n' "$err" | grep -c .)
  [ "$lines" -eq 1 ] || { echo "expected one line on stderr, got $lines: $err"; exit 1; }
  [ -z "$out" ] || { echo "expected nothing on stdout, got: $out"; exit 1; }
fi
printf '%s\n%s\n' "$out" "$err" | grep -Eq -- "$pattern" || { echo "output does not match '$pattern': $out $err"; exit 1; }
echo "ok: $*"
