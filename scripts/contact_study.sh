#!/usr/bin/env bash
# Multi-asperity static friction on generated surfaces (thesis §5.2, Fig. 5.8–5.10, 5.16–5.24,
# and the §6.2 validation case, Fig. 6.17–6.19):
# the statistical model (summits of the map), the deterministic model (equivalent asperities,
# no bulk deformation) and, when the build has the BEM solver, the deterministic model with bulk
# deformation — all through `static-friction contact --surface`. Data (SI, whitespace columns with
# a '#' header) go to build/contact_study/, figures to docs/figures/fig5_*.png.
#
# Surfaces: 128² periodic exponential-ACF maps, 3 µm spacing (384 µm square, about A_n of
# Table 5.4), correlation length 15 µm. "Smooth" Rq = 16 nm (R_a ≈ 0.013 µm, example 1 of
# §5.2.2), "rough" Rq = 85 nm (R_a ≈ 0.068 µm, example 2). Material Table 5.4, layer and
# δ_t = 5e-8 t of Table 5.5 (the tool's defaults), t = 2 s.
# Points where the equivalent asperities percolate before carrying the load (the tool warns) are
# written with warn = 1 and left out of the figures. Needs gnuplot and python3 (standard library).
set -euo pipefail
cd "$(dirname "$0")/.."

data=build/contact_study
figures=docs/figures
source scripts/lib/figures.sh  # exe, checks, terminal, progress, logspace, temporary-file clean-up

# ---- surfaces ---------------------------------------------------------------------------------
surface_options=(--nx 128 --dx 3e-6 --beta-x 15e-6 --seed 3)
"$exe" surface generate "${surface_options[@]}" --Rq 1.6e-8 --output "$data/smooth.gsf" >/dev/null
"$exe" surface generate "${surface_options[@]}" --Rq 8.5e-8 --output "$data/rough.gsf" >/dev/null

models=(statistical deterministic)
if "$exe" contact --model bem --surface "$data/smooth.gsf" --periodic --load 1e-3 --curve-points 0 >/dev/null 2>"$data/bem.err"; then
  models+=(bem)
else
  progress "BEM skipped: $(head -1 "$data/bem.err")"
fi

# contact MODEL SURFACE ARGS...: one JSON result on stdout.
contact() { "$exe" contact --model "$1" --surface "$2" --periodic --json "${@:3}"; }

# sweep MODEL SURFACE FILE "PRESSURES": one line per nominal pressure.
sweep() {
  local model=$1 surface=$2 out=$3
  echo "# p_n[Pa] F_nt[N] n_spots[-] A_r[m^2] area_fraction[-] F_s[N] mu_s[-] delta_l[m] p_max[Pa] warn" >"$out"
  for p in $4; do
    contact "$model" "$surface" --nominal-pressure "$p" --curve-points 0 2>/dev/null | python3 -c '
import json, sys
j = json.load(sys.stdin)
keys = ["p_n", "F_nt", "n_spots", "A_r", "area_fraction", "F_s", "mu_s", "delta_l", "p_max"]
print(" ".join("%.6g" % j[k] for k in keys), 1 if j.get("warnings") else 0)' >>"$out"
  done
}

smooth_p=$(logspace 3e3 2e4 8)
rough_p=$(logspace 700 8e5 10)
for m in "${models[@]}"; do
  sweep "$m" "$data/smooth.gsf" "$data/smooth_$m.dat" "$smooth_p"
  sweep "$m" "$data/rough.gsf" "$data/rough_$m.dat" "$rough_p"
done
sweep statistical "$data/smooth.gsf" "$data/smooth_area_statistical.dat" "$(logspace 1e3 6.7e4 10)"
sweep deterministic "$data/smooth.gsf" "$data/smooth_area_deterministic.dat" "$(logspace 1e3 6.7e4 10)"
progress "sweeps done (${models[*]})"

# ---- spot tables and maps at F_nt = 1 mN (Fig. 5.8-5.9, 5.18-5.19) ------------------------------
# The thesis uses 2 mN; on this surface the equivalent asperities percolate before 2 mN (about
# 1.9 mN is the most they carry), so the spot figures are drawn at 1 mN (p_n = 6.8 kPa).
spot_load=1e-3
for m in "${models[@]}"; do
  extra=()
  [[ $m != statistical ]] && extra=(--write-spots "$data/spots_$m.gsf" --write-pressure "$data/pressure_$m.gsf")
  contact "$m" "$data/smooth.gsf" --load "$spot_load" --spots --curve-points 80 "${extra[@]}" 2>/dev/null | python3 -c '
