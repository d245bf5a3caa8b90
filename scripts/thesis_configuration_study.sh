#!/usr/bin/env bash
# The evidence behind friction_law/sweeps/table_7_1.json (docs/validation.md, "The configuration the
# thesis supports" and "The reproduction under test"): the summit statistics of generated surfaces at
# the pixel of the thesis's measurements against Table 3.6, the fitted eq. 7.1-7.4 of the admissible
# alternatives (other beta/dx, other models), and the seed scatter of the reduced sweep that the CTest
# 'reproduction' runs, from which its tolerances follow. Sweeps resume from build/thesis_configuration/.
# Usage: scripts/thesis_configuration_study.sh [surfaces|alternatives|tolerances]... (default: all)
set -euo pipefail
cd "$(dirname "$0")/.."
exe=build/bin/static-friction
[[ -x "$exe" ]] || { echo "$(basename "$0"): $exe not found; run scripts/build.sh first" >&2; exit 1; }
python3 scripts/lib/thesis_configuration.py "$exe" build/thesis_configuration "${THREADS:-2}" "$@"
