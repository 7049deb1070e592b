"""cmake --install puts an importable package into the prefix's site directory."""
import os
import subprocess
import sys


def test_install_into_a_scratch_prefix(tmp_path):
    cmake, build, site = os.environ["HAMSTRIP_INSTALL_CHECK"].split("|")
    subprocess.run([cmake, "--install", build, "--prefix", tmp_path, "--component", "python"], check=True,
                   capture_output=True)
    env = dict(os.environ, PYTHONPATH=str(tmp_path / site))
    code = "import hamstrip, numpy; print(hamstrip.__file__); print(len(hamstrip.strip(numpy.array(" \
           "[[0,1,2,3],[4,7,6,5],[0,4,5,1],[1,5,6,2],[2,6,7,3],[3,7,4,0]])).triangles))"
    out = subprocess.run([sys.executable, "-c", code], env=env, cwd=tmp_path, check=True, capture_output=True,
                         text=True).stdout.split()
    assert out == [str(tmp_path / site / "hamstrip" / "__init__.py"), "12"]
