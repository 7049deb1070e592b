#!/bin/sh
# Builds the libFuzzer targets with clang-14 (ASan + UBSan) and runs each for a bounded time
# over its committed seed corpus. Usage: scripts/fuzz.sh [seconds per target, default 60]
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
secs=${1:-60}
sh "$here/scripts/setup.sh" fuzz
build="$here/build-fuzz"
CC=clang-14 CXX=clang++-14 cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DHAMSTRIP_BUILD_FUZZERS=ON -DHAMSTRIP_BUILD_TESTS=OFF -DHAMSTRIP_BUILD_TOOLS=ON >/dev/null
cmake --build "$build" -j"$(nproc)" --target fuzz_core fuzz_mesh_reader
for t in core mesh_reader; do
  corpus="$here/tests/fuzz/corpus/$t"
  work=$(mktemp -d)
  echo "fuzz_$t: ${secs}s over $(ls "$corpus" | wc -l) seeds"
  "$build/tests/fuzz/fuzz_$t" -max_total_time="$secs" -max_len=4096 -rss_limit_mb=2048 -timeout=10 \
    -print_final_stats=1 "$work" "$corpus" 2>&1 | tail -n 4
  rm -rf "$work"
done
