"""Every strategy works on generated meshes, in every input form, and the levels carry them down."""
import numpy as np
import pytest

import hamstrip
from conftest import MODELS, check_bits, torus

GENERATED = {
    "torus 8x12 (2-colourable)": torus(8, 12),
    "torus 7x9 (not 2-colourable)": torus(7, 9),
    "torus 3x3": torus(3, 3),
    "klein 6x10 (non-orientable)": torus(6, 10, klein=True),
    "klein 5x7": torus(5, 7, klein=True),
}


@pytest.mark.parametrize("strategy", hamstrip.strategies)
@pytest.mark.parametrize("name", GENERATED)
def test_every_strategy_gives_one_valid_strip(name, strategy):
    vertices, faces = GENERATED[name]
    for k in (8, 16, 64):
        s = hamstrip.strip(faces, strategy=strategy, cache_size=k)
        assert hamstrip.verify(faces, s) == ""
        assert s.closed and len(s) == 2 * len(faces) and s.triangles.shape == (2 * len(faces), 3)
        assert s.generalized.shape == (len(s) + 2,) and s.swaps.shape == (len(s) - 1,)
        assert s.swaps.dtype == np.bool_ and s.triangles.dtype == np.uint32
        assert np.array_equal(np.sort(s.triangle_ids), np.arange(len(s)))
        check_bits(faces, s)
        assert s.acmr(k) == hamstrip.fifo_acmr(s.triangles, k) == hamstrip.fifo_acmr(s.triangles.ravel(), k)
        assert s.stats["strip"]["acmr"]["16"] == s.acmr(16)
        assert s.stats["strip"]["strategy"] == s.strategy == (
            "bands" if strategy == "default" else strategy)
        assert s.stats["mesh"]["faces"] == len(faces)


def test_input_forms_agree():
    _, faces = torus(6, 10)
    want = hamstrip.strip(faces, strategy="random", seed=7)
    forms = [faces.astype(np.int64), faces.astype(np.int32), faces.tolist(), np.asfortranarray(faces),
             (np.full(len(faces), 4), faces.ravel()), (np.full(len(faces), 4, np.uint32), faces.ravel())]
    for form in forms:
        s = hamstrip.strip(form, strategy="random", seed=7)
        np.testing.assert_array_equal(s.triangles, want.triangles)
    other = hamstrip.strip(faces, strategy="random", seed=8)
    assert not np.array_equal(other.bits, want.bits)


def test_options_reach_the_core():
    _, faces = torus(10, 14)
    spiral = hamstrip.strip(faces, strategy="valence")
    given = hamstrip.strip(faces, strategy="valence", traversal="input")
    assert hamstrip.verify(faces, given) == "" and hamstrip.verify(faces, spiral) == ""
    s = hamstrip.strip(faces, num_vertices=200)  # 60 unused vertices
    assert s.num_vertices == 200 and s.stats["mesh"]["vertices"] == 200


def test_verify_refuses_a_changed_strip():
    _, faces = torus(6, 8)
    s = hamstrip.strip(faces)
    assert hamstrip.verify(faces, (s.generalized, s.swaps, s.gl)) == ""
    assert hamstrip.verify(faces, (s.generalized, s.swaps)) == ""
    swaps = s.swaps.copy()
    swaps[5] = not swaps[5]
    assert hamstrip.verify(faces, (s.generalized, swaps)) != ""
    assert "expected" in hamstrip.verify(faces, (s.generalized[:-1], s.swaps[:-1]))


@pytest.mark.parametrize("cage", ["cage_cube.obj", "cage_pentagonal_prism.obj", "genus3.obj"])
def test_levels_every_fine_strategy(cage):
    vertices, faces = hamstrip.read_mesh(MODELS / cage)
    got = list(hamstrip.levels(vertices, faces, levels=2, fine="all", limit=True, verify=True))
    assert [l.level for l in got] == [0, 1, 2]
    for level in got:
        nf = len(level.quads) if level.strips else None
        assert level.vertices.shape[1] == 3 and level.limit_positions.shape == level.vertices.shape
        for name, s in level.strips.items():
            assert hamstrip.verify(level.quads, s) == "" and len(s) == 2 * nf
            assert s.stats["level"] == level.level and s.stats["strategy"] == name == s.strategy
            assert s.acmr(16) == s.stats["acmr"]["16"]
    fine = got[-1]
    assert set(fine.strips) == set(hamstrip.fine_strategies)
    assert len(fine.quads) == 4 * len(got[1].quads)


def test_levels_options():
    vertices, faces = hamstrip.read_mesh(MODELS / "cage_cube.obj")
    assert [list(l.strips) for l in hamstrip.levels(vertices, faces, levels=1, fine="hier,fresh")] == [
        ["hier", "fresh"]] * 2
    assert [list(l.strips) for l in hamstrip.levels(vertices, faces, levels=1, fine=["native"])] == [["native"]] * 2
    got = list(hamstrip.levels(vertices, faces, levels=0))
    assert len(got) == 1 and got[0].limit_positions is None
