"""seaforce.plot takes simulation results from Python and writes PNGs (Agg backend)."""

import collections.abc
import json
import os

import matplotlib.image
import numpy as np

import seaforce

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"
# The colours seaforce.plot draws the data in: measured, desired, command.
MEASURED, DESIRED, COMMAND = (0x1f, 0x77, 0xb4), (0xd6, 0x27, 0x28), (0x2c, 0xa0, 0x2c)


def colour_pixels(image, rgb):
    """How many pixels of an RGB(A) float image show this 8-bit colour on the white background,
    anti-aliased edges of a thin line included: a pixel p = a c + (1 - a) white with a > 0.3."""
    ink = 1.0 - image[..., :3].reshape(-1, 3)
    colour = 1.0 - np.array(rgb) / 255.0
    a = ink @ colour / (colour @ colour)
    off = np.linalg.norm(ink - np.outer(a, colour), axis=1)
    return int(np.count_nonzero((a > 0.3) & (off < 0.06)))


def is_png(path, size=None, colours=()):
    """The file is a PNG that shows a drawing, not only that it exists. Read back as an image:
    it has the figure's size in pixels (width, height) when given, to the pixel the renderer
    rounds; at least 3 % of its pixels differ from the background (a blank figure has none,
    empty axes 4.5 %); and each of `colours` covers at least 200 pixels (data drawn: the
    four-panel figure has 3175 to 6791 of each, its axes without the data lines 0 to 71)."""
    if not (path.exists() and path.read_bytes()[:8] == PNG_MAGIC):
        return False
    image = matplotlib.image.imread(str(path))
    height, width = image.shape[:2]
    if size is not None and (abs(width - size[0]) > 1 or abs(height - size[1]) > 1):
        print(f"{path.name}: {width} x {height} pixels, expected {size}")
        return False
    ink = float(np.any(np.abs(image[..., :3] - image[0, 0, :3]) > 0.05, axis=-1).mean())
    drawn = {rgb: colour_pixels(image, rgb) for rgb in colours}
    if ink < 0.03 or any(n < 200 for n in drawn.values()):
        print(f"{path.name}: {ink:.3f} of the pixels drawn, data colours {drawn}")
        return False
    return True


def pixels(fig):
    """The size save() gives the figure, in pixels."""
    width, height = fig.get_size_inches() * fig.dpi
    return (round(width), round(height))


def test_four_panel_of_a_simulation_result_writes_a_png(tmp_path, short_scenario):
    r = seaforce.simulate(short_scenario)
    assert isinstance(r, collections.abc.Mapping)
    fig = seaforce.plot.four_panel(r, release_time=short_scenario.human.release_time, title="ILA")
    assert len(fig.axes) == 4
    # The panels hold the run's own data: tau_s and tau_d on top, the error in 1e-3 Nm, tau_m.
    top = fig.axes[0].get_lines()
    assert np.array_equal(top[0].get_xdata(), r["t"]) and np.allclose(top[0].get_ydata(), r["tau_s"])
    assert np.allclose(top[1].get_ydata(), r["tau_d"])
    error = np.asarray(r["tau_s"]) - np.asarray(r["tau_d"])
    assert np.allclose(fig.axes[2].get_lines()[0].get_ydata(), 1e3 * error)
    assert np.allclose(fig.axes[3].get_lines()[0].get_ydata(), r["tau_m"])
    size = pixels(fig)
    seaforce.plot.save(fig, str(tmp_path / "four_panel.png"))
    assert is_png(tmp_path / "four_panel.png", size, (MEASURED, DESIRED, COMMAND))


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
    size = pixels(fig)
    seaforce.plot.save(fig, str(tmp_path / "result.png"))
    assert is_png(tmp_path / "result.png", size, (MEASURED, DESIRED, COMMAND))


