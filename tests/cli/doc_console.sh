#!/usr/bin/env bash
# Usage: doc_console.sh ROUGHCOOL DOC.md [--update]
# Runs every command of the ```console blocks of DOC.md: a line "$ roughcool ARGS..." is run (ARGS split on blank
# space), it must exit 0, and each following line of the block up to the next "$ " line must be a line of what it
# printed, exactly. So every number shown in the page is what the program prints now. Scratch files: none.
# --update writes the page to stdout with the table rows ("| ...") under each `roughcool derive --step K` replaced
# by what the command prints now (other output lines are kept as they are, to be edited by hand).
set -u
exe=$1 doc=$2 update=${3:-}
if [ "$update" = --update ]; then
  rows=""  # the rows of the last `derive --step` command, written at the end of its output lines
  while IFS= read -r line || [ -n "$line" ]; do
    if [[ $line == '$ '* || $line == '```' ]] && [ -n "$rows" ]; then printf '%s\n' "$rows"; rows=""; fi
    if [[ $line == '$ roughcool derive'*'--step '* ]]; then
      printf '%s\n' "$line"
      read -r -a words <<<"${line#\$ roughcool }"
      rows=$("$exe" "${words[@]}" | grep '^| [0-9]')
      continue
    fi
    if [ -n "$rows" ] && [[ $line == '| '* ]]; then continue; fi
    printf '%s\n' "$line"
  done <"$doc"
  exit 0
fi
in_block=0 failed=0 commands=0 cmd="" out=""
check_line() {
  if ! grep -qxF -- "$1" <<<"$out"; then
    echo "$doc: \`$cmd\` no longer prints:"; echo "  $1"; failed=1
  fi
}
while IFS= read -r line || [ -n "$line" ]; do
  if [ $in_block -eq 0 ]; then
    [ "$line" = '```console' ] && in_block=1
    continue
  fi
  if [ "$line" = '```' ]; then in_block=0; cmd=""; continue; fi
  if [[ $line == '$ roughcool '* ]]; then
    cmd=${line#\$ }
    read -r -a words <<<"${cmd#roughcool }"
    out=$("$exe" "${words[@]}" 2>&1)
    rc=$?
    commands=$((commands + 1))
    if [ $rc -ne 0 ]; then echo "$doc: \`$cmd\` exited with $rc: $out"; failed=1; fi
    continue
  fi
  [ -n "$cmd" ] && [ -n "$line" ] && check_line "$line"
done <"$doc"
if [ $commands -eq 0 ]; then echo "$doc: no console commands found"; exit 1; fi
[ $failed -eq 0 ] && echo "$doc: all $commands commands print what the page shows"
exit $failed
