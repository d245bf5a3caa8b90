#!/usr/bin/env bash
# Single-asperity parametric study (thesis chapter 4, §4.2.3–4.6.4) with `static-friction asperity`.
# Data (SI units, whitespace columns with a '#' header) go to build/study/, figures to
# docs/figures/, a summary table to stdout and one progress line per figure to stderr.
# Needs a built tree (scripts/build.sh), gnuplot and python3 (standard library only, to read the
# JSON series). See docs/theory/single-asperity.md for the model and the comparison with the thesis.
set -euo pipefail
cd "$(dirname "$0")/.."

data=build/study
figures=docs/figures
source scripts/lib/figures.sh

# ---------------------------------------------------------------------------------------------
# Inputs. Table 4.6: R = 2 mm, h = 0.2 µm, F_t = 10^-3.5 t^1.5 (the tool's defaults).
table_4_6=()
# Table 4.7: R = 50 µm, F_n = 1e-5 N, h = 10 nm, F_t = 1e-7 t; SLS and Maxwell layer as Table 4.6.
table_4_7=(--R 5e-5 --h 1e-8 --c1 1e-7 --c2 1)
# Table 4.3: the SLS of Fig. 4.14–4.15 (R = 50 µm) and the loading work of adhesion W_v. The
# thesis prints "0.34 mJ/m²"; the study uses 0.34 J/m² (see the W_v check printed at the end).
table_4_3_material=(--g1 6.43e7 --g2 2.34e8 --eta1 1.49e9)
wv_chosen=0.34
wv_printed=0.34e-3
adhesion=(--adhesion jkr --W12 0.071)

# ---------------------------------------------------------------------------------------------
# Helpers.

# solve ARGS...: one static friction solve; prints
#   t_max F_s mu_s delta_l a p_max F_total F_a sliding_at_start(0/1)
solve() {
  "$exe" asperity --curve-points 0 "$@" | awk '
    { v[$1] = $2 }
    END {
      if (!("t_max" in v)) exit 1
      printf "%s %s %s %s %s %s %s %s %d\n", v["t_max"], v["F_s"], v["mu_s"], v["delta_l"], v["a"],
             v["p_max"], v["F_total"], v["F_a"], (v["sliding_at_start"] == "yes")
    }'
}

sweep_header="t_max[s] F_s[N] mu_s[-] delta_l[m] a[m] p_max[Pa] F_total[N] F_a[N] sliding_at_start"

# sweep FILE OPTION "VALUES" ARGS...: one solve per value of --OPTION (given last, so it wins).
sweep() {
  local file=$1 option=$2 values=$3
  shift 3
  local tmp="$file.tmp.$$"
  {
    echo "# $option $sweep_header"
    local v
    for v in $values; do echo "$v $(solve "$@" --"$option" "$v")"; done
  } >"$tmp"
  mv "$tmp" "$file"
}

# json_series KEY COLUMNS ARGS...: a JSON series of the asperity tool as whitespace columns.
json_series() {
  local key=$1 columns=$2
  shift 2
  "$exe" asperity --json "$@" | json_columns "$key" "$columns"
}

# ---------------------------------------------------------------------------------------------
progress "Fig. 4.15 (contact radius vs time, Table 4.3, F_n = 1e-5 N)"
json_series contact_history t,a_v,a_1v,a_cv,F_n1 --R 5e-5 --Fn 1e-5 "${table_4_3_material[@]}" "${adhesion[@]}" \
  --Wv "$wv_chosen" --contact-history 50 --history-points 101 --curve-points 0 | write "$data/fig4_15_wv_chosen.dat"
json_series contact_history t,a_v,a_1v,a_cv,F_n1 --R 5e-5 --Fn 1e-5 "${table_4_3_material[@]}" "${adhesion[@]}" \
  --Wv "$wv_printed" --contact-history 50 --history-points 101 --curve-points 0 | write "$data/fig4_15_wv_printed.dat"
