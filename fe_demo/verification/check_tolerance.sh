#!/usr/bin/env bash
# check_tolerance.sh RESULTS_DIR: each post-processor, re-run on the coarse results of its
# FeVerification.* test with a zero tolerance, must exit 1 and write passed = false: the tests
# would fail if the FE missed the closed form. Reports and figures go to a scratch folder so the
# tests' own results stay as they were.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
results=$1
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
for scene in hertz mindlin sliding_block stick; do
  status=0
  python3 "$here/$scene.py" "$results/$scene" --tolerance 0 --report "$scratch/$scene.json" \
    --figure "$scratch/$scene.png" >"$scratch/$scene.log" || status=$?
  if ((status != 1)); then
    echo "check_tolerance: $scene.py exited $status with a zero tolerance, expected 1:" >&2
    cat "$scratch/$scene.log" >&2
    exit 1
  fi
  python3 -c 'import json, sys; sys.exit(json.load(open(sys.argv[1]))["passed"] is not False)' "$scratch/$scene.json" ||
    { echo "check_tolerance: $scene.json does not say passed = false" >&2; exit 1; }
  echo "check_tolerance: $scene.py exits 1 outside the tolerance"
done
