#!/bin/sh
# Builds hamstrip with AddressSanitizer + UndefinedBehaviorSanitizer and runs the whole test suite.
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
sh "$here/scripts/build.sh" "$here/build-asan" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHAMSTRIP_SANITIZE=ON
cd "$here/build-asan"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
  ctest --output-on-failure -j"$(nproc)"
