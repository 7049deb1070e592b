"""hamstrip: Hamiltonian triangle strips on quad meshes and their Catmull-Clark levels (docs/python.md).

    import hamstrip
    vertices, faces = hamstrip.read_mesh("models/genus3.obj")
    s = hamstrip.strip(faces, strategy="cache", cache_size=32)
    s.triangles, s.generalized, s.swaps, s.gl    # read-only views of the strip's own memory
    s.acmr(16), s.stats                          # the CLI's `strip --json` statistics
    for level in hamstrip.levels(vertices, faces, levels=3, fine="all"):
        print(level.level, {name: s.acmr(16) for name, s in level.strips.items()})

Bad input raises ValueError with the message the CLI prints after the file name.
"""
import json
import os

from . import _hamstrip
from ._hamstrip import Level, Strip, fifo_acmr, fine_strategies, keep_freed_memory, read_mesh, strategies, strip

__all__ = ["Level", "Strip", "fifo_acmr", "fine_strategies", "keep_freed_memory", "levels", "read_mesh",
           "strategies", "strip", "verify", "write_gltf"]

Strip.__repr__ = lambda s: f"<hamstrip.Strip {s.strategy}: {len(s)} triangles>"
Level.__repr__ = lambda l: f"<hamstrip.Level {l.level}: {len(l.quads[0] if isinstance(l.quads, tuple) else l.quads)} " \
                          f"faces, strips {', '.join(l.strips) or 'none'}>"
Level.stats = property(lambda l: {name: s.stats for name, s in l.strips.items()},
                       doc="Per fine strategy, the `hamstrip subdiv --json` row of this level (a new dict).")


def levels(vertices, faces, levels=4, fine="hier", limit=False, *, cache_size=16, verify=False,
           max_faces=50_000_000, allow_non_manifold=False):
    """The levels 0..levels of a cage, one Level at a time, each with one strip per fine strategy.

    fine: "hier", "hier,fresh", "all" (as `subdiv --fine` takes them) or a list of names. The cage
    and the options are checked at once; a level that fails raises when it is reached."""
    names = fine.split(",") if isinstance(fine, str) else list(fine)
    names = list(fine_strategies) if "all" in names else list(dict.fromkeys(names))
    hierarchy = _hamstrip._levels(vertices, faces, levels, names, limit, cache_size, verify, max_faces,
                                  allow_non_manifold)
    return iter(hierarchy.next, None)


def verify(faces, strip, *, num_vertices=None):
    """'' when strip (a Strip, or a (generalized, swaps[, gl]) tuple of arrays) is a valid single
    cover of the faces' triangulation, else the reason (`hamstrip verify`'s)."""
    if isinstance(strip, Strip):
        return _hamstrip._verify(faces, strip.generalized, strip.swaps, strip.gl, num_vertices or strip.num_vertices)
    if not isinstance(strip, tuple) or len(strip) not in (2, 3):
        raise TypeError("strip must be a hamstrip.Strip or a (generalized, swaps[, gl]) tuple")
    return _hamstrip._verify(faces, strip[0], strip[1], strip[2] if len(strip) == 3 else None, num_vertices)


def write_gltf(levels, path, *, strategy=None, mode="strip", shared_vertices=False, extras=None,
               timings_in_extras=False, pixel_tolerance=1.0, screen_height=1080.0):
    """Writes one strip of each level (coarse to fine) as a glTF LOD chain (.glb), as `subdiv --gltf`
    does, atomically: nothing is left at path on failure. strategy names the strip where levels
    have several; extras go into asset.extras; mode is "strip" (mode 5) or "triangles" (mode 4)."""
    chosen = []
    for level in levels:
        if not isinstance(level, Level):
            raise TypeError("levels must hold hamstrip.Level objects")
        if not level.strips:
            continue  # a non-quad cage's level 0, which `subdiv --gltf` leaves out too
        if strategy is None and len(level.strips) > 1:
            raise ValueError(f"level {level.level} has strips of several strategies: pass strategy=")
        name = strategy or next(iter(level.strips))
        if name not in level.strips:
            raise ValueError(f"level {level.level} has no '{name}' strip")
        chosen.append((level, level.strips[name]))
    if not chosen:
        raise ValueError(f"{os.fspath(path)}: no level with a strip to write")
    if shared_vertices and chosen[-1][0].limit_positions is None:
        raise ValueError("shared_vertices needs limit positions: hamstrip.levels(..., limit=True)")
    _hamstrip._write_gltf(chosen, os.fspath(path), mode, shared_vertices, json.dumps(extras or {}, allow_nan=False),
                          timings_in_extras, pixel_tolerance, screen_height)
