"""seaforce.load_trace reads the CSV and the HDF5 trace of `seaforce simulate` into the same
structure, value for value (NaN where a column is undefined), with the units and the scenario."""

import os
import subprocess

import numpy as np
import pytest

import seaforce

BUILD_DIR = os.environ.get("SEAFORCE_BUILD_DIR")
CLI = os.path.join(BUILD_DIR, "apps", "seaforce", "seaforce") if BUILD_DIR else None
needs_cli = pytest.mark.skipif(not CLI or not os.path.exists(CLI),
                               reason="needs the built CLI (SEAFORCE_BUILD_DIR, set by CTest)")


def simulate(out, trace_format, controller="ilar"):
    subprocess.run([CLI, "simulate", "--controller", controller, "--set", "sim.duration=0.5",
                    "--set", "human.release_time=0.25", "--trace-format", trace_format,
                    "--out", str(out), "--quiet"], check=True)
    return out / ("trace.h5" if trace_format == "hdf5" else "trace.csv")


@needs_cli
@pytest.mark.parametrize("controller", ["ilar", "adaptive"])
def test_csv_and_hdf5_hold_the_same_trace(tmp_path, controller):
    csv = seaforce.load_trace(simulate(tmp_path / "csv", "csv", controller))
    h5 = seaforce.load_trace(simulate(tmp_path / "h5", "hdf5", controller))
    assert list(csv) == list(h5) == ["t", "tau_d", "tau_s", "tau_s_meas", "tau_m",
                                     "tau_m_delivered", "theta_m", "theta_h", "omega_m",
                                     "omega_h", "w", "tau_r", "tau_contact", "tau_human", "status"]
    assert len(csv["t"]) == 1500  # 0.5 s at 3 kHz
    for name in csv:
        assert csv[name].dtype == h5[name].dtype, name
        np.testing.assert_array_equal(csv[name], h5[name], err_msg=name)  # NaN equals NaN
    assert csv.units == h5.units
    assert (csv.units["t"], csv.units["tau_s"], csv.units["theta_m"], csv.units["w"]) == (
        "s", "Nm", "rad", "Nm/s")
    assert csv.defined == h5.defined
    # The sliding variable exists for ILAR only, the reference-model torque for the adaptive law.
    assert csv.defined["w"] == (controller == "ilar")
    assert csv.defined["tau_r"] == (controller == "adaptive")
    for name, defined in csv.defined.items():
        values = csv[name].astype(float)
        assert np.isfinite(values).all() if defined else np.isnan(values).all(), name
    with open(tmp_path / "csv" / "config.yaml", encoding="utf-8") as f:
        effective = f.read()
    assert csv.scenario == h5.scenario == effective
    # The scenario read back is the run's: the same controller and duration.
    assert f'kind: "{controller}"' in effective or f"kind: {controller}" in effective


@needs_cli
def test_the_csv_is_still_plain_for_other_readers(tmp_path):
    path = simulate(tmp_path, "csv")
    frame = seaforce.load_trace(path).to_dataframe()
    import pandas as pd
    # pandas' default float parser is off by an ulp now and then: exact needs round_trip.
    direct = pd.read_csv(path, comment="#", float_precision="round_trip")
    assert list(direct.columns) == list(frame.columns)
    np.testing.assert_array_equal(direct["tau_s"].to_numpy(), frame["tau_s"].to_numpy())
    assert direct["w"].notna().all()
    assert seaforce.plot.load_trace is seaforce.load_trace


def test_a_file_that_is_neither_is_refused(tmp_path):
    path = tmp_path / "trace.csv"
    path.write_text("t,tau_d\n0,1,2\n", encoding="utf-8")
    with pytest.raises(ValueError, match="2 column names but 3 columns"):
        seaforce.load_trace(path)
