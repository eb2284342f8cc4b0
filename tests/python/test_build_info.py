"""seaforce.__version__ and seaforce.build_info(): the same build as `seaforce --version`."""

import os
import re
import subprocess

import pytest

import seaforce

BUILD_DIR = os.environ.get("SEAFORCE_BUILD_DIR")


def test_build_info_names_version_revision_compiler_and_library():
    info = seaforce.build_info()
    assert set(info) == {"version", "revision", "compiler", "standard_library"}
    assert info["version"] == seaforce.__version__
    assert re.fullmatch(r"\d+\.\d+\.\d+", seaforce.__version__)
    assert info["revision"] == "unknown" or re.fullmatch(
        r"([\w./-]+-g)?[0-9a-f]{4,40}(-dirty)?", info["revision"])
    assert info["standard_library"] in {"libstdc++", "libc++"}


@pytest.mark.skipif(not BUILD_DIR, reason="needs SEAFORCE_BUILD_DIR (set by CTest)")
def test_build_info_matches_the_command_line_tool():
    cli = os.path.join(BUILD_DIR, "apps", "seaforce", "seaforce")
    if not os.path.exists(cli):
        pytest.skip("the seaforce command was not built")
    line = subprocess.run([cli, "--version"], check=True, capture_output=True, text=True).stdout
    info = seaforce.build_info()
    assert line == "seaforce {version} ({revision}, {compiler}, {standard_library})\n".format(**info)
