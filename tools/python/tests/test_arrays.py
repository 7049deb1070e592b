"""Arrays are read-only views or copies as docs/python.md says, and the GIL is let go."""
import gc
import sys
import threading
import time

import numpy as np
import pytest

import hamstrip
from conftest import MODELS, torus


def address(a):
    return a.__array_interface__["data"][0]


def test_strip_arrays_are_read_only_views_of_the_strip():
    _, faces = torus(6, 8)
    s = hamstrip.strip(faces)
    for name in ("triangles", "generalized", "swaps", "gl", "triangle_ids", "bits"):
        a = getattr(s, name)
        assert not a.flags.writeable and not a.flags.owndata and a.base is s, name
        assert address(a) == address(getattr(s, name)), name  # the same memory every time
        with pytest.raises(ValueError):
            a[0] = 0
    assert s.bits.dtype == np.uint8 and s.bits.shape == (len(faces),)
    t = s.triangles
    del s
    gc.collect()
    assert t.base.num_vertices == 48 and t.shape == (96, 3)  # the view keeps its strip alive


def test_stats_are_fresh_dicts():
    _, faces = torus(6, 8)
    s = hamstrip.strip(faces)
    d = s.stats
    d["strip"]["flips"] = -1
    assert s.stats["strip"]["flips"] != -1 and s.stats is not d


def test_input_is_not_copied_or_changed():
    _, faces = torus(6, 8)
    before = faces.copy()
    refs = sys.getrefcount(faces)
    hamstrip.strip(faces)
    np.testing.assert_array_equal(faces, before)
    assert sys.getrefcount(faces) == refs  # no reference kept


def test_level_arrays_are_read_only_views_of_the_level():
    vertices, faces = hamstrip.read_mesh(MODELS / "cage_pentagonal_prism.obj")
    got = list(hamstrip.levels(vertices, faces, levels=1, limit=True))
    sizes, indices = got[0].quads  # the cage's own polygons
    np.testing.assert_array_equal(sizes, faces[0])
    np.testing.assert_array_equal(indices, faces[1])
    for level in got:
        arrays = [level.vertices, level.limit_positions] + (
            [level.quads] if level.level else list(level.quads))
        for a in arrays:
            assert not a.flags.writeable and a.base is level
    assert got[1].quads.shape == (30, 4) and got[1].vertices.dtype == np.float64
    np.testing.assert_array_equal(got[0].vertices, vertices)


def test_read_mesh_gives_read_only_views_of_what_it_read():
    vertices, faces = hamstrip.read_mesh(MODELS / "cage_cube.obj")
    assert vertices.shape == (8, 3) and faces.shape == (6, 4) and faces.dtype == np.uint32
    assert not vertices.flags.writeable and not faces.flags.writeable
    assert vertices.base is faces.base  # one owner: the reader's mesh
    sizes, indices = hamstrip.read_mesh(MODELS / "cage_pentagonal_prism.obj")[1]
    assert sorted(sizes.tolist()) == [4] * 5 + [5] * 2
    assert indices.shape == (sum(sizes),) and indices.base is sizes.base


def test_the_strip_lets_other_threads_run():
    _, faces = torus(400, 400)
    ticks = []
    stop = threading.Event()

    def tick():
        while not stop.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.001)

    t = threading.Thread(target=tick)
    t.start()
    time.sleep(0.02)
    start = time.perf_counter()
    hamstrip.strip(faces)
    end = time.perf_counter()
    stop.set()
    t.join()
    inside = [x for x in ticks if start + 0.005 < x < end - 0.005]
    assert end - start > 0.03, "the mesh is too small to tell"
    assert len(inside) >= 3, f"{len(inside)} ticks during a {1e3 * (end - start):.0f} ms strip"
