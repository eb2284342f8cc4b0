"""Shared fixtures. CTest sets PYTHONPATH to <build>/python; run by hand, the tests fall back on
<repo>/build-*/python or <repo>/build/python when seaforce is not importable."""

import glob
import os
import sys

import pytest

SOURCE_DIR = os.environ.get(
    "SEAFORCE_SOURCE_DIR", os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))

try:
    import seaforce  # noqa: F401
except ImportError:
    for candidate in [os.path.join(SOURCE_DIR, "build", "python")] + sorted(
            glob.glob(os.path.join(SOURCE_DIR, "build-*", "python"))):
        if os.path.isdir(os.path.join(candidate, "seaforce")):
            sys.path.insert(0, candidate)
            break
    import seaforce  # noqa: F401


@pytest.fixture
def source_dir():
    return SOURCE_DIR


@pytest.fixture
def config_path():
    """The path of a shipped scenario file."""
    return lambda name: os.path.join(SOURCE_DIR, "configs", name)


@pytest.fixture
def short_scenario():
    """The default scenario (ILA, 4 Hz sine, wood frame held then released) cut to 0.5 s."""
    s = seaforce.Scenario()
    s.update({"sim.duration": 0.5, "human.release_time": 0.25})
    return s
