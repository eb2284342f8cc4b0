"""Robust tuning from Python: ``seaforce.tune()`` runs what ``seaforce tune`` runs (the C++
``seaforce::Tuner``: pagmo's CMA-ES over the Monte Carlo samples, checked on held-out ones) and
returns every evaluation as numpy arrays, the held-out outcomes and the tuned scenario.

    r = seaforce.tune("configs/sine_hold_release.yaml", "ila",
                      params={"controller.boundary_layer": (5, 40)},
                      monte_carlo=8, perturb={"human.stiffness": "50%"}, budget=24)
    r.held_out_tuned.objective < r.held_out_start.objective
    seaforce.simulate(r.scenario)

    from dask.distributed import Client
    r = seaforce.tune(..., client=Client("tcp://scheduler:8786"))   # the same result

With ``client=`` the optimiser stays here and each generation's candidates go to the cluster:
``Tuner.run_batched()`` (seaforce/tune/tuner.hpp) asks for them a generation at a time, each
candidate is checked here (``Tuner.rejection()``: invalid values and the analytic limits cost
no simulation), and the samples of the others are split into tasks of ``chunk_samples``
consecutive samples (``Tuner.simulate_samples()``), so a generation of 7 candidates with 16
samples each can keep up to 112 worker threads busy. The pieces are combined here in order
(``Tuner.combine()``); since a sample depends on the candidate's values, the seed and its index
alone, the result equals the local run's.
"""

from __future__ import annotations

import collections.abc
import functools
from typing import Dict, List, Optional, Tuple

import numpy as np

from . import _seaforce
from .sweep_runs import _base, _check_chunk_option, _chunks, _overrides, _perturbations, _text


def _parameters(params) -> Tuple[str, ...]:
    if not isinstance(params, collections.abc.Mapping) or not params:
        raise TypeError("params: expected a dict {key: (lo, hi), (lo, hi, 'log') or 'LO:HI[:log]'}")
    specs = []
    for key, value in params.items():
        if isinstance(value, str):
            specs.append(f"{key}={value}")
        else:
            specs.append(f"{key}=" + ":".join(_text(v) for v in value))
    return tuple(specs)


@functools.lru_cache(maxsize=8)
def _tuner(spec: tuple, threads: int) -> "_seaforce.Tuner":
    (yaml, source, controller, overrides, parameters, monte_carlo, perturbations, distribution,
     seed, held_out_seed, metric, statistic, limits, budget) = spec
    return _seaforce.Tuner(yaml, source, controller, list(overrides), list(parameters), monte_carlo,
                           list(perturbations), distribution, seed, held_out_seed, metric,
                           statistic, list(limits), budget, threads)


def _simulate_samples(spec: tuple, values: List[float], seed: int, first: int,
                      count: int) -> List["_seaforce.TuneSample"]:
    """Samples [first, first + count) of one candidate on one thread: the task a dask worker
    runs."""
    return _tuner(spec, 1).simulate_samples(values, seed, first, count)


def _evaluate_on(client, spec: tuple, tuner, candidates, seed: int, chunk_samples):
    outcomes = [tuner.rejection(values, seed) for values in candidates]
    simulated = [i for i, outcome in enumerate(outcomes) if outcome is None]
    if not simulated:
        return outcomes
    # About two tasks per worker thread over the generation, so that a slow task does not leave
    # the others idle.
    samples = tuner.samples_per_candidate
    chunks = _chunks(samples, client, chunk_samples, name="chunk_samples", tasks_per_thread=2,
                     work=samples * len(simulated))
    tasks = [(i, begin, end - begin) for i in simulated for begin, end in chunks]
    futures = client.map(_simulate_samples, [spec] * len(tasks),
                         [candidates[i] for i, _, _ in tasks], [seed] * len(tasks),
                         [first for _, first, _ in tasks], [count for _, _, count in tasks])
    pieces: Dict[int, list] = {i: [] for i in simulated}
    for (i, _, _), part in zip(tasks, client.gather(futures)):
        pieces[i].extend(part)
    for i in simulated:
        outcomes[i] = tuner.combine(candidates[i], pieces[i])
    return outcomes


