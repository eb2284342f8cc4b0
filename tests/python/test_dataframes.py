"""Runs and sweeps as tables: SimulationResult.to_dataframe(), seaforce.load_sweep on what
`seaforce sweep` writes, and pandas as an optional dependency (python3-pandas)."""

import json
import os
import subprocess
import sys

import numpy as np
import pytest

import seaforce

BUILD_DIR = os.environ.get("SEAFORCE_BUILD_DIR", "")
CLI = os.path.join(BUILD_DIR, "apps", "seaforce", "seaforce")
needs_cli = pytest.mark.skipif(not os.access(CLI, os.X_OK),
                               reason="needs the seaforce command (SEAFORCE_BUILD_APPS, CTest)")


def test_result_to_dataframe_has_every_column_in_trace_order(short_scenario):
    r = seaforce.simulate(short_scenario)
    df = r.to_dataframe()
    assert list(df.columns) == r.columns and len(df) == r.rows == 1500
    for name in r.columns:
        np.testing.assert_array_equal(df[name].to_numpy(), r[name])
    assert df["status"].dtype == np.uint16 and df["tau_s"].dtype == np.float64
    df.loc[0, "tau_m"] = 99.0  # a copy: the result is untouched
    assert r["tau_m"][0] != 99.0
    assert df.set_index("t").index[-1] == pytest.approx(r["t"][-1])


def test_pandas_is_imported_only_on_first_use():
    script = "import sys, seaforce; print('pandas' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", script], check=True, capture_output=True,
                         text=True).stdout.strip()
    assert out == "False"


def test_missing_pandas_names_the_debian_package(short_scenario, monkeypatch, tmp_path):
    r = seaforce.simulate(short_scenario)
    monkeypatch.setitem(sys.modules, "pandas", None)  # import pandas now raises ImportError
    with pytest.raises(ImportError, match=r"to_dataframe\(\) needs pandas.*apt-get install python3-pandas"):
        r.to_dataframe()
    table = seaforce.SweepTable({"controller": ["ila"], "diverged": [0],
                                 "divergence_reason": ["none"], "m": [1.0]}, [], ["m"])
    with pytest.raises(ImportError, match="python3-pandas"):
        table.to_dataframe()


def run_sweep(out, *arguments):
    subprocess.run([CLI, "sweep", "--config", os.path.join(os.environ["SEAFORCE_SOURCE_DIR"],
                                                           "configs", "sine_held.yaml"),
                    "--set", "sim.duration=0.5", "--out", str(out), "--quiet", *arguments],
                   check=True, capture_output=True)
    with open(os.path.join(out, "sweep.json")) as f:
        return json.load(f)


@needs_cli
def test_load_sweep_reads_the_table_of_seaforce_sweep(tmp_path):
    described = run_sweep(tmp_path, "--param", "human.stiffness=0.1:100:3:log",
                          "--param", "human.damping=0:0.1:2", "--controller", "ism,ila")
    t = seaforce.load_sweep(tmp_path)
    assert t.rows == len(described["runs"]) == 12
    assert t.controllers == ["ism", "ila"]
    assert t.parameters == ("human.stiffness", "human.damping") and t.perturbed == ()
    assert list(t.metrics) == described["metric_names"] and not t.monte_carlo
    assert t.units == described["metric_units"] and t.units["whole_run.rms"] == "Nm"
    # Row by row, the values sweep.json holds for the same runs.
    for i, run in enumerate(described["runs"]):
        assert t["controller"][i] == run["controller"]
        for key, value in run["parameters"].items():
            assert t[key][i] == pytest.approx(value, rel=1e-12)
        assert t["diverged"][i] == run["divergence"]["diverged"]
        assert t["divergence_reason"][i] == run["divergence"]["reason"]
        for name, value in run["metrics"].items():
            # null: the metric does not apply; "nan": it applies but has no finite value.
            missing = value is None or value == "nan"
            assert (np.isnan(t[name][i]) if missing else t[name][i] == value), name
    # ILA and ISM have a sliding variable; the boundary-layer share is ILA's alone.
    assert np.isnan(t["sliding.inside_boundary"][t["controller"] == "ism"]).all()
    assert t["diverged"].dtype == bool and t["human.stiffness"].dtype == np.float64

    df = seaforce.load_sweep(tmp_path / "sweep.csv").to_dataframe()
    assert list(df.columns) == t.columns and len(df) == 12
    assert df.attrs["units"]["effort.rms"] == "Nm"
    best = df.loc[df.groupby("controller")["whole_run.rms"].idxmin()]
    assert set(best["controller"]) == {"ism", "ila"}


@needs_cli
def test_load_sweep_reads_a_monte_carlo_sweep(tmp_path):
    run_sweep(tmp_path, "--param", "human.stiffness=1:10:2", "--controller", "ilar",
              "--monte-carlo", "3", "--perturb", "plant.spring_stiffness=10%", "--seed", "4")
    t = seaforce.load_sweep(tmp_path)
    assert t.monte_carlo and t.perturbed == ("plant.spring_stiffness",)
    assert t.rows == 6 and t["sample"].tolist() == [0, 1, 2, 0, 1, 2]
    assert np.all(np.abs(t["plant.spring_stiffness"] / 1.04 - 1.0) <= 0.1 + 1e-12)
    assert t.columns[:4] == ["controller", "human.stiffness", "sample", "plant.spring_stiffness"]


def test_sweep_table_is_read_only_and_rejects_a_wrong_layout(tmp_path):
    table = seaforce.SweepTable({"controller": ["ila", "ila"], "k": [1.0, 2.0],
                                 "diverged": [0, 1], "divergence_reason": ["none", "non_finite"],
                                 "m": [1.0, float("nan")]}, ["k"], ["m"], units={"m": "Nm"})
    assert table.rows == 2 and len(table) == 5 and "k" in table
    with pytest.raises(ValueError):
        table["k"][0] = 5.0
    with pytest.raises(KeyError, match="no column 'x'"):
        table["x"]
    with pytest.raises(ValueError, match="missing \\['m'\\]"):
        seaforce.SweepTable({"controller": [], "diverged": [], "divergence_reason": []}, [], ["m"])
    with pytest.raises(ValueError, match="different lengths"):
        seaforce.SweepTable({"controller": ["a"], "diverged": [0, 0], "divergence_reason": ["none"]},
                            [], [])
    bad = tmp_path / "trace.csv"
    bad.write_text("t,tau_d\n0,0\n")
    with pytest.raises(ValueError, match="not a sweep.csv"):
        seaforce.load_sweep(bad)