def test_step_grid_and_table4_bars_from_results(tmp_path):
    s = seaforce.Scenario.from_dict({"reference": {"kind": "step", "amplitude": 0.5, "start_time": 0.02},
                                     "human.schedule": "held", "sim.duration": 0.2})
    rows = []
    for kind in ("sm", "ism"):
        s.controller.kind = kind
        rows.append([seaforce.simulate(s)])
    fig = seaforce.plot.step_grid(rows, ["SM", "ISM"], ["0.5 Nm"], step_time=0.02)
    drawn = [line.get_ydata() for ax in fig.axes for line in ax.get_lines()]
    for row in rows:  # each run's tau_s is on the grid
        assert any(len(y) == len(row[0]["tau_s"]) and np.allclose(y, row[0]["tau_s"]) for y in drawn)
    size = pixels(fig)
    seaforce.plot.save(fig, str(tmp_path / "steps.png"))
    assert is_png(tmp_path / "steps.png", size, (MEASURED, DESIRED))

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
    # One bar per controller and condition, as tall as its mean in 1e-3 Nm.
    heights = sorted(round(p.get_height(), 9) for p in fig.axes[0].patches)
    means = sorted(round(1e3 * stats[c][k]["rms"][0], 9) for c in stats for k in ("high", "low"))
    assert heights == means
    size = pixels(fig)
    seaforce.plot.save(fig, str(tmp_path / "table4.png"))
    assert is_png(tmp_path / "table4.png", size, ((0x2c, 0xa0, 0x2c), (0xe6, 0xb8, 0x00)))


def test_bode_of_the_boundary_dynamics(tmp_path):
    d = seaforce.BoundaryDynamics()
    f = np.logspace(-1, 2, 100)
    w = 2 * np.pi * f
    curves = {"ILAR": seaforce.boundary_transfer(d).frequency_response(w)["magnitude_db"],
              "ILA": seaforce.ila_boundary_transfer(d).frequency_response(w)["magnitude_db"]}
    fig = seaforce.plot.bode(f, curves, marker_hz=4.0)
    lines = fig.axes[0].get_lines()
    assert np.allclose(lines[0].get_ydata(), curves["ILAR"])
    assert np.allclose(lines[1].get_ydata(), curves["ILA"])
    size = pixels(fig)
    seaforce.plot.save(fig, str(tmp_path / "bode.png"))
    assert is_png(tmp_path / "bode.png", size, (MEASURED,))


def _texts(labels):
    return [label.get_text() for label in labels]


def test_sweep_distribution_one_box_per_controller_with_counts_and_scaled_unit():
    fig = seaforce.plot.sweep_distribution(
        {"ila": [0.002, 0.003, 0.004], "ilar": [0.001, 0.0015]}, "whole_run.rms", "Nm",
        diverged={"ilar": 1})
    ax = fig.axes[0]
    assert _texts(ax.get_xticklabels()) == ["ila\n(3 runs)", "ilar\n(2 runs, 1 diverged)"]
    assert ax.get_ylabel() == "whole_run.rms [$10^{-3}$ Nm]"
    # The medians, in 1e-3 Nm: 3 for ila, 1.25 for ilar.
    medians = sorted(float(line.get_ydata()[0]) for line in ax.get_lines()
                     if len(line.get_ydata()) == 2 and line.get_ydata()[0] == line.get_ydata()[1]
                     and line.get_color() == "#d62728")
    assert np.allclose(medians, [1.25, 3.0])
    seaforce.plot.plt.close(fig)


def test_sweep_over_one_parameter_draws_a_line_per_controller_and_marks_divergence():
    parameters = [{"key": "human.stiffness", "values": [1.0, 10.0, 100.0], "log": True,
                   "unit": "Nm/rad"}]
    fig = seaforce.plot.sweep_over_grid(
        parameters, {"ila": [0.01, 0.02, np.nan], "ism": [0.03, 0.02, 0.01]}, "whole_run.rms",
        "Nm", diverged={"ila": [False, False, True]})
    ax = fig.axes[0]
    assert ax.get_xscale() == "log" and ax.get_xlabel() == "human.stiffness [Nm/rad]"
    assert ax.get_ylabel() == "whole_run.rms [$10^{-3}$ Nm]"
    assert _texts(ax.get_legend().get_texts()) == ["ila", "ism", "diverged (on the axis)"]
    ila = ax.get_lines()[0]
    assert np.allclose(ila.get_ydata()[:2], [10.0, 20.0]) and np.isnan(ila.get_ydata()[2])
    marks = [line for line in ax.get_lines() if line.get_marker() == "x" and len(line.get_xdata())]
    assert len(marks) == 1 and list(marks[0].get_xdata()) == [100.0]
    seaforce.plot.plt.close(fig)


