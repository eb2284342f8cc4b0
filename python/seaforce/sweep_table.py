"""The table of a parameter sweep: one row per run, as ``seaforce sweep`` writes it to sweep.csv.

    t = seaforce.load_sweep("out/sweep")          # the --out directory, or its sweep.csv
    t.parameters, t.metrics, t.controllers         # ('human.stiffness',), (...), ['ism', 'ila']
    t["whole_run.rms"]                             # numpy column; NaN where a metric is undefined
    t.units["whole_run.rms"]                       # 'Nm' (from sweep.json beside the table)
    df = t.to_dataframe()                          # pandas (python3-pandas), imported on first use

The columns of sweep.csv, in order (apps/seaforce/commands/sweep.cpp):
``controller``, one column per swept key (``--param``), with ``--monte-carlo`` ``sample`` and one
column per perturbed key (``--perturb``), then ``diverged`` (0/1), ``divergence_reason`` and the
summary metrics. A ``SweepTable`` is built from columns, so a sweep run from Python can return
the same type.
"""

from __future__ import annotations

import collections.abc
import csv
import io
import json
import os
from typing import Dict, Iterator, List, Mapping, Optional, Sequence

import numpy as np

from ._files import read_text
from ._optional import require

# The fixed columns of sweep.csv around the swept, perturbed and metric columns.
_CONTROLLER = "controller"
_SAMPLE = "sample"
_DIVERGED = "diverged"
_REASON = "divergence_reason"


class SweepTable(collections.abc.Mapping):
    """Runs of a sweep, column by column: a Mapping from column names to numpy arrays of
    ``rows`` entries each (read-only views)."""

    def __init__(self, columns: Mapping[str, Sequence], parameters: Sequence[str],
                 metrics: Sequence[str], perturbed: Sequence[str] = (),
                 units: Optional[Mapping[str, str]] = None):
        """columns: every column by name: controller, the parameters, sample and the perturbed
        keys for a Monte Carlo sweep (perturbed not empty), diverged, divergence_reason and the
        metrics. units: metric name -> unit ('Nm', 'Nm/s', '-')."""
        self.parameters = tuple(parameters)
        self.perturbed = tuple(perturbed)
        self.metrics = tuple(metrics)
        self.units: Dict[str, str] = dict(units or {})
        monte_carlo = (_SAMPLE,) + self.perturbed if self.perturbed else ()
        order = ((_CONTROLLER,) + self.parameters + monte_carlo + (_DIVERGED, _REASON)
                 + self.metrics)
        missing = [name for name in order if name not in columns]
        extra = [name for name in columns if name not in order]
        if missing or extra:
            raise ValueError(f"SweepTable: columns do not match the layout: missing {missing}, "
                             f"unexpected {extra}")
        kinds = {_CONTROLLER: str, _REASON: str, _DIVERGED: bool, _SAMPLE: np.int64}
        self._columns: Dict[str, np.ndarray] = {}
        for name in order:
            array = np.array(columns[name], dtype=kinds.get(name, np.float64))
            array.setflags(write=False)
            self._columns[name] = array
        lengths = {name: len(a) for name, a in self._columns.items()}
        if len(set(lengths.values())) > 1:
            raise ValueError(f"SweepTable: columns of different lengths: {lengths}")
        self.rows = lengths[_CONTROLLER]

    @classmethod
    def from_csv(cls, path: str, units: Optional[Mapping[str, str]] = None) -> "SweepTable":
        """Reads a sweep.csv; units as in the constructor."""
        # A FIFO, a device, a binary file or one larger than the memory: a ValueError naming it.
        with io.StringIO(read_text(path, "a sweep table"), newline="") as f:
            reader = csv.reader(f)
            try:
                header = next(reader)
            except StopIteration:
                raise ValueError(f"{path}: empty file, expected a sweep.csv header") from None
            rows = list(reader)
        if header[:1] != [_CONTROLLER] or _DIVERGED not in header or _REASON not in header:
            raise ValueError(f"{path}: not a sweep.csv: the header must start with "
                             f"'{_CONTROLLER}' and hold '{_DIVERGED}' and '{_REASON}', got "
                             f"{header[:4]}...")
        diverged_at = header.index(_DIVERGED)
        swept = header[1:diverged_at]
        perturbed: List[str] = []
        if _SAMPLE in swept:
            at = swept.index(_SAMPLE)
            swept, perturbed = swept[:at], swept[at + 1:]
        metrics = header[diverged_at + 2:]
        for number, row in enumerate(rows, start=2):
            if len(row) != len(header):
                raise ValueError(f"{path}:{number}: {len(row)} cells, the header has "
                                 f"{len(header)}")
        cells = {name: [row[i] for row in rows] for i, name in enumerate(header)}
        columns: Dict[str, Sequence] = {}
        for name, values in cells.items():
            if name in (_CONTROLLER, _REASON):
                columns[name] = values
            elif name in (_DIVERGED, _SAMPLE):
                columns[name] = [int(v) for v in values]
            else:  # the CLI writes an undefined metric as an empty cell
                columns[name] = [float(v) if v else np.nan for v in values]
        return cls(columns, swept, metrics, perturbed, units)

    @property
    def controllers(self) -> List[str]:
        """The controllers, in the order of the sweep."""
        return list(dict.fromkeys(self._columns[_CONTROLLER].tolist()))

    @property
    def monte_carlo(self) -> bool:
        return bool(self.perturbed)

    @property
    def columns(self) -> List[str]:
        return list(self._columns)

    def __getitem__(self, name: str) -> np.ndarray:
        try:
            return self._columns[name]
        except KeyError:
            raise KeyError(f"no column '{name}' in this sweep; columns: {self.columns}") from None

    def __iter__(self) -> Iterator[str]:
        return iter(self._columns)

    def __len__(self) -> int:
        """The number of columns (Mapping semantics); ``rows`` is the number of runs."""
        return len(self._columns)

    def to_dataframe(self):
        """The table as a pandas.DataFrame, one row per run, columns in sweep.csv order; the
        metric units are in ``df.attrs["units"]``."""
        pandas = require("pandas", "SweepTable.to_dataframe()")
        frame = pandas.DataFrame({name: np.array(a) for name, a in self._columns.items()})
        frame.attrs["units"] = dict(self.units)
        return frame

    def __repr__(self) -> str:
        return (f"seaforce.SweepTable(rows={self.rows}, controllers={self.controllers}, "
                f"parameters={list(self.parameters)}, perturbed={list(self.perturbed)}, "
                f"metrics={len(self.metrics)})")


def load_sweep(path: str) -> SweepTable:
    """The table of ``seaforce sweep --out DIR``: path is DIR or DIR/sweep.csv. The metric
    units come from the sweep.json written beside it, when it is there."""
    path = os.fspath(path)
    table = os.path.join(path, "sweep.csv") if os.path.isdir(path) else path
    units = None
    described = os.path.join(os.path.dirname(table), "sweep.json")
    if os.path.isfile(described):
        units = json.loads(read_text(described, "the sweep's description")).get("metric_units")
    return SweepTable.from_csv(table, units)
