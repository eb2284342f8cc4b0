"""Identification from Python: ``seaforce.identify()`` fits plant.* and human.* fields to a logged
run as ``seaforce identify`` does (seaforce/identification/identification.hpp: the logged
command replayed open loop, Ceres' bounded Levenberg-Marquardt on the output error) and returns
the estimates, their 95 % intervals, which of them the log really tells, the residuals and the
identified scenario.

    log = seaforce.simulate_logged_run(truth)            # or "log.csv", or a dict of arrays
    r = seaforce.identify(start, log, params={"plant.spring_stiffness": (0.3, 3),
                                              "human.inertia": None})
    r.values["plant.spring_stiffness"], r.intervals[...], r.identifiability[...]
    seaforce.simulate(r.scenario)
"""

from __future__ import annotations

import collections.abc
import os
from typing import Dict, List, Optional, Tuple

import numpy as np

from . import _seaforce
from .sweep_runs import _text


def _scenario(scenario) -> "_seaforce.Scenario":
    if isinstance(scenario, (str, os.PathLike)):
        s = _seaforce.load_config(os.fspath(scenario))
    elif isinstance(scenario, _seaforce.Scenario):
        s = scenario.copy()
    elif isinstance(scenario, collections.abc.Mapping):
        s = _seaforce.Scenario.from_dict(scenario)
    else:
        raise TypeError("scenario: expected a path to a scenario file, a seaforce.Scenario or a "
                        f"dict, got {type(scenario).__name__}")
    return s


def _parameters(params) -> List[str]:
    if isinstance(params, str):
        return [params]
    if isinstance(params, collections.abc.Mapping):
        specs = []
        for key, bounds in params.items():
            if bounds is None:
                specs.append(str(key))
            elif isinstance(bounds, str):
                specs.append(f"{key}={bounds}")
            else:
                lo, hi = bounds
                specs.append(f"{key}={_text(lo)}:{_text(hi)}")
        return specs
    if isinstance(params, collections.abc.Iterable):
        return [str(p) for p in params]
    raise TypeError("params: expected {field: (lo, hi) or None} or ['FIELD[=LO:HI]', ...]")


class IdentificationResult:
    """What ``seaforce.identify()`` found.

    estimates: {path: dict} with unit, initial, lower, upper, estimate, standard_error,
    interval (95 %, NaN without a covariance), relative_sensitivity, effect_counts, at_bound,
    identifiability ("identified", "no_effect", "rank_deficient", "below_resolution",
    "uncertain") and reason. values, intervals, identifiability: {path: ...} of those.
    identified: the paths with a confident number. residual: {signal: (rms at the start, rms
    fitted)}; signals: {signal: {measured, initial, fitted}} (numpy), t: the log's time.
    solver: Ceres' report (converged, termination, message, iterations, costs, simulations,
    jacobian_condition). scenario: the scenario with the identified estimates (the CLI's
    identified.yaml), or None when the fit did not converge; nominal_updated: the
    controller.nominal.* paths set by update_nominal=True."""

    def __init__(self, raw: dict):
        self.estimates: Dict[str, dict] = {e["path"]: e for e in raw["estimates"]}
        self.values: Dict[str, float] = {p: e["estimate"] for p, e in self.estimates.items()}
        self.intervals: Dict[str, Tuple[float, float]] = {
            p: e["interval"] for p, e in self.estimates.items()}
        self.identifiability: Dict[str, str] = {
            p: e["identifiability"] for p, e in self.estimates.items()}
        self.identified: List[str] = [
            p for p, label in self.identifiability.items() if label == "identified"]
        self.residual: Dict[str, Tuple[float, float]] = {
            s["name"]: (s["rms_initial"], s["rms_fitted"]) for s in raw["signals"]}
        self.signals: Dict[str, Dict[str, np.ndarray]] = {
            s["name"]: {k: s[k] for k in ("measured", "initial", "fitted")} for s in raw["signals"]}
        self.units: Dict[str, str] = {s["name"]: s["unit"] for s in raw["signals"]}
        self.t: np.ndarray = raw["t"]
        self.solver: dict = raw["solver"]
        self.converged: bool = raw["solver"]["converged"]
        self.scenario: Optional["_seaforce.Scenario"] = raw["identified"] if self.converged else None
        self.nominal_updated: List[str] = list(raw["nominal_updated"])

    def __repr__(self) -> str:
        parts = ", ".join(f"{p}={v:.6g} ({self.identifiability[p]})" for p, v in self.values.items())
        return f"seaforce.IdentificationResult(converged={self.converged}, {parts})"


def identify(scenario, trace, params, output="angles", max_iterations=100,
             update_nominal=False) -> IdentificationResult:
    """Fits fields of scenario to a logged run, as ``seaforce identify`` does.

    scenario: a path to a scenario file, a seaforce.Scenario or a dict of fields: the model to
    fit, whose values of the fitted fields are the starting guesses.
    trace: a CSV log (path; the columns of `seaforce run` or `seaforce simulate`) or a mapping of
    numpy arrays under t (or time), tau_m (or tau_command), theta_m, theta_h, e.g.
    seaforce.simulate_logged_run()'s.
    params: {field: (lo, hi) or None (the field's allowed range)} or ["FIELD[=LO:HI]", ...]:
    plant.* and human.* fields (--param).
    output: "angles" (theta_m and theta_h) or "spring_torque". update_nominal: also set
    controller.nominal.NAME from every identified plant.NAME in the returned scenario.
    Raises seaforce.ConfigError for a bad option or a log that does not fit the scenario; a fit
    that does not converge is reported (converged False, scenario None), not raised."""
    s = _scenario(scenario)
    raw = _seaforce.identify_fields(s, trace, _parameters(params), str(output),
                                    int(max_iterations), bool(update_nominal))
    return IdentificationResult(raw)


def simulate_logged_run(scenario) -> Dict[str, np.ndarray]:
    """A closed-loop run of scenario recorded as hardware records it: {t, tau_m, theta_m,
    theta_h, tau_d}, the angles as its quantised, noisy encoders read them."""
    return _seaforce.simulate_logged_run(_scenario(scenario))
