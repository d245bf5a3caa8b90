#!/usr/bin/env bash
# The speed–accuracy trade of the law kinds (the tiers of docs/performance.md): the error of
# Coulomb, the fitted power law and tables of 4^3 to 32^3 against the direct statistical model at
# 10^4 random points (static-friction accuracy), the evaluation time of each kind (runtime_bench),
# and a Pareto plot. Takes about a minute on two cores; not part of CI.
# FORMING=1 also measures the shipped forming-pressure laws against the direct BEM model at
# FORMING_POINTS points (default 1000; about 15 minutes on two shared cores): docs/forming-law.md.
set -euo pipefail
cd "$(dirname "$0")/.."

data=build/accuracy
figures=docs/figures
source scripts/lib/figures.sh

config=friction_law/sweeps/accuracy_statistical.json
points=${POINTS:-10000}
progress "errors against the direct model at $points random points ($config)"
"$exe" accuracy --config "$config" --points "$points" --tables 4,8,16,32 --json | write "$data/accuracy.json"
progress "evaluation time of every kind (build/bin/runtime_bench)"
build/bin/runtime_bench --benchmark_filter='^BM_(Coulomb|PowerLaw3|Table/[0-9]+)$' --benchmark_repetitions=3 \
  --benchmark_report_aggregates_only=true --benchmark_format=json 2>/dev/null | write "$data/bench.json"

python3 - "$data" <<'PY' | write "$data/pareto.dat"
import json, sys
folder = sys.argv[1]
acc = json.load(open(folder + "/accuracy.json"))
bench = json.load(open(folder + "/bench.json"))
ns = {}
for b in bench["benchmarks"]:
    if b.get("aggregate_name") == "mean":
        ns[b["run_name"]] = b["cpu_time"]  # ns (the benchmarks report in ns)
names = {"coulomb": "BM_Coulomb", "power-law": "BM_PowerLaw3"}
print("# kind ns_per_evaluation tau_median tau_p95 tau_max delta_median delta_p95 delta_max")
for k in acc["kinds"]:
    kind = k["kind"]
    run = names.get(kind, "BM_Table/" + kind.split("-")[-1])
    d = k["delta_l"] or {"median": "nan", "p95": "nan", "max": "nan"}
    t = k["tau_s"]
    print(kind, ns.get(run, float("nan")), t["median"], t["p95"], t["max"], d["median"], d["p95"], d["max"])
PY
plot speed_accuracy_pareto "
set title 'Speed against accuracy of the law kinds (statistical model, Table 7.1 inputs, 10^4 points)'
set xlabel 'evaluation time [ns] (CPU, one point)'; set ylabel 'relative error of {/Symbol t}_s against the direct model'
set logscale xy; set key top right; set xrange [3:100]; set format y '10^{%T}'
plot '$data/pareto.dat' using 2:4 with points pt 7 ps 1.5 title '95th percentile', \
     '' using 2:3 with points pt 6 ps 1.5 title 'median', \
     '' using 2:4:1 with labels offset 1.2,0.8 left notitle"
awk '!/^#/ { printf "%-10s %7.1f ns   tau_s: median %.2e  p95 %.2e  max %.2e   delta_l: median %.2e  p95 %.2e  max %.2e\n",
             $1, $2, $3, $4, $5, $6, $7, $8 }' "$data/pareto.dat"
if [[ "${FORMING:-0}" == 1 ]]; then
  progress "forming laws against the direct BEM model at ${FORMING_POINTS:-1000} random points"
  "$exe" accuracy --config friction_law/sweeps/forming_bem.json --points "${FORMING_POINTS:-1000}" \
    --law-files friction_law/laws/forming_bem.json,friction_law/laws/forming_bem_table.json --json |
    write "$data/accuracy_forming.json"
  python3 - "$data/accuracy_forming.json" <<'PY'
import json, sys
for k in json.load(open(sys.argv[1]))["kinds"]:
    t, d = k["tau_s"], k["delta_l"] or {"median": float("nan"), "p95": float("nan")}
    print("%-18s tau_s: median %.2e  p95 %.2e  max %.2e   delta_l: median %.2e  p95 %.2e"
          % (k["kind"], t["median"], t["p95"], t["max"], d["median"], d["p95"]))
PY
fi
python3 -c 'import json,sys; print("direct model: %.2f ms per point (CPU, all surfaces of the configuration)" % (1e3 * json.load(open(sys.argv[1]))["direct_seconds_per_point"]))' "$data/accuracy.json"
