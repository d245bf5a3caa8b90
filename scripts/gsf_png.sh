#!/usr/bin/env bash
# Renders a Gwyddion Simple Field (.gsf) written by `static-friction contact --write-pressure FILE` or
# `--write-spots FILE` (or any height map) as a PNG colour map with gnuplot.
# Usage: scripts/gsf_png.sh IN.gsf OUT.png [TITLE]
set -euo pipefail
[[ $# -ge 2 ]] || { echo "usage: $0 IN.gsf OUT.png [TITLE]" >&2; exit 2; }
in=$1 out=$2 title=${3:-$(basename "$1")}
[[ -r "$in" ]] || { echo "gsf_png: cannot read '$in'" >&2; exit 2; }
command -v gnuplot >/dev/null || { echo "gsf_png: gnuplot not found (scripts/setup.sh installs it)" >&2; exit 1; }
# The text header ends at the first NUL; the float32 data are the last XRes·YRes·4 bytes.
header=$(head -c 4096 "$in" | tr '\0' '\n' | sed -n '1,/^$/p')
value() { echo "$header" | awk -F' *= *' -v k="$1" '$1 == k { print $2; exit }'; }
nx=$(value XRes) ny=$(value YRes) lx=$(value XReal) ly=$(value YReal)
[[ -n "$nx" && -n "$ny" && -n "$lx" && -n "$ly" ]] || { echo "gsf_png: '$in' has no XRes/YRes/XReal/YReal" >&2; exit 2; }
offset=$(( $(stat -c %s "$in") - 4 * nx * ny ))
(( offset > 0 )) || { echo "gsf_png: '$in' is shorter than its XRes x YRes data" >&2; exit 2; }
terminal=png
gnuplot -e 'set terminal' 2>&1 | grep -q pngcairo && terminal=pngcairo
tmp="$out.tmp.$$.png"
trap 'rm -f "$tmp"' EXIT
dx_um=$(awk -v l="$lx" -v n="$nx" 'BEGIN { print 1e6 * l / n }')
dy_um=$(awk -v l="$ly" -v n="$ny" 'BEGIN { print 1e6 * l / n }')
gnuplot <<GNUPLOT
set terminal $terminal size 760,700 enhanced font ",11"
set output "$tmp"
set title "$title"
set size ratio -1
set xlabel 'x [{/Symbol m}m]'; set ylabel 'y [{/Symbol m}m]'
set xrange [0:$(awk -v l="$lx" 'BEGIN { print 1e6 * l }')]; set yrange [0:$(awk -v l="$ly" 'BEGIN { print 1e6 * l }')]
set palette defined (0 "white", 1 "#fdae61", 2 "#d7191c", 3 "#2b0000")
set cblabel "$(value ZUnits)"
unset key
plot '$in' binary skip=$offset format='%float32' array=${nx}x${ny} dx=$dx_um dy=$dy_um endian=little with image
GNUPLOT
mv "$tmp" "$out"
