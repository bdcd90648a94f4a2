"""Builds the Python package with the project's own CMake (target _jetridge).

    pip install --no-build-isolation .

Environment: JETRIDGE_CMAKE_ARGS (extra arguments to the configure step), JETRIDGE_BUILD_JOBS
(parallel jobs, default all cores), JETRIDGE_PIP_BUILD_DIR (CMake's build directory, default
build-pip/ in the source tree). ccache is used when installed.
"""
import os
import re
import shutil
import subprocess
import sysconfig
import sys
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = Path(__file__).resolve().parent
VERSION = re.search(r"project\(jetridge VERSION ([0-9.]+)", (ROOT / "CMakeLists.txt").read_text()).group(1)


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        # One level below the source tree, as scripts/build.sh's build/: compile commands are then
        # the same relative to ccache's base directory, so the objects build/ compiled are reused.
        build = Path(os.environ.get("JETRIDGE_PIP_BUILD_DIR", ROOT / "build-pip"))
        build.mkdir(parents=True, exist_ok=True)
        args = [
            "-DCMAKE_BUILD_TYPE=Release",
            "-DJETRIDGE_BUILD_TESTS=OFF",
            "-DJETRIDGE_BUILD_BENCH=OFF",
            "-DJETRIDGE_BUILD_PYTHON=ON",
            f"-DPython_EXECUTABLE={sys.executable}",
        ]
        env = dict(os.environ)
        if shutil.which("ninja"):
            args += ["-G", "Ninja"]
        if shutil.which("ccache"):
            # The same base directory as scripts/build.sh: objects are shared with build/.
            args.append("-DCMAKE_CXX_COMPILER_LAUNCHER=ccache")
            env.setdefault("CCACHE_BASEDIR", str(ROOT))
            env.setdefault("CCACHE_NOHASHDIR", "1")
        args += os.environ.get("JETRIDGE_CMAKE_ARGS", "").split()
        subprocess.run(["cmake", "-S", str(ROOT), "-B", str(build)] + args, check=True, env=env)
        jobs = os.environ.get("JETRIDGE_BUILD_JOBS", str(os.cpu_count() or 1))
        subprocess.run(["cmake", "--build", str(build), "--target", "_jetridge", "--parallel", jobs], check=True, env=env)
        suffix = sysconfig.get_config_var("EXT_SUFFIX")
        built = list((build / "python" / "jetridge").glob("_jetridge" + suffix))
        if len(built) != 1:
            raise RuntimeError(f"expected one _jetridge*.so in {build}/python/jetridge, found {built}")
        target = Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(built[0], target)


setup(
    version=VERSION,
    packages=["jetridge"],
    package_dir={"": "python"},
    package_data={"jetridge": ["*.pyi", "py.typed"]},
    ext_modules=[Extension("jetridge._jetridge", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    # setuptools' own build directory, away from CMake's build/ tree.
    options={"build": {"build_base": "build/setuptools"}, "egg_info": {"egg_base": "build"}},
    zip_safe=False,
)
