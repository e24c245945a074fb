#!/usr/bin/env bash
# Usage: dsmc_figures.sh ROUGHCOOL SCENE
# Runs the long DSMC comparison of docs/dsmc.md for SCENE (fig2 or fig8) - the page's commands, 8 replicas of
# 20000 particles to tau = 1e6 - and checks the rows of the page's table: T and R of DSMC to the digits shown, and
# T_DSMC/T_theory and R/T to their rounding. The run is deterministic (seed 1; results do not depend on threads).
set -u
exe=$1 scene=$2
case $scene in
  fig2) material="--eps 0.9 --mu 0.5 --beta0 0.5"
        # tau T R T/T_theory R/T
        want="1e4 2.6465e-06 1.9549e-06 0.9908 0.7387
1e5 2.6547e-08 1.9664e-08 0.9897 0.7407
1e6 2.6568e-10 1.9664e-10 0.9900 0.7401" ;;
  fig8) material="--eps 0.87 --mu 0.25 --beta0 0.43"
        want="1e4 2.6347e-06 3.8587e-06 1.0018 1.465
1e5 2.6766e-08 1.4423e-06 1.0106 53.88
1e6 2.7099e-10 1.3809e-06 1.0224 5096" ;;
  *) echo "unknown scene $scene"; exit 1 ;;
esac
out=dsmc_figures_$scene
# shellcheck disable=SC2086
"$exe" dsmc --N 20000 $material --tau-max 1e6 --points-per-decade 1 --replicas 8 --threads 2 --seed 1 --out "$out" --force || exit 1
# shellcheck disable=SC2086
theory=$("$exe" cool $material --tau 10000,100000,1000000 | grep -v '^#' | tail -n +2) || exit 1
got=$(grep -v '^#' "$out/series.csv" | awk -F, 'NR > 1 && $1 >= 1e4' | paste -d, - <(printf '%s\n' "$theory") |
  awk -F, '{ printf "%.0e %.5g %.5g %.4f %.4g\n", $1, $2, $4, $2 / $9, $4 / $2 }' | sed 's/e+0/e/')
if [ "$got" != "$want" ]; then
  printf 'docs/dsmc.md (%s) no longer holds; measured (tau T R T/T_theory R/T):\n%s\nexpected:\n%s\n' "$scene" "$got" "$want"
  exit 1
fi
echo "docs/dsmc.md ($scene): the rows at tau = 1e4, 1e5, 1e6 hold"
