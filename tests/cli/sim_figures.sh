#!/usr/bin/env bash
# Usage: sim_figures.sh ROUGHCOOL
# Runs the smooth-sphere run of docs/sim.md (eps = 0.9, mu = 0, N = 3250, phi = 0.101, 8 replicas to tau = 100)
# and checks the page's figures: T over Haff's law (roughcool cool --mu 0) minus 1, in percent, with its standard
# error, at tau = 25, 63 and 100, to the digits shown. Deterministic: seed 1, results independent of threads.
set -u
exe=$1
out=sim_figures_smooth09
"$exe" sim --paper-density radius --N 3250 --eps 0.9 --mu 0 --tau-max 100 --replicas 8 --threads 2 --seed 1 --out "$out" --force || exit 1
haff=$("$exe" cool --eps 0.9 --mu 0 --tau 25.118864315095795,63.09573444801933,100 | grep -v '^#' | tail -n +2) || exit 1
got=$(grep -v '^#' "$out/timeseries.csv" | awk -F, 'NR > 1 && ($1 == 25.118864315095795 || $1 == 63.09573444801933 || $1 == 100)' |
  paste -d, - <(printf '%s\n' "$haff") | awk -F, '{ printf "%.0f %.2f %.2f\n", $1, 100 * ($2 / $9 - 1), 100 * $3 / $9 }')
want="25 1.00 0.27
63 2.21 0.36
100 2.40 0.21"
if [ "$got" != "$want" ]; then
  printf 'docs/sim.md no longer holds; measured (tau, T/T_Haff - 1 in %%, se in %%):\n%s\nexpected:\n%s\n' "$got" "$want"
  exit 1
fi
echo "docs/sim.md: T above Haff at tau = 25, 63, 100 as the page says"
