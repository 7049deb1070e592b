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

from ._hamstrip import (Level, Levels, Strip, fifo_acmr, fine_strategies, levels, read_mesh, strategies, strip,
                        verify, write_gltf)

__all__ = ["Level", "Levels", "Strip", "fifo_acmr", "fine_strategies", "levels", "read_mesh", "strategies",
           "strip", "verify", "write_gltf"]

Strip.__repr__ = lambda s: f"<hamstrip.Strip {s.strategy}: {len(s)} triangles>"
Level.__repr__ = lambda l: f"<hamstrip.Level {l.level}: {len(l.quads)} faces, strips {', '.join(l.strips)}>"
Level.stats = property(lambda l: {name: s.stats for name, s in l.strips.items()},
                       doc="Per fine strategy, the `hamstrip subdiv --json` row of this level (a new dict).")
