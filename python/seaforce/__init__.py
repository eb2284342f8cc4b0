"""seaforce from Python: robust force control of series elastic actuators.

The compiled core (``seaforce._seaforce``) provides configurations, every controller, the
closed-loop simulator, the step-by-step plant, the metrics and the loop analyses; the pure-Python
``seaforce.plot`` draws the paper's figures from simulation results (imported on first use, so
that ``import seaforce`` does not load matplotlib).

    import seaforce
    s = seaforce.load_config("configs/sine_hold_release.yaml")
    s.controller.kind = "ilar"
    r = seaforce.simulate(s)
    r["tau_s"], r.metrics.periodic.rms_mean
    seaforce.plot.four_panel(r, release_time=s.human.release_time)
    r.to_dataframe(), seaforce.load_sweep("out/sweep").to_dataframe()   # pandas, if installed

See docs/python.md for the tour.
"""

import importlib as _importlib

from . import _seaforce
from ._seaforce import *  # noqa: F401,F403  (the compiled API is the package's API)
from ._seaforce import __version__  # noqa: F401
from . import results  # noqa: F401  (adds the Mapping protocol and helpers to SimulationResult)
from .sweep_table import SweepTable, load_sweep  # noqa: F401
from .sweep_runs import SweepResult, sweep  # noqa: F401  (seaforce.sweep(), local or on dask)
from .traces import TraceFile, load_trace  # noqa: F401  (trace files, CSV or HDF5)
from .tuning import TuneResult, tune  # noqa: F401  (seaforce.tune(), local or on dask)
from .identification import IdentificationResult, identify, simulate_logged_run  # noqa: F401

__all__ = [name for name in dir(_seaforce) if not name.startswith("_")] + [
    "results", "SweepTable", "load_sweep", "SweepResult", "sweep", "TuneResult", "tune",
    "IdentificationResult", "identify"]


def __getattr__(name):
    # seaforce.plot is imported lazily: matplotlib costs more to import than the rest together.
    if name == "plot":
        return _importlib.import_module(".plot", __name__)
    raise AttributeError(f"module 'seaforce' has no attribute '{name}'")


def __dir__():
    return sorted(set(globals()) | {"plot"})
