"""Nothing leaks: 1000 calls, good and bad, under tracemalloc and an RSS bound."""
import tracemalloc

import numpy as np
import pytest

import hamstrip
from conftest import BAD, MODELS, torus


def rss_bytes():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * 4096


CUBE = hamstrip.read_mesh(MODELS / "cage_cube.obj")


def calls(faces, bad_files):
    s = hamstrip.strip(faces, strategy="short")
    s.triangles, s.generalized, s.swaps, s.gl, s.bits, s.stats, s.acmr(8)
    assert hamstrip.verify(faces, s) == ""
    hamstrip.fifo_acmr(s.triangles, 32)
    for path in bad_files:
        try:
            v, f = hamstrip.read_mesh(path)
            hamstrip.strip(f, num_vertices=len(v))
        except ValueError:
            pass
    try:
        hamstrip.strip(np.vstack([faces, faces[:1]]))
    except ValueError:
        pass
    for level in hamstrip.levels(*CUBE, levels=1, fine="hier,native"):
        level.stats, level.vertices, level.quads


def test_a_thousand_calls_leak_nothing():
    _, faces = torus(20, 24)
    bad = [BAD / n for n in ("fin.obj", "garbage.obj", "truncated.off", "nan.obj")]
    for _ in range(100):  # warm up: allocator pools, numpy caches, pybind11's type caches
        calls(faces, bad)
    tracemalloc.start()
    rss0 = rss_bytes()
    snap0 = tracemalloc.take_snapshot()
    for _ in range(1000):
        calls(faces, bad)
    grown = sum(d.size_diff for d in tracemalloc.take_snapshot().compare_to(snap0, "filename"))
    rss1 = rss_bytes()
    tracemalloc.stop()
    # One strip of this mesh holds ~60 KB: a leaked strip per call would be 60 MB.
    assert grown < 64 * 1024, f"Python allocations grew by {grown} bytes"
    assert rss1 - rss0 < 4 * 2**20, f"RSS grew by {(rss1 - rss0) / 2**20:.1f} MB"
