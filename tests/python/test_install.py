"""`cmake --install <build> --component python` gives an importable package, without pip or the
network: installed into a temporary prefix and imported from there by a fresh interpreter."""

import os
import subprocess
import sys

import pytest

BUILD_DIR = os.environ.get("SEAFORCE_BUILD_DIR")
CMAKE = os.environ.get("SEAFORCE_CMAKE", "cmake")


@pytest.mark.skipif(not BUILD_DIR, reason="needs SEAFORCE_BUILD_DIR (set by CTest)")
def test_installed_package_imports_and_simulates_from_the_prefix(tmp_path):
    prefix = tmp_path / "prefix"
    subprocess.run([CMAKE, "--install", BUILD_DIR, "--component", "python", "--prefix",
                    str(prefix)], check=True, capture_output=True, text=True)
    site = subprocess.run(
        [sys.executable, "-c",
         "import sysconfig; print(sysconfig.get_path('platlib', vars={'base': '/P', 'platbase': '/P'}))"],
        check=True, capture_output=True, text=True).stdout.strip()
    relative = site.split("/P/", 1)[1]
    if relative.startswith("local/"):  # Debian's posix_local scheme: <prefix>/lib/python3.X/...
        relative = relative[len("local/"):]
    package_dir = prefix / relative / "seaforce"
    installed = sorted(p.name for p in package_dir.iterdir())
    assert "__init__.py" in installed and "plot.py" in installed and "results.py" in installed
    assert any(name.startswith("_seaforce.") and name.endswith(".so") for name in installed)

    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["PYTHONPATH"] = str(prefix / relative)
    env["MPLBACKEND"] = "Agg"
    script = (
        "import seaforce, seaforce.plot\n"
        "print(seaforce.__file__)\n"
        "r = seaforce.simulate({'sim.duration': 0.1, 'human.schedule': 'held'})\n"
        "print(r.rows)\n"
    )
    out = subprocess.run([sys.executable, "-c", script], cwd=tmp_path, env=env, check=True,
                         capture_output=True, text=True).stdout.split()
    assert out[0] == str(package_dir / "__init__.py")
    assert out[1] == "300"