plot fig4_15_contact_radius_vs_time "
set title 'Fig. 4.15: contact radius vs time (Table 4.3, R = 50 µm, F_n = 10^{-5} N, step load)'
set xlabel 'time t [s]'
set ylabel 'contact radius [µm]'
set key bottom right
set yrange [0:*]
plot '$data/fig4_15_wv_chosen.dat' u 1:(\$2*1e6) w l lw 2 lc rgb 'black' t 'Hertz a_v (eq. B.3)', \
     '' u 1:(\$3*1e6) w l lw 2 lc rgb 'red' t 'modified JKR a_{1v} (eq. B.9), W_v = 0.34 J/m^2', \
     '' u 1:(\$4*1e6) w l lw 2 lc rgb 'blue' t 'compressive a_{cv} (eq. B.12), W_v = 0.34 J/m^2', \
     '$data/fig4_15_wv_printed.dat' u 1:(\$3*1e6) w l lw 1 dt 2 lc rgb 'red' t 'a_{1v}, W_v = 0.34 mJ/m^2', \
     '' u 1:(\$4*1e6) w l lw 1 dt 2 lc rgb 'blue' t 'a_{cv}, W_v = 0.34 mJ/m^2'
"

# ---------------------------------------------------------------------------------------------
progress "Fig. 4.22 (pre-sliding F_t vs delta_t, Table 4.7, F_n = 1e-5 and 1e-4 N)"
for fn in 1e-5 1e-4; do
  json_series curve t,F_t,delta_t,c "${table_4_7[@]}" --Fn "$fn" --curve-points 100 | write "$data/fig4_22_Fn$fn.dat"
  # The thesis's own Fig. 4.22 setting (§4.4.1, Table 4.4): Mindlin with a constant μ = 0.2, sliding
  # at F_t = μ F_n, i.e. eq. 4.44 with the limit μ F_n on the creeping contact a_v(t), φ(t):
  # δ_t = 3 μF_n (2φ) (2 − ν) / (16 a_v) [1 − (1 − F_t/(μF_n))^(2/3)], ν = 0.5.
  t_end=$(awk -v f="$fn" 'BEGIN { printf "%.6g", 0.2 * f / 1e-7 }')
  json_series contact_history t,phi,a_v "${table_4_7[@]}" --Fn "$fn" --contact-history "$t_end" --history-points 100 \
    --curve-points 0 | awk -v fn="$fn" '
      /^#/ { print "# t[s] F_t[N] delta_t[m] (constant mu = 0.2, eq. 4.44)"; next }
      { lim = 0.2 * fn; ft = 1e-7 * $1; if (ft > lim) ft = lim
        d = 3 * lim * 2 * $2 * 1.5 / (16 * $3) * (1 - (1 - ft / lim) ^ (2 / 3)); print $1, ft, d }' |
    write "$data/fig4_22_mu0.2_Fn$fn.dat"
done
plot fig4_22_Ft_vs_delta_t "
set multiplot layout 1,2 title 'Fig. 4.22: tangential load vs tangential displacement (Table 4.7, F_t = 10^{-7} t)'
set xlabel 'tangential displacement {/Symbol d}_t [nm]'
set ylabel 'tangential load F_t [µN]'
set title 'limit F_s of the interfacial layer (eq. 4.61)'
plot '$data/fig4_22_Fn1e-5.dat' u (\$3*1e9):(\$2*1e6) w l lw 2 lc rgb 'blue' t 'F_n = 10^{-5} N', \
     '$data/fig4_22_Fn1e-4.dat' u (\$3*1e9):(\$2*1e6) w l lw 2 lc rgb 'red' t 'F_n = 10^{-4} N'
set title 'constant {/Symbol m} = 0.2 (the thesis setting, Table 4.4)'
plot '$data/fig4_22_mu0.2_Fn1e-5.dat' u (\$3*1e9):(\$2*1e6) w l lw 2 lc rgb 'blue' t 'F_n = 10^{-5} N', \
     '$data/fig4_22_mu0.2_Fn1e-4.dat' u (\$3*1e9):(\$2*1e6) w l lw 2 lc rgb 'red' t 'F_n = 10^{-4} N'
