"""Shared fixtures: the package from the build tree (or the installed one), the CLI beside it,
and small meshes made by the CLI itself."""
import os
import subprocess
import sys
import tarfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
BUILD = Path(os.environ.get("JETRIDGE_BUILD_DIR", ROOT / "build"))

# The build tree's package unless the tests are asked to use an installed one.
if os.environ.get("JETRIDGE_TEST_INSTALLED") != "1":
    sys.path.insert(0, str(BUILD / "python"))

CLI = Path(os.environ.get("JETRIDGE_CLI", BUILD / "bin" / "jetridge"))
CGAL_DATA = [Path("/usr/share/doc/libcgal-dev/data.tar.gz"), Path("/usr/share/doc/libcgal-demo/data.tar.gz")]


def run_cli(*args):
    """Runs the jetridge command; its stderr on failure."""
    r = subprocess.run([str(CLI), *map(str, args)], capture_output=True, text=True)
    if r.returncode != 0:
        raise AssertionError(f"jetridge {' '.join(map(str, args))} failed ({r.returncode}): {r.stderr}")
    return r


@pytest.fixture(scope="session")
def cli():
    if not CLI.exists():
        pytest.fail(f"the jetridge command is not built: {CLI} (bash scripts/build.sh)")
    return run_cli


@pytest.fixture(scope="session")
def data_dir(tmp_path_factory):
    return tmp_path_factory.mktemp("data")


@pytest.fixture(scope="session")
def bezier_off(cli, data_dir):
    """The thesis's (4,4) Bézier surface as a 51 x 51 grid (2601 vertices), by the CLI."""
    path = data_dir / "bezier.off"
    cli("generate", "bezier", "-n", 50, "-o", path)
    return path


@pytest.fixture(scope="session")
def fandisk_off(data_dir):
    """CGAL's fandisk (Debian: libcgal-demo's data.tar.gz; never copied into the repository)."""
    for tarball in CGAL_DATA:
        if tarball.exists():
            with tarfile.open(tarball) as t:
                member = t.getmember("data/meshes/fandisk.off")
                member.name = "fandisk.off"
                t.extract(member, data_dir)
            return data_dir / "fandisk.off"
    pytest.skip("CGAL's data.tar.gz (libcgal-demo) is not installed")
