#!/usr/bin/env bash
# The longer fuzzing campaign (docs/reliability.md): every libFuzzer target of tests/fuzz for
# SECONDS each (default 600), one after the other, from the seed corpora and the corpus of
# earlier runs in build-fuzz/tests/fuzz/corpus/. Prints one line per target (executions,
# coverage, corpus size, findings); crashing inputs are kept as build-fuzz/fuzz-findings/<target>/crash-*.
#   bash scripts/fuzz_campaign.sh [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-600}"
bash scripts/fuzz_smoke.sh --build-only >/dev/null
[[ -x build-fuzz/bin/capi_fuzz ]] || { echo "fuzz campaign: no fuzz build (clang with libFuzzer missing)" >&2; exit 1; }

seeds=tests/fuzz/seeds
declare -A extra=(
  [law_reader_fuzz]="friction_law/laws $seeds/law_reader"
  [capi_fuzz]=""
  [abaqus_fuzz]=""
  [height_map_fuzz]="$seeds/height_map"
  [sweep_config_fuzz]="friction_law/sweeps"
)
printf '%-18s %12s %8s %8s %8s %s\n' target executions "exec/s" edges corpus findings
status=0
for target in law_reader_fuzz capi_fuzz abaqus_fuzz height_map_fuzz sweep_config_fuzz; do
  corpus=build-fuzz/tests/fuzz/corpus/$target findings=build-fuzz/fuzz-findings/$target
  mkdir -p "$corpus" "$findings"
  log=build-fuzz/fuzz-findings/$target.log
  # shellcheck disable=SC2086  # the extra seed directories are separate arguments
  if build-fuzz/bin/$target -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
      -artifact_prefix="$findings/" "$corpus" ${extra[$target]} >"$log" 2>&1; then
    found=0
  else
    found=$(find "$findings" -name 'crash-*' -o -name 'leak-*' -o -name 'timeout-*' -o -name 'oom-*' | wc -l)
    status=1
  fi
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log")
  edges=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | cut -d' ' -f2)
  printf '%-18s %12s %8s %8s %8s %s\n' "$target" "${execs:-?}" "${rate:-?}" "${edges:-?}" "$(ls "$corpus" | wc -l)" "$found"
done
exit $status
