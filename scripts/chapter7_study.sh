#!/usr/bin/env bash
# Thesis chapter 7: the sweep of friction_law/sweeps/table_7_1.json (Table 7.1 inputs, random
# surfaces) with each contact model, the fitted power laws next to eq. 7.1-7.4, Fig. 7.1-7.7 and
# μ_s(p_n) of the three models against the thesis's FE law. The whole-box power laws are written
# as law files friction_law/laws/table7_1_<model>.json, the project's own fitted laws. A sweep resumes from its results file
# in build/chapter7/ if interrupted. Data in SI units; axes are converted for reading only.
set -euo pipefail
cd "$(dirname "$0")/.."

data=build/chapter7
figures=docs/figures
source scripts/lib/figures.sh

config=friction_law/sweeps/table_7_1.json
# Every model sweeps the same grid and surfaces. Fig. 7.1-7.7 show the deterministic model
# (equivalent asperities), the model the thesis's evidence points to for chapter 7 (docs/validation.md,
# "The configuration the thesis supports").
models="statistical deterministic bem"
figure_model=deterministic

for model in $models; do
  progress "sweep, $model model -> $data/results_$model.csv"
  # Results written before the validity columns cannot be resumed: this script made them, so it
  # runs them again.
  if [[ -s "$data/results_$model.csv" ]] && ! head -1 "$data/results_$model.csv" | grep -q ',F_s_valid,'; then
    rm -f "$data/results_$model.csv"
  fi
  "$exe" sweep --config "$config" --model "$model" --results "$data/results_$model.csv" --quiet >/dev/null
  # --include-invalid: the Table 7.1 fits keep every row (rows past a model's validity are counted
  # in valid_rows of the fit JSON; docs/theory/full-contact.md).
  "$exe" fit --results "$data/results_$model.csv" --E-ref 13.5e6 --Ra-ref 0.6e-6 --json --include-invalid \
    --output "friction_law/laws/table7_1_$model.json" --name "table7_1_$model" \
    --source "$config with --model $model (scripts/chapter7_study.sh)" | write "$data/fit_$model.json"
  # Mean over the surfaces of every grid point: p_n R_a E F_s delta_l mu_s.
  awk -F, 'NR > 1 { k = $5 " " $6 " " $7; n[k]++; f[k] += $8; d[k] += $9; m[k] += $10 }
           END { print "# p_n[Pa] R_a[m] E[Pa] F_s[N] delta_l[m] mu_s"
                 for (k in n) printf "%s %.9g %.9g %.9g\n", k, f[k] / n[k], d[k] / n[k], m[k] / n[k] }' \
    "$data/results_$model.csv" | sort -g -k3 -k2 -k1 | write "$data/means_$model.dat"
done

# at FILE R_A E: the means at one roughness and modulus ("-" keeps every value of that column).
at() {
  awk -v ra="$2" -v e="$3" '/^#/ || ((ra == "-" || ($2 / ra > 0.999999 && $2 / ra < 1.000001)) &&
                                     (e == "-" || ($3 / e > 0.999999 && $3 / e < 1.000001)))' "$1"
}
means=$data/means_$figure_model.dat
at "$means" - 13.5e6 | write "$data/at_E_ref.dat"
at "$means" 0.6e-6 - | write "$data/at_Ra_ref.dat"
at "$means" 0.6e-6 13.5e6 | write "$data/at_ref.dat"

pressures="1000 10000 100000 1000000"
# split FILE: FILE.p<P> with the rows of each nominal pressure P, so that every curve is one file.
split() {
  local p
  for p in $pressures; do
    awk -v v="$p" '/^#/ || ($1 / v > 0.999999 && $1 / v < 1.000001)' "$1" | write "$1.p$p"
  done
}
split "$data/at_E_ref.dat"
split "$data/at_Ra_ref.dat"
# curves FILE XCOL YCOL XSCALE YSCALE: one line per nominal pressure (points with F_s = 0, where
# every contact slides at once, drop out of the log axes).
curves() {
  local first=1 p cmd=""
  for p in $pressures; do
    [[ $first -eq 1 ]] || cmd+=", "
    cmd+="'$1.p$p' using (\$$2*$4):(\$$3*$5) with linespoints pt 7 title 'p_n = $p Pa'"
    first=0
  done
  echo "$cmd"
}

