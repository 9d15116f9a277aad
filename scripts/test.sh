#!/usr/bin/env bash
# The README's second command (and CI's): install what is missing, build, run the whole test suite:
# the layout check (clang-format); the ci preset's tests (warnings are errors) and clang-tidy on the
# trusted core; the sanitizer preset's tests (all but the simulator's, which the ci preset runs: it is the
# slowest part to build); and a bounded run of every fuzz target.
# Set IINV_SKIP_ASAN=1 or IINV_SKIP_FUZZ=1 to leave a stage out locally.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
jobs=${IINV_JOBS:-2}

echo "== layout: clang-format"
bash scripts/check-format.sh

echo "== ci preset: build and test"
cmake --preset ci >/dev/null
cmake --build --preset ci -j "$jobs"
ctest --preset ci

echo "== clang-tidy on the trusted core"
bash scripts/check-tidy.sh out/ci

if [ "${IINV_SKIP_ASAN:-0}" != 1 ]; then
  echo "== asan preset: build and test"
  cmake --preset asan >/dev/null
  cmake --build --preset asan -j "$jobs"
  ctest --preset asan
fi

if [ "${IINV_SKIP_FUZZ:-0}" != 1 ]; then
  echo "== fuzz preset: bounded runs"
  cmake --preset fuzz >/dev/null
  cmake --build --preset fuzz -j "$jobs" --target fuzzers
  bash scripts/run-fuzzers.sh out/fuzz "${IINV_FUZZ_SECONDS:-30}"
fi
echo "all stages passed"
