#!/bin/sh
# The README's first command: install, build, and run the main job on a bundled model: the
# OpenSubdiv pipeline on the bundled cube cage, levels 0-5, one Hamiltonian strip per level for
# the paper's two inheritance rules and for hier, compared per level (docs/subdivision.md),
# then the finest hier strip checked by `hamstrip verify`.
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
sh "$here/scripts/build.sh" "$here/build"
out=$here/build/demo-subdiv
"$here/build/tools/hamstrip" subdiv "$here/models/cage_cube.obj" --levels 5 \
  --fine parallel,orthogonal,hier -o "$out"
"$here/build/tools/hamstrip" verify "$out/level-5.obj" "$out/level-5.hier.strip"
