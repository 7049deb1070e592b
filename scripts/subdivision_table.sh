#!/bin/sh
# Generates the comparison tables of docs/subdivision.md: `hamstrip subdiv --fine all --json --verify`
# on levels 0-5 of the bundled models, ../shared/models/closed_quad/ and the closed shapes of
# ../shared/models/osd_regression/ (shapes `subdiv` refuses, e.g. with boundaries, are listed
# as skipped). The tables replace the text between the two "generated" markers of the doc.
# Usage: scripts/subdivision_table.sh [hamstrip-binary] [levels] [json-dir]
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
bin=${1:-$here/build/tools/hamstrip}
levels=${2:-5}
out=${3:-$here/build/subdivision-table}
shared=$here/../shared/models
mkdir -p "$out"
rm -f "$out"/*.json "$out"/skipped.txt
for f in "$here"/models/*.obj "$shared"/closed_quad/*.obj "$shared"/osd_regression/*.obj; do
  [ -f "$f" ] || continue
  case $f in
    "$here"/models/*) group=bundled ;;
    */closed_quad/*) group=closed_quad ;;
    *) group=osd_regression ;;
  esac
  name=$group.$(basename "$f" .obj)
  # Klein bottles cannot be wound consistently; OpenSubdiv makes those edges sharp.
  if "$bin" subdiv "$f" --levels "$levels" --fine all --json --verify --allow-non-manifold --max-faces 8000000 \
      >"$out/$name.json" 2>"$out/$name.err"; then
    rm -f "$out/$name.err"
  else
    echo "$name: $(tail -n 1 "$out/$name.err" | sed -e 's/^hamstrip: error: //' -e "s|^$f: ||")" >>"$out/skipped.txt"
    rm -f "$out/$name.json" "$out/$name.err"
  fi
done
python3 "$here/scripts/subdivision_table.py" "$out" "$here/docs/subdivision.md"
