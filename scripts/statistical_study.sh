#!/usr/bin/env bash
# Rough surfaces and the statistical multi-summit model (thesis §3.5.2, §5.1) with
# `static-friction surface` and `static-friction contact --model statistical`: Fig. 3.17-3.18, 5.1,
# 5.3-5.6. Data (SI units) go to build/statistical/, figures to docs/figures/, one progress line
# per figure to stderr. See docs/theory/statistical-model.md.
set -euo pipefail
cd "$(dirname "$0")/.."

data=build/statistical
figures=docs/figures
source scripts/lib/figures.sh

# Table 5.1: PU 95 Shore A summits (β = 343.4 µm, η = 1.41e10 m⁻², σ_s = 16 nm), A_n = 6 cm²,
# t = 2 s, local law of Table 5.2 — the tool's defaults.
contact() { "$exe" contact --model statistical --json "$@"; }

# ---------------------------------------------------------------------------------------------
progress "Fig. 3.17-3.18 (summits of a generated Gaussian surface, exponential ACF)"
surface="$data/generated_surface.gsf"
"$exe" surface generate --nx 256 --dx 1e-6 --Rq 1e-6 --beta-x 4e-6 --seed 17 --output "$surface" >/dev/null
"$exe" surface analyze "$surface" --summits --json | json_columns summit_list x,y,z,radius | write "$data/summits.dat"
plot fig3_17_summit_radius_vs_height "
set title 'Fig. 3.17: summits of a generated surface (R_q = 1 {/Symbol m}m, {/Symbol b}_{corr} = 4 {/Symbol m}m, 256^2, {/Symbol D}x = 1 {/Symbol m}m)'
set xlabel 'summit height above the mean plane [{/Symbol m}m]'
set ylabel 'summit radius 1/{/Symbol k} [{/Symbol m}m]'
set logscale y
plot '$data/summits.dat' using (\$3*1e6):(\$4*1e6) with points pt 7 ps 0.4 title 'nine-point summits'"
plot fig3_18_summit_locations "
set title 'Fig. 3.18: summit locations of the generated surface'
set xlabel 'x [{/Symbol m}m]'
set ylabel 'y [{/Symbol m}m]'
set size ratio -1
set key off
set cblabel 'height [{/Symbol m}m]'
plot '$data/summits.dat' using (\$1*1e6):(\$2*1e6):(\$3*1e6) with points pt 7 ps 0.5 palette" 760,700

# ---------------------------------------------------------------------------------------------
progress "Fig. 5.1 (area fraction vs nominal pressure, rough and smooth surface, t = 2 s)"
rough=(--beta 0.6e-6 --sigma-s 1.9e-6 --eta 4e10)
smooth=(--beta 343.4e-6 --sigma-s 0.016e-6 --eta 1.4e10)
{
  echo "# p_n[Pa] area_fraction_rough area_fraction_smooth"
  for p in $(logspace 1e3 1e6 16); do
    echo "$p $(contact "${rough[@]}" --nominal-pressure "$p" --curve-points 0 | json_values area_fraction)" \
         "$(contact "${smooth[@]}" --nominal-pressure "$p" --curve-points 0 | json_values area_fraction)"
  done
} | write "$data/fig5_1.dat"
plot fig5_1_area_fraction_vs_pressure "
set title 'Fig. 5.1: fraction of area in contact (t = 2 s)'
set xlabel 'nominal pressure p_n [Pa]'
set ylabel 'A_r / A_n [-]'
set logscale xy
plot '$data/fig5_1.dat' using 1:3 with linespoints pt 7 title 'smooth: {/Symbol b} = 343.4 {/Symbol m}m, {/Symbol s}_s = 0.016 {/Symbol m}m', \
     '' using 1:2 with linespoints pt 5 title 'rough: {/Symbol b} = 0.6 {/Symbol m}m, {/Symbol s}_s = 1.9 {/Symbol m}m'"

