#!/usr/bin/env bash
# The fuzz stage of the test suite (docs/reliability.md): configures build-fuzz with clang, every
# library under AddressSanitizer and UndefinedBehaviorSanitizer, builds the libFuzzer targets of
# tests/fuzz and runs each for STATIC_FRICTION_FUZZ_SECONDS (default 20 s) through CTest (label
# `fuzz`). Without clang and its libFuzzer runtime (Debian: clang, libclang-rt-14-dev, installed
# by scripts/setup.sh) it says so and exits 0, so that a gcc-only machine still runs the suite.
#   bash scripts/fuzz_smoke.sh [--build-only]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${STATIC_FRICTION_FUZZ_SECONDS:-20}"

has_libfuzzer() {
  command -v clang++ >/dev/null 2>&1 || return 1
  local probe
  probe=$(mktemp -d)
  echo 'extern "C" int LLVMFuzzerTestOneInput(const unsigned char*, unsigned long) { return 0; }' >"$probe/p.cpp"
  clang++ -fsanitize=fuzzer,address,undefined "$probe/p.cpp" -o "$probe/p" >/dev/null 2>&1
  local status=$?
  rm -rf "$probe"
  return $status
}

if ! has_libfuzzer; then
  echo "fuzz: clang++ with libFuzzer not found (apt-get install clang libclang-rt-14-dev); fuzz smoke tests skipped" >&2
  exit 0
fi

start=$(date +%s)
cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DSTATIC_FRICTION_FUZZ=ON -DSTATIC_FRICTION_TESTS=OFF -DSTATIC_FRICTION_BENCHMARKS=OFF \
  -DSTATIC_FRICTION_FUZZ_SECONDS="$seconds" >/dev/null
cmake --build build-fuzz -j2 --target law_reader_fuzz capi_fuzz abaqus_fuzz height_map_fuzz sweep_config_fuzz
built=$(date +%s)
[[ "${1:-}" == "--build-only" ]] && exit 0
ctest --test-dir build-fuzz -L fuzz --output-on-failure
echo "fuzz: build $((built - start)) s, smoke runs $(($(date +%s) - built)) s" >&2
