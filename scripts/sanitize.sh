#!/bin/sh
# Builds hamstrip with AddressSanitizer + UndefinedBehaviorSanitizer and runs the whole test suite.
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
# -O1 -g1 rather than RelWithDebInfo's -O2 -g -DNDEBUG: the sanitizers check the same code at
# -O1, -g1 keeps file and line in their stack traces, asserts stay on, and the build takes about
# half as long (measured on cmd_scale.cpp: 133 s at -O2 -g, 67 s at -O1 -g1).
sh "$here/scripts/build.sh" "$here/build-asan" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" -DHAMSTRIP_SANITIZE=ON
cd "$here/build-asan"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
  ctest --output-on-failure -j"$(nproc)"