unset multiplot
" 1100,520

# ---------------------------------------------------------------------------------------------
progress "Fig. 4.31-4.32 (Table 4.6, F_n = 0.1-2 N)"
sweep "$data/fig4_31_table4_6_Fn.dat" Fn "$(logspace 0.1 2 13)" "${table_4_6[@]}"
plot fig4_31_Fs_vs_delta_l "
set title 'Fig. 4.31: static friction force vs limiting displacement (Table 4.6, F_n = 0.1-2 N)'
set xlabel 'limiting displacement {/Symbol d}_l [µm]'
set ylabel 'static friction force F_s [N]'
plot '$data/fig4_31_table4_6_Fn.dat' u (\$5*1e6):3 w lp pt 7 lw 2 t 'F_n = 0.1 ... 2 N (points log-spaced)', \
     '' u (\$5*1e6):3:(sprintf('%.2g N', \$1)) every 3 w labels offset 4,-0.6 font ',9' notitle
"
plot fig4_32_mu_s_vs_Fn "
set title 'Fig. 4.32: coefficient of static friction vs normal load (Table 4.6)'
set xlabel 'normal load F_n [N]'
set ylabel 'coefficient of static friction {/Symbol m}_s [-]'
set key top right
plot '$data/fig4_31_table4_6_Fn.dat' u 1:4 w lp pt 7 lw 2 t '{/Symbol m}_s = F_s/F_n'
"

# ---------------------------------------------------------------------------------------------
progress "Fig. 4.33-4.36 (Table 4.6, F_n = 1 N, g1 and g2 sweeps)"
sweep "$data/fig4_33_g1.dat" g1 "$(logspace 1e7 1e9 17)" "${table_4_6[@]}" --Fn 1
sweep "$data/fig4_35_g2.dat" g2 "$(logspace 1e7 1e9 17)" "${table_4_6[@]}" --Fn 1
for spec in "fig4_33_Fs_vs_g1|g1|1|3|static friction force F_s [N]|4.33|static friction force" \
            "fig4_34_delta_l_vs_g1|g1|1e6|5|limiting displacement {/Symbol d}_l [µm]|4.34|limiting displacement" \
            "fig4_35_Fs_vs_g2|g2|1|3|static friction force F_s [N]|4.35|static friction force" \
            "fig4_36_delta_l_vs_g2|g2|1e6|5|limiting displacement {/Symbol d}_l [µm]|4.36|limiting displacement"; do
  IFS='|' read -r name g scale col label number what <<<"$spec"
  file="$data/fig4_33_g1.dat"
  [[ "$g" == g2 ]] && file="$data/fig4_35_g2.dat"
  other="g_2 = 2.3x10^8 Pa"
  [[ "$g" == g2 ]] && other="g_1 = 6.4x10^7 Pa"
  plot "$name" "
set title 'Fig. $number: $what vs SLS spring ${g/g/g_} (Table 4.6, F_n = 1 N, $other)'
set xlabel 'SLS spring modulus ${g/g/g_} [Pa]'
set ylabel '$label'
set logscale xy
set format y '10^{%L}'
set format x '10^{%L}'
set key top right
plot '$file' u 1:(\$$col*$scale) w lp pt 7 lw 2 t '$what'
"
done

