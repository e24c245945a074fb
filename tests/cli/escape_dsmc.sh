#!/usr/bin/env bash
# Usage: escape_dsmc.sh ROUGHCOOL N REPLICAS TAU_LIST [SCENES]
# The fast-spinner tail of the tagged-spinner theory (roughcool tail) against DSMC: the Fig. 2 and Fig. 8 materials
# (the theory predicts escape) and the Fig. 2 material with a floor beta_min = -0.5 (no escape predicted). Each DSMC
# run starts from T = 1, R = 0 (Maxwellian velocities, the paper's protocol without space) with grouped pairing and
# writes a snapshot at every tau of TAU_LIST (comma separated, the last one is tau-max). Every snapshot of every
# replica is measured with `roughcool analyze` (fast spinners: |omega| > 10 x median |omega|); per tau one markdown
# row: the mean share of E_rot the fast spinners hold with its standard error over the replicas, the replicas that
# hold at least one, the mean count, and the theory's expected number of escapees N P, the probability of at least
# one, 1 - exp(-N P), and the expected escaped share r/(1 + r) with r(tau) = M (1 + |a_T| sqrt(T0) (tau - tau0)/2)^2
# (the escaped energy kept while the bulk's decays by Haff's law; M = energy_share, docs/tail.md Sec. 4).
# SCENES: any of fig2, fig8, floor (default all three). Deterministic: seed 11. Scratch: ./escape_dsmc (the caller's
# directory, the build tree in tests), snapshots deleted after each state. Prints "escape_dsmc: done" at the end and
# exits 1 if a command fails. With FLOOR_MUST_BE_EMPTY=1 it also fails unless the floor scene has no fast spinner
# in any snapshot (the theory's "no escape", checked by DSMC).
set -u
exe=$1 n=$2 replicas=$3 taus=$4 scenes=${5:-"fig2 fig8 floor"}
out=escape_dsmc
mkdir -p "$out"
get() { grep -o "\"$1\":[^,}]*" <<<"$2" | head -1 | cut -d: -f2; }
tau_max=${taus##*,}
failed=0
echo "| scene | N x replicas | tau | DSMC: fast-spinner share of E_rot | replicas with one | mean count | theory: N P | P(any) | expected escaped share |"
echo "|---|---|---|---|---|---|---|---|---|"
for scene in $scenes; do
  case $scene in
    fig2) mat="--eps 0.9 --mu 0.5 --beta0 0.5 --beta-min -1" ;;
    fig8) mat="--eps 0.87 --mu 0.25 --beta0 0.43 --beta-min -1" ;;
    floor) mat="--eps 0.9 --mu 0.5 --beta0 0.5 --beta-min -0.5" ;;
    *) echo "unknown scene $scene"; exit 1 ;;
  esac
  # shellcheck disable=SC2086
  th=$("$exe" tail $mat --n "$n" --json) || exit 1
  esc=$(get escapes "$th") P=$(get escape_fraction "$th") M=$(get energy_share "$th")
  aT=$(get a_T "$th") T0=$(get T0 "$th") tau0=$(get tau0 "$th")
  dir="$out/$scene"
  # shellcheck disable=SC2086
  "$exe" dsmc $mat --N "$n" --replicas "$replicas" --threads 2 --seed 11 --pairing grouped --tau-max "$tau_max" \
    --snapshot-tau "$taus" --points-per-decade 2 --out "$dir" --force >/dev/null || exit 1
  IFS=, read -ra tlist <<<"$taus"
  for k in "${!tlist[@]}"; do
    tau=${tlist[$k]}
    idx=$(printf '%03d' "$k")
    shares="" counts=""
    for f in "$dir"/replica_*/snapshot_"${idx}"_*.h5 "$dir"/snapshot_"${idx}"_*.h5; do
      [ -e "$f" ] || continue
      an=$("$exe" analyze --json "$f") || exit 1
      shares="$shares $(get fast_spinner_share "$an")" counts="$counts $(get fast_spinner_count "$an")"
    done
    row=$(awk -v sh="$shares" -v co="$counts" -v n="$n" -v m="$replicas" -v tau="$tau" -v sc="$scene" -v esc="$esc" \
      -v P="$P" -v M="$M" -v aT="$aT" -v T0="$T0" -v tau0="$tau0" 'BEGIN {
        ns = split(sh, s, " "); split(co, c, " ")
        sum = 0; sum2 = 0; with = 0; cnt = 0
        for (i = 1; i <= ns; ++i) { sum += s[i]; sum2 += s[i] * s[i]; cnt += c[i]; if (c[i] > 0) ++with }
        mean = sum / ns; se = ns > 1 ? sqrt((sum2 - ns * mean * mean) / (ns - 1) / ns) : 0
        if (se != se) se = 0
        if (esc != "true") { np = "0 (no escape)"; pany = "0"; share = "0" }
        else {
          np = sprintf("%.3g", n * P); pany = sprintf("%.3g", n * P < 1e-8 ? n * P : 1 - exp(-n * P))
          if (M == "null" || tau <= tau0) share = "-"
          else { x = 1 - aT * sqrt(T0) * (tau - tau0) / 2; r = M * x * x; share = sprintf("%.3g", r / (1 + r)) }
        }
        printf "| %s | %g x %d | %g | %.4f +- %.4f | %d/%d | %.3g | %s | %s | %s | %d\n",
          sc, n, m, tau, mean, se, with, ns, cnt / ns, np, pany, share, cnt }')
    echo "${row% *}"
    if [ "${FLOOR_MUST_BE_EMPTY:-0}" = 1 ] && [ "$scene" = floor ] && [ "${row##* }" != 0 ]; then
      echo "floor scene: DSMC has fast spinners at tau = $tau although the theory predicts no escape"
      failed=1
    fi
  done
  rm -f "$dir"/replica_*/snapshot_*.h5 "$dir"/snapshot_*.h5
done
[ $failed -eq 0 ] && echo "escape_dsmc: done"
exit $failed