progress "Fig. 7.1-7.2 (F_s, delta_l against R_a at E = 13.5 MPa, $figure_model model)"
plot fig7_1_Fs_vs_Ra "
set title 'Fig. 7.1: F_s against R_a ($figure_model model, E = 13.5 MPa, A_n = 6.6e-8 m^2)'
set xlabel 'average roughness R_a [{/Symbol m}m]'; set ylabel 'F_s [N]'
set logscale xy; set key bottom left; set format y '10^{%T}'
plot $(curves "$data/at_E_ref.dat" 2 4 1e6 1)"
plot fig7_2_delta_l_vs_Ra "
set title 'Fig. 7.2: limiting displacement against R_a ($figure_model model, E = 13.5 MPa)'
set xlabel 'average roughness R_a [{/Symbol m}m]'; set ylabel '{/Symbol d}_l [{/Symbol m}m]'
set logscale xy; set key bottom left
plot $(curves "$data/at_E_ref.dat" 2 5 1e6 1e6)"

progress "Fig. 7.3-7.4 (F_s, delta_l against E at R_a = 0.6 um)"
plot fig7_3_Fs_vs_E "
set title 'Fig. 7.3: F_s against E ($figure_model model, R_a = 0.6 {/Symbol m}m)'
set xlabel 'rubber modulus E [MPa]'; set ylabel 'F_s [N]'
set logscale xy; set key bottom left; set format y '10^{%T}'
plot $(curves "$data/at_Ra_ref.dat" 3 4 1e-6 1)"
plot fig7_4_delta_l_vs_E "
set title 'Fig. 7.4: limiting displacement against E ($figure_model model, R_a = 0.6 {/Symbol m}m)'
set xlabel 'rubber modulus E [MPa]'; set ylabel '{/Symbol d}_l [{/Symbol m}m]'
set logscale xy; set key bottom left
plot $(curves "$data/at_Ra_ref.dat" 3 5 1e-6 1e6)"

progress "Fig. 7.5-7.7 (F_s against delta_l as R_a, E and p_n vary)"
plot fig7_5_Fs_vs_delta_l_Ra "
set title 'Fig. 7.5: ({/Symbol d}_l, F_s) as R_a goes from 0.3 to 1.2 {/Symbol m}m ($figure_model, E = 13.5 MPa)'
set xlabel '{/Symbol d}_l [{/Symbol m}m]'; set ylabel 'F_s [N]'
set logscale xy; set key bottom right; set format y '10^{%T}'
plot $(curves "$data/at_E_ref.dat" 5 4 1e6 1)"
plot fig7_6_Fs_vs_delta_l_E "
set title 'Fig. 7.6: ({/Symbol d}_l, F_s) as E goes from 6.75 to 54 MPa ($figure_model, R_a = 0.6 {/Symbol m}m)'
set xlabel '{/Symbol d}_l [{/Symbol m}m]'; set ylabel 'F_s [N]'
set logscale xy; set key bottom right; set format y '10^{%T}'
plot $(curves "$data/at_Ra_ref.dat" 5 4 1e6 1)"
plot fig7_7_Fs_vs_delta_l_pn "
set title 'Fig. 7.7: ({/Symbol d}_l, F_s) as p_n goes from 1e3 to 1e6 Pa (R_a = 0.6 {/Symbol m}m, E = 13.5 MPa)'
set xlabel '{/Symbol d}_l [{/Symbol m}m]'; set ylabel 'F_s [N]'
set logscale xy; set key bottom right; set format y '10^{%T}'
plot '$data/at_ref.dat' using (\$5*1e6):4 with linespoints pt 7 title '$figure_model model, mean of 4 surfaces'"

