# Shared helpers of the figure scripts (sourced, not run). The caller sets $data (data folder) and
# $figures (PNG folder) before sourcing. Data files and figures are written under temporary names
# and renamed, so an interrupted run leaves nothing half-written.

exe=build/bin/static-friction
[[ -x "$exe" ]] || { echo "$(basename "$0"): $exe not found; run scripts/build.sh first" >&2; exit 1; }
command -v gnuplot >/dev/null || { echo "$(basename "$0"): gnuplot not found (scripts/setup.sh installs it)" >&2; exit 1; }
command -v python3 >/dev/null || { echo "$(basename "$0"): python3 not found (scripts/setup.sh installs it)" >&2; exit 1; }
mkdir -p "$data" "$figures"
trap 'rm -f "$data"/*.tmp.* "$figures"/.*.tmp.*' EXIT

terminal=png
gnuplot -e 'set terminal' 2>&1 | grep -q pngcairo && terminal=pngcairo

progress() { echo "$(basename "$0" .sh): $*" >&2; }

# logspace LO HI N: N values evenly spaced in log10 from LO to HI.
logspace() {
  awk -v lo="$1" -v hi="$2" -v n="$3" 'BEGIN {
    for (i = 0; i < n; i++) printf "%.6g\n", exp(log(lo) + (log(hi) - log(lo)) * i / (n - 1)) }'
}

# write FILE: stdin to FILE through a temporary file.
write() {
  local tmp="$1.tmp.$$"
  cat >"$tmp"
  mv "$tmp" "$1"
}

# json_columns KEY COLUMNS: the JSON series KEY (an object of equally long arrays) read from stdin,
# printed as whitespace columns COLUMNS (comma-separated names) under a '#' header.
json_columns() {
  python3 -c '
import json, sys
key, columns = sys.argv[1], sys.argv[2].split(",")
series = json.load(sys.stdin)[key]
print("# " + " ".join(columns))
for row in zip(*(series[c] for c in columns)):
    print(" ".join("nan" if x is None else repr(x) for x in row))
' "$1" "$2"
}

# json_values KEYS: the scalar values KEYS (comma-separated) of a JSON object read from stdin, on one line.
json_values() {
  python3 -c '
import json, sys
d = json.load(sys.stdin)
print(" ".join(repr(d[k]) for k in sys.argv[1].split(",")))
' "$1"
}

# plot NAME GNUPLOT-COMMANDS [SIZE]: renders $figures/NAME.png (SIZE in pixels, default 800,560).
plot() {
  local tmp="$figures/.$1.tmp.$$.png"
  gnuplot <<GNUPLOT
set terminal $terminal size ${3:-800,560} enhanced font ",11"
set output "$tmp"
set grid
set key top left box opaque
set datafile commentschars "#"
set autoscale xfix
$2
GNUPLOT
  mv "$tmp" "$figures/$1.png"
}

# range_of FILE COLUMN: column extremes (1-based) as "min max", skipping comment lines.
range_of() {
  awk -v c="$2" '!/^#/ { if (n++ == 0 || $c < lo) lo = $c; if (n == 1 || $c > hi) hi = $c }
                 END { printf "%g %g\n", lo, hi }' "$1"
}
