#!/usr/bin/env bash
# verify.sh SCENE OUTPUT_DIR [--coarse]
# Runs the verification scene fe_demo/scenes/SCENE.prm (hertz, mindlin, sliding_block, stick)
# with fe-demo into OUTPUT_DIR, then its post-processor SCENE.py, which writes
# OUTPUT_DIR/verification.json and OUTPUT_DIR/SCENE.png. Exit code: the post-processor's (0 within
# the tolerance, 1 outside), or fe-demo's when the run itself fails.
#
# --coarse: the CI versions (CTest FeVerification.*), the same scenes through --set overrides:
# the coarse cylinder meshes, fewer load steps. The overrides live here only, so the tests and
# scripts/verification_study.sh run the same thing.
#
# Executables: $FE_DEMO and $FRICTION_LAW_EXE when set (CTest passes its targets), else build/bin/.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
[[ $# -ge 2 ]] || { echo "usage: verify.sh SCENE OUTPUT_DIR [--coarse]" >&2; exit 2; }
scene=$1 out=$2 coarse=${3:-}
fe_demo=${FE_DEMO:-$root/build/bin/fe-demo}
export FRICTION_LAW_EXE=${FRICTION_LAW_EXE:-$root/build/bin/static-friction}
[[ -x "$fe_demo" ]] || { echo "verify.sh: $fe_demo not found (build the target fe-demo)" >&2; exit 2; }

overrides=()
if [[ "$coarse" == --coarse ]]; then
  case "$scene" in
    hertz) overrides=(--set "mesh=$root/meshes/hertz_cylinder_coarse.msh") ;;
    # 2 um steps: Q/(mu P) = 0.5 is still bracketed to within 0.03.
    mindlin) overrides=(--set "mesh=$root/meshes/mindlin_cylinder_coarse.msh" --set "Loading/Stage 2/steps=12") ;;
    sliding_block) overrides=(--set "Loading/Stage 2/steps=10" --set "Loading/Stage 3/steps=4") ;;
    # 1 um steps at the top: still ~20 steps on the stick branch.
    stick) overrides=(--set "Loading/Stage 2/steps=26" --set "Loading/Stage 3/steps=9") ;;
    *) echo "verify.sh: unknown scene '$scene' (hertz, mindlin, sliding_block, stick)" >&2; exit 2 ;;
  esac
elif [[ -n "$coarse" ]]; then
  echo "verify.sh: unexpected argument '$coarse'" >&2; exit 2
fi
[[ -f "$root/fe_demo/scenes/$scene.prm" ]] || { echo "verify.sh: no scene $root/fe_demo/scenes/$scene.prm" >&2; exit 2; }

mkdir -p "$out"
# A previous run's results must not be read as this one's when fe-demo stops early.
rm -f "$out/run.json" "$out/history.csv" "$out/verification.json" "$out"/contact_step_*.csv
start=$(date +%s.%N)
status=0
"$fe_demo" "$root/fe_demo/scenes/$scene.prm" "${overrides[@]}" --output "$out" 2>"$out/fe-demo.log" || status=$?
if ((status != 0)); then
  echo "verify.sh: fe-demo failed on $scene (exit $status):" >&2
  tr '\r' '\n' <"$out/fe-demo.log" | grep -v '^\[.*ETA' | tail -5 >&2
  exit "$status"
fi
echo "verify.sh: $scene ran in $(awk -v s="$start" -v e="$(date +%s.%N)" 'BEGIN { printf "%.1f", e - s }') s"
python3 "$root/fe_demo/verification/$scene.py" "$out"
