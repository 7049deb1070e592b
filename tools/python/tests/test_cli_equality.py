"""Python results equal the CLI's on the same meshes: the same strip, bits and statistics."""
import numpy as np
import pytest

import hamstrip
from conftest import MODELS, SHARED, check_bits, cli_json, read_obj_triangles, read_strip_file, run_cli

MESHES = [MODELS / "genus3.obj", MODELS / "klein_12x18.obj"]  # orientable; not: both 2-colourable
MESHES += sorted((SHARED / "closed_quad").glob("cgal_*.obj"))  # two small real ones, not 2-colourable


@pytest.mark.parametrize("strategy", hamstrip.strategies)
@pytest.mark.parametrize("mesh", MESHES, ids=lambda p: p.stem)
def test_strip_equals_cli(tmp_path, mesh, strategy):
    out = cli_json("strip", mesh, "--json", "--strategy", strategy, "--cache-size", 32,
                   "--strip", tmp_path / "s.strip", "-o", tmp_path / "t.obj")
    vertices, faces = hamstrip.read_mesh(mesh)
    s = hamstrip.strip(faces, strategy=strategy, cache_size=32, num_vertices=len(vertices))
    f = read_strip_file(tmp_path / "s.strip")
    assert (f["vertices"], f["closed"]) == (s.num_vertices, s.closed)
    for key in ("generalized", "swaps", "gl"):
        np.testing.assert_array_equal(getattr(s, key), f[key])
    np.testing.assert_array_equal(s.triangles, read_obj_triangles(tmp_path / "t.obj"))
    check_bits(faces, s)  # the bits are the ones the CLI's triangles split the faces by
    stats = s.stats
    assert set(stats) == set(out)
    for key in ("mesh", "diagonals", "strip"):
        assert stats[key] == out[key], key
    assert set(stats["time_ms"]) == set(out["time_ms"])


def test_levels_equal_subdiv_json():
    cage = MODELS / "cage_pentagonal_prism.obj"  # a non-quad cage: level 0 has no strip
    out = cli_json("subdiv", cage, "--levels", 3, "--fine", "all", "--json")
    rows = {(r["level"], r.get("strategy")): r for r in out["levels"]}
    vertices, faces = hamstrip.read_mesh(cage)
    seen = 0
    for level in hamstrip.levels(vertices, faces, levels=3, fine="all"):
        if level.level == 0:
            assert level.strips == {} and level.stats == {}
            assert rows[(0, None)]["strips"] == 0
            continue
        assert list(level.strips) == list(hamstrip.fine_strategies)
        for name, row in level.stats.items():
            want = dict(rows[(level.level, name)])
            assert set(row["time_ms"]) == set(want.pop("time_ms"))
            row.pop("time_ms")
            assert row == want
            seen += 1
    assert seen == 3 * len(hamstrip.fine_strategies)


def test_level_strips_equal_subdiv_files(tmp_path):
    run_cli("subdiv", MODELS / "cage_cube.obj", "--levels", 2, "--fine", "hier", "-o", tmp_path)
    vertices, faces = hamstrip.read_mesh(MODELS / "cage_cube.obj")
    for level in hamstrip.levels(vertices, faces, levels=2):
        f = read_strip_file(tmp_path / f"level-{level.level}.strip")
        s = level.strips["hier"]
        for key in ("generalized", "swaps", "gl"):
            np.testing.assert_array_equal(getattr(s, key), f[key])
        lv, lf = hamstrip.read_mesh(tmp_path / f"level-{level.level}.obj")
        np.testing.assert_array_equal(level.quads, lf)
        np.testing.assert_allclose(level.vertices, lv, rtol=1e-6)  # the OBJ holds floats
        check_bits(level.quads, s)
        assert hamstrip.verify(level.quads, s) == ""


@pytest.mark.parametrize("shared", [False, True])
def test_write_gltf_equals_cli_bytes(tmp_path, shared):
    cage = MODELS / "cage_cube.obj"
    flags = ["--shared-vertices"] if shared else []
    run_cli("subdiv", cage, "--levels", 3, "--fine", "hier", "--gltf", tmp_path / "cli.glb", *flags)
    vertices, faces = hamstrip.read_mesh(cage)
    levels = list(hamstrip.levels(vertices, faces, levels=3, fine="hier", limit=True))
    hamstrip.write_gltf(levels, tmp_path / "py.glb", shared_vertices=shared,
                        extras={"input": cage.name, "fine": "hier", "cache_size": 16})
    assert (tmp_path / "py.glb").read_bytes() == (tmp_path / "cli.glb").read_bytes()
