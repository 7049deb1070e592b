#!/bin/sh
# The README's first command: install, build, and run the main job on a bundled model.
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
sh "$here/scripts/build.sh" "$here/build"
"$here/build/tools/hamstrip" strip "$here/models/genus3.obj" -o "$here/build/genus3.strip.obj" \
  --strip "$here/build/genus3.strip"
"$here/build/tools/hamstrip" verify "$here/models/genus3.obj" "$here/build/genus3.strip"
