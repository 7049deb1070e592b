#!/bin/sh
# Installs every Debian 12 package hamstrip needs (compiler and CMake included), idempotently.
# Run as root on a fresh machine; apt is the only thing assumed to work.
set -eu

PKGS="build-essential cmake ninja-build git pkg-config ca-certificates \
  libosd-dev libopenmesh-dev libeigen3-dev catch2 \
  libcli11-dev nlohmann-json3-dev libtinygltf-dev libstb-dev \
  libmeshoptimizer-dev libosmesa6-dev"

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
