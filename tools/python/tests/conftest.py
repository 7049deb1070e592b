"""Shared pieces of the Python module's tests: paths from ctest's environment, the CLI, meshes."""
import json
import os
import pathlib
import subprocess

import numpy as np
import pytest

SOURCE = pathlib.Path(os.environ.get("HAMSTRIP_SOURCE_DIR", pathlib.Path(__file__).parents[3]))
MODELS = SOURCE / "models"
BAD = SOURCE / "tests" / "data" / "bad"
SHARED = pathlib.Path(os.environ.get("HAMSTRIP_SHARED_MODELS", SOURCE.parent / "shared" / "models"))
CLI = os.environ.get("HAMSTRIP_CLI", str(SOURCE / "build" / "tools" / "hamstrip"))


def run_cli(*args, check=True):
    """Runs the hamstrip CLI; returns the completed process (stdout and stderr as text)."""
    p = subprocess.run([CLI, *map(str, args)], capture_output=True, text=True)
    if check and p.returncode != 0:
        raise AssertionError(f"hamstrip {' '.join(map(str, args))}: exit {p.returncode}: {p.stderr}")
    return p


def cli_json(*args):
    return json.loads(run_cli(*args).stdout)


def read_strip_file(path):
    """The .strip format (docs/formats.md) as a dict of numpy arrays."""
    fields = dict(line.split(" ", 1) if " " in line else (line, "") for line in path.read_text().splitlines())
    return {
        "vertices": int(fields["vertices"]),
        "closed": fields["closed"] == "1",
        "generalized": np.array(fields["generalized"].split(), dtype=np.uint32),
        "swaps": np.array([c == "1" for c in fields["swaps"].strip()], dtype=bool),
        "gl": np.array(fields["gl"].split(), dtype=np.uint32),
    }


def read_obj_triangles(path):
    faces = [line.split()[1:] for line in path.read_text().splitlines() if line.startswith("f ")]
    return np.array(faces, dtype=np.int64).reshape(-1, 3) - 1


def torus(n, m, klein=False):
    """An n x m torus grid of quads (a Klein bottle with klein=True): (vertices, faces)."""
    i, j = np.meshgrid(np.arange(n), np.arange(m), indexing="ij")
    v = lambda a, b: (a % n) * m + (b % m)
    i1, j1 = i + 1, j + 1
    if klein:  # the last column of faces glues row i to row n-1-i, flipping the surface
        wrap = j1 == m
        i1w = np.where(wrap, (n - 1 - i) % n, i)
        i2w = np.where(wrap, (n - 1 - (i + 1)) % n, i + 1)
        faces = np.stack([v(i, j), v(i + 1, j), v(i2w, j1), v(i1w, j1)], axis=-1)
    else:
        faces = np.stack([v(i, j), v(i1, j), v(i1, j1), v(i, j1)], axis=-1)
    a, b = 2 * np.pi * i / n, 2 * np.pi * j / m
    verts = np.stack([(2 + np.cos(a)) * np.cos(b), (2 + np.cos(a)) * np.sin(b), np.sin(a)], axis=-1)
    return verts.reshape(-1, 3), faces.reshape(-1, 4).astype(np.uint32)


def check_bits(faces, s):
    """The strip's bits split each face as its triangles do (hamstrip.h's conventions)."""
    faces = np.asarray(faces, dtype=np.int64)
    f = s.triangle_ids >> 1
    second = (s.triangle_ids & 1).astype(bool)
    b = s.bits[f].astype(np.int64)
    start = np.where(second, b + 2, b)  # 2f: corners b, b+1, b+2; 2f+1: b+2, b+3, b
    corners = (start[:, None] + np.arange(3)[None, :]) % 4
    np.testing.assert_array_equal(s.triangles, faces[f[:, None], corners])


@pytest.fixture
def cube():
    import hamstrip
    return hamstrip.read_mesh(MODELS / "cage_cube.obj")


def pytest_report_header():
    if SHARED.is_dir():
        return f"real meshes from {SHARED}"
    return f"{SHARED} is absent: the tests on real meshes are left out"
