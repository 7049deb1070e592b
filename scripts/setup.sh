#!/bin/sh
# Installs every Debian 12 package hamstrip needs (compiler and CMake included), idempotently.
# Run as root on a fresh machine; apt is the only thing assumed to work.
set -eu

PKGS="build-essential cmake ninja-build git pkg-config ca-certificates \
  libosd-dev libopenmesh-dev libeigen3-dev catch2 \
  libcli11-dev nlohmann-json3-dev libtinygltf-dev libstb-dev \
  libmeshoptimizer-dev libosmesa6-dev \
  pybind11-dev python3-pybind11 python3-dev python3-numpy python3-pytest"

# `setup.sh fuzz` adds clang and its sanitizer/libFuzzer runtime for scripts/fuzz.sh.
if [ "${1:-}" = "fuzz" ]; then
  PKGS="$PKGS clang-14 libclang-rt-14-dev"
fi

missing=""
for p in $PKGS; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done

if [ -n "$missing" ]; then
  echo "hamstrip setup: installing$missing" >&2
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  # shellcheck disable=SC2086
  apt-get install -y -qq --no-install-recommends $missing >/dev/null
fi

# The Khronos glTF validator that the test suite runs (tests/gltf_test.cpp): node and npm, then
# the npm package gltf-validator at the version pinned in tools/gltf_validate/package.json, into
# tools/gltf_validate/node_modules (ignored by git). Skipped when that version is already there.
if ! command -v node >/dev/null 2>&1 || ! command -v npm >/dev/null 2>&1; then
  echo "hamstrip setup: installing nodejs npm" >&2
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends nodejs npm >/dev/null
fi
validator_dir="$(cd "$(dirname "$0")/.." && pwd)/tools/gltf_validate"
want=$(sed -n 's/.*"gltf-validator": *"\([^"]*\)".*/\1/p' "$validator_dir/package.json")
have=$(sed -n 's/^ *"version": *"\([^"]*\)".*/\1/p' "$validator_dir/node_modules/gltf-validator/package.json" 2>/dev/null | head -n 1)
if [ "$have" != "$want" ]; then
  echo "hamstrip setup: installing gltf-validator $want (npm)" >&2
  npm install --prefix "$validator_dir" --no-package-lock --no-audit --no-fund --loglevel=error >/dev/null
fi
