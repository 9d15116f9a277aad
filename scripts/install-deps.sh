#!/usr/bin/env bash
# Installs every Debian package iinv needs to build, test, benchmark and draw.
# Idempotent: packages already present are skipped by apt-get.
set -euo pipefail
packages=(
  build-essential cmake ninja-build pkg-config git clang libclang-rt-14-dev
  clang-format-14 clang-tidy-14  # the layout and lint checks (scripts/check-format.sh, check-tidy.sh)
  libboost-dev libeigen3-dev nlohmann-json3-dev libfmt-dev libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev librapidcheck-dev
  libgraphviz-dev graphviz libbullet-dev libplplot-dev plplot-driver-cairo
  libopenmpi-dev openmpi-bin coinor-libclp-dev coinor-libcbc-dev libssl-dev python3 python3-jsonschema
  neovim  # editor support: the neovim client test (tests/lsp)
  zsh fish  # the completion scripts are run in each shell (tests/cli)
)
# The VS Code extension's build and grammar tests need node and npm: Debian's, unless some node is there already
# (a NodeSource node carries its own npm, and Debian's npm package would conflict with it).
command -v npm >/dev/null 2>&1 || packages+=(nodejs npm)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  sudo=""; [ "$(id -u)" -ne 0 ] && sudo=sudo
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