progress "mu_s against p_n for the three contact models and the thesis's FE law"
for model in $models; do at "$data/means_$model.dat" 0.3e-6 13.5e6 | write "$data/mu_$model.dat"; done
plot fig7_mu_s_vs_pn_models "
set title '{/Symbol m}_s against p_n (R_a = 0.3 {/Symbol m}m, E = 13.5 MPa)'
set xlabel 'nominal pressure p_n [Pa]'; set ylabel '{/Symbol m}_s [-]'
set logscale xy; set key top right; set yrange [0.005:2]
plot '$data/mu_statistical.dat' using 1:6 with linespoints pt 7 title 'statistical', \
     '$data/mu_deterministic.dat' using 1:6 with linespoints pt 5 title 'deterministic (equivalent asperities)', \
     '$data/mu_bem.dat' using 1:6 with linespoints pt 9 title 'BEM (bulk deformation)', \
     [1e3:1e6] 0.0082*x**0.28 with lines dt 2 lw 2 title 'thesis FE law: 0.0082 p_n^{0.28}'"

progress "fit residuals: whole-box power laws against the swept values"
for model in $models; do
  read -r fc fa fb fe dc da db de < <(json_values F_s_C,F_s_a_p,F_s_b_Ra,F_s_c_E,delta_l_C,delta_l_a_p,delta_l_b_Ra,delta_l_c_E \
    <"$data/fit_$model.json")
  awk -F, -v fc="$fc" -v fa="$fa" -v fb="$fb" -v fe="$fe" -v dc="$dc" -v da="$da" -v db="$db" -v de="$de" '
    NR == 1 { print "# F_s[N] F_s_fit[N] delta_l[m] delta_l_fit[m]"; next }
    $8 > 0 { print $8, fc * $5^fa * $6^fb * $7^fe, $9, dc * $5^da * $6^db * $7^de }' \
    <(head -n 1 "$data/results_$model.csv"; tail -n +2 "$data/results_$model.csv" | sort -t, -k1,1n) |
    write "$data/residuals_$model.dat"  # rows in task order, so that the figure does not depend on thread timing
done
for q in F_s delta_l; do
  if [[ $q == F_s ]]; then cols="1:2"; label="F_s [N]"; else cols="3:4"; label="{/Symbol d}_l [m]"; fi
  plot "fit_residuals_$q" "
set title 'Whole-box power-law fits against the swept values: $q (Table 7.1 sweep, every surface)'
set xlabel 'computed $label'; set ylabel 'power-law fit $label'
set logscale xy; set key top left; set format x '10^{%T}'; set format y '10^{%T}'
plot '$data/residuals_statistical.dat' using $cols with points pt 7 ps 0.4 title 'statistical', \
     '$data/residuals_deterministic.dat' using $cols with points pt 5 ps 0.4 title 'deterministic', \
     '$data/residuals_bem.dat' using $cols with points pt 9 ps 0.4 title 'BEM', \
     x with lines lw 2 lc rgb 'black' title 'fit = computed'"
done

# The fitted exponents next to the thesis's (eq. 7.1-7.4).
python3 - "$data" $models <<'PY'
import json, sys
folder, models = sys.argv[1], sys.argv[2:]
rows = [("F_s(p_n, R_a)  eq. 7.1", "F_s_pRa", [("a_p", 1.28), ("b_Ra", -1.4)]),
        ("delta_l(p_n, R_a) eq. 7.2", "delta_l_pRa", [("a_p", 0.55), ("b_Ra", -0.45)]),
        ("F_s(p_n, E)  eq. 7.3", "F_s_pE", [("a_p", 1.07), ("c_E", -2.0)]),
        ("delta_l(p_n, E) eq. 7.4", "delta_l_pE", [("a_p", 0.22), ("c_E", -2.0)])]
print("Chapter 7 sweep (Table 7.1 inputs): fitted exponents [thesis]")
for model in models:
    f = json.load(open("%s/fit_%s.json" % (folder, model)))
    print("  %s model:" % model)
    for title, key, exps in rows:
        parts = ["%s = %.3f [%g]" % (name, f[key + "_" + name], thesis) for name, thesis in exps]
        print("    %-26s %s   R2 = %.3f" % (title, ",  ".join(parts), f[key + "_R2"]))
PY

echo "The configuration the thesis supports ($figure_model model) against eq. 7.1-7.4 (fit over thesis in brackets):"
python3 scripts/lib/thesis_comparison.py "$data/fit_$figure_model.json"
