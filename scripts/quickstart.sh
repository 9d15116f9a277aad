#!/usr/bin/env bash
# The README's first command: install what is needed, build, and check the bundled specs with their proofs.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake --preset dev -DIINV_BUILD_TESTS=OFF -DIINV_BUILD_BENCH=OFF >/dev/null
cmake --build --preset dev --target iinv
out/dev/src/cli/iinv check -v specs