# ---------------------------------------------------------------------------------------------
progress "Fig. 5.3-5.4 (mu_s vs load, F_s vs delta_l; Table 5.1, thesis law and chapter 4 per summit)"
{
  echo "# F_nt[N] mu_s F_s[N] delta_l[m] mu_s_direct F_s_direct[N] delta_l_direct[m]"
  for f in $(logspace 1 50 10); do
    echo "$f $(contact --load "$f" --curve-points 0 | json_values mu_s,F_s,delta_l)" \
         "$(contact --load "$f" --curve-points 0 --local-friction direct | json_values mu_s,F_s,delta_l)"
  done
} | write "$data/fig5_3.dat"
plot fig5_3_mu_s_vs_load "
set title 'Fig. 5.3: global static friction coefficient (Table 5.1, t = 2 s)'
set xlabel 'total normal load F_{nt} [N]'
set ylabel '{/Symbol m}_s [-]'
set logscale x
set key top right
plot '$data/fig5_3.dat' using 1:2 with linespoints pt 7 title 'local law of Table 5.2', \
     '' using 1:5 with linespoints pt 5 title 'chapter 4 model at every summit'"
plot fig5_4_Fs_vs_delta_l "
set title 'Fig. 5.4: F_{st,max} against {/Symbol d}_{lg} for F_{nt} = 1-50 N (Table 5.1)'
set xlabel 'global limiting displacement {/Symbol d}_{lg} [nm]'
set ylabel 'static friction force F_{st,max} [N]'
plot '$data/fig5_3.dat' using (\$4*1e9):3 with linespoints pt 7 title 'local law of Table 5.2', \
     '' using (\$7*1e9):6 with linespoints pt 5 title 'chapter 4 model at every summit'"

# ---------------------------------------------------------------------------------------------
progress "Fig. 5.5 (mu_s vs R_a: beta and sigma_s varied at constant eta and beta sigma_s eta, Table 5.2)"
{
  echo "# beta[m] sigma_s[m] Ra[m] mu_s"
  while read -r beta c k; do
    sigma=$(awk -v b="$beta" 'BEGIN { printf "%.6g", 0.016e-6 * 343.4e-6 / b }')
    ra=$(awk -v s="$sigma" 'BEGIN { printf "%.6g", sqrt(2 / 3.141592653589793) * s }')
    echo "$beta $sigma $ra $(contact --load 20 --curve-points 0 --beta "$beta" --sigma-s "$sigma" --mu-c "$c" --mu-k "$k" |
      json_values mu_s)"
  done <<'ROWS'
343e-6 6.1e-4 -0.61
90e-6 4.7e-4 -0.58
50e-6 4.4e-4 -0.57
10e-6 5.4e-4 -0.47
ROWS
} | write "$data/fig5_5.dat"
plot fig5_5_mu_s_vs_Ra "
set title 'Fig. 5.5: {/Symbol m}_s against roughness (F_{nt} = 20 N; R_a taken as (2/{/Symbol p})^{1/2} {/Symbol s}_s)'
set xlabel 'average roughness R_a [{/Symbol m}m]'
set ylabel '{/Symbol m}_s [-]'
set key top right
plot '$data/fig5_5.dat' using (\$3*1e6):4 with linespoints pt 7 title 'local laws of Table 5.2'"

# ---------------------------------------------------------------------------------------------
progress "Fig. 5.6 (F_t = F_stick + F_slip vs delta_t; Table 5.1, F_nt = 20 N)"
contact --load 20 --curve-points 80 | json_columns curve delta_t,F_stick,F_slip | write "$data/fig5_6.dat"
plot fig5_6_Ft_vs_delta_t "
set title 'Fig. 5.6: tangential load against tangential displacement (Table 5.1, F_{nt} = 20 N)'
set xlabel 'tangential displacement {/Symbol d}_t [nm]'
set ylabel 'tangential load [N]'
plot '$data/fig5_6.dat' using (\$1*1e9):(\$2+\$3) with lines lw 2 title 'F_t', \
     '' using (\$1*1e9):3 with lines lw 2 dt 2 title 'F_{slip}', \
     '' using (\$1*1e9):2 with lines lw 2 dt 3 title 'F_{stick}'"

echo "Statistical study: data in $data/, figures in $figures/ (fig3_17, fig3_18, fig5_1, fig5_3 to fig5_6)."
