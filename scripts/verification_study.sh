#!/usr/bin/env bash
# Verification of the FE demo against closed forms (docs/fe-demo-verification.md): Hertz,
# Cattaneo-Mindlin, gross sliding of a block and the stick test, each run by
# fe_demo/verification/verify.sh (fe-demo + the scene's post-processor).
#
#   scripts/verification_study.sh           the default scenes (fine meshes; Mindlin takes
#                                           ~15 min on 2 cores), results in
#                                           results/verification/<scene>/, figures copied to
#                                           docs/figures/fe_verification_<scene>.png
#   scripts/verification_study.sh --coarse  the CI versions (the FeVerification.* tests), results
#                                           in results/verification/coarse/<scene>/; the
#                                           documented figures are left alone
#
# Needs build/bin/fe-demo and build/bin/static-friction (scripts/build.sh), python3 and gnuplot.
# Exit code 1 when any scene misses its tolerance.
set -euo pipefail
cd "$(dirname "$0")/.."

mode=${1:-}
case "$mode" in
  "") results=results/verification ;;
  --coarse) results=results/verification/coarse ;;
  *) echo "usage: scripts/verification_study.sh [--coarse]" >&2; exit 2 ;;
esac
scenes=(hertz mindlin sliding_block stick)
failed=()
summary=()
for scene in "${scenes[@]}"; do
  out=$results/$scene
  start=$(date +%s)
  status=0
  bash fe_demo/verification/verify.sh "$scene" "$out" $mode || status=$?
  seconds=$(($(date +%s) - start))
  ((status == 0)) || failed+=("$scene")
  if [[ -z "$mode" && -f "$out/$scene.png" && -f "$out/verification.json" ]]; then
    mkdir -p docs/figures
    cp "$out/$scene.png" "docs/figures/fe_verification_$scene.png.tmp"
    mv "docs/figures/fe_verification_$scene.png.tmp" "docs/figures/fe_verification_$scene.png"
  fi
  if [[ -f "$out/verification.json" ]]; then
    summary+=("$(python3 - "$out/verification.json" "$seconds" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
parts = [f"{k} {d['measured'][k]:.5g} vs {d['expected'][k]:.5g} ({100 * d['relative_error'][k]:+.2f} %)" for k in d["expected"]]
print(f"{d['scene']:<14} {'pass' if d['passed'] else 'FAIL'}  {'; '.join(parts)}  "
      f"[tol {100 * d['tolerance']:g} %, {d['details'].get('dofs', '?')} dofs, {sys.argv[2]} s]")
PY
)")
  else
    summary+=("$(printf '%-14s FAIL  no verification.json (the run failed: %s/fe-demo.log)' "$scene" "$out")")
  fi
done

echo
echo "verification_study${mode:+ $mode}: results in $results/"
printf '  %s\n' "${summary[@]}"
if ((${#failed[@]} > 0)); then
  echo "verification_study: FAILED: ${failed[*]}" >&2
  exit 1
fi