def test_sweep_over_two_parameters_draws_heat_maps_on_one_colour_scale():
    parameters = [{"key": "controller.boundary_layer", "values": [10.0, 20.0], "log": False},
                  {"key": "human.damping", "values": [0.05, 0.1, 0.15], "log": False}]
    surfaces = {"ila": [[1.0, 2.0, 3.0], [4.0, 5.0, np.nan]],
                "ism": [[2.0, 2.0, 2.0], [6.0, 7.0, 8.0]]}
    fig = seaforce.plot.sweep_over_grid(parameters, surfaces, "effort.rms", "Nm",
                                        diverged={"ila": [[False] * 3, [False, False, True]]})
    maps = [ax for ax in fig.axes if ax.collections]
    heat = [ax for ax in maps if ax.get_title()]
    assert [ax.get_title() for ax in heat] == ["ila", "ism"]
    assert {ax.collections[0].get_clim() for ax in heat} == {(1.0, 8.0)}
    assert heat[0].get_ylabel() == "controller.boundary_layer"
    assert heat[0].get_xlabel() == "human.damping"
    assert "div." in _texts(heat[0].texts) and "div." not in _texts(heat[1].texts)
    assert _texts(heat[1].texts)[:3] == ["2", "2", "2"]  # the values, written in the cells
    assert any(ax.get_ylabel() == "effort.rms [Nm]" for ax in fig.axes)  # colour bar, not scaled
    seaforce.plot.plt.close(fig)


def _sweep_json(directory):
    """A Monte Carlo sweep of two samples at two grid points for one controller, as
    `seaforce sweep` writes sweep.json; at k=2 one sample diverged."""
    runs = []
    for k, values, diverged in ((1.0, [0.010, 0.020], [False, False]),
                                (2.0, [0.040, None], [False, True])):
        for sample, (v, d) in enumerate(zip(values, diverged)):
            runs.append({"controller": "ila", "parameters": {"human.stiffness": k},
                         "sample": sample, "divergence": {"diverged": d},
                         "metrics": {"whole_run.rms": v}})
    data = {"controllers": ["ila"], "metric": "whole_run.rms", "metric_names": ["whole_run.rms"],
            "metric_units": {"whole_run.rms": "Nm"}, "grid_points": 2,
            "parameters": [{"key": "human.stiffness", "values": [1.0, 2.0], "log": False}],
            "monte_carlo": {"samples": 2}, "runs": runs}
    (directory / "sweep.json").write_text(json.dumps(data))
    return data


def test_sweep_directory_means_over_samples_that_did_not_diverge(tmp_path):
    from seaforce import plot_commands

    data = _sweep_json(tmp_path)
    per = plot_commands._sweep_values(data, "whole_run.rms")["ila"]
    assert sorted(per["values"]) == [0.010, 0.020, 0.040] and per["diverged"] == 1
    assert np.allclose(per["mean"], [0.015, 0.040])
    assert list(per["all_diverged"]) == [False, False]
    written = plot_commands.sweep(str(tmp_path))
    assert [os.path.basename(w) for w in written] == ["sweep_distribution.png", "sweep_grid.png"]
    assert all(is_png(tmp_path / os.path.basename(w)) for w in written)


def test_plot_commands_fail_with_the_reason_and_exit_1(tmp_path, capsys):
    from seaforce import plot_commands

    _sweep_json(tmp_path)
    assert plot_commands.main(["plot_commands.py", "sweep", str(tmp_path), "--metric", "nope"]) == 1
    assert "'nope' is not a metric of this sweep" in capsys.readouterr().err
    assert plot_commands.main(["plot_commands.py", "simulate", str(tmp_path / "missing")]) == 1
    assert "trace.csv" in capsys.readouterr().err


