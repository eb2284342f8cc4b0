"""The compiled half of the pip build: setuptools' build_ext runs CMake on this source tree.

pyproject.toml declares the package; this file adds the extension `seaforce._seaforce`, which
CMake builds (target seaforce_python, python/CMakeLists.txt) with the interpreter that runs pip.
Only that target and what it links are built: the CLI, the real-time runner, the benchmarks, the
examples and the tests are switched off, and ccache is used when it is on PATH.

The CMake build directory is <source>/build-pip (SEAFORCE_PIP_BUILD_DIR overrides it) and is
kept, so a second `pip install .` only rebuilds what changed. It sits one level below the source
like scripts/build.sh's build/, so that with ccache's base_dir the compilations are the same
commands and hit the cache that build filled. SEAFORCE_CMAKE_ARGS adds configure arguments
(e.g. "-DSEAFORCE_WITH_MUJOCO=OFF"); CMAKE_BUILD_PARALLEL_LEVEL sets the number of jobs.
"""

import os
import re
import shlex
import shutil
import subprocess
import sys
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = Path(__file__).resolve().parent

# Components the Python module does not need.
_CONFIGURE_OPTIONS = [
    "-DCMAKE_BUILD_TYPE=Release",
    "-DSEAFORCE_BUILD_PYTHON=ON",
    "-DSEAFORCE_BUILD_APPS=OFF",
    "-DSEAFORCE_BUILD_RT=OFF",
    "-DSEAFORCE_BUILD_BENCHMARKS=OFF",
    "-DSEAFORCE_BUILD_EXAMPLES=OFF",
    "-DBUILD_TESTING=OFF",
]


def project_version() -> str:
    """project(seaforce VERSION x.y.z) of CMakeLists.txt: the one place the version is declared."""
    text = (ROOT / "CMakeLists.txt").read_text()
    match = re.search(r"project\(\s*seaforce\s+VERSION\s+([0-9][0-9.]*)", text)
    if not match:
        raise RuntimeError(f"{ROOT / 'CMakeLists.txt'}: no 'project(seaforce VERSION x.y.z)'")
    return match.group(1)


class CMakeExtension(Extension):
    """An extension whose sources CMake compiles; setuptools only places the result."""

    def __init__(self, name: str, target: str):
        super().__init__(name, sources=[])
        self.target = target


class CMakeBuild(build_ext):
    def build_extension(self, ext: CMakeExtension) -> None:
        cmake = shutil.which("cmake")
        if cmake is None:
            raise RuntimeError("seaforce: cmake not found on PATH (apt-get install cmake)")
        build_dir = Path(os.environ.get("SEAFORCE_PIP_BUILD_DIR", ROOT / "build-pip")).resolve()
        configure = [cmake, "-S", str(ROOT), "-B", str(build_dir),
                     f"-DPython_EXECUTABLE={sys.executable}", *_CONFIGURE_OPTIONS]
        if shutil.which("ninja") and not (build_dir / "CMakeCache.txt").exists():
            configure += ["-G", "Ninja"]
        if shutil.which("ccache"):
            configure.append("-DCMAKE_CXX_COMPILER_LAUNCHER=ccache")
        configure += shlex.split(os.environ.get("SEAFORCE_CMAKE_ARGS", ""))
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL", str(os.cpu_count() or 1))
        subprocess.run(configure, check=True)
        subprocess.run([cmake, "--build", str(build_dir), "--target", ext.target, "--parallel",
                        jobs], check=True)

        destination = Path(self.get_ext_fullpath(ext.name))
        built = build_dir / "python" / "seaforce" / destination.name
        if not built.is_file():
            found = sorted(p.name for p in built.parent.glob("_seaforce*"))
            raise RuntimeError(f"seaforce: CMake did not produce {built} (found: {found}); is "
                               f"the extension built for another interpreter than {sys.executable}?")
        destination.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(built, destination)


setup(
    version=project_version(),
    ext_modules=[CMakeExtension("seaforce._seaforce", target="seaforce_python")],
    cmdclass={"build_ext": CMakeBuild},
    # setuptools' own staging directory, kept apart from scripts/build.sh's CMake tree build/.
    options={"build": {"build_base": str(Path("build-pip") / "setuptools")}},
)
