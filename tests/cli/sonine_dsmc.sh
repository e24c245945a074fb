#!/usr/bin/env bash
# Usage: sonine_dsmc.sh ROUGHCOOL N REPLICAS [STATE...]
# DSMC against the first Sonine approximation at six states (three constant beta0, three Coulomb friction, one of
# them with a floor): each DSMC run starts at the Gaussian theory's stationary R/T (or the Sonine one) with
# Maxwellian statistics, runs to tau = 600 (30-50 collisions per particle: the cumulants relax in a few), and is
# measured at tau = 300, 400, 500, 600 (`roughcool analyze` over all snapshots of all replicas; theta from the last
# row of series.csv). Prints one markdown row per state. Passes when, for every state and each of theta, a20, a02,
# a11, the Sonine value is closer to DSMC than the Gaussian theory's (theta of Eq. (18), cumulants 0) - the claim
# that the closure improves on the Maxwellian one. Deterministic: seed 7. Scratch: ./sonine_dsmc (build tree), or $SONINE_DSMC_OUT.
# STATE: "eps mu beta0 beta_min" (default: the six of docs/sonine.md). With SE_TOLERANCE=1 a state passes only if
# also each of theta, a20, a02, a11 agrees with DSMC within 4 standard errors of the DSMC value (over the replicas and
# snapshots) plus the truncation allowance of the first Sonine approximation (2 % of theta, 15 % of a cumulant: the
# largest gaps measured at 1e5 spheres x 8 replicas at the constant-beta and floor states, docs/sonine.md, are
# 1.2 % and 14 %), and the Gaussian theory's a02 = 0 is more than 4 standard errors away (the test can tell).
set -u
exe=$1 n=$2 replicas=$3
shift 3
states=("$@")
[ ${#states[@]} -gt 0 ] || states=("0.9 inf 0.5 -1" "0.7 inf 0.0 -1" "0.9 inf -0.5 -1" "0.9 0.5 0.5 -1" "0.8 1.0 0.2 -0.3" "0.7 0.6 0.8 -1")
se_tol=${SE_TOLERANCE:-0}
out=${SONINE_DSMC_OUT:-sonine_dsmc}
mkdir -p "$out"
get() { grep -o "\"$1\":[^,}]*" <<<"$2" | head -1 | cut -d: -f2; }
failed=0
echo "| eps | mu | beta0 | beta_min | theta: Sonine / DSMC / Gaussian | a20: Sonine / DSMC | a02: Sonine / DSMC | a11: Sonine / DSMC |"
echo "|---|---|---|---|---|---|---|---|"
for s in "${states[@]}"; do
  read -r e mu b bmin <<<"$s"
  son=$("$exe" sonine --eps "$e" --mu "$mu" --beta0 "$b" --beta-min "$bmin" --json) || exit 1
  th_s=$(get theta "$son") th_g=$(get gaussian_theta "$son")
  a20_s=$(get a20 "$son") a02_s=$(get a02 "$son") a11_s=$(get a11 "$son")
  dir="$out/e${e}_mu${mu}_b${b}_bm${bmin}"
  "$exe" dsmc --eps "$e" --mu "$mu" --beta0 "$b" --beta-min "$bmin" --R0 "$th_g" --N "$n" --replicas "$replicas" \
    --threads 2 --seed 7 --tau-max 600 --snapshot-tau 300,400,500,600 --points-per-decade 2 --out "$dir" --force \
    >/dev/null || exit 1
  an=$("$exe" analyze --json "$dir"/replica_*/snapshot_*.h5 2>/dev/null || "$exe" analyze --json "$dir"/snapshot_*.h5) || exit 1
  last=$(grep -v '^#' "$dir/series.csv" | tail -1)
  row=$(awk -F, -v ts="$th_s" -v tg="$th_g" \
    -v s20="$a20_s" -v s02="$a02_s" -v s11="$a11_s" \
    -v d20="$(get a20 "$an")" -v e20="$(get a20_se "$an")" -v d02="$(get a02 "$an")" -v e02="$(get a02_se "$an")" \
    -v d11="$(get a11 "$an")" -v e11="$(get a11_se "$an")" -v st="$s" -v se_tol="$se_tol" '
    function abs(x) { return x < 0 ? -x : x }
    { T = $2; R = $4; th = R / T; se = th * sqrt(($3 / T)^2 + ($5 / R)^2)
      ok = abs(th - ts) < abs(th - tg) && abs(d20 - s20) < abs(d20) && abs(d02 - s02) < abs(d02) && abs(d11 - s11) < abs(d11)
      if (se_tol == 1) {
        z = 4
        ok = ok && abs(th - ts) <= z * se + 0.02 * ts && abs(d20 - s20) <= z * e20 + 0.15 * abs(s20) &&
             abs(d02 - s02) <= z * e02 + 0.15 * abs(s02) && abs(d11 - s11) <= z * e11 + 0.15 * abs(s11) &&
             abs(d02) > z * e02
        printf "# z-scores (difference / standard error): theta %.1f, a20 %.1f, a02 %.1f, a11 %.1f; Gaussian a02 %.1f\n",
          (th - ts) / se, (d20 - s20) / e20, (d02 - s02) / e02, (d11 - s11) / e11, d02 / e02 > "/dev/stderr"
      }
      split(st, p, " ")
      printf "| %s | %s | %s | %s | %.4f / %.4f(%.0f) / %.4f | %.4f / %.4f(%.0f) | %.3f / %.3f(%.0f) | %.4f / %.4f(%.0f) | %s\n",
        p[1], p[2], p[3], p[4], ts, th, se * 1e4, tg, s20, d20, e20 * 1e4, s02, d02, e02 * 1e3, s11, d11, e11 * 1e4,
        ok ? "ok" : "FAIL" }' <<<"$last")
  echo "${row% *}"
  [ "${row##* }" = ok ] || { echo "state $s: the Sonine values are not closer to DSMC than the Gaussian ones"; failed=1; }
done
if [ $failed -eq 0 ]; then
  echo "sonine_dsmc: the Sonine theory is closer to DSMC than the Gaussian one at all ${#states[@]} states"
  [ "$se_tol" = 1 ] && echo "sonine_dsmc: and within 4 standard errors plus the truncation allowance"
fi
exit $failed