def test_simulate_directory_writes_the_four_panel_png(tmp_path, short_scenario):
    r = seaforce.simulate(short_scenario)
    columns = ["t", "tau_d", "tau_s", "tau_m"]
    rows = np.column_stack([np.asarray(r[c]) for c in columns])
    np.savetxt(tmp_path / "trace.csv", rows, delimiter=",", header=",".join(columns), comments="")
    from seaforce import plot_commands

    assert plot_commands.simulate(str(tmp_path), release_time=0.25) == [
        str(tmp_path / "four_panel.png")]
    assert is_png(tmp_path / "four_panel.png", (750, 820), (MEASURED, DESIRED, COMMAND))


def _identify_directory(tmp_path, units):
    """A replay.csv and the identify.json beside it, as `seaforce identify` writes them, for
    signals {name: unit}."""
    t = np.arange(0.0, 0.1, 0.01)
    columns = {"t": t}
    for k, name in enumerate(units):
        columns[f"{name}_measured"] = np.sin(t + k)
        columns[f"{name}_initial"] = 1.1 * np.sin(t + k)
        columns[f"{name}_fitted"] = np.sin(t + k) + 1e-4
    np.savetxt(tmp_path / "replay.csv", np.column_stack(list(columns.values())), delimiter=",",
               header=",".join(columns), comments="")
    residuals = [{"signal": n, "unit": u, "rms_initial": 0.1, "rms_fitted": 1e-4}
                 for n, u in units.items()]
    (tmp_path / "identify.json").write_text(json.dumps({"residuals": residuals}))


def test_identify_figure_gives_every_axis_its_quantity_and_the_unit_identify_declares(tmp_path):
    from seaforce import plot_commands

    for units in ({"theta_m": "rad", "theta_h": "rad"}, {"spring_torque": "Nm"}):
        _identify_directory(tmp_path, units)
        fig = plot_commands.identify_figure(str(tmp_path))
        top, bottom = fig.axes[: len(units)], fig.axes[len(units):]
        assert [ax.get_ylabel() for ax in top] == [f"{n} [{u}]" for n, u in units.items()]
        assert [ax.get_ylabel() for ax in bottom] == [
            f"{n} residual [{u}]" for n, u in units.items()]
        assert [ax.get_xlabel() for ax in bottom] == ["t [s]"] * len(units)
        seaforce.plot.plt.close(fig)
    assert plot_commands.identify(str(tmp_path)) == [str(tmp_path / "identify_fit.png")]
    assert is_png(tmp_path / "identify_fit.png")


def test_identify_figure_without_the_units_of_identify_json_fails_with_the_reason(tmp_path,
                                                                                capsys):
    from seaforce import plot_commands

    _identify_directory(tmp_path, {"theta_m": "rad"})
    (tmp_path / "identify.json").write_text(json.dumps({"residuals": []}))
    assert plot_commands.main(["plot_commands.py", "identify", str(tmp_path)]) == 1
    assert "identify.json gives no unit for the signal(s) theta_m" in capsys.readouterr().err
    assert not (tmp_path / "identify_fit.png").exists()


def test_comparison_of_a_trace_file_column_labels_it_with_the_files_unit(tmp_path):
    trace = seaforce.traces.TraceFile("run.csv", {"t": np.arange(3.0), "tau_m": np.zeros(3)},
                                      {"t": "s", "tau_m": "Nm"}, {"t": True, "tau_m": True}, "")
    fig = seaforce.plot.comparison([trace], ["run"], quantity="tau_m")
    assert fig.axes[0].get_ylabel() == "tau_m [Nm]"
    seaforce.plot.plt.close(fig)
    plain = {"t": np.arange(3.0), "tau_m": np.zeros(3)}  # no units to give
    fig = seaforce.plot.comparison([plain], ["run"], quantity="tau_m")
    assert fig.axes[0].get_ylabel() == "tau_m"
    seaforce.plot.plt.close(fig)
