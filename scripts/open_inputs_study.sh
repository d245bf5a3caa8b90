#!/usr/bin/env bash
# The inputs Table 7.1 leaves open (correlation length, grid spacing, map size, surfaces per point,
# tangential loading, time, contact model): for each, small sweeps of every variant and the fitted
# eq. 7.1-7.4, as a table (build/open_inputs/<input>.md, printed) and docs/figures/open_inputs_<input>.png.
# Usage: scripts/open_inputs_study.sh [INPUT...] (default: all, in the order of scripts/lib/open_inputs.py).
# The sweeps resume from their results files in build/open_inputs/; THREADS (default 2) sets the workers.
set -euo pipefail
cd "$(dirname "$0")/.."

data=build/open_inputs
figures=docs/figures
source scripts/lib/figures.sh

python3 scripts/lib/open_inputs.py "$exe" "$data" "$figures" "${THREADS:-2}" "$terminal" "$@"
