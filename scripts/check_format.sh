#!/usr/bin/env bash
# Fails (exit 1) when a C or C++ source of the tree differs from what clang-format makes of it with
# the project's .clang-format, and names the files; exit 77 (CTest: skipped) without clang-format.
# Reformat a file with: clang-format -i <file>
#   bash scripts/check_format.sh
set -uo pipefail
cd "$(dirname "$0")/.."
formatter="${CLANG_FORMAT:-$(command -v clang-format || command -v clang-format-14 || true)}"
if [[ -z "$formatter" ]]; then
  echo "format check: clang-format not found (apt-get install clang-format); skipped" >&2
  exit 77
fi
mapfile -d '' files < <(find friction_law fe_demo tests benchmarks python \
  \( -name '*.cpp' -o -name '*.hpp' -o -name '*.h' -o -name '*.c' \) -type f -print0 | sort -z)
# One process for all files (a process per file took most of the check's time); each differing file
# is named in its "file:line:col: error: code should be clang-formatted" lines.
report=$("$formatter" --style=file --dry-run --Werror "${files[@]}" 2>&1)
status=$?
mapfile -t unformatted < <(grep -o '^[^:]*:[0-9]*:[0-9]*: error' <<<"$report" | cut -d: -f1 | sort -u)
if ((status != 0 && ${#unformatted[@]} == 0)); then
  echo "format check: $formatter failed: $report" >&2
  exit 1
fi
if ((${#unformatted[@]})); then
  echo "format check: ${#unformatted[@]} of ${#files[@]} files differ from .clang-format (clang-format -i <file>):" >&2
  printf '  %s\n' "${unformatted[@]}" >&2
  exit 1
fi
echo "format check: ${#files[@]} files formatted"
