"""seaforce.sweep(): the same runs as the CLI's `seaforce sweep`, column for column and run for
run, locally and on a dask cluster in chunks; statistics equal to sweep.json's."""

import json
import os
import subprocess

import numpy as np
import pytest

import seaforce

BUILD_DIR = os.environ.get("SEAFORCE_BUILD_DIR", "")
CLI = os.path.join(BUILD_DIR, "apps", "seaforce", "seaforce")

SHORT = {"sim.duration": 0.5, "human.release_time": 0.25, "reference.frequency": 20}
OPTIONS = dict(controllers=["ila", "ilar"], grid={"human.stiffness": "50:500:2"}, monte_carlo=4,
               perturb={"plant.spring_stiffness": "5%", "plant.motor_inertia": 10}, seed=4,
               overrides=SHORT)


def same(a, b):
    a, b = np.asarray(a), np.asarray(b)
    if a.dtype.kind == "f" or b.dtype.kind == "f":
        return a.shape == b.shape and np.array_equal(a.astype(float), b.astype(float),
                                                      equal_nan=True)
    return a.tolist() == b.tolist()


def cli_sweep(tmp_path, config):
    out = tmp_path / "cli"
    args = [CLI, "sweep", "-q", "--config", config, "--out", str(out), "--controller", "ila,ilar",
            "--param", "human.stiffness=50:500:2", "--monte-carlo", "4", "--perturb",
            "plant.spring_stiffness=5%", "--perturb", "plant.motor_inertia=10%", "--seed", "4"]
    for key, value in SHORT.items():
        args += ["--set", f"{key}={value}"]
    subprocess.run(args, check=True, capture_output=True)
    return out


@pytest.fixture(scope="module")
def local(tmp_path_factory):
    return seaforce.sweep(os.path.join(os.environ.get("SEAFORCE_SOURCE_DIR", "."), "configs",
                                       "sine_hold_release.yaml"), **OPTIONS)


@pytest.mark.skipif(not os.path.isfile(CLI), reason="needs the seaforce CLI (SEAFORCE_BUILD_DIR)")
def test_equals_the_cli_run_for_run(tmp_path, config_path, local):
    out = cli_sweep(tmp_path, config_path("sine_hold_release.yaml"))
    table = seaforce.load_sweep(out)
    assert local.columns == table.columns
    assert local.rows == table.rows == 16  # 2 controllers x 2 points x 4 samples
    for name in table.columns:
        assert same(local[name], table[name]), name
    with open(out / "sweep.json") as f:
        expected = json.load(f)["statistics"]
    assert len(local.statistics) == len(expected) == 4
    for got, want in zip(local.statistics, expected):
        assert got["controller"] == want["controller"]
        assert got["parameters"] == want["parameters"]
        assert (got["runs"], got["diverged"]) == (want["runs"], want["diverged"])
        for metric, s in want["metrics"].items():
            for key in ("mean", "std", "worst"):
                value = s[key]
                value = float(value) if isinstance(value, str) else value
                assert same(got["metrics"][metric][key], value), (metric, key)


def test_paired_samples_and_a_perturbed_plant(local):
    # Sample k perturbs the plant the same way for every controller and grid point, within +-5 %.
    k = local["plant.spring_stiffness"]
    assert np.all(k[:4] == k[4:8]) and np.all(k[:4] == k[8:12])
    assert np.all(np.abs(k / 1.04 - 1.0) <= 0.05)
    assert len(set(k[:4].tolist())) == 4
    assert local["sample"].tolist() == [0, 1, 2, 3] * 4
    assert not local["diverged"].any()
    assert np.all(np.isfinite(local["whole_run.rms"]))


def test_dask_cluster_equals_local(local):
    distributed = pytest.importorskip("distributed")
    with distributed.LocalCluster(n_workers=1, threads_per_worker=2, processes=False,
                                  dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        config = os.path.join(os.environ.get("SEAFORCE_SOURCE_DIR", "."), "configs",
                              "sine_hold_release.yaml")
        remote = seaforce.sweep(config, client=client, chunk_runs=3, **OPTIONS)  # 6 chunks
    assert remote.columns == local.columns
    for name in local.columns:
        assert same(remote[name], local[name]), name
    assert remote.statistics == local.statistics
    assert remote.fingerprint == local.fingerprint


def test_a_scenario_object_and_a_grid_tuple():
    s = seaforce.Scenario()
    s.update(SHORT)
    r = seaforce.sweep(s, controllers="stw,ila", grid={"human.damping": (1, 4, 2)})
    assert r.controllers == ["stw", "ila"]
    assert r["human.damping"].tolist() == [1.0, 4.0, 1.0, 4.0]
    assert len(r.statistics) == 4 and all(g["runs"] == 1 for g in r.statistics)
    assert not r.monte_carlo


def test_bad_options_raise_config_error_before_running():
    with pytest.raises(seaforce.ConfigError, match="needs at least one --perturb"):
        seaforce.sweep(seaforce.Scenario(), monte_carlo=3)
    with pytest.raises(seaforce.ConfigError, match="human.stifness"):
        seaforce.sweep(seaforce.Scenario(), grid={"human.stifness": "1:2:2"})
    with pytest.raises(TypeError):
        seaforce.sweep(42)
    # A chunk size without a cluster would do nothing.
    with pytest.raises(ValueError, match="chunk_runs = 3: only for a run on a dask client"):
        seaforce.sweep(seaforce.Scenario(), chunk_runs=3)
