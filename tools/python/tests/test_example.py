"""tools/python/examples/strategy_study.py runs on two meshes and prints every strategy and level."""
import subprocess
import sys

import hamstrip
from conftest import MODELS, SOURCE


def test_strategy_study_on_two_meshes():
    script = SOURCE / "tools" / "python" / "examples" / "strategy_study.py"
    p = subprocess.run([sys.executable, script, MODELS / "genus3.obj", MODELS / "cage_pentagonal_prism.obj",
                        "--levels", "1", "--k", "8", "16", "64"], capture_output=True, text=True, check=True)
    lines = p.stdout.splitlines()
    assert lines[0].split() == ["mesh", "level", "faces", "strategy", "K=8", "K=16", "K=64"]
    names = set(hamstrip.fine_strategies) | set(hamstrip.strategies) - {"default"}
    rows = [l.split() for l in lines[1:] if l and l.split()[0] in ("genus3", "cage_pentagonal_prism")]
    want = {("genus3", "0"), ("genus3", "1"), ("cage_pentagonal_prism", "1")}  # the prism's level 0 is no quad mesh
    assert {(r[0], r[1]) for r in rows} == want
    for mesh, level in want:
        got = {r[3] for r in rows if (r[0], r[1]) == (mesh, level)}
        assert got == names, (mesh, level)
    for r in rows:
        acmr = [float(x) for x in r[4:]]
        assert len(acmr) == 3 and acmr[0] >= acmr[1] >= acmr[2] > 0.4
    assert "mean over 2 meshes" in p.stdout
