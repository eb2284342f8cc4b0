"""seaforce.plot takes simulation results from Python and writes PNGs (Agg backend)."""

import collections.abc

import numpy as np

import seaforce

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


def is_png(path):
    return path.exists() and path.stat().st_size > 1000 and path.read_bytes()[:8] == PNG_MAGIC


def test_four_panel_of_a_simulation_result_writes_a_png(tmp_path, short_scenario):
    r = seaforce.simulate(short_scenario)
    assert isinstance(r, collections.abc.Mapping)
    fig = seaforce.plot.four_panel(r, release_time=short_scenario.human.release_time, title="ILA")
    assert len(fig.axes) == 4
    seaforce.plot.save(fig, str(tmp_path / "four_panel.png"))
    assert is_png(tmp_path / "four_panel.png")


def test_result_plot_uses_the_scenarios_release_time(tmp_path, short_scenario):
    r = seaforce.simulate(short_scenario)
    fig = r.plot()
    release = short_scenario.human.release_time
    vertical_at_release = [line for line in fig.axes[0].get_lines()
                           if np.all(np.asarray(line.get_xdata(), dtype=float) == release)]
    assert vertical_at_release, "the release bar is missing"
    held = short_scenario.copy()
    held.human.schedule = "held"
    assert seaforce.results.release_time(held) is None  # no bar without a release
    seaforce.plot.save(fig, str(tmp_path / "result.png"))
    assert is_png(tmp_path / "result.png")


def test_step_grid_and_table4_bars_from_results(tmp_path):
    s = seaforce.Scenario.from_dict({"reference": {"kind": "step", "amplitude": 0.5, "start_time": 0.02},
                                     "human.schedule": "held", "sim.duration": 0.2})
    rows = []
    for kind in ("sm", "ism"):
        s.controller.kind = kind
        rows.append([seaforce.simulate(s)])
    fig = seaforce.plot.step_grid(rows, ["SM", "ISM"], ["0.5 Nm"], step_time=0.02)
    seaforce.plot.save(fig, str(tmp_path / "steps.png"))
    assert is_png(tmp_path / "steps.png")

    stats = {}
    for kind in ("ila", "ilar"):
        runs = {}
        for condition, schedule in (("high", "held"), ("low", "free")):
            r = seaforce.simulate({"controller.kind": kind, "human.schedule": schedule,
                                   "sim.duration": 0.5})
            p = r.metrics.periodic
            runs[condition] = {"rms": (p.rms_mean, p.rms_std), "max": (p.max_mean, p.max_std)}
        stats[kind.upper()] = runs
    fig = seaforce.plot.table4_bars(stats, title="per-period error")
    seaforce.plot.save(fig, str(tmp_path / "table4.png"))
    assert is_png(tmp_path / "table4.png")


def test_bode_of_the_boundary_dynamics(tmp_path):
    d = seaforce.BoundaryDynamics()
    f = np.logspace(-1, 2, 100)
    w = 2 * np.pi * f
    curves = {"ILAR": seaforce.boundary_transfer(d).frequency_response(w)["magnitude_db"],
              "ILA": seaforce.ila_boundary_transfer(d).frequency_response(w)["magnitude_db"]}
    seaforce.plot.save(seaforce.plot.bode(f, curves, marker_hz=4.0), str(tmp_path / "bode.png"))
    assert is_png(tmp_path / "bode.png")
