#!/usr/bin/env bash
# Fails when a C++ file of the project is not formatted by the project's own
# .clang-format (Debian 12's clang-format 14; scripts/setup.sh installs it).
# Fix with: git ls-files '*.h' '*.cpp' | xargs clang-format -i
set -euo pipefail
cd "$(dirname "$0")/.."
command -v clang-format >/dev/null || { echo "check_format: clang-format is missing (run scripts/setup.sh)" >&2; exit 1; }
mapfile -t files < <(git ls-files '*.h' '*.cpp')
log=$(mktemp)
trap 'rm -f "$log"' EXIT
if ! clang-format --dry-run --Werror "${files[@]}" 2> "$log"; then
  grep -E "^[^ ].*(warning|error):" "$log" | cut -d: -f1 | sort -u | sed 's/^/  not formatted: /' >&2
  echo "check_format: fix with: git ls-files '*.h' '*.cpp' | xargs clang-format -i" >&2
  exit 1
fi
echo "check_format: ${#files[@]} files formatted as .clang-format says"
