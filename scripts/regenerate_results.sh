#!/bin/sh
# Regenerates the published measurements, docs/results.md and docs/scale.md (each with its .json):
# a Release build (scripts/build.sh), then the full `hamstrip bench` and `hamstrip scale`. The
# commands themselves only print their reports; this script is the one place that writes docs/.
# Slow: bench times the 1000 x 1000 torus and cube level 7, scale goes up to 16M faces.
# Usage: scripts/regenerate_results.sh [build-dir]
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$here/build}
sh "$here/scripts/build.sh" "$build"
# From the repository root: scale finds the real models at ../shared/models/closed_quad.
cd "$here"
"$build/tools/hamstrip" bench --out docs/results.md
"$build/tools/hamstrip" scale --out docs/scale.md