class TuneResult:
    """What ``seaforce.tune()`` found.

    parameters: the tuned keys; start and tuned: {key: value} (tuned is None without a feasible
    candidate). Every evaluation, in the order the search asked for them (0 is the start), as
    numpy arrays: values (evaluations x parameters), objective (NaN unless every sample ran),
    feasible, simulated, reason (list of str, empty when feasible), samples, diverged,
    limit_violation, best_so_far, sample_values (evaluations x samples). best: the index of the
    best feasible evaluation or None. held_out_start, held_out_tuned: seaforce.TuneCandidate on
    the held_out_seed's samples (held_out_tuned None without a choice). scenario: the
    unperturbed scenario with the tuned values, for seaforce.simulate() (the CLI's tuned.yaml),
    or None when the choice is not to be used: then failure says why."""

    def __init__(self, tuner, raw: dict):
        self.parameters: List[str] = list(tuner.parameters)
        self.metric: str = tuner.metric
        self.statistic: str = tuner.statistic
        self.higher_is_better: bool = tuner.higher_is_better
        self.seed: int = tuner.seed
        self.start: Dict[str, float] = dict(zip(self.parameters, raw["start"]))
        e = raw["evaluations"]
        self.values: np.ndarray = e["values"]
        self.objective: np.ndarray = e["objective"]
        self.feasible: np.ndarray = e["feasible"]
        self.simulated: np.ndarray = e["simulated"]
        self.reason: List[str] = list(e["reason"])
        self.samples: np.ndarray = e["samples"]
        self.diverged: np.ndarray = e["diverged"]
        self.limit_violation: np.ndarray = e["limit_violation"]
        self.best_so_far: np.ndarray = e["best_so_far"]
        self.sample_values: np.ndarray = e["sample_values"]
        self.best: Optional[int] = raw["best"]
        self.held_out_seed: int = raw["held_out_seed"]
        self.held_out_start: "_seaforce.TuneCandidate" = raw["held_out_start"]
        self.held_out_tuned: Optional["_seaforce.TuneCandidate"] = raw["held_out_tuned"]
        self.population: int = raw["population"]
        self.generations: int = raw["generations"]
        self.tuned: Optional[Dict[str, float]] = None
        self.scenario: Optional["_seaforce.Scenario"] = None
        self.failure: str = ""
        if self.best is None:
            self.failure = (f"no feasible candidate in {len(self.objective)} (the start: "
                            f"{self.reason[0]})")
            return
        self.tuned = dict(zip(self.parameters, self.values[self.best].tolist()))
        if raw["trustworthy"]:
            self.scenario = tuner.scenario_at(self.values[self.best].tolist())
        else:
            self.failure = ("the tuned gains fail on the held-out samples ("
                            f"{self.held_out_tuned.reason})")

    @property
    def evaluations(self) -> int:
        return len(self.objective)

    def __repr__(self) -> str:
        start = self.held_out_start.objective
        tuned = self.held_out_tuned.objective if self.held_out_tuned is not None else float("nan")
        return (f"seaforce.TuneResult({self.evaluations} evaluations, {self.metric} "
                f"{self.statistic} held-out: start {start:.6g}, tuned {tuned:.6g})")


def tune(scenario, controller=None, params=None, monte_carlo=0, perturb=None,
         distribution="uniform", seed=1, metric="whole_run.rms", statistic="mean", limits=None,
         budget=60, held_out_seed=0, client=None, *, overrides=None, threads=2,
         chunk_samples=None) -> TuneResult:
    """Tunes as ``seaforce tune`` does and returns every evaluation and the held-out check.

    scenario: a path to a scenario file, a seaforce.Scenario or a dict of fields (as for
    seaforce.sweep()). controller: controller.kind (None: the scenario's).
    params: {key: (lo, hi), (lo, hi, "log") or "LO:HI[:log]"}: the fields to tune (--param);
    the start is each one's configured value. monte_carlo, perturb ({key: "5%" or 5}),
    distribution, seed: the training samples (seed also seeds the search); held_out_seed: the
    held-out samples' (0: seed + 1). metric: a sweep metric; statistic: "mean", "p95" or
    "worst"; limits: ["metric<=bound", ...] kept on every training sample; budget: candidates
    at most, the start included. overrides: {key: value} or ["key=value"] after
    controller.kind (--set).
    client: a dask.distributed.Client: each generation's candidates are evaluated on its
    workers in tasks of chunk_samples consecutive Monte Carlo samples of one candidate (default:
    about two tasks per worker thread over a generation); None: here, on threads threads
    (chunk_samples then raises ValueError: it would do nothing).
    Either way the result is the CLI's for the same options.
    Raises seaforce.ConfigError for a bad option, before anything runs."""
    if params is None:
        raise TypeError("params: give at least one field to tune, e.g. "
                        "{'controller.boundary_layer': (5, 40)}")
    yaml, source = _base(scenario)
    spec = (yaml, source, "" if controller is None else str(controller), _overrides(overrides),
            _parameters(params), int(monte_carlo), _perturbations(perturb), str(distribution),
            int(seed), int(held_out_seed), str(metric), str(statistic),
            tuple(limits) if limits is not None else (), int(budget))
    _check_chunk_option("chunk_samples", chunk_samples, client)
    tuner = _tuner(spec, int(threads))
    if client is None:
        return TuneResult(tuner, tuner.run())

    def evaluate_batch(candidates, batch_seed):
        return _evaluate_on(client, spec, tuner, candidates, batch_seed, chunk_samples)

    return TuneResult(tuner, tuner.run_batched(evaluate_batch))