import json, sys
j = json.load(sys.stdin)
t, c = j["spot_table"], j["curve"]
with open(sys.argv[1], "w") as f:
    f.write("# x[m] y[m] area[m^2] load[N] radius[m] t_max[s] F_s[N] delta_l[m]\n")
    for r in zip(t["x"], t["y"], t["area"], t["load"], t["radius"], t["t_max"], t["F_s"], t["delta_l"]):
        f.write(" ".join("%.6g" % v for v in r) + "\n")
with open(sys.argv[2], "w") as f:
    f.write("# t[s] delta_t[m] F_stick[N] F_slip[N]\n")
    for r in zip(c["t"], c["delta_t"], c["F_stick"], c["F_slip"]):
        f.write(" ".join("%.6g" % v for v in r) + "\n")
print("%s: %d spots at 1 mN, F_s = %.3g N, mu_s = %.3g" % (sys.argv[3], len(t["load"]), j["F_s"], j["mu_s"]), file=sys.stderr)
' "$data/spots_$m.dat" "$data/curve_$m.dat" "$m"
done

# ---- figures ------------------------------------------------------------------------------------
figure() {  # figure NAME TITLE: gnuplot commands on stdin after the common preamble
  local tmp="$figures/.$1.tmp.png"
  { cat <<EOF
set terminal $terminal size 800,560 enhanced font ",11"
set output "$tmp"
set grid
set key top left box opaque
set datafile commentschars "#"
set title "$2"
EOF
    cat; } | gnuplot
  mv "$tmp" "$figures/$1.png"
  progress "$figures/$1.png"
}
style_statistical='lc rgb "#1f77b4" pt 7'
style_deterministic='lc rgb "#d62728" pt 5'
style_bem='lc rgb "#2ca02c" pt 9'
# series FILE-PREFIX XCOL YCOL [XSCALE YSCALE]: plot clauses for every model, warn = 0 points only.
series() {
  local s="" m
  for m in "${models[@]}"; do
    local style="style_$m"
    s+="${s:+, }'$data/$1_$m.dat' using (\$10 == 0 ? \$$2*${4:-1} : NaN):(\$$3*${5:-1}) with linespoints ${!style} title '$m'"
  done
  echo "plot $s"
}

figure fig5_08_09_spot_locations "Fig. 5.8-5.9: summits and equivalent asperities in contact, F_{nt} = 1 mN" <<EOF
set size ratio -1
set xlabel 'x [µm]'; set ylabel 'y [µm]'
set xrange [0:384]; set yrange [0:384]
set key below
plot '$data/spots_statistical.dat' using (\$1*1e6):(\$2*1e6) with points pt 7 ps 0.4 lc rgb "#1f77b4" title 'summits', \
     '$data/spots_deterministic.dat' using (\$1*1e6):(\$2*1e6):(sqrt(\$3/pi)*1e6) with circles lc rgb "#d62728" fs transparent solid 0.4 title 'equivalent asperities (Hertz radius)'
EOF

figure fig5_10_area_fraction "Fig. 5.10: fraction of area in contact vs nominal pressure (smooth surface)" <<EOF
set xlabel 'nominal pressure p_n [Pa]'; set ylabel 'A_r / A_n [-]'
set logscale xy
plot '$data/smooth_area_statistical.dat' using 1:(\$10 == 0 ? \$5 : NaN) with linespoints $style_statistical title 'statistical', \
     '$data/smooth_area_deterministic.dat' using 1:(\$10 == 0 ? \$5 : NaN) with linespoints $style_deterministic title 'deterministic'
EOF

for ex in smooth rough; do
  case $ex in smooth) f_fs=fig5_16 f_mu=fig5_20 f_dl=fig5_23 label='example 1, R_a 0.013 µm';;
              rough) f_fs=fig5_21 f_mu=fig5_22 f_dl=fig5_24 label='example 2, R_a 0.068 µm';; esac
  figure "${f_fs}_Fs_vs_Fn_$ex" "Static friction force vs normal load ($label)" <<EOF
