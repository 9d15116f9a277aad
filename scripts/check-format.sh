#!/usr/bin/env bash
# Checks that every C++ file of the repository is in the layout of .clang-format (clang-format 14, the
# version the layout was made with: another version may lay some lines out otherwise). Lists the files that
# are not and exits 1; `--fix` rewrites them instead.
set -euo pipefail
cd "$(dirname "$0")/.."
tool=$(command -v clang-format-14 || command -v clang-format || true)
if [ -z "$tool" ]; then
  echo "check-format: clang-format 14 is not installed (bash scripts/install-deps.sh installs it)" >&2
  exit 2
fi
mapfile -t files < <(git ls-files '*.cpp' '*.hpp')
if [ "${1:-}" = "--fix" ]; then
  "$tool" -i "${files[@]}"
  exit 0
fi
# Two at a time (CI has two cores); each worker prints the files that differ from their layout.
mapfile -t bad < <(printf '%s\0' "${files[@]}" |
  xargs -0 -P 2 -n 25 sh -c 'for f; do "$0" "$f" | cmp -s "$f" - || echo "$f"; done' "$tool" | sort)
if [ ${#bad[@]} -gt 0 ]; then
  printf '%s\n' "${bad[@]}"
  echo "check-format: ${#bad[@]} file(s) not in the layout of .clang-format; run: bash scripts/check-format.sh --fix" >&2
  exit 1
fi
echo "check-format: ${#files[@]} files in the layout"
