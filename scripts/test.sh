#!/bin/sh
# The README's second command: install, build, and run the whole test suite through ctest.
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
sh "$here/scripts/build.sh" "$here/build"
cd "$here/build" && ctest --output-on-failure -j"$(nproc)"
