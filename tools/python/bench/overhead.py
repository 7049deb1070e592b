#!/usr/bin/env python3
"""The module's targets (issue 20): the call overhead on a 100-face mesh, and hamstrip.strip()
against the core's own time for the same stages on the 1000^2 torus (bench/core_stages.cpp, no
Python in its process). Each side runs in a process of its own, under glibc's default malloc and
under the CLI's heap policy (hamstrip.keep_freed_memory()), twice, interleaved.

    cmake --build build --target hamstrip_core_stages hamstrip_python
    PYTHONPATH=build/tools/python /usr/bin/python3 tools/python/bench/overhead.py build/tools/python/hamstrip_core_stages
"""
import json
import pathlib
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, str(pathlib.Path(__file__).parents[1] / "tests"))
from conftest import torus  # noqa: E402

CASES = [(10, 20000), (1000, 9)]  # torus n x n, repetitions
STRATEGIES = ["random", "default"]


def measure_python(n, strategy, reps, keep):
    import hamstrip
    if keep:
        hamstrip.keep_freed_memory()
    _, faces = torus(n, n)
    wall, cpu = [], []
    for _ in range(reps):
        t, c = time.perf_counter(), time.thread_time()
        s = hamstrip.strip(faces, strategy=strategy)
        cpu.append(1e3 * (time.thread_time() - c))
        wall.append(1e3 * (time.perf_counter() - t))
        del s  # outside the timed call, as the C++ side frees its results after its clock stops
    wall.sort(), cpu.sort()
    print(json.dumps({"median_ms": wall[reps // 2], "cpu_median_ms": cpu[reps // 2]}))


def run(program, n, strategy, reps, keep):
    with tempfile.NamedTemporaryFile(suffix=".u32") as f:
        _, faces = torus(n, n)
        faces.tofile(f.name)
        core = [program, f.name, str(n * n), strategy, str(reps)] + (["keep"] if keep else [])
        py = [sys.executable, __file__, "--measure", str(n), strategy, str(reps), str(int(keep))]
        return [json.loads(subprocess.run(c, check=True, capture_output=True, text=True).stdout) for c in (core, py)]


def main():
    if sys.argv[1] == "--measure":
        return measure_python(int(sys.argv[2]), sys.argv[3], int(sys.argv[4]), sys.argv[5] == "1")
    for n, reps in CASES:
        for keep in (False, True):
            for strategy in STRATEGIES:
                rows = [run(sys.argv[1], n, strategy, reps, keep) for _ in range(2)]
                line = f"{n * n:>8} faces {strategy:<8} {'kept heap' if keep else 'glibc    '}"
                for key in ("median_ms", "cpu_median_ms"):
                    core, py = (min(r[side][key] for r in rows) for side in (0, 1))
                    line += f" | {key[:-10] or 'wall'}: core {core:9.4f} ms, module {py:9.4f} ms, x{py / core:5.3f}, " \
                            f"+{1e3 * (py - core):.2f} us"
                print(line + f" (medians of {reps}, best of 2 runs)", flush=True)


if __name__ == "__main__":
    main()
