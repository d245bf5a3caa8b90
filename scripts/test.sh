#!/usr/bin/env bash
# Set up, build and run the whole test suite through CTest, then the runtime, plugin and CLI tests
# again built Debug with -Werror under AddressSanitizer and UndefinedBehaviorSanitizer (the `dev`
# preset of CMakePresets.json, in build-dev/).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
ctest --test-dir build --output-on-failure -j2
cmake --preset dev >/dev/null
cmake --build --preset dev
ctest --preset dev
bash scripts/fuzz_smoke.sh
