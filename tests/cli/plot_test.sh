#!/usr/bin/env bash
# Usage: plot_test.sh PNG ROWS -- COMMAND...
# Runs COMMAND (which is to draw PNG with --plot); passes if it exits 0 with nothing on stderr (gnuplot's warnings
# must not leak), PNG is a PNG image (signature, an IHDR of at least 400 x 300 pixels, more than 5 kB), no
# temporary file is left, and the script PNG-without-.png.gp beside it holds data blocks of the given numbers of
# rows: ROWS is a comma-separated list, one count per block, each a number or @FILE.csv (the data rows of that
# CSV file: lines that are neither '#' comments nor its header); an empty ROWS checks no counts. Scratch files stay
# in the working directory.
set -u
png=$1 rows=$2
shift 2
[ "$1" = "--" ] || { echo "plot_test.sh: expected --"; exit 1; }
shift
gp=${png%.png}.gp
rm -f -- "$png" "$gp" "$png.tmp"
err_file=$(mktemp ./plot-test-stderr.XXXXXX)
"$@" >/dev/null 2>"$err_file"
rc=$?
err=$(cat "$err_file")
rm -f "$err_file"
[ "$rc" -eq 0 ] || { echo "exit code $rc: $err"; exit 1; }
[ -z "$err" ] || { echo "expected nothing on stderr, got: $err"; exit 1; }
[ -f "$png" ] || { echo "no image $png"; exit 1; }
[ ! -e "$png.tmp" ] || { echo "temporary file $png.tmp left"; exit 1; }
sig=$(head -c 8 "$png" | od -An -tx1 | tr -d ' \n')
[ "$sig" = "89504e470d0a1a0a" ] || { echo "$png is not a PNG (signature $sig)"; exit 1; }
size=$(wc -c <"$png")
[ "$size" -gt 5000 ] || { echo "$png has only $size bytes"; exit 1; }
# IHDR: width and height, big-endian, at bytes 16-23.
width=$((16#$(od -An -tx1 -j16 -N4 "$png" | tr -d ' \n')))
height=$((16#$(od -An -tx1 -j20 -N4 "$png" | tr -d ' \n')))
[ "$width" -ge 400 ] && [ "$height" -ge 300 ] || { echo "$png is $width x $height pixels"; exit 1; }
[ -f "$gp" ] || { echo "no script $gp"; exit 1; }
[ -n "$rows" ] || { echo "ok: $png ${width}x${height}, $size bytes"; exit 0; }
# Rows of each inline data block ($dataK << EOD ... EOD), in order.
got=$(awk '/^\$data[0-9]+ << EOD$/ {n = 0; inside = 1; next} inside && /^EOD$/ {printf "%s%d", sep, n; sep = ","; inside = 0; next} inside {n++}' "$gp")
want=""
IFS=, read -r -a items <<<"$rows"
for item in "${items[@]}"; do
  if [[ $item == @* ]]; then
    csv=${item#@}
    [ -f "$csv" ] || { echo "no file $csv"; exit 1; }
    item=$(grep -v '^#' "$csv" | tail -n +2 | grep -c .)
  fi
  want+="${want:+,}$item"
done
[ "$got" = "$want" ] || { echo "data blocks of $gp have $got rows, expected $want"; exit 1; }
echo "ok: $png ${width}x${height}, $size bytes, data blocks of $got rows"
