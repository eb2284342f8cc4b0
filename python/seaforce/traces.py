"""Reading the trace files seaforce writes: CSV (``--trace-format csv``) and HDF5
(``--trace-format hdf5``), as laid out in docs/traces.md. Both read into the same structure:

    tr = seaforce.load_trace("out/run/trace.h5")     # or trace.csv
    tr["tau_s"], tr.units["tau_s"]                    # numpy array, "Nm"
    tr.defined["w"]                                   # False for a controller without one
    tr.scenario                                       # the effective scenario, YAML text

Pure numpy; h5py (Debian's python3-h5py) is imported for HDF5 files only. The module does not
import the compiled extension, so that plot.py, run as a script, can use it too.
"""

from __future__ import annotations

import collections.abc
import io
from typing import Dict, Iterator

import numpy as np

try:
    from ._files import decode_text, open_regular
except ImportError:  # run as a script (plot.py): _files.py is beside this file
    from _files import decode_text, open_regular

_HDF5_SIGNATURE = b"\x89HDF\r\n\x1a\n"
_STATUS = "status"  # the one integer column (uint16 flag bits)


class TraceFile(collections.abc.Mapping):
    """A trace read from a file: a Mapping of column name to numpy array, in the file's column
    order, with the columns' units, whether each is defined for the run (an undefined column
    is all NaN) and the effective scenario ("" when the file records none)."""

    def __init__(self, path: str, columns: Dict[str, np.ndarray], units: Dict[str, str],
                 defined: Dict[str, bool], scenario: str):
        self.path = path
        self._columns = columns
        self.units = units
        self.defined = defined
        self.scenario = scenario

    def __getitem__(self, name: str) -> np.ndarray:
        return self._columns[name]

    def __iter__(self) -> Iterator[str]:
        return iter(self._columns)

    def __len__(self) -> int:
        return len(self._columns)

    def __repr__(self) -> str:
        rows = len(next(iter(self._columns.values()))) if self._columns else 0
        return f"<seaforce.TraceFile {self.path!r}: {rows} rows, {len(self)} columns>"

    def to_dataframe(self):
        """The columns as a pandas DataFrame (pandas is imported on first use)."""
        import pandas as pd  # noqa: PLC0415  (optional dependency)
        return pd.DataFrame(dict(self._columns))


def _load_csv(path: str, text: str) -> TraceFile:
    units_list = None
    defined_flags = None
    scenario_lines = []
    with io.StringIO(text) as f:
        line = f.readline()
        while line.startswith("#"):
            text = line.rstrip("\n")
            if text.startswith("# units: "):
                units_list = text[len("# units: "):].split(",")
            elif text.startswith("# defined: "):
                defined_flags = [flag == "1" for flag in text[len("# defined: "):].split(",")]
            elif text.startswith("# scenario: "):
                scenario_lines.append(text[len("# scenario: "):])
            line = f.readline()
        header = line.rstrip("\n").split(",")
        body = f.read()
    # An undefined column is an empty cell, never the first or last one: make it NaN for the
    # fast parser (twice, as neighbouring empty cells share a comma).
    body = body.replace(",,", ",nan,").replace(",,", ",nan,")
    rows = body.splitlines()
    data = np.loadtxt(rows, delimiter=",", ndmin=2) if rows else np.zeros((0, len(header)))
    if data.shape[1] != len(header):
        raise ValueError(f"{path}: {len(header)} column names but {data.shape[1]} columns")
    columns = {name: data[:, i] for i, name in enumerate(header)}
    if _STATUS in columns:
        columns[_STATUS] = columns[_STATUS].astype(np.uint16)
    units = dict(zip(header, units_list)) if units_list else {}
    if defined_flags is None:  # a file without the comments: an all-empty column is undefined
        defined_flags = [name == _STATUS or not (len(v) and np.isnan(v).all())
                         for name, v in columns.items()]
    scenario = "".join(line + "\n" for line in scenario_lines)
    return TraceFile(path, columns, units, dict(zip(header, defined_flags)), scenario)


def _text(value) -> str:
    return value.decode("utf-8") if isinstance(value, bytes) else str(value)


def _load_hdf5(path: str) -> TraceFile:
    try:
        import h5py  # noqa: PLC0415  (needed for HDF5 only)
    except ImportError as error:
        raise ImportError(f"{path}: reading an HDF5 trace needs h5py "
                          "(apt-get install python3-h5py)") from error
    with h5py.File(path, "r") as f:
        names = [_text(n) for n in f.attrs["columns"]] if "columns" in f.attrs else list(f)
        columns = {name: f[name][()] for name in names}
        units = {name: _text(f[name].attrs.get("units", "")) for name in names}
        defined = {name: bool(f[name].attrs.get("defined", 1)) for name in names}
        scenario = _text(f.attrs.get("scenario", ""))
    return TraceFile(path, columns, units, defined, scenario)


def load_trace(path) -> TraceFile:
    """Reads a trace file written by seaforce (simulate, reproduce), CSV or HDF5: the format is
    recognised from the file's first bytes, not its name."""
    path = str(path)
    # A FIFO, a device (/dev/zero), a file larger than the memory or a binary file that is not
    # HDF5 is refused with a ValueError naming it.
    with open_regular(path, "a trace") as f:
        signature = f.read(len(_HDF5_SIGNATURE))
        if signature == _HDF5_SIGNATURE:
            text = None
        else:
            text = decode_text(signature + f.read(), path, "a trace")
    return _load_hdf5(path) if text is None else _load_csv(path, text)
