#!/usr/bin/python3
"""The figures of a seaforce command's output directory: the command-line side of seaforce.plot.

    python3 python/seaforce/plot_commands.py reproduce DIR    every figure of DIR/manifest.json
    python3 python/seaforce/plot_commands.py simulate DIR [--release-time S] [--title TEXT]
    python3 python/seaforce/plot_commands.py sweep DIR [--metric NAME]
    python3 python/seaforce/plot_commands.py identify DIR      DIR/identify_fit.png
    python3 python/seaforce/plot_commands.py tune DIR         DIR/tune_convergence.png

The seaforce CLI runs it (apps/seaforce/python_plot.hpp) in ONE process per command with the Agg
backend, because importing matplotlib costs more than drawing a figure. A new command with
figures (identify, tune) adds one function here and one entry to COMMANDS. Exit status: 0 when
every figure was written, 1 with the reason on stderr when the directory cannot be drawn, 2 on a
usage error.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
from typing import Dict, List, Mapping, Sequence

import numpy as np

if __package__:
    from . import plot
else:  # run as a script: plot.py is beside this file, which is first on sys.path
    import plot


# --- reproduce: the manifest written by `seaforce reproduce` (docs/reproduction.md) -----------

def _trace(base: str, cache: Dict[str, Dict[str, np.ndarray]], name: str) -> Dict[str, np.ndarray]:
    if name not in cache:
        cache[name] = plot.load_trace(os.path.join(base, name))
    return cache[name]


def render_figure(spec: Mapping, base: str, cache: Dict[str, Dict[str, np.ndarray]]):
    """Builds one figure from its manifest entry (see docs/reproduction.md for the layout)."""
    kind = spec["kind"]
    title = spec.get("title", "")
    if kind == "four_panel":
        return plot.four_panel(_trace(base, cache, spec["trace"]),
                               release_time=spec.get("release_time"), title=title,
                               error_ylim=spec.get("error_ylim"))
    if kind == "step_grid":
        traces = [[_trace(base, cache, n) for n in row] for row in spec["traces"]]
        return plot.step_grid(traces, spec["row_labels"], spec["column_labels"],
                              reaching_times=_none_to_nan(spec["reaching_times"])
                              if "reaching_times" in spec else None,
                              step_time=spec.get("step_time", 0.0),
                              annotations=spec.get("annotations"), title=title)
    if kind == "step_normalised":
        traces = [[_trace(base, cache, n) for n in row] for row in spec["traces"]]
        return plot.step_normalised(traces, spec["row_labels"], spec["amplitudes"], title=title)
    if kind == "comparison":
        traces = [_trace(base, cache, n) for n in spec["traces"]]
        return plot.comparison(traces, spec["labels"], quantity=spec.get("quantity", "error"),
                               title=title, annotations=spec.get("annotations"))
    if kind == "table4_bars":
        return plot.table4_bars(spec["stats"], title=title, sigma=spec.get("sigma", 3.0),
                                paper=spec.get("paper"), order=spec.get("order"))
    if kind == "impact":
        traces = [_trace(base, cache, n) for n in spec["traces"]]
        return plot.impact(traces, spec["labels"], peak_contact=spec.get("peak_contact"),
                           title=title)
    if kind == "bode":
        return plot.bode(spec["frequency_hz"], spec["magnitudes_db"],
                         marker_hz=spec.get("marker_hz"), title=title)
    if kind == "margins":
        return plot.margins(spec["inertia"], spec["curves"],
                            marker_inertia=spec.get("marker_inertia"), title=title,
                            ylabel=spec.get("ylabel", "gain margin [dB]"))
    if kind == "sweep_heatmap":
        return plot.sweep_heatmap(spec["psi"], spec["k_r"], _none_to_nan(spec["rms"]),
                                  bound=spec.get("bound"), reference_rms=spec.get("reference_rms"),
                                  title=title)
    raise ValueError(f"manifest: unknown figure kind '{kind}'")


def _none_to_nan(rows):
    """JSON has no NaN: the C++ side writes null for a diverged run."""
    return [[np.nan if v is None else v for v in row] for row in rows]


def reproduce(directory: str, verbose: bool = True) -> int:
    """Renders every figure listed in directory/manifest.json; returns the number written."""
    with open(os.path.join(directory, "manifest.json"), "r", encoding="utf-8") as f:
        manifest = json.load(f)
    cache: Dict[str, Dict[str, np.ndarray]] = {}
    count = 0
    for spec in manifest["figures"]:
        start = time.perf_counter()
        fig = render_figure(spec, directory, cache)
        path = os.path.join(directory, spec["file"])
        if "dpi" in manifest:
            plot.save(fig, path, dpi=int(manifest["dpi"]))
        else:
            plot.save(fig, path)
        count += 1
        if verbose:
            print(f"  plot {spec['file']:<28s} {time.perf_counter() - start:5.2f} s", flush=True)
    return count


# --- simulate: trace.csv (or trace.h5) of `seaforce simulate` ---------------------------------

def simulate(directory: str, release_time=None, title: str = "") -> List[str]:
    """DIR/four_panel.png from DIR/trace.csv (trace.h5 for --trace-format hdf5): the run's torque,
    its rate, the error and the motor torque, with the release marked when release_time [s] is
    given. Returns the files written."""
    hdf5 = os.path.join(directory, "trace.h5")
    trace = plot.load_trace(hdf5 if os.path.exists(hdf5) else os.path.join(directory, "trace.csv"))
    path = os.path.join(directory, "four_panel.png")
    plot.save(plot.four_panel(trace, release_time=release_time, title=title), path)
    return [path]


# --- sweep: sweep.json of `seaforce sweep` -----------------------------------------------------

def _sweep_values(sweep: Mapping, metric: str) -> Dict[str, Dict]:
    """Per controller: the metric of every run that did not diverge, the diverged count, and per
    grid point the mean over its runs that did not diverge (NaN when none) and whether all
    diverged."""
    points = int(sweep["grid_points"])
    keys = [p["key"] for p in sweep["parameters"]]
    grids = [list(p["values"]) for p in sweep["parameters"]]
    out: Dict[str, Dict] = {}
    for name in sweep["controllers"]:
        out[name] = {"values": [], "diverged": 0, "sums": np.zeros(points),
                     "counts": np.zeros(points), "runs": np.zeros(points),
                     "diverged_runs": np.zeros(points)}
    for run in sweep["runs"]:
        c = out[run["controller"]]
        # The grid point's index, first parameter slowest (sweep.json "row_order").
        index = 0
        for key, values in zip(keys, grids):
            index = index * len(values) + values.index(run["parameters"][key])
        c["runs"][index] += 1
        value = run["metrics"][metric]
        if run["divergence"]["diverged"]:
            c["diverged"] += 1
            c["diverged_runs"][index] += 1
        elif value is not None:
            c["values"].append(value)
            c["sums"][index] += value
            c["counts"][index] += 1
    for c in out.values():
        with np.errstate(invalid="ignore", divide="ignore"):
            c["mean"] = np.where(c["counts"] > 0, c["sums"] / c["counts"], np.nan)
        c["all_diverged"] = (c["runs"] > 0) & (c["diverged_runs"] == c["runs"])
    return out


def sweep(directory: str, metric: str = "") -> List[str]:
    """DIR/sweep_distribution.png (the metric per controller over all its runs) and, for a one-
    or two-parameter grid of more than one point, DIR/sweep_grid.png (the metric over the grid;
    with --monte-carlo the mean over the samples that did not diverge)."""
    with open(os.path.join(directory, "sweep.json"), "r", encoding="utf-8") as f:
        data = json.load(f)
    metric = metric or data["metric"]
    if metric not in data["metric_names"]:
        raise ValueError(f"--metric '{metric}' is not a metric of this sweep; one of: "
                         + ", ".join(data["metric_names"]))
    unit = data["metric_units"][metric]
    per = _sweep_values(data, metric)
    samples = data["monte_carlo"]["samples"] if data.get("monte_carlo") else 1
    written = []
    fig = plot.sweep_distribution({n: c["values"] for n, c in per.items()}, metric, unit,
                                  diverged={n: c["diverged"] for n, c in per.items()},
                                  title=f"{metric} over {len(data['runs'])} runs")
    written.append(os.path.join(directory, "sweep_distribution.png"))
    plot.save(fig, written[-1])
    parameters = data["parameters"]
    if 1 <= len(parameters) <= 2 and int(data["grid_points"]) > 1:
        shape = [len(p["values"]) for p in parameters]
        what = f"mean over {samples} samples" if samples > 1 else "one run per point"
        fig = plot.sweep_over_grid(
            parameters, {n: c["mean"].reshape(shape) for n, c in per.items()}, metric, unit,
            diverged={n: c["all_diverged"].reshape(shape) for n, c in per.items()},
            title=f"{metric} over the grid ({what})")
        written.append(os.path.join(directory, "sweep_grid.png"))
        plot.save(fig, written[-1])
    return written


# --- identify: replay.csv of `seaforce identify` ---------------------------------------------

def _signal_units(directory: str) -> Dict[str, str]:
    """{signal: unit} from DIR/identify.json, which the identify command writes before
    replay.csv: the units are declared with the signals in C++, not here."""
    with open(os.path.join(directory, "identify.json"), "r", encoding="utf-8") as f:
        return {r["signal"]: r["unit"] for r in json.load(f)["residuals"]}


def identify_figure(directory: str):
    """The figure of DIR/replay.csv and DIR/identify.json: per fitted signal, the measured one and
    the model at the starting values and at the optimum, and below it the residual of each, in
    the signal's unit."""
    trace = plot.load_trace(os.path.join(directory, "replay.csv"))
    names = [c[: -len("_measured")] for c in trace if c.endswith("_measured")]
    if not names:
        raise ValueError("replay.csv has no *_measured column")
    units = _signal_units(directory)
    missing = [n for n in names if not units.get(n)]
    if missing:
        raise ValueError("identify.json gives no unit for the signal(s) " + ", ".join(missing))
    t = trace["t"]
    fig, axes = plot.plt.subplots(2, len(names), figsize=(6.0 * len(names), 6.0), sharex=True,
                                  squeeze=False)
    for k, name in enumerate(names):
        top, bottom = axes[0][k], axes[1][k]
        measured = trace[f"{name}_measured"]
        top.plot(t, measured, color="0.2", lw=1.0, label="measured")
        top.plot(t, trace[f"{name}_initial"], color="tab:orange", lw=0.8, ls="--",
                 label="model, start")
        top.plot(t, trace[f"{name}_fitted"], color="tab:blue", lw=0.8, label="model, identified")
        top.set_ylabel(f"{name} [{units[name]}]")
        top.legend(loc="upper right", fontsize="small")
        bottom.plot(t, trace[f"{name}_initial"] - measured, color="tab:orange", lw=0.6,
                    label="start")
        bottom.plot(t, trace[f"{name}_fitted"] - measured, color="tab:blue", lw=0.6,
                    label="identified")
        bottom.set_ylabel(f"{name} residual [{units[name]}]")
        bottom.set_xlabel("t [s]")
        bottom.legend(loc="upper right", fontsize="small")
    fig.suptitle("measured vs re-simulated (seaforce identify)")
    return fig


