"""Helpers on simulation results, so that a ``seaforce.SimulationResult`` can go wherever
``seaforce.plot`` expects a trace (a mapping of column names to numpy arrays).

    r = seaforce.simulate(s)
    r.error                      # tau_s - tau_d [Nm]
    fig = r.plot()               # seaforce.plot.four_panel with the scenario's release time
    table = seaforce.results.period_table(r, window=(1.5, 3.0))
    df = r.to_dataframe()        # pandas (python3-pandas), imported on first use
"""

from __future__ import annotations

import collections.abc
from typing import Dict, Optional, Sequence

import numpy as np

from ._optional import require
from ._seaforce import Scenario, SimulationResult, TimeWindow

# The result implements __getitem__, __iter__, __len__, keys, items, values and get: declaring it
# a Mapping lets isinstance checks (and the plot functions' type hints) accept it.
collections.abc.Mapping.register(SimulationResult)


def release_time(scenario: Scenario) -> Optional[float]:
    """The time of the impedance change of a hold-and-release scenario [s], or None."""
    if scenario.human.schedule == "hold_release":
        return float(scenario.human.release_time)
    return None


def four_panel(result: SimulationResult, **kwargs):
    """seaforce.plot.four_panel of a result: the release bar and a title from its scenario
    unless given (release_time=None hides the bar)."""
    from . import plot

    scenario = result.scenario
    kwargs.setdefault("release_time", release_time(scenario))
    kwargs.setdefault("title", f"{scenario.name}: {scenario.controller.kind.upper()}")
    return plot.four_panel(result, **kwargs)


def period_table(result: SimulationResult, window: Optional[Sequence[float]] = None,
                 frequency: Optional[float] = None) -> Dict[str, np.ndarray]:
    """Per-period RMS and max |e| [Nm] with the period start times [s] (Table 4's raw data)."""
    w = TimeWindow() if window is None else TimeWindow(*window)
    stats = result.summarize(w, frequency).periodic
    return {"period_start": stats.period_start, "rms": stats.rms, "max_abs": stats.max_abs}


def _error(self: SimulationResult) -> np.ndarray:
    """e = tau_s - tau_d [Nm], a new array."""
    return self["tau_s"] - self["tau_d"]


def _plot(self: SimulationResult, **kwargs):
    """The four-panel figure of this run (Figs. 4-9): seaforce.results.four_panel(self)."""
    return four_panel(self, **kwargs)


def _to_dataframe(self: SimulationResult):
    """The trace as a pandas.DataFrame: one row per control period, the columns of
    ``self.columns`` in trace order (copies; ``status`` stays uint16). Index by time with
    ``.set_index("t")``."""
    pandas = require("pandas", "SimulationResult.to_dataframe()")
    return pandas.DataFrame({name: np.array(self[name]) for name in self.columns})


SimulationResult.error = property(_error)
SimulationResult.plot = _plot
SimulationResult.to_dataframe = _to_dataframe