# ---------------------------------------------------------------------------------------------
progress "Fig. 4.37-4.42 (Table 4.7: F_n, h and R sweeps)"
sweep "$data/fig4_37_table4_7_Fn.dat" Fn "$(logspace 1e-7 1e-4 13)" "${table_4_7[@]}"
sweep "$data/fig4_39_table4_7_h.dat" h "$(logspace 1e-10 1e-7 13)" "${table_4_7[@]}" --Fn 1e-5
sweep "$data/fig4_41_table4_7_R.dat" R "$(logspace 1e-6 1e-3 13)" "${table_4_7[@]}" --Fn 1e-5
for spec in "fig4_37_Fs_delta_l_vs_Fn|fig4_37_table4_7_Fn|normal load F_n [N]|4.37|F_n (h = 10 nm, R = 50 µm)" \
            "fig4_39_Fs_delta_l_vs_h|fig4_39_table4_7_h|interfacial layer thickness h [m]|4.39|h (F_n = 10^{-5} N, R = 50 µm)" \
            "fig4_41_Fs_delta_l_vs_R|fig4_41_table4_7_R|asperity radius R [m]|4.41|R (F_n = 10^{-5} N, h = 10 nm)"; do
  IFS='|' read -r name file xlabel number what <<<"$spec"
  plot "$name" "
set title 'Fig. $number: F_s and {/Symbol d}_l vs $what, Table 4.7'
set xlabel '$xlabel'
set ylabel 'static friction force F_s [N]'
set y2label 'limiting displacement {/Symbol d}_l [nm]'
set logscale xyy2
set format x '10^{%L}'
set format y '10^{%L}'
set format y2 '10^{%L}'
set ytics nomirror
set y2tics
plot '$data/$file.dat' u 1:(\$10 != 0 ? 1/0 : \$3) w lp pt 7 lw 2 t 'F_s (left axis)', \
     '' u 1:(\$10 != 0 ? 1/0 : \$5*1e9) axes x1y2 w lp pt 5 lw 2 dt 2 t '{/Symbol d}_l (right axis)'
"
done
for spec in "fig4_38_mu_s_vs_Fn|fig4_37_table4_7_Fn|normal load F_n [N]|4.38|F_n" \
            "fig4_40_mu_s_vs_h|fig4_39_table4_7_h|interfacial layer thickness h [m]|4.40|h" \
            "fig4_42_mu_s_vs_R|fig4_41_table4_7_R|asperity radius R [m]|4.42|R"; do
  IFS='|' read -r name file xlabel number what <<<"$spec"
  plot "$name" "
set title 'Fig. $number: coefficient of static friction vs $what, Table 4.7'
set xlabel '$xlabel'
set ylabel 'coefficient of static friction {/Symbol m}_s [-]'
set logscale xy
set format x '10^{%L}'
set format y '10^{%L}'
set key top right
plot '$data/$file.dat' u 1:(\$10 != 0 ? 1/0 : \$4) w lp pt 7 lw 2 t '{/Symbol m}_s = F_s/F_n'
"
done

# ---------------------------------------------------------------------------------------------
progress "Fig. 4.43-4.44 (Table 4.7 with adhesion, W_v of Table 4.3, F_n = 1e-8-1e-4 N)"
fn_adhesion="$(logspace 1e-8 1e-4 9)"
sweep "$data/fig4_43_no_adhesion.dat" Fn "$fn_adhesion" "${table_4_7[@]}"
sweep "$data/fig4_43_wv_chosen.dat" Fn "$fn_adhesion" "${table_4_7[@]}" "${adhesion[@]}" --Wv "$wv_chosen"
sweep "$data/fig4_43_wv_printed.dat" Fn "$fn_adhesion" "${table_4_7[@]}" "${adhesion[@]}" --Wv "$wv_printed"
plot fig4_43_Fs_vs_delta_l_adhesion "
set title 'Fig. 4.43: influence of adhesion on F_s vs {/Symbol d}_l (Table 4.7, F_n = 10^{-8}-10^{-4} N)'
set xlabel 'limiting displacement {/Symbol d}_l [nm]'
set ylabel 'static friction force F_s [N]'
set logscale y
set format y '10^{%L}'
plot '$data/fig4_43_no_adhesion.dat' u (\$5*1e9):3 w lp pt 7 lw 2 t 'no adhesion', \
     '$data/fig4_43_wv_chosen.dat' u (\$5*1e9):3 w lp pt 5 lw 2 t 'modified JKR, W_v = 0.34 J/m^2', \
     '$data/fig4_43_wv_printed.dat' u (\$5*1e9):3 w lp pt 4 lw 1 dt 2 t 'modified JKR, W_v = 0.34 mJ/m^2 (as printed)'
