#!/bin/sh
# Installs what is missing (scripts/setup.sh), then configures and builds hamstrip in Release.
# Usage: scripts/build.sh [build-dir] [extra cmake args...]
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
sh "$here/scripts/setup.sh"
build=${1:-$here/build}
[ $# -gt 0 ] && shift
cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
cmake --build "$build" -j"$(nproc)"
