"""Sweeps from Python: ``seaforce.sweep()`` runs what ``seaforce sweep`` runs and returns its
table, on local threads or, with ``client=``, on a dask cluster.

    r = seaforce.sweep("configs/sine_hold_release.yaml", controllers=["ila", "ilar"],
                       grid={"human.stiffness": "10:1000:3:log"},
                       monte_carlo=20, perturb={"plant.spring_stiffness": "5%"}, seed=3)
    r["whole_run.rms"]          # numpy, one entry per run, in sweep.csv's order
    r.statistics[0]["metrics"]["whole_run.rms"]["mean"]

    from dask.distributed import Client
    r = seaforce.sweep(..., client=Client("tcp://scheduler:8786"))   # the same numbers

The runs are those of the compiled ``SweepPlan`` (seaforce/sweep/sweep_plan.hpp): numbered
controller, grid point, sample, each depending on the plan and its number alone, so a chunk of
runs on any worker gives the rows the CLI writes for those runs.
"""

from __future__ import annotations

import collections.abc
import functools
import math
import os
from typing import Dict, List, Optional, Sequence, Tuple, Union

import numpy as np

from . import _seaforce
from .sweep_table import SweepTable

# Chunks per worker thread when the runs go to a cluster: enough to balance uneven runs, few
# enough that the plan is rebuilt rarely (once per worker process, cached).
_CHUNKS_PER_THREAD = 4


class SweepResult(SweepTable):
    """The table of a sweep (a Mapping from sweep.csv's column names to numpy arrays, one entry
    per run) with its statistics: ``statistics`` is a list, per controller and grid point in run
    order, of dicts with controller, parameters, runs, diverged, diverged_samples and metrics
    ({name: {count, mean, std, worst}} over the samples that did not diverge), as in sweep.json.
    ``fingerprint`` identifies the plan (equal for the shards of one sweep)."""

    def __init__(self, columns, parameters, metrics, perturbed, units, statistics, fingerprint):
        super().__init__(columns, parameters, metrics, perturbed, units)
        self.statistics: List[dict] = statistics
        self.fingerprint: int = fingerprint

    def __repr__(self) -> str:
        return super().__repr__().replace("seaforce.SweepTable", "seaforce.SweepResult", 1)


def _text(value) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return repr(value)
    return str(value)


def _base(scenario) -> Tuple[str, str]:
    """The base scenario as YAML text and a name for messages."""
    if isinstance(scenario, (str, os.PathLike)):
        path = os.fspath(scenario)
        with open(path) as f:
            return f.read(), path
    if isinstance(scenario, _seaforce.Scenario):
        return scenario.to_yaml(), "<seaforce.Scenario>"
    if isinstance(scenario, collections.abc.Mapping):
        return _seaforce.Scenario.from_dict(scenario).to_yaml(), "<dict>"
    raise TypeError("scenario: expected a path to a scenario file, a seaforce.Scenario or a dict, "
                    f"got {type(scenario).__name__}")


def _ranges(grid) -> Tuple[str, ...]:
    if grid is None:
        return ()
    if not isinstance(grid, collections.abc.Mapping):
        raise TypeError("grid: expected a dict {key: 'START:STOP:N[:log]' or (start, stop, n"
                        "[, 'log'])}")
    specs = []
    for key, value in grid.items():
        if isinstance(value, str):
            specs.append(f"{key}={value}")
        else:
            specs.append(f"{key}=" + ":".join(_text(v) for v in value))
    return tuple(specs)


def _perturbations(perturb) -> Tuple[str, ...]:
    if perturb is None:
        return ()
    if not isinstance(perturb, collections.abc.Mapping):
        raise TypeError("perturb: expected a dict {key: '5%' or 5 (percent)}")
    return tuple(f"{key}={value}" if isinstance(value, str) else f"{key}={_text(value)}%"
                 for key, value in perturb.items())


def _overrides(overrides) -> Tuple[str, ...]:
    if overrides is None:
        return ()
    if isinstance(overrides, collections.abc.Mapping):
        return tuple(f"{key}={_text(value)}" for key, value in overrides.items())
    return tuple(overrides)


def _controllers(controllers) -> Tuple[str, ...]:
    if controllers is None:
        return ()
    if isinstance(controllers, str):
        return tuple(name.strip() for name in controllers.split(","))
    return tuple(controllers)


@functools.lru_cache(maxsize=8)
def _plan(spec: tuple) -> "_seaforce.SweepPlan":
    yaml, source, controllers, overrides, parameters, monte_carlo, perturbations, distribution, \
        seed = spec
    return _seaforce.SweepPlan(yaml, source, list(controllers), list(overrides), list(parameters),
                               monte_carlo, list(perturbations), distribution, seed)


def _run_chunk(spec: tuple, begin: int, end: int) -> dict:
    """Runs [begin, end) of the plan on one thread: the task a dask worker runs."""
    return _plan(spec).run(begin, end, 1)