"
plot fig4_44_mu_s_vs_Fn_adhesion "
set title 'Fig. 4.44: influence of adhesion on {/Symbol m}_s (Table 4.7; with adhesion {/Symbol m}_s = F_s/(F_n + F_a))'
set xlabel 'normal load F_n [N]'
set ylabel 'coefficient of static friction {/Symbol m}_s [-]'
set logscale xy
set format x '10^{%L}'
set format y '10^{%L}'
set key top right
plot '$data/fig4_43_no_adhesion.dat' u 1:4 w lp pt 7 lw 2 t 'no adhesion', \
     '$data/fig4_43_wv_chosen.dat' u 1:4 w lp pt 5 lw 2 t 'modified JKR, W_v = 0.34 J/m^2', \
     '$data/fig4_43_wv_printed.dat' u 1:4 w lp pt 4 lw 1 dt 2 t 'modified JKR, W_v = 0.34 mJ/m^2 (as printed)'
"

# ---------------------------------------------------------------------------------------------
# Summary on stdout.
{
  echo "# Table 4.6 (R = 2 mm, h = 0.2 um, F_t = 10^-3.5 t^1.5): F_n" "$sweep_header"
  for fn in 0.1 1 5; do echo "$fn $(solve "${table_4_6[@]}" --Fn "$fn")"; done
} | write "$data/summary_table4_6.dat"

mpa() { awk '{ printf "%.2f-%.2f MPa", $1 / 1e6, $2 / 1e6 }'; }
echo "Single-asperity static friction, Table 4.6 (R = 2 mm, h = 0.2 um, F_t = 10^-3.5 t^1.5):"
awk '!/^#/ { if (!hdr++) printf "%8s %10s %11s %9s %13s %12s %10s\n", "F_n [N]", "t_max [s]", "F_s [N]", "mu_s [-]",
                                  "delta_l [um]", "a [um]", "p_max [MPa]"
             printf "%8g %10.4g %11.4g %9.4g %13.4g %12.4g %10.4g\n", $1, $2, $3, $4, $5 * 1e6, $6 * 1e6, $7 / 1e6 }' \
  "$data/summary_table4_6.dat"
echo
echo "Peak pressure ranges (thesis statement in brackets):"
echo "  Table 4.6, F_n = 0.1-2 N:           $(range_of "$data/fig4_31_table4_6_Fn.dat" 7 | mpa)  [2 to 9 MPa]"
echo "  Table 4.7, F_n = 1e-7-1e-4 N:       $(range_of "$data/fig4_37_table4_7_Fn.dat" 7 | mpa)  [0.5 to 5 MPa]"
echo "  Table 4.7, F_n = 1e-8-1e-4 N:"
echo "    no adhesion:                      $(range_of "$data/fig4_43_no_adhesion.dat" 7 | mpa)  [0.2 to 5 MPa]"
echo "    adhesion, W_v = 0.34 J/m^2:       $(range_of "$data/fig4_43_wv_chosen.dat" 7 | mpa)  [4.3 to 5.6 MPa]"
echo "    adhesion, W_v = 0.34 mJ/m^2:      $(range_of "$data/fig4_43_wv_printed.dat" 7 | mpa)  [4.3 to 5.6 MPa]"
awk '!/^#/ { r = $4 / $3 } END { printf "Fig. 4.15 at t = 50 s: a_cv/a_1v = %.3f (W_v = 0.34 J/m^2) [about 0.8]", r }' \
  "$data/fig4_15_wv_chosen.dat"
awk '!/^#/ { r = $4 / $3 } END { printf ", %.3f (W_v = 0.34 mJ/m^2)\n", r }' "$data/fig4_15_wv_printed.dat"
echo "Data: $data/, figures: $figures/"
