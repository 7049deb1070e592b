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
status=0
for t in core mesh_reader; do
  corpus="$here/tests/fuzz/corpus/$t"
  work=$(mktemp -d)
  echo "fuzz_$t: ${secs}s over $(ls "$corpus" | wc -l) seeds"
  # A crash, leak, timeout or out-of-memory makes libFuzzer exit non-zero: then show the end of
  # its log (with the reproducer it saved) and fail.
  if "$build/tests/fuzz/fuzz_$t" -max_total_time="$secs" -max_len=4096 -rss_limit_mb=2048 -timeout=10 \
      -print_final_stats=1 -artifact_prefix="$work/" "$work" "$corpus" >"$work/log" 2>&1; then
    grep -E "^stat::(number_of_executed_units|average_exec_per_sec|new_units_added|peak_rss_mb)" "$work/log"
  else
    tail -n 40 "$work/log"
    ls "$work" | grep -E "^(crash|leak|timeout|oom)-" || true
    status=1
  fi
  rm -rf "$work"
done
exit $status