def identify(directory: str) -> List[str]:
    """DIR/identify_fit.png: identify_figure(DIR). Returns the files written."""
    path = os.path.join(directory, "identify_fit.png")
    plot.save(identify_figure(directory), path)
    return [path]


# --- tune: tune.json of `seaforce tune` ----------------------------------------------------------

def tune(directory: str) -> List[str]:
    """DIR/tune_convergence.png: every candidate's objective in evaluation order (infeasible
    ones as crosses on a strip along the bottom edge), the best so far, and the held-out start and tuned values."""
    with open(os.path.join(directory, "tune.json"), "r", encoding="utf-8") as f:
        data = json.load(f)
    evaluations = data["evaluations"]
    index = np.array([e["index"] + 1 for e in evaluations])
    feasible = np.array([bool(e["feasible"]) for e in evaluations])
    objective = np.array([np.nan if e["objective"] is None else float(e["objective"])
                          for e in evaluations])
    # json_number() writes NaN (no feasible candidate yet) as the string "nan".
    best = np.array([np.nan if e["best_so_far"] is None else float(e["best_so_far"])
                     for e in evaluations])
    fig, ax = plot.plt.subplots(figsize=(8.4, 3.8))
    ax.plot(index[feasible], objective[feasible], ".", color="0.55", label="candidate")
    ax.step(index, best, where="post", color="C0", label="best so far (training)")
    if (~feasible).any():
        # An infeasible candidate has no objective: mark it on a strip along the bottom edge
        # (x in data, y in axes units) so that it is never read as a value.
        ax.plot(index[~feasible], np.full((~feasible).sum(), 0.03), "x", color="C3",
                transform=ax.get_xaxis_transform(), clip_on=False, label="infeasible")
    held = data["held_out"]
    for key, color in (("start", "C1"), ("tuned", "C2")):
        if held.get(key) and held[key]["objective"] is not None:
            ax.axhline(float(held[key]["objective"]), color=color, linestyle="--",
                       label=f"held-out {key} (seed {held['seed']})")
    ax.set_xlabel("evaluation")
    ax.set_ylabel(f"{data['metric']} {data['statistic']} [{data['metric_unit']}]")
    ax.set_title(f"tune: {data['controller']}, {len(evaluations)} candidates")
    # Beside the axes: inside, it hid the early candidates, which sit high.
    ax.legend(fontsize="small", loc="upper left", bbox_to_anchor=(1.01, 1.0))
    fig.tight_layout()
    written = [os.path.join(directory, "tune_convergence.png")]
    plot.save(fig, written[0])
    return written


