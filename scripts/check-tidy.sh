#!/usr/bin/env bash
# clang-tidy (the checks of .clang-tidy, every finding an error) on the trusted core: the kernel, the
# calculus it recomputes with, the certificate codec that feeds it, and the diagnostics. Run after a build
# that wrote compile_commands.json: `scripts/check-tidy.sh BUILD_DIR` (scripts/test.sh passes out/ci).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-out/ci}
tool=$(command -v clang-tidy-14 || command -v clang-tidy || true)
if [ -z "$tool" ]; then
  echo "check-tidy: clang-tidy 14 is not installed (bash scripts/install-deps.sh installs it)" >&2
  exit 2
fi
if [ ! -f "$build/compile_commands.json" ]; then
  echo "check-tidy: no $build/compile_commands.json; configure a preset first (cmake --preset ci)" >&2
  exit 2
fi
mapfile -t files < <(git ls-files 'src/kernel/*.cpp' 'src/calculus/*.cpp' 'src/codec/*.cpp' 'src/diag/*.cpp')
# Two at a time; clang-tidy prints its findings and exits non-zero on any (WarningsAsErrors).
printf '%s\0' "${files[@]}" | xargs -0 -P 2 -n 4 "$tool" -p "$build" --quiet
echo "check-tidy: ${#files[@]} files, no findings"
