"""seaforce.load_trace reads the HDF5 trace of `seaforce run` (the real-time runner) as it reads
the simulator's: the same columns as run's CSV, in order, with units, integer columns in their own
types, and the effective scenario."""

import json
import os
import subprocess

import numpy as np
import pytest

import seaforce

BUILD_DIR = os.environ.get("SEAFORCE_BUILD_DIR")
CLI = os.path.join(BUILD_DIR, "apps", "seaforce", "seaforce") if BUILD_DIR else None


def has_run_verb():
    if not CLI or not os.path.exists(CLI):
        return False
    return subprocess.run([CLI, "run", "--help"], capture_output=True).returncode == 0


needs_run = pytest.mark.skipif(not has_run_verb(),
                               reason="needs the built CLI with seaforce_rt (SEAFORCE_BUILD_DIR)")


def run(tmp_path, trace_format):
    out = tmp_path / ("trace.h5" if trace_format == "hdf5" else "trace.csv")
    report = tmp_path / f"{trace_format}.json"
    subprocess.run([CLI, "run", "--hardware", "sim", "--duration", "0.2", "--no-mlock",
                    "--priority", "0", "--trace-format", trace_format, "--out", str(out),
                    "--json", str(report), "--quiet",
                    # A loaded test machine misses deadlines, and the supervisor then faults; the
                    # trace is written either way, and this test is about the trace.
                    "--allow-fault-exit-zero"], check=True, stdout=subprocess.DEVNULL)
    with open(report, encoding="utf-8") as f:
        return out, json.load(f)


@needs_run
def test_the_hdf5_trace_of_run_reads_like_its_csv(tmp_path):
    csv_path, _ = run(tmp_path, "csv")
    h5_path, report = run(tmp_path, "hdf5")
    csv = seaforce.load_trace(csv_path)
    h5 = seaforce.load_trace(h5_path)
    assert list(h5) == list(csv)
    assert len(h5["cycle"]) == report["trace"]["records"] > 0
    assert (h5.units["time"], h5.units["tau_s"], h5.units["omega_m"], h5.units["lateness_ns"],
            h5.units["cycle"]) == ("s", "Nm", "rad/s", "ns", "")
    assert all(h5.defined.values())
    assert (h5["cycle"].dtype, h5["update_ns"].dtype, h5["latched"].dtype,
            h5["controller_status"].dtype, h5["state"].dtype) == (
        np.uint64, np.int64, np.uint32, np.uint16, np.uint8)
    assert (np.diff(h5["cycle"]) > 0).all() and (np.diff(h5["time"]) > 0).all()
    # The in-process plant is stepped once a period, whatever the wake-up times: two runs agree
    # on the reference wherever they traced the same cycle.
    common, in_csv, in_h5 = np.intersect1d(csv["cycle"].astype(np.uint64), h5["cycle"],
                                           return_indices=True)
    assert len(common) > 0
    np.testing.assert_array_equal(csv["tau_d"][in_csv], h5["tau_d"][in_h5])
    assert "controller:" in h5.scenario and csv.scenario == ""