# --- the command line --------------------------------------------------------------------------

def _reproduce_command(args) -> None:
    reproduce(args.directory)


def _simulate_command(args) -> None:
    simulate(args.directory, release_time=args.release_time, title=args.title)


def _sweep_command(args) -> None:
    sweep(args.directory, metric=args.metric)


def _identify_command(args) -> None:
    identify(args.directory)


def _tune_command(args) -> None:
    tune(args.directory)


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="plot_commands.py",
                                     description="Draw the figures of a seaforce output directory")
    commands = parser.add_subparsers(dest="command", required=True)
    p = commands.add_parser("reproduce", help="every figure of DIR/manifest.json")
    p.add_argument("directory", metavar="DIR")
    p.set_defaults(run=_reproduce_command)
    p = commands.add_parser("simulate", help="DIR/four_panel.png from DIR/trace.csv")
    p.add_argument("directory", metavar="DIR")
    p.add_argument("--release-time", type=float, default=None, help="release bar at S [s]")
    p.add_argument("--title", default="", help="figure title")
    p.set_defaults(run=_simulate_command)
    p = commands.add_parser("sweep", help="DIR/sweep_distribution.png and DIR/sweep_grid.png")
    p.add_argument("directory", metavar="DIR")
    p.add_argument("--metric", default="", help="a sweep.csv metric (default: sweep.json's)")
    p.set_defaults(run=_sweep_command)
    p = commands.add_parser(
        "identify", help="DIR/identify_fit.png from DIR/replay.csv and DIR/identify.json")
    p.add_argument("directory", metavar="DIR")
    p.set_defaults(run=_identify_command)
    p = commands.add_parser("tune", help="DIR/tune_convergence.png from DIR/tune.json")
    p.add_argument("directory", metavar="DIR")
    p.set_defaults(run=_tune_command)
    return parser


def main(argv: Sequence[str]) -> int:
    args = _parser().parse_args(argv[1:])  # exits 2 on a usage error
    # Headless and deterministic: the script never needs a display. (Importers keep their own
    # backend, e.g. a notebook's inline one.)
    plot.plt.switch_backend("Agg")
    try:
        args.run(args)
    except (OSError, ValueError, KeyError) as error:
        print(f"plot_commands.py {args.command}: {error}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
