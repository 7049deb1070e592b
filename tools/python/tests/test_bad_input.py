"""Bad input raises ValueError with the CLI's own message; nothing crashes, nothing is written."""
import numpy as np
import pytest

import hamstrip
from conftest import BAD, MODELS, run_cli, torus

BAD_FILES = sorted(p for p in BAD.iterdir() if p.name != "README.md")


def python_error(path):
    """What the module says about a file: reading it, then stripping it, then refining it."""
    try:
        vertices, faces = hamstrip.read_mesh(path)
    except ValueError as e:
        return "read", str(e)
    try:
        hamstrip.strip(faces, num_vertices=len(vertices))
    except ValueError as e:
        return "strip", str(e)
    try:
        list(hamstrip.levels(vertices, faces, levels=1))
    except ValueError as e:
        return "levels", str(e)
    return None, None


# strip() is the CLI's closed quad path. Where that refuses a mesh for one of these, `hamstrip strip`
# goes on to its path for other manifold meshes (issue 16), which strips it or refuses it in its own
# words, and the module does not wrap that path yet.
OPEN_PATH = ("vertices, not a quad", "boundary edge", "connected components")


@pytest.mark.parametrize("path", BAD_FILES, ids=lambda p: p.name)
def test_bad_file_raises_the_cli_message(path):
    stage, message = python_error(path)
    assert stage is not None, f"{path.name} was accepted"
    if stage == "strip" and any(reason in message for reason in OPEN_PATH):
        return
    command = "subdiv" if stage == "levels" else "strip"
    p = run_cli(command, path, "--levels", 1, check=False) if command == "subdiv" else run_cli("strip", path,
                                                                                                 check=False)
    assert p.returncode in (2, 3)
    cli = p.stderr.strip().removeprefix("hamstrip: error: ")
    if stage == "read":
        assert message == cli
    else:  # the CLI names the file first and may add a hint naming one of its flags
        assert cli.startswith(f"{path}: {message}")
        assert cli == f"{path}: {message}" or cli[len(f"{path}: {message}"):].startswith(" (")


def test_a_directory_and_a_missing_file():
    for path in (BAD, BAD / "no such file.obj"):
        with pytest.raises(ValueError) as e:
            hamstrip.read_mesh(path)
        assert str(e.value) == run_cli("strip", path, check=False).stderr.strip().removeprefix("hamstrip: error: ")


def test_arrays_the_core_refuses():
    _, faces = torus(4, 4)
    cases = {
        "non-manifold edge (0,1) shared by 3 faces (0, 12, 16)": np.vstack([faces, [[0, 1, 20, 21]]]),
        "face 0 repeats vertex 0": np.vstack([[[0, 0, 1, 2]], faces]),
        "mesh has no faces": np.zeros((0, 4), np.uint32),
        "face 5 refers to vertex 10 but there are only 10 vertices": (faces, 10),
        "face 0 has 3 vertices, not a quad": (np.array([3, 4]), np.array([0, 1, 2, 0, 2, 3, 4])),
    }
    for want, arg in cases.items():
        with pytest.raises(ValueError, match="^" + want.replace("(", r"\(").replace(")", r"\)") + "$"):
            if isinstance(arg, tuple) and len(arg) == 2 and isinstance(arg[1], int):
                hamstrip.strip(arg[0], num_vertices=arg[1])
            else:
                hamstrip.strip(arg)


