#!/usr/bin/env bash
# Regenerates friction_law/src/model/bem_fft_wisdom.cpp, the BEM's committed FFT plans (FFTW_MEASURE
# wisdom, bem_fft_wisdom.hpp), from build/bin/bem_fft_wisdom. Run on an idle machine: the plans are
# chosen by timing. New plans change BEM results at round-off, so the artefacts made from BEM solves
# are regenerated afterwards (docs/performance-bem.md).
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --build build --target bem_fft_wisdom >/dev/null
out=friction_law/src/model/bem_fft_wisdom.cpp
build/bin/bem_fft_wisdom >"$out.tmp"
mv "$out.tmp" "$out"
clang-format -i "$out"
echo "wrote $out"
