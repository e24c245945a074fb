#!/usr/bin/env bash
# Usage: sweep.sh ROUGHCOOL WORK [MPIEXEC]
# results.csv of a sweep is the same byte for byte serially and under `mpirun -n 3` (theory and DSMC), after a
# sweep stopped by --max-tasks is run again, and after a sweep killed by SIGKILL is run again.
set -u
exe=$1 work=$2 mpiexec=${3:-}
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fail() { echo "FAILED: $*"; exit 1; }
run() { "$exe" sweep "$@" >>log.txt 2>&1 || fail "roughcool sweep $* (exit $?): $(tail -3 log.txt)"; }
mpi() { "$mpiexec" --allow-run-as-root --oversubscribe -n 3 "$exe" sweep "$@" >>log.txt 2>&1 ||
          fail "mpirun -n 3 roughcool sweep $* (exit $?): $(tail -5 log.txt)"; }
same() { cmp -s "$1" "$2" || { diff "$1" "$2" | head; fail "$1 and $2 differ"; }; }

theory=(--grid eps=0.5:0.9:3 mu=0.05,0.15,0.5,inf --beta0 0.5)
dsmc=(--engine dsmc --grid mu=0.05,0.5 eps=0.7,0.9 --N 300 --tau-max 20 --replicas 2 --seed 3)

run "${theory[@]}" --out t1
grep -q '^# command: sweep$' t1/results.csv || fail "no provenance in t1/results.csv"
[ "$(grep -vc '^#' t1/results.csv)" -eq 13 ] || fail "t1/results.csv: expected a header and 12 rows"
run "${dsmc[@]}" --out d1
grep -q '^# seed: 3$' d1/results.csv || fail "no seed in d1/results.csv"

if [ -n "$mpiexec" ]; then
  mpi "${theory[@]}" --out t3
  same t1/results.csv t3/results.csv
  mpi "${dsmc[@]}" --out d3
  same d1/results.csv d3/results.csv
  # Stopped under MPI after 3 tasks, finished serially.
  mpi "${dsmc[@]}" --max-tasks 3 --out dm
  [ ! -e dm/results.csv ] || fail "a stopped sweep wrote results.csv"
  [ "$(ls dm/tasks | wc -l)" -eq 3 ] || fail "expected 3 task files in dm/tasks"
  run "${dsmc[@]}" --out dm
  same d1/results.csv dm/results.csv
  echo "mpirun -n 3 gives the serial tables"
  # Bad input under MPI: the one line, once (rank 0 says it), exit code 2, whatever else mpirun prints. Checked
  # before MPI starts (a bad grid, a bad option value) and by rank 0 alone (another sweep in the directory).
  bad_once() {
    local want=$1; shift
    "$mpiexec" --allow-run-as-root --oversubscribe -n 3 "$exe" sweep "$@" >mpi_bad.txt 2>&1
    local rc=$?
    [ $rc -eq 2 ] || fail "mpirun -n 3 roughcool sweep $*: exit $rc, expected 2: $(cat mpi_bad.txt)"
    [ "$(grep -c '^roughcool: error: ' mpi_bad.txt)" -eq 1 ] ||
      fail "mpirun -n 3 roughcool sweep $*: not one error line: $(cat mpi_bad.txt)"
    grep -qF "roughcool: error: $want" mpi_bad.txt || fail "mpirun -n 3 roughcool sweep $*: no '$want': $(cat mpi_bad.txt)"
  }
  bad_once "--grid 'eps=0.5:x:3': field HI = 'x' is not a finite number" --grid eps=0.5:x:3 --out bad1
  bad_once "--N: N = abc is not an integer" --engine dsmc --grid mu=0.1 --N abc --out bad2
  bad_once "output directory 'd1' holds a different sweep" --engine dsmc --grid mu=0.05,0.5 eps=0.7,0.9 --N 300 \
           --tau-max 20 --replicas 2 --seed 4 --out d1
  echo "bad input under mpirun -n 3: one line, exit 2"
else
  echo "MPI not found: only the serial tests"
fi

# Stopped by --max-tasks twice, then finished.
out=$("$exe" sweep "${dsmc[@]}" --max-tasks 3 --out dr 2>/dev/null) || fail "--max-tasks 3"
[[ $out == "sweep incomplete: 3 of 8 tasks done in dr; run the same command again to continue" ]] || fail "said: $out"
run "${dsmc[@]}" --max-tasks 2 --out dr
out=$("$exe" sweep "${dsmc[@]}" --out dr 2>/dev/null) || fail "resume"
[[ $out == *"3 tasks run now"* ]] || fail "the resumed sweep ran other than the 3 missing tasks: $out"
same d1/results.csv dr/results.csv

# Killed (SIGKILL) part-way, wherever it was, then run again.
long=(--engine dsmc --grid mu=0.05,0.2,0.5,0.9 --N 10000 --tau-max 1000 --replicas 2 --seed 5)
run "${long[@]}" --out k1
timeout -s KILL 1 "$exe" sweep "${long[@]}" --out k2 >/dev/null 2>&1
[ ! -e k2/results.csv ] || echo "note: the killed sweep had finished already"
run "${long[@]}" --out k2
same k1/results.csv k2/results.csv

# Another sweep in the same directory is refused (exit 2) rather than mixed in.
"$exe" sweep --engine dsmc --grid mu=0.05,0.5 eps=0.7,0.9 --N 300 --tau-max 20 --replicas 2 --seed 4 --out d1 >/dev/null 2>err.txt
[ $? -eq 2 ] && grep -q "holds a different sweep" err.txt || fail "a different sweep in d1 was not refused"

# The simulated phase diagram with its plot.
run --engine dsmc --grid eps=0.6,0.9 mu=0.02,0.5 --beta0 0.5 --N 300 --tau-max 50 --R0 1 --plot --out pd
grep -q "phase_lines.csv" pd/phase_diagram.gp || fail "no phase_diagram.gp"
if command -v gnuplot >/dev/null; then [ -s pd/phase_diagram.png ] || fail "no phase_diagram.png"; fi
echo "sweep tests: ok"
