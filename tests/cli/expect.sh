#!/usr/bin/env bash
# Usage: expect.sh CODE PATTERN [--file FILE FILE_PATTERN] [--no-stderr] -- COMMAND...
# Runs COMMAND; passes if it exits with CODE, and for CODE 2 its stderr is exactly one line matching PATTERN
# (an extended regex) and it wrote nothing to stdout. With --file, FILE is removed first and must then exist and
# match FILE_PATTERN. With --no-stderr, COMMAND must write nothing to stderr. An argument written <empty> is passed as the empty string. Scratch files stay in the
# working directory (the build tree).
set -u
code=$1 pattern=$2
shift 2
file="" file_pattern="" no_stderr=0
while [ "$1" != "--" ]; do
  case $1 in
    --file) file=$2 file_pattern=$3; shift 3; rm -f -- "$file" ;;
    --no-stderr) no_stderr=1; shift ;;
    *) echo "expect.sh: unknown option $1"; exit 1 ;;
  esac
done
shift  # --
args=()
for a in "$@"; do
  if [ "$a" = "<empty>" ]; then args+=(""); else args+=("$a"); fi
done
err_file=$(mktemp ./cli-expect-stderr.XXXXXX)
out=$("${args[@]}" 2>"$err_file")
rc=$?
err=$(cat "$err_file")
rm -f "$err_file"
if [ "$rc" -ne "$code" ]; then
  echo "expected exit code $code, got $rc"; echo "stderr: $err"; exit 1
fi
if [ "$code" -eq 2 ]; then
  lines=$(printf '%s\n' "$err" | grep -c .)
  [ "$lines" -eq 1 ] || { echo "expected one line on stderr, got $lines: $err"; exit 1; }
  [ -z "$out" ] || { echo "expected nothing on stdout, got: $out"; exit 1; }
fi
if [ "$no_stderr" -eq 1 ] && [ -n "$err" ]; then
  echo "expected nothing on stderr, got: $err"; exit 1
fi
printf '%s\n%s\n' "$out" "$err" | grep -Eq -- "$pattern" || { echo "output does not match '$pattern': $out $err"; exit 1; }
if [ -n "$file" ]; then
  [ -f "$file" ] || { echo "expected the file $file"; exit 1; }
  grep -Eq -- "$file_pattern" "$file" || { echo "$file does not match '$file_pattern':"; cat "$file"; exit 1; }
fi
echo "ok: ${args[*]}"
