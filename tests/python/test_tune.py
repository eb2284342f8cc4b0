"""seaforce.tune(): the CLI's `seaforce tune` from Python. The tuned gains beat the start on
held-out samples, the evaluations are the CLI's candidate for candidate, a dask cluster gives the
local result, and a search with no feasible candidate gives no scenario to use."""

import json
import os
import pickle
import subprocess

import numpy as np
import pytest

import seaforce

BUILD_DIR = os.environ.get("SEAFORCE_BUILD_DIR", "")
CLI = os.path.join(BUILD_DIR, "apps", "seaforce", "seaforce")

# ILA holding a hand for 0.5 s on a 10 Hz reference (tests/tune/tuner_test.cpp's problem).
SHORT = {"sim.duration": 0.5, "human.schedule": "held", "reference.frequency": 10}
PERTURB = {"human.stiffness": "50%", "human.inertia": "50%", "plant.torque_constant": "5%"}
OPTIONS = dict(params={"controller.boundary_layer": (5, 40),
                       "controller.switching_gain": (0.3, 0.8)},
               monte_carlo=4, perturb=PERTURB, seed=3, budget=18, overrides=SHORT)


def same(a, b):
    return np.array_equal(np.asarray(a, dtype=float), np.asarray(b, dtype=float), equal_nan=True)


@pytest.fixture(scope="module")
def local():
    return seaforce.tune(seaforce.Scenario(), "ila", **OPTIONS)


def test_tuned_beats_the_start_on_held_out_samples(local):
    assert local.parameters == ["controller.boundary_layer", "controller.switching_gain"]
    assert local.values.shape == (18, 2) and local.population == 6
    assert local.start == {"controller.boundary_layer": 20.0, "controller.switching_gain": 0.5}
    assert local.values[0].tolist() == [20.0, 0.5]
    assert local.held_out_seed == 4
    assert local.held_out_start.feasible and local.held_out_tuned.feasible
    # A thinner layer and a stronger switching gain track better (alpha = g k/Jm / Phi): by far
    # more than the spread of the samples.
    assert local.held_out_tuned.objective < 0.8 * local.held_out_start.objective
    assert np.all(np.diff(local.best_so_far) <= 0)
    best = local.best
    assert local.objective[best] == np.nanmin(np.where(local.feasible, local.objective, np.nan))
    assert local.tuned == dict(zip(local.parameters, local.values[best].tolist()))
    # The tuned scenario is the start with the tuned values, ready to simulate.
    s = local.scenario
    assert s.controller.kind == "ila"
    assert s.controller.boundary_layer == local.tuned["controller.boundary_layer"]
    assert s.sim.duration == 0.5
    assert local.failure == ""
    # and it tracks better than the start on the nominal plant and person too.
    start = s.copy()
    start.update(local.start)
    assert seaforce.simulate(s).metrics.error.rms < 0.8 * seaforce.simulate(start).metrics.error.rms


@pytest.mark.skipif(not os.path.isfile(CLI), reason="needs the seaforce CLI (SEAFORCE_BUILD_DIR)")
def test_equals_the_cli_candidate_for_candidate(tmp_path, local):
    out = tmp_path / "cli"
    args = [CLI, "tune", "-q", "--out", str(out), "--controller", "ila",
            "--param", "controller.boundary_layer=5:40", "--param",
            "controller.switching_gain=0.3:0.8", "--monte-carlo", "4", "--seed", "3",
            "--budget", "18"]
    for key, value in PERTURB.items():
        args += ["--perturb", f"{key}={value}"]
    for key, value in SHORT.items():
        args += ["--set", f"{key}={value}"]
    subprocess.run(args, check=True, capture_output=True)
    with open(out / "tune.json") as f:
        cli = json.load(f)
    assert len(cli["evaluations"]) == local.evaluations
    for i, e in enumerate(cli["evaluations"]):
        assert [e["parameters"][k] for k in local.parameters] == local.values[i].tolist(), i
        assert same(e["objective"] if e["objective"] is not None else np.nan, local.objective[i])
        assert e["feasible"] == local.feasible[i]
    assert cli["best"] == local.best
    assert cli["held_out"]["tuned"]["objective"] == local.held_out_tuned.objective
    assert cli["held_out"]["start"]["objective"] == local.held_out_start.objective
    assert seaforce.load_config(str(out / "tuned.yaml")) == local.scenario