def test_arguments_refused_before_the_core():
    _, faces = torus(4, 4)
    with pytest.raises(ValueError, match="holds -1 at position 5"):
        hamstrip.strip(np.where(np.arange(64).reshape(16, 4) == 5, -1, faces.astype(np.int64)))
    with pytest.raises(ValueError, match="holds -1 at position 2"):
        hamstrip.strip(np.where(np.arange(64).reshape(16, 4) == 2, -1, faces.astype(np.int32)))
    with pytest.raises(ValueError, match="beyond the 64 corners"):
        hamstrip.strip(np.where(faces == 3, 2**31, faces))
    with pytest.raises(ValueError, match=r"tuple, not \(16, 3\)$"):
        hamstrip.strip(faces[:, :3])
    with pytest.raises(ValueError, match="add up to 8 but there are 7"):
        hamstrip.strip((np.array([4, 4]), np.arange(7)))
    with pytest.raises(TypeError, match="must be integers"):
        hamstrip.strip(faces.astype(float))
    with pytest.raises(ValueError, match="unknown strategy 'best'"):
        hamstrip.strip(faces, strategy="best")
    with pytest.raises(ValueError, match=r"^cache size 0 is not in \[1, 4096\]$"):
        hamstrip.strip(faces, cache_size=0)
    with pytest.raises(ValueError, match="unknown traversal"):
        hamstrip.strip(faces, traversal="zigzag")
    with pytest.raises(ValueError, match="cache size 0"):
        hamstrip.fifo_acmr(faces[:, :3], 0)
    with pytest.raises(ValueError, match="not 3 each"):
        hamstrip.fifo_acmr(faces, 16)
    with pytest.raises(ValueError, match="only 4 vertices"):
        hamstrip.fifo_acmr([0, 1, 5], 16, num_vertices=4)
    with pytest.raises(TypeError):
        hamstrip.verify(faces, "not a strip")


def test_levels_refusals():
    vertices, faces = hamstrip.read_mesh(MODELS / "cage_cube.obj")
    with pytest.raises(ValueError, match="^fine strategy 'best': unknown"):
        hamstrip.levels(vertices, faces, fine="best")
    with pytest.raises(ValueError, match=r"^at most 15 levels \(asked for 16\)$"):
        hamstrip.levels(vertices, faces, levels=16)
    with pytest.raises(ValueError, match="^level 5 would have 6144 faces, over the limit of 1000$"):
        hamstrip.levels(vertices, faces, levels=5, max_faces=1000)
    with pytest.raises(ValueError, match=r"vertices must be a \(V,3\) array"):
        hamstrip.levels(vertices[:, :2], faces)
    with pytest.raises(ValueError, match="^face 1 refers to vertex 6 but there are only 6 vertices$"):
        hamstrip.levels(vertices[:6], faces)
    bad = vertices.copy()
    bad[3, 1] = np.nan
    with pytest.raises(ValueError):
        list(hamstrip.levels(bad, faces, levels=1))


def test_write_gltf_failures_leave_no_file(tmp_path):
    vertices, faces = hamstrip.read_mesh(MODELS / "cage_cube.obj")
    levels = list(hamstrip.levels(vertices, faces, levels=1, fine="hier,fresh"))
    out = tmp_path / "out.glb"
    with pytest.raises(ValueError, match="several strategies"):
        hamstrip.write_gltf(levels, out)
    with pytest.raises(ValueError, match="has no 'native' strip"):
        hamstrip.write_gltf(levels, out, strategy="native")
    with pytest.raises(ValueError, match="needs limit positions"):
        hamstrip.write_gltf(levels, out, strategy="hier", shared_vertices=True)
    with pytest.raises(ValueError, match="unknown mode"):
        hamstrip.write_gltf(levels, out, strategy="hier", mode="fan")
    with pytest.raises(ValueError, match="no level with a strip"):
        hamstrip.write_gltf([], out)
    with pytest.raises(ValueError):
        hamstrip.write_gltf(levels, out, strategy="hier", extras={"x": float("nan")})
    with pytest.raises(OSError, match="does not exist"):
        hamstrip.write_gltf(levels, tmp_path / "missing" / "out.glb", strategy="hier")
    with pytest.raises(TypeError):
        hamstrip.write_gltf([1, 2], out)
    assert list(tmp_path.iterdir()) == []
    hamstrip.write_gltf(levels, out, strategy="fresh", mode="triangles")
    assert [p.name for p in tmp_path.iterdir()] == ["out.glb"]
