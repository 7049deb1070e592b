#!/usr/bin/env python3
"""ACMR against FIFO cache size for every strip strategy and Catmull-Clark level over a folder of meshes.

    python3 tools/python/examples/strategy_study.py ../shared/models/closed_quad --levels 2

Each mesh is refined with hamstrip.levels(); on every level each fine strategy (the strip carried
down from the coarser level: parallel, orthogonal, hier, fresh, native) and each core strategy
(a fresh split of that level: random, valence, spiral, bands, cache, short) gives one strip, whose
average cache miss ratio is simulated for every K. The last table is the mean over the meshes.
"""
import argparse
import collections
import pathlib
import sys
import time

import hamstrip


def study(path, levels, ks, cache_size):
    """Rows (mesh, level, faces, strategy, [ACMR per K]) of one mesh."""
    vertices, faces = hamstrip.read_mesh(path)
    for level in hamstrip.levels(vertices, faces, levels=levels, fine="all", cache_size=cache_size):
        if not level.strips:
            continue  # a non-quad cage's level 0
        strips = dict(level.strips)
        for name in hamstrip.strategies:
            if name != "default":  # default is bands
                strips[name] = hamstrip.strip(level.quads, strategy=name, cache_size=cache_size,
                                              num_vertices=len(level.vertices))
        for name, s in strips.items():
            yield path.stem, level.level, len(level.quads), name, [s.acmr(k) for k in ks]


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("inputs", nargs="+", type=pathlib.Path, help="mesh files or folders of them")
    p.add_argument("--levels", type=int, default=2, help="Catmull-Clark levels after the cage (default 2)")
    p.add_argument("--k", type=int, nargs="+", default=[8, 16, 32, 64], help="FIFO sizes (default 8 16 32 64)")
    p.add_argument("--cache-size", type=int, default=16, help="the FIFO that cache, fresh and hier aim at")
    a = p.parse_args()
    files = [f for i in a.inputs for f in (sorted(i.iterdir()) if i.is_dir() else [i]) if f.is_file()]
    start = time.perf_counter()
    head = f"{'mesh':<28} {'level':>5} {'faces':>7} {'strategy':<10}" + "".join(f" {'K=' + str(k):>7}" for k in a.k)
    print(head)
    means = collections.defaultdict(list)
    for path in files:
        try:
            for mesh, level, nf, name, acmr in study(path, a.levels, a.k, a.cache_size):
                print(f"{mesh[:28]:<28} {level:>5} {nf:>7} {name:<10}" + "".join(f" {x:>7.3f}" for x in acmr))
                means[level, name].append(acmr)
        except ValueError as e:  # a mesh hamstrip refuses: say why and go on
            print(f"{path.name}: skipped: {e}", file=sys.stderr)
    print(f"\nmean over {len(files)} meshes\n{'level':>5} {'strategy':<10}" + "".join(f" {'K=' + str(k):>7}" for k in a.k))
    for (level, name), rows in sorted(means.items()):
        print(f"{level:>5} {name:<10}" + "".join(f" {sum(c) / len(c):>7.3f}" for c in zip(*rows)))
    print(f"\n{len(files)} meshes, levels 0-{a.levels}, {time.perf_counter() - start:.1f} s", file=sys.stderr)


if __name__ == "__main__":
    main()
