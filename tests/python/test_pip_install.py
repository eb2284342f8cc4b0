"""`pip install .` from a fresh copy of the source tree, offline, with Debian's toolchain:

    python3 -m venv --system-site-packages V
    V/bin/pip install --no-index --no-build-isolation .

gives a package that imports and simulates from any directory. The copy is made under the CTest
build tree, one level above its CMake build directory (like scripts/build.sh's build/), so that
ccache (base_dir) serves the compilations a normal build already made."""

import importlib.util
import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

import pytest

SOURCE_DIR = Path(os.environ.get("SEAFORCE_SOURCE_DIR", Path(__file__).resolve().parents[2]))
BUILD_DIR = os.environ.get("SEAFORCE_BUILD_DIR")


def copy_source(destination: Path) -> None:
    """The files of a clone: no build trees, outputs, caches or git metadata."""
    def ignore(directory, names):
        top = Path(directory) == SOURCE_DIR
        return [n for n in names
                if n == "__pycache__" or n.endswith(".egg-info")
                or (top and (n.startswith("build") or n in (".git", "out")))]
    shutil.copytree(SOURCE_DIR, destination, ignore=ignore)


@pytest.mark.skipif(importlib.util.find_spec("ensurepip") is None,
                    reason="python3 -m venv needs ensurepip: apt-get install python3-venv")
def test_pip_install_builds_the_extension_and_imports_from_anywhere(tmp_path):
    work = Path(BUILD_DIR) / "pip-install" if BUILD_DIR else tmp_path / "pip-install"
    shutil.rmtree(work, ignore_errors=True)
    source = work / "seaforce"
    copy_source(source)
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "SEAFORCE_PIP_BUILD_DIR")}
    env["PIP_DISABLE_PIP_VERSION_CHECK"] = "1"

    venv = work / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--system-site-packages", str(venv)],
                   check=True, env=env)
    started = time.monotonic()
    install = subprocess.run(
        [str(venv / "bin" / "pip"), "install", "--no-index", "--no-build-isolation", "-v", "."],
        cwd=source, env=env, capture_output=True, text=True, timeout=1200)
    seconds = time.monotonic() - started
    assert install.returncode == 0, install.stdout[-4000:] + install.stderr[-4000:]
    print(f"pip install took {seconds:.1f} s")  # shown by ctest -V or pytest -s

    # Only the extension and what it links were built: no CLI, runner, benchmarks or tests.
    cmake_dir = source / "build-pip"
    assert (cmake_dir / "CMakeCache.txt").is_file()
    for unwanted in ("apps", "bench", "examples", "tests", "src/rt"):
        assert not (cmake_dir / unwanted).exists(), unwanted

    script = (
        "import importlib.metadata, seaforce, seaforce.plot\n"
        "print(seaforce.__file__)\n"
        "print(seaforce.__version__, importlib.metadata.version('seaforce'))\n"
        "r = seaforce.simulate({'sim.duration': 0.1, 'human.schedule': 'held'})\n"
        "print(r.rows, r.metrics.error.rms < 0.05, callable(seaforce.load_sweep))\n"
    )
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    out = subprocess.run([str(venv / "bin" / "python"), "-c", script], cwd=elsewhere, env=env,
                         check=True, capture_output=True, text=True).stdout.split()
    site = venv / "lib" / f"python{sys.version_info.major}.{sys.version_info.minor}" / "site-packages"
    assert out[0] == str(site / "seaforce" / "__init__.py")
    assert out[1] == out[2]  # the extension's version is the distribution's
    assert out[3:] == ["300", "True", "True"]
