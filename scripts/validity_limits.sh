#!/usr/bin/env bash
# Where each contact model stops being valid (docs/theory/full-contact.md): the three models on a
# periodic 128² exponential map (R_q = 0.75 µm, β = 4 µm, Δx = 1 µm; the sweep's surface family)
# at E = 13.5 MPa (elastic, E* = 18 MPa), p_n from 1e3 to 1e8 Pa in quarter decades. Writes
# build/validity/limits.dat (p_n, model, F_s, μ_s, δ_l, A_r/A_n, the spots' area at sliding / A_n,
# largest spot / A_n, F_s valid, δ_l valid) and prints, per model, the first pressure at which F_s
# and δ_l are no longer valid.
set -euo pipefail
cd "$(dirname "$0")/.."
exe=build/bin/static-friction
[[ -x "$exe" ]] || { echo "validity_limits: $exe not found; run scripts/build.sh first" >&2; exit 1; }
data=build/validity
mkdir -p "$data"
surface=$data/surface.gsf
"$exe" surface generate --nx 128 --dx 1e-6 --Rq 0.75e-6 --beta-x 4e-6 --seed 11 --output "$surface" >/dev/null
out=$data/limits.dat
tmp=$out.tmp.$$
echo "# p_n[Pa] model F_s[N] mu_s delta_l[m] area_fraction sliding_area_fraction largest_spot_fraction F_s_valid delta_l_valid" >"$tmp"
for model in statistical deterministic bem; do
  for p in $(awk 'BEGIN { for (k = 0; k <= 20; k++) printf "%.6g\n", 1e3 * 10 ^ (k / 4) }'); do
    "$exe" contact --model "$model" --surface "$surface" --periodic --E-star 18e6 --curve-points 0 \
      --nominal-pressure "$p" --json 2>/dev/null |
      python3 -c "
import json, sys
d = json.load(sys.stdin); v = d['validity']
print('$p $model %.6g %.6g %.6g %.4f %.4f %.4f %d %d' % (d['F_s'], d['mu_s'], d['delta_l'], d['area_fraction'],
      v['sliding_area_fraction'], v['largest_spot_fraction'], v['F_s'], v['delta_l']))" >>"$tmp"
  done
done
mv "$tmp" "$out"
awk '!/^#/ { if (!($2 in fs) && $9 == 0) fs[$2] = $1; if (!($2 in dl) && $10 == 0) dl[$2] = $1; seen[$2] = 1 }
     END { for (m in seen) printf "%-13s F_s valid below %-8s delta_l valid below %s\n", m,
                                  (m in fs) ? fs[m] " Pa" : "(all)", (m in dl) ? dl[m] " Pa" : "(all)" }' "$out" | sort