set xlabel 'F_{nt} [N]'; set ylabel 'F_{st,max} [N]'
set logscale xy
$(series "$ex" 2 6)
EOF
  figure "${f_mu}_mu_s_vs_Fn_$ex" "Coefficient of static friction vs normal load ($label)" <<EOF
set xlabel 'F_{nt} [N]'; set ylabel '{/Symbol m}_s [-]'
set logscale x
$(series "$ex" 2 7)
EOF
  figure "${f_dl}_Fs_vs_delta_l_$ex" "Static friction force vs limiting displacement ($label)" <<EOF
set xlabel '{/Symbol d}_{lg} [nm]'; set ylabel 'F_{st,max} [N]'
set logscale xy
$(series "$ex" 8 6 1e9)
EOF
done

figure fig5_17_Ar_vs_Fn_smooth "Fig. 5.17: real contact area vs normal load (example 1)" <<EOF
set xlabel 'F_{nt} [N]'; set ylabel 'A_r [m^2]'
set logscale xy
$(series smooth 2 4)
EOF

for m in "${models[@]}"; do
  [[ $m == statistical ]] && continue
  fig=fig5_18; [[ $m == bem ]] && fig=fig5_19
  figure "${fig}_local_area_vs_load_$m" "Local contact area vs local load, $m, F_{nt} = 1 mN (example 1)" <<EOF
set xlabel 'local load [N]'; set ylabel 'local contact area [µm^2]'
set logscale xy
plot '$data/spots_$m.dat' using 4:(\$3*1e12) with points $(eval echo \$style_$m) title '$m'
EOF
  # The spot map and the pressure field from the .gsf files (float32 after the text header).
  for field in spots pressure; do
    file="$data/${field}_$m.gsf"
    offset=$(( $(stat -c %s "$file") - 4 * 128 * 128 ))
    if [[ $field == spots ]]; then  # neighbouring spot indices get unrelated colours
      colours='set palette maxcolors 14; set palette defined (0 "white", 1 "#1f77b4", 2 "#ff7f0e", 3 "#2ca02c", 4 "#d62728", 5 "#9467bd", 6 "#8c564b", 7 "#e377c2", 8 "#7f7f7f", 9 "#bcbd22", 10 "#17becf", 11 "#393b79", 12 "#637939", 13 "#843c39"); set cbrange [0:13]; unset colorbox'
      value='($1 > 0 ? int($1 * 7) % 13 + 1 : 0)'
    else
      colours='set palette defined (0 "white", 1 "#fdae61", 2 "#d7191c", 3 "#2b0000"); set cblabel "p [Pa]"'
      value='1'
    fi
    figure "fig5_map_${field}_$m" "$m: ${field} map at F_{nt} = 1 mN (example 1)" <<EOF
set size square
set xlabel 'x [µm]'; set ylabel 'y [µm]'
set xrange [0:384]; set yrange [0:384]
$colours
unset key
plot '$file' binary skip=$offset format='%float32' array=128x128 dx=3 dy=3 endian=little using $value with image
EOF
  done
done

figure fig5_15_Ft_vs_delta_t "Total tangential load vs imposed displacement, F_{nt} = 1 mN (example 1)" <<EOF
set xlabel '{/Symbol d}_t = c t [nm]'; set ylabel 'F_t = F_{stick} + F_{slip} [N]'
set key bottom right
plot $(for m in "${models[@]}"; do s="style_$m"; printf "'%s' using (\$2*1e9):(\$3+\$4) with lines lw 2 %s title '%s', " "$data/curve_$m.dat" "${!s% pt *}" "$m"; done | sed 's/, $//')
EOF