def _concatenate(chunks: Sequence[dict], plan) -> dict:
    if not chunks:
        return plan.run(0, 0, 1)
    rows = {}
    for name in chunks[0]:
        if name == "divergence_reason":
            rows[name] = [reason for c in chunks for reason in c[name]]
        else:
            rows[name] = np.concatenate([c[name] for c in chunks])
    return rows


def _check_chunk_option(name: str, chunk: Optional[int], client) -> None:
    """A chunk size sizes the tasks of a client: without one it would do nothing."""
    if chunk is not None and client is None:
        raise ValueError(f"{name} = {chunk}: only for a run on a dask client (client=)")


def _chunks(items: int, client, chunk: Optional[int], *, name: str = "chunk_runs",
            tasks_per_thread: int = _CHUNKS_PER_THREAD,
            work: Optional[int] = None) -> List[Tuple[int, int]]:
    """[begin, end) ranges of `chunk` consecutive items of `items`. chunk None: sized so that
    `work` items (default: `items`) make about tasks_per_thread tasks per worker thread of the
    client. name: the option chunk came from, for the error."""
    if chunk is None:
        threads = sum(w.get("nthreads", 1) for w in client.scheduler_info()["workers"].values())
        total = items if work is None else work
        chunk = max(1, math.ceil(total / max(1, threads * tasks_per_thread)))
    if chunk < 1:
        raise ValueError(f"{name} = {chunk}: expected at least 1")
    return [(begin, min(begin + chunk, items)) for begin in range(0, items, chunk)]


def sweep(scenario, controllers=None, grid=None, monte_carlo=0, perturb=None,
          distribution="uniform", seed=1, client=None, *, overrides=None, threads=2,
          chunk_runs=None) -> SweepResult:
    """Runs a sweep as ``seaforce sweep`` does and returns its table and statistics.

    scenario: a path to a scenario file (the controller's nominal model follows a swept plant
    field unless the file pins it, as on the command line), a seaforce.Scenario or a dict of
    fields (every field then counts as given: the nominal model stays as it is).
    controllers: kinds to run ("ila,ilar" or a list); None: the scenario's own.
    grid: {key: "START:STOP:N[:log]" or (start, stop, n[, "log"])}, the first key slowest.
    monte_carlo: perturbed samples per controller and grid point (needs perturb).
    perturb: {key: "5%" or 5}: relative perturbations in percent.
    distribution: "uniform" or "normal"; seed: the seed of the draws.
    overrides: {key: value} or ["key=value"], applied after controller.kind (--set).
    client: a dask.distributed.Client: the runs go to its workers in chunks of chunk_runs
    consecutive runs (default: about four chunks per worker thread); None: threads local
    threads (chunk_runs then raises ValueError: it would do nothing). Either way the result
    equals the CLI's sweep.csv run for run.
    Raises seaforce.ConfigError for a bad option, before anything runs."""
    yaml, source = _base(scenario)
    spec = (yaml, source, _controllers(controllers), _overrides(overrides), _ranges(grid),
            int(monte_carlo), _perturbations(perturb), str(distribution), int(seed))
    _check_chunk_option("chunk_runs", chunk_runs, client)
    plan = _plan(spec)
    if client is None:
        rows = plan.run(0, plan.runs, threads)
    else:
        ranges = _chunks(plan.runs, client, chunk_runs)
        futures = client.map(_run_chunk, [spec] * len(ranges), [b for b, _ in ranges],
                             [e for _, e in ranges])
        rows = _concatenate(client.gather(futures), plan)
    return _result(plan, rows)


def _result(plan, rows: dict) -> SweepResult:
    controllers = np.array(plan.controllers, dtype=object)
    columns: Dict[str, Union[Sequence, np.ndarray]] = {
        "controller": [str(c) for c in controllers[rows["controller"]]] if len(rows["run"]) else []}
    points = np.array([plan.grid_point(g) for g in range(plan.grid_points)], dtype=float)
    for k, key in enumerate(plan.parameters):
        columns[key] = points[rows["grid_point"], k]
    perturbed = plan.perturbed if plan.monte_carlo > 0 else []
    if perturbed:
        columns["sample"] = rows["sample"]
        for k, key in enumerate(perturbed):
            columns[key] = rows["perturbed"][:, k]
    columns["diverged"] = rows["diverged"]
    columns["divergence_reason"] = rows["divergence_reason"]
    values = np.where(rows["defined"], rows["values"], np.nan)
    for m, name in enumerate(plan.metrics):
        columns[name] = values[:, m]
    statistics = plan.statistics(rows["run"], rows["diverged"], rows["values"])
    return SweepResult(columns, plan.parameters, plan.metrics, perturbed, plan.units, statistics,
                       plan.fingerprint)