# None: the default split (here a whole candidate per task); 1: a task per sample; 3: uneven.
@pytest.mark.parametrize("chunk_samples", [None, 1, 3])
def test_dask_cluster_equals_local(local, chunk_samples):
    distributed = pytest.importorskip("distributed")
    with distributed.LocalCluster(n_workers=1, threads_per_worker=2, processes=False,
                                  dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        remote = seaforce.tune(seaforce.Scenario(), "ila", client=client,
                               chunk_samples=chunk_samples, **OPTIONS)
    for name in ("values", "objective", "feasible", "simulated", "samples", "diverged",
                 "limit_violation", "best_so_far", "sample_values"):
        assert same(getattr(remote, name), getattr(local, name)), name
    assert remote.reason == local.reason
    assert remote.best == local.best
    assert same(remote.held_out_start.sample_values, local.held_out_start.sample_values)
    assert same(remote.held_out_tuned.sample_values, local.held_out_tuned.sample_values)
    assert remote.held_out_tuned.objective == local.held_out_tuned.objective
    assert remote.scenario == local.scenario


def test_worker_processes_equal_local():
    # Workers in other processes: the options go out and the candidates come back pickled.
    distributed = pytest.importorskip("distributed")
    options = dict(OPTIONS, params={"controller.boundary_layer": (5, 40)}, budget=12)
    local = seaforce.tune(seaforce.Scenario(), "ila", **options)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        remote = seaforce.tune(seaforce.Scenario(), "ila", client=client, chunk_samples=2,
                               **options)
    assert same(remote.values, local.values)
    assert same(remote.sample_values, local.sample_values)
    assert remote.held_out_tuned.objective == local.held_out_tuned.objective


def test_a_candidate_pickles_as_a_worker_sends_it(local):
    c = pickle.loads(pickle.dumps(local.held_out_tuned))
    assert same(c.values, local.held_out_tuned.values)
    assert same(c.sample_values, local.held_out_tuned.sample_values)
    assert (c.feasible, c.objective, c.samples) == (True, local.held_out_tuned.objective, 4)


def test_split_samples_combine_to_the_candidate_and_pickle(local):
    # One candidate's samples in two pieces, one of them sent through pickle as a worker would.
    tuner = seaforce._seaforce.Tuner(
        seaforce.Scenario().to_yaml(), controller="ila",
        overrides=[f"{k}={v}" for k, v in SHORT.items()],
        parameters=["controller.boundary_layer=5:40"], monte_carlo=4,
        perturbations=[f"{k}={v}" for k, v in PERTURB.items()], seed=3, budget=12, threads=1)
    whole = tuner.evaluate([20.0], 3)
    assert tuner.rejection([20.0], 3) is None
    pieces = tuner.simulate_samples([20.0], 3, 0, 3) + tuner.simulate_samples([20.0], 3, 3, 1)
    pieces = pickle.loads(pickle.dumps(pieces))
    combined = tuner.combine([20.0], pieces)
    assert same(combined.sample_values, whole.sample_values)
    assert combined.objective == whole.objective and combined.feasible == whole.feasible
    assert [p.value for p in pieces] == whole.sample_values.tolist()
    with pytest.raises(seaforce.ConfigError):
        tuner.combine([20.0], pieces[:3])
    with pytest.raises(seaforce.ConfigError):
        tuner.simulate_samples([20.0], 3, 2, 3)


def test_no_feasible_candidate_gives_no_scenario():
    r = seaforce.tune(seaforce.Scenario(), "ila", params={"controller.boundary_layer": (5, 40)},
                      limits=["effort.rms<=1e-9"], budget=12, overrides=SHORT)
    assert r.best is None and r.tuned is None and r.scenario is None
    assert not r.feasible.any() and 0 < r.evaluations <= 12
    assert r.failure.startswith(f"no feasible candidate in {r.evaluations} (the start: limit")
    assert "limit effort.rms<=1e-9 broken" in r.reason[0]


def test_bad_options_raise_config_error_before_running():
    with pytest.raises(seaforce.ConfigError, match="did you mean 'controller.boundary_layer'"):
        seaforce.tune(seaforce.Scenario(), "ila", params={"controller.boundary_layr": (5, 40)})
    with pytest.raises(seaforce.ConfigError, match="--budget 11 is out of range: allowed 12"):
        seaforce.tune(seaforce.Scenario(), "ila", params={"controller.boundary_layer": (5, 40)},
                      budget=11)
    with pytest.raises(seaforce.ConfigError, match="--statistic"):
        seaforce.tune(seaforce.Scenario(), "ila", params={"controller.boundary_layer": (5, 40)},
                      statistic="median")
    with pytest.raises(TypeError):
        seaforce.tune(seaforce.Scenario(), "ila")
    with pytest.raises(ValueError, match="chunk_samples = 2: only for a run on a dask client"):
        seaforce.tune(seaforce.Scenario(), "ila", params={"controller.boundary_layer": (5, 40)},
                      chunk_samples=2)