# ---- §6.2: the rough polyurethane sample (Table 6.4, C.4; Fig. 6.17-6.19) -----------------------
# A 947 µm square (A_n 8.85e-7 m²), 256², Rq 0.3 µm, correlation length 15 µm: R_a 0.24 µm,
# β 32 µm, η 4.9e9 m⁻² (Table 6.4: 0.24 µm, 28.6 µm, 5e9 m⁻²). Layer h = 0.7 µm, v = 5 µm/s.
# Here the equivalent asperities percolate from about 0.3 MPa: one "dominant" spot carries the
# load, as in Fig. 6.18. Those points are drawn with open symbols.
"$exe" surface generate --nx 256 --dx 3.7e-6 --Rq 0.3e-6 --beta-x 15e-6 --seed 5 --output "$data/pu95.gsf" >/dev/null
pu=(--h 0.7e-6 --delta-rate 5e-6)
pu_p=$(logspace 5e4 2.35e6 7)
for m in "${models[@]}"; do
  out="$data/pu95_$m.dat"
  echo "# p_n[Pa] F_nt[N] n_spots[-] A_r[m^2] area_fraction[-] F_s[N] mu_s[-] delta_l[m] p_max[Pa] warn dominant_load_fraction[-] dominant_radius[m]" >"$out"
  for p in $pu_p; do
    contact "$m" "$data/pu95.gsf" --nominal-pressure "$p" --curve-points 0 --spots "${pu[@]}" 2>/dev/null | python3 -c '
import json, sys
j = json.load(sys.stdin)
t = j.get("spot_table", {"load": [0.0], "radius": [0.0]})
k = max(range(len(t["load"])), key=lambda i: t["load"][i])
keys = ["p_n", "F_nt", "n_spots", "A_r", "area_fraction", "F_s", "mu_s", "delta_l", "p_max"]
print(" ".join("%.6g" % j[k] for k in keys), 1 if j.get("warnings") else 0, "%.4g %.4g" % (t["load"][k] / j["F_nt"], t["radius"][k]))' >>"$out"
  done
done
for m in "${models[@]}"; do
  contact "$m" "$data/pu95.gsf" --load 2.1 --spots --curve-points 0 "${pu[@]}" 2>/dev/null | python3 -c '
import json, sys
t = json.load(sys.stdin)["spot_table"]
with open(sys.argv[1], "w") as f:
    f.write("# area[m^2] load[N] radius[m]\n")
    for r in zip(t["area"], t["load"], t["radius"]):
        f.write(" ".join("%.6g" % v for v in r) + "\n")' "$data/pu95_spots_$m.dat"
done
# series6 YCOL [YSCALE]: every model, percolated deterministic points as open symbols.
series6() {
  local s="" m
  for m in "${models[@]}"; do
    local style="style_$m"
    s+="${s:+, }'$data/pu95_$m.dat' using 1:(\$10 == 0 ? \$$1*${2:-1} : NaN) with linespoints ${!style} title '$m'"
    [[ $m == deterministic ]] && s+=", '$data/pu95_$m.dat' using 1:(\$10 == 1 ? \$$1*${2:-1} : NaN) with linespoints lc rgb '#d62728' pt 4 dt 2 title 'deterministic, one dominant (percolating) spot'"
  done
  echo "plot $s"
}
figure fig6_17_mu_s_vs_pressure "Fig. 6.17: coefficient of static friction vs mean pressure (Table 6.4, C.4)" <<EOF
set xlabel 'mean nominal pressure p_n [Pa]'; set ylabel '{/Symbol m}_s [-]'
set logscale xy
set format y '10^{%L}'
set yrange [1e-6:*]
set key bottom right
$(series6 7)
EOF
figure fig6_18_local_area_vs_load "Fig. 6.18: local contact area vs local load, F_{nt} = 2.1 N (Table 6.4, C.4)" <<EOF
set xlabel 'local load [N]'; set ylabel 'local contact area [m^2]'
set logscale xy
plot $(for m in "${models[@]}"; do s="style_$m"; printf "'%s' using 2:1 with points %s title '%s', " "$data/pu95_spots_$m.dat" "${!s}" "$m"; done | sed 's/, $//')
EOF
figure fig6_19_delta_l_vs_pressure "Fig. 6.19: limiting displacement vs mean pressure (Table 6.4, C.4)" <<EOF
set xlabel 'mean nominal pressure p_n [Pa]'; set ylabel '{/Symbol d}_{lg} [µm]'
set logscale xy
set key bottom right
$(series6 8 1e6)
EOF
progress "§6.2 done"

# ---- summary --------------------------------------------------------------------------------------
for ex in smooth rough pu95; do
  for m in "${models[@]}"; do
    echo "== $ex / $m: p_n F_nt n_spots A_r area_fraction F_s mu_s delta_l p_max warn"
    grep -v '^#' "$data/${ex}_$m.dat"
  done
done
