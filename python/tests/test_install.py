"""The README's install command, into a fresh venv that sees Debian's packages, outside the
source tree; then the import works from another directory."""
import os
import subprocess
import sys
from pathlib import Path

import pytest

from conftest import ROOT


@pytest.mark.skipif(not Path("/usr/bin/python3").exists(), reason="Debian's /usr/bin/python3 is needed")
def test_pip_install_into_a_venv(tmp_path):
    venv = tmp_path / "venv"
    subprocess.run(["/usr/bin/python3", "-m", "venv", "--system-site-packages", str(venv)], check=True)
    python = venv / "bin" / "python"
    env = dict(os.environ)
    env.pop("PYTHONPATH", None)
    r = subprocess.run([str(python), "-m", "pip", "install", "--no-build-isolation", "--no-index", "-q", str(ROOT)],
                       capture_output=True, text=True, env=env)
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    r = subprocess.run([str(python), "-c", "import jetridge, numpy as np; print(jetridge.__version__, jetridge.__file__);"
                        "q = jetridge.curvature(np.random.default_rng(1).random((50, 3)));"
                        "print(len(q.k1))"],
                       capture_output=True, text=True, cwd=tmp_path, env=env)
    assert r.returncode == 0, r.stderr
    version, where, count = r.stdout.split()
    assert (ROOT / "CMakeLists.txt").read_text().count(f"VERSION {version} ") == 1
    assert where.startswith(str(venv)) and count == "50"
    stubs = list(venv.glob("lib/python3*/site-packages/jetridge/*.pyi"))
    assert len(stubs) == 2 and list(venv.glob("lib/python3*/site-packages/jetridge/py.typed"))
