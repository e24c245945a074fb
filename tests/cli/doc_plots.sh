#!/usr/bin/env bash
# Usage: doc_plots.sh ROUGHCOOL PLOT_TEST SCRATCH DOCS_DIR
# Runs every command line of the pages in DOCS_DIR that draws a plot - an indented line "roughcool ... --plot
# FILE.png ..." - in the scratch directory SCRATCH (emptied first), and checks its image with PLOT_TEST (a PNG,
# nothing on stderr). So every --plot command the pages show works as shown. Fails when a page has none.
set -u
exe=$1 plot_test=$2 scratch=$3 docs=$4
rm -rf -- "$scratch"
mkdir -p -- "$scratch"
cd -- "$scratch" || exit 1
failed=0 commands=0
while IFS= read -r hit; do
  page=${hit%%:*}
  line=${hit#*:}
  line=${line#"${line%%[![:space:]]*}"}   # leading blanks
  line=${line%%#*}                        # a trailing comment
  read -r -a words <<<"${line#roughcool }"
  png=""
  for ((i = 0; i < ${#words[@]}; i++)); do
    [ "${words[$i]}" = --plot ] && png=${words[$((i + 1))]}
  done
  commands=$((commands + 1))
  if ! out=$(bash "$plot_test" "$png" "" -- "$exe" "${words[@]}" 2>&1); then
    echo "$(basename "$page"): \`$line\`: $out"; failed=1
  fi
done < <(grep -H -E '^ +roughcool .*--plot [^ ]+\.png' "$docs"/*.md)
[ $commands -gt 0 ] || { echo "no --plot command found in $docs"; exit 1; }
[ $failed -eq 0 ] && echo "all $commands --plot commands of the pages draw their images"
exit $failed
