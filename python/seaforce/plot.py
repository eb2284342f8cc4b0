#!/usr/bin/python3
"""Figures of the paper's Section 5, drawn from seaforce traces (pure matplotlib + numpy).

Two ways in:

* As a library (``seaforce.plot`` for notebook users): every function takes traces as dicts of
  numpy arrays keyed by the Trace column names (``t``, ``tau_d``, ``tau_s``, ``tau_m``, ...) and
  returns a matplotlib Figure. Nothing here imports the compiled module.
* As a script: ``/usr/bin/python3 python/seaforce/plot.py reproduce DIR`` reads DIR/manifest.json
  (written by ``seaforce reproduce``) and the trace files it names (CSV or HDF5), and writes
  every PNG in ONE process with the Agg backend, because importing matplotlib costs more than
  drawing a figure.

Units on the axes follow the paper: torques in Nm, their rates in Nm/s, errors in 1e-3 Nm.
"""

from __future__ import annotations

import json
import os
import sys
import time
from typing import Dict, Mapping, Optional, Sequence

import matplotlib.pyplot as plt
import numpy as np

try:
    from .traces import load_trace  # noqa: F401  (seaforce.plot.load_trace, as before)
except ImportError:  # run as a script: traces.py is beside this file
    from traces import load_trace  # noqa: F401

Trace = Mapping[str, np.ndarray]

# Colours shared by all figures so that a quantity looks the same everywhere.
_DESIRED = "#d62728"
_MEASURED = "#1f77b4"
_COMMAND = "#2ca02c"
_CONTACT = "#9467bd"
_RELEASE = "#555555"
_HIGH = "#2ca02c"  # Fig. 13: high impedance in green
_LOW = "#e6b800"  # Fig. 13: low impedance in yellow
_DPI = 100


def _layout(fig: plt.Figure, left=0.12, right=0.97, bottom=0.08, top=0.93, hspace=0.15,
            wspace=0.2) -> None:
    """Fixed margins: tight_layout costs more than drawing the figure itself."""
    fig.subplots_adjust(left=left, right=right, bottom=bottom, top=top, hspace=hspace,
                        wspace=wspace)


def _derivative(t: np.ndarray, x: np.ndarray) -> np.ndarray:
    """Central finite difference; the true plant torque is smooth enough at the control rate."""
    if len(t) < 3:
        return np.zeros_like(x)
    return np.gradient(x, t)


def _mark_release(axes, release_time: Optional[float], label_axis=None) -> None:
    if release_time is None:
        return
    for ax in axes:
        ax.axvline(release_time, color=_RELEASE, linestyle="--", linewidth=1.0)
    if label_axis is not None:
        label_axis.annotate("release", xy=(release_time, 1.0), xycoords=("data", "axes fraction"),
                            xytext=(3, -12), textcoords="offset points", color=_RELEASE,
                            fontsize=8)


def _symmetric_limits(x: np.ndarray, floor: float) -> tuple:
    m = float(np.nanmax(np.abs(x))) if x.size else floor
    m = max(m, floor) * 1.1
    return (-m, m)


def four_panel(trace: Trace, release_time: Optional[float] = None, title: str = "",
               error_ylim: Optional[Sequence[float]] = None,
               skip_initial: float = 0.05) -> plt.Figure:
    """Figs. 4-9, 11, 12: torque, its derivative, the error and the motor torque, stacked.

    trace needs t, tau_d, tau_s and tau_m. The torque rate is the finite difference of tau_s
    (and of tau_d for the reference). release_time draws the vertical bar of the impedance change.
    error_ylim is in Nm (shown in 1e-3 Nm); by default it fits the error after skip_initial
    seconds, so that a start-up transient does not flatten the steady error.
    """
    t = np.asarray(trace["t"])
    tau_d = np.asarray(trace["tau_d"])
    tau_s = np.asarray(trace["tau_s"])
    tau_m = np.asarray(trace["tau_m"])
    error = tau_s - tau_d
    fig, axes = plt.subplots(4, 1, sharex=True, figsize=(7.5, 8.2))
    ax_tau, ax_rate, ax_err, ax_cmd = axes

    ax_tau.plot(t, tau_s, color=_MEASURED, linewidth=1.2, label=r"$\tau_s$")
    ax_tau.plot(t, tau_d, color=_DESIRED, linewidth=0.8, linestyle="--", label=r"$\tau_d$")
    ax_tau.set_ylabel("torque [Nm]")
    ax_tau.legend(loc="upper right", fontsize=8, ncol=2)

    ax_rate.plot(t, _derivative(t, tau_s), color=_MEASURED, linewidth=0.8,
                 label=r"$\dot\tau_s$")
    ax_rate.plot(t, _derivative(t, tau_d), color=_DESIRED, linewidth=0.8, linestyle="--",
                 label=r"$\dot\tau_d$")
    ax_rate.set_ylabel("torque rate [Nm/s]")
    ax_rate.legend(loc="upper right", fontsize=8, ncol=2)

    ax_err.plot(t, 1e3 * error, color=_MEASURED, linewidth=0.7)
    ax_err.axhline(0.0, color="black", linewidth=0.5)
    ax_err.set_ylabel(r"error $\tau_s-\tau_d$ [$10^{-3}$ Nm]")
    if error_ylim is not None:
        ax_err.set_ylim(1e3 * error_ylim[0], 1e3 * error_ylim[1])
    else:
        late = error[t >= t[0] + skip_initial] if t.size else error
        lo, hi = _symmetric_limits(late, 1e-3)
        ax_err.set_ylim(1e3 * lo, 1e3 * hi)

    ax_cmd.plot(t, tau_m, color=_COMMAND, linewidth=0.6)
    ax_cmd.set_ylabel(r"$\tau_m$ [Nm]")
    ax_cmd.set_xlabel("time [s]")
    if t.size:
        ax_cmd.set_xlim(t[0], t[-1])

    for ax in axes:
        ax.grid(True, linewidth=0.3, alpha=0.6)
    _mark_release(axes, release_time, label_axis=ax_tau)
    if title:
        fig.suptitle(title, fontsize=11)
    _layout(fig, left=0.12, right=0.97, bottom=0.06, top=0.94, hspace=0.12)
    return fig


def step_grid(traces: Sequence[Sequence[Trace]], row_labels: Sequence[str],
              column_labels: Sequence[str],
              reaching_times: Optional[Sequence[Sequence[Optional[float]]]] = None,
              step_time: float = 0.0,
              annotations: Optional[Sequence[Sequence[str]]] = None,
              title: str = "") -> plt.Figure:
    """Fig. 10: step responses, one row per controller and one column per step amplitude.

    traces[row][column] needs t, tau_d and tau_s. reaching_times[row][column] [s after
    step_time] (None or NaN when not reached) is drawn as a dotted marker; annotations[row][column]
    is the text written on the panel (by default the reaching time).
    """
    rows, cols = len(traces), len(traces[0]) if traces else 0
    fig, axes = plt.subplots(rows, cols, sharex=True, figsize=(4.0 * cols, 2.4 * rows + 0.6),
                             squeeze=False)
    for r in range(rows):
        for c in range(cols):
            ax = axes[r][c]
            tr = traces[r][c]
            t = np.asarray(tr["t"])
            ax.plot(t, tr["tau_d"], color=_DESIRED, linewidth=1.0, label=r"$\tau_d$")
            ax.plot(t, tr["tau_s"], color=_MEASURED, linewidth=0.9, label=r"$\tau_s$")
            ax.grid(True, linewidth=0.3, alpha=0.6)
            if r == 0:
                ax.set_title(column_labels[c], fontsize=10)
            if c == 0:
                ax.set_ylabel(f"{row_labels[r]}\ntorque [Nm]")
            if r == rows - 1:
                ax.set_xlabel("time [s]")
            rt = None if reaching_times is None else reaching_times[r][c]
            if rt is not None and np.isfinite(rt):
                ax.axvline(step_time + rt, color=_RELEASE, linestyle=":", linewidth=1.0)
                text = f"reaching time {rt:.3f} s"
            else:
                text = "reaching time: not reached"
            if annotations is not None:
                text = annotations[r][c]
            ax.text(0.97, 0.06, text, transform=ax.transAxes, ha="right", va="bottom",
                    fontsize=8, bbox=dict(facecolor="white", edgecolor="none", alpha=0.8))
            if r == 0 and c == cols - 1:
                ax.legend(loc="center right", fontsize=8)
            if t.size:
                ax.set_xlim(t[0], t[-1])
    if title:
        fig.suptitle(title, fontsize=11)
    height = fig.get_figheight()
    _layout(fig, left=0.12, right=0.98, bottom=0.5 / height, top=1.0 - 0.62 / height,
            hspace=0.12, wspace=0.18)
    return fig


def step_normalised(traces: Sequence[Sequence[Trace]], row_labels: Sequence[str],
                    amplitudes: Sequence[float], title: str = "") -> plt.Figure:
    """The responses of Fig. 10 divided by their step amplitude and overlaid per controller:
    a reaching-phase-free law gives coinciding curves."""
    rows = len(traces)
    fig, axes = plt.subplots(1, rows, sharey=True, figsize=(3.6 * rows, 3.0), squeeze=False)
    styles = ["-", "--", ":", "-."]
    for r in range(rows):
        ax = axes[0][r]
        for c, tr in enumerate(traces[r]):
            ax.plot(tr["t"], np.asarray(tr["tau_s"]) / amplitudes[c], linestyle=styles[c % 4],
                    linewidth=1.0, label=f"{amplitudes[c]:g} Nm")
        ax.set_title(row_labels[r], fontsize=10)
        ax.set_xlabel("time [s]")
        ax.grid(True, linewidth=0.3, alpha=0.6)
        ax.legend(fontsize=8, loc="lower right")
    axes[0][0].set_ylabel(r"$\tau_s / A$ [-]")
    if title:
        fig.suptitle(title, fontsize=11)
    _layout(fig, left=0.07, right=0.98, bottom=0.17, top=0.80, wspace=0.08)
    return fig


def comparison(traces: Sequence[Trace], labels: Sequence[str], quantity: str = "error",
               title: str = "", annotations: Optional[Sequence[str]] = None) -> plt.Figure:
    """Stacked panels of one quantity ("error" = tau_s - tau_d in 1e-3 Nm, or any column) for
    several runs: used for the zero-switching-gain test."""
    n = len(traces)
    fig, axes = plt.subplots(n, 1, sharex=True, figsize=(7.5, 1.9 * n + 0.8), squeeze=False)
    for i, tr in enumerate(traces):
        ax = axes[i][0]
        t = np.asarray(tr["t"])
        if quantity == "error":
            ax.plot(t, 1e3 * (np.asarray(tr["tau_s"]) - np.asarray(tr["tau_d"])),
                    color=_MEASURED, linewidth=0.7)
            ax.set_ylabel("error\n[$10^{-3}$ Nm]")
        else:
            ax.plot(t, tr[quantity], color=_MEASURED, linewidth=0.7)
            ax.set_ylabel(quantity)
        ax.set_title(labels[i], fontsize=9, loc="left")
        if annotations is not None and annotations[i]:
            ax.text(0.99, 0.9, annotations[i], transform=ax.transAxes, ha="right", va="top",
                    fontsize=8, bbox=dict(facecolor="white", edgecolor="none", alpha=0.8))
        ax.grid(True, linewidth=0.3, alpha=0.6)
        if t.size:
            ax.set_xlim(t[0], t[-1])
    axes[-1][0].set_xlabel("time [s]")
    if title:
        fig.suptitle(title, fontsize=11)
    height = fig.get_figheight()
    _layout(fig, left=0.13, right=0.97, bottom=0.5 / height, top=1.0 - 0.55 / height,
            hspace=0.35)
    return fig


def table4_bars(stats: Mapping[str, Mapping[str, Mapping[str, Sequence[float]]]],
                title: str = "", sigma: float = 3.0,
                paper: Optional[Mapping[str, Mapping[str, Mapping[str, Sequence[float]]]]] = None,
                order: Optional[Sequence[str]] = None) -> plt.Figure:
    """Fig. 13: mean +- sigma*std of the per-period RMS and maximum error.

    stats[controller][condition][metric] = (mean, std) in Nm, condition "high" (green) or "low"
    (yellow), metric "rms" or "max". paper, if given, has the same layout and is drawn as black
    markers (the paper's Table 4 values). order gives the controllers' left-to-right order.
    """
    controllers = [c for c in order if c in stats] if order is not None else list(stats.keys())
    x = np.arange(len(controllers))
    width = 0.36
    fig, axes = plt.subplots(1, 2, figsize=(10, 3.8))
    for ax, metric, name in ((axes[0], "rms", "RMS error"), (axes[1], "max", "maximum error")):
        for offset, condition, colour, label in ((-width / 2, "high", _HIGH, "high impedance"),
                                                 (width / 2, "low", _LOW, "low impedance")):
            means = np.array([1e3 * stats[c][condition][metric][0] for c in controllers])
            stds = np.array([1e3 * stats[c][condition][metric][1] for c in controllers])
            ax.bar(x + offset, means, width, color=colour, edgecolor="black", linewidth=0.5,
                   yerr=sigma * stds, capsize=4, label=f"{label} (mean $\\pm${sigma:g}$\\sigma$)")
            if paper is not None:
                px = [x[i] + offset for i, c in enumerate(controllers) if c in paper]
                py = [1e3 * paper[c][condition][metric][0] for c in controllers if c in paper]
                if px:
                    ax.plot(px, py, "kx", markersize=7,
                            label="paper, Table 4" if condition == "high" else None)
        ax.set_xticks(x)
        ax.set_xticklabels(controllers)
        ax.set_ylabel(f"per-period {name} [$10^{{-3}}$ Nm]")
        ax.set_ylim(bottom=0.0)
        ax.grid(True, axis="y", linewidth=0.3, alpha=0.6)
    axes[0].legend(fontsize=8, loc="upper right")
    if title:
        fig.suptitle(title, fontsize=11)
    _layout(fig, left=0.07, right=0.98, bottom=0.09, top=0.88, wspace=0.22)
    return fig


def impact(traces: Sequence[Trace], labels: Sequence[str],
           peak_contact: Optional[Sequence[float]] = None, title: str = "") -> plt.Figure:
    """Fig. 14: tracking during intermittent contact, one controller per row (adaptive on top,
    ILAR below in the paper). Each row shows tau_d, tau_r where defined (the adaptive
    controller's reference model) and tau_s, and the contact torque below."""
    n = len(traces)
    fig, axes = plt.subplots(2 * n, 1, sharex=True, figsize=(7.5, 2.6 * n + 1.8),
                             gridspec_kw={"height_ratios": [2, 1] * n}, squeeze=False)
    for i, tr in enumerate(traces):
        ax, ax_c = axes[2 * i][0], axes[2 * i + 1][0]
        t = np.asarray(tr["t"])
        ax.plot(t, tr["tau_d"], color=_DESIRED, linewidth=1.0, label=r"$\tau_d$")
        tau_r = np.asarray(tr.get("tau_r", np.full_like(t, np.nan)))
        if np.isfinite(tau_r).any():
            # The adaptive controller tracks its reference model (26), not tau_d itself.
            ax.plot(t, tau_r, color=_DESIRED, linestyle="--", linewidth=0.9,
                    label=r"$\tau_r$ (reference model)")
        ax.plot(t, tr["tau_s"], color=_MEASURED, linewidth=0.8, label=r"$\tau_s$")
        ax.set_ylabel("torque [Nm]")
        ax.set_title(labels[i], fontsize=10, loc="left")
        ax.legend(loc="upper right", fontsize=8, ncol=3)
        contact = np.asarray(tr.get("tau_contact", np.zeros_like(t)))
        ax_c.plot(t, contact, color=_CONTACT, linewidth=0.8)
        ax_c.set_ylabel("contact\n[Nm]")
        if peak_contact is not None:
            ax_c.text(0.99, 0.88, f"peak contact torque {peak_contact[i]:.3f} Nm",
                      transform=ax_c.transAxes, ha="right", va="top", fontsize=8,
                      bbox=dict(facecolor="white", edgecolor="none", alpha=0.8))
        for a in (ax, ax_c):
            a.grid(True, linewidth=0.3, alpha=0.6)
        if t.size:
            ax.set_xlim(t[0], t[-1])
    axes[-1][0].set_xlabel("time [s]")
    if title:
        fig.suptitle(title, fontsize=11)
    height = fig.get_figheight()
    _layout(fig, left=0.12, right=0.97, bottom=0.5 / height, top=1.0 - 0.7 / height,
            hspace=0.3)
    return fig


def bode(frequency_hz: Sequence[float], magnitudes_db: Mapping[str, Sequence[float]],
         marker_hz: Optional[float] = None, title: str = "") -> plt.Figure:
    """Bode magnitude of one or more transfer functions (Eq. (25): eta -> w, ILA vs ILAR).
    magnitudes_db[label] has one value [dB] per frequency [Hz]; marker_hz draws a vertical line
    at the task frequency."""
    fig, ax = plt.subplots(figsize=(7.0, 4.0))
    for label, mag in magnitudes_db.items():
        ax.semilogx(frequency_hz, mag, linewidth=1.2, label=label)
    if marker_hz is not None:
        ax.axvline(marker_hz, color=_RELEASE, linestyle="--", linewidth=1.0)
        ax.annotate(f"{marker_hz:g} Hz", xy=(marker_hz, 1.0), xycoords=("data", "axes fraction"),
                    xytext=(3, -12), textcoords="offset points", fontsize=8, color=_RELEASE)
    ax.set_xlabel("frequency [Hz]")
    ax.set_ylabel(r"$|w/\eta|$ [dB re 1 s]")
    ax.grid(True, which="both", linewidth=0.3, alpha=0.6)
    ax.legend(fontsize=8)
    if title:
        ax.set_title(title, fontsize=11)
    _layout(fig, left=0.11, right=0.97, bottom=0.13, top=0.91)
    return fig


def margins(inertia: Sequence[float], curves: Mapping[str, Sequence[float]],
            marker_inertia: Optional[Mapping[str, float]] = None, title: str = "",
            ylabel: str = "gain margin [dB]") -> plt.Figure:
    """Stability margin of the PD loop of Eq. (17) against the human inertia J_h [kg m^2];
    curves[label] gives one margin per inertia (non-finite = unstable, not drawn)."""
    fig, ax = plt.subplots(figsize=(7.0, 4.0))
    j = np.asarray(inertia, dtype=float)
    styles = ["-", "--", "-.", ":"]
    for n, (label, values) in enumerate(curves.items()):
        v = np.asarray([np.nan if x is None else x for x in values], dtype=float)
        ax.semilogx(j, np.where(np.isfinite(v), v, np.nan), linewidth=1.4,
                    linestyle=styles[n % len(styles)], label=label)
    if marker_inertia:
        for label, value in marker_inertia.items():
            ax.axvline(value, color=_RELEASE, linestyle=":", linewidth=1.0)
            ax.annotate(label, xy=(value, 0.02), xycoords=("data", "axes fraction"),
                        xytext=(3, 2), textcoords="offset points", fontsize=8, rotation=90,
                        color=_RELEASE)
    ax.set_xlabel(r"human inertia $J_h$ [kg m$^2$]")
    ax.set_ylabel(ylabel)
    ax.grid(True, which="both", linewidth=0.3, alpha=0.6)
    ax.legend(fontsize=8)
    if title:
        ax.set_title(title, fontsize=11)
    _layout(fig, left=0.11, right=0.97, bottom=0.13, top=0.91)
    return fig


def sweep_heatmap(psi: Sequence[float], k_r: Sequence[float], rms: Sequence[Sequence[float]],
                  bound: Optional[Sequence[float]] = None, reference_rms: Optional[float] = None,
                  title: str = "") -> plt.Figure:
    """Per-period RMS error [Nm] of ILAR over a psi x k_r grid (rms[i][j] for psi[i], k_r[j]),
    shown in 1e-3 Nm on a log colour scale; non-finite cells (diverged runs) are hatched. bound[i]
    is the analytic stability limit on k_r for psi[i]; reference_rms is ILA's RMS (k_r = 0),
    printed in the title for comparison."""
    from matplotlib.colors import LogNorm

    p = np.asarray(psi, dtype=float)
    k = np.asarray(k_r, dtype=float)
    z = 1e3 * np.asarray(rms, dtype=float)
    fig, ax = plt.subplots(figsize=(7.5, 5.0))
    finite = z[np.isfinite(z) & (z > 0)]
    norm = LogNorm(vmin=finite.min(), vmax=finite.max()) if finite.size else None
    masked = np.ma.masked_invalid(z)
    mesh = ax.pcolormesh(np.arange(len(k) + 1), np.arange(len(p) + 1), masked, cmap="viridis_r",
                         norm=norm, shading="flat")
    for i in range(len(p)):
        for j in range(len(k)):
            if np.isfinite(z[i, j]):
                ax.text(j + 0.5, i + 0.5, f"{z[i, j]:.1f}", ha="center", va="center", fontsize=7,
                        color="white" if norm is not None and z[i, j] > np.sqrt(
                            norm.vmin * norm.vmax) else "black")
            else:
                ax.add_patch(plt.Rectangle((j, i), 1, 1, fill=False, hatch="xx",
                                           edgecolor="#aa0000", linewidth=0.0))
                ax.text(j + 0.5, i + 0.5, "div.", ha="center", va="center", fontsize=7,
                        color="#aa0000")
    ylabels = [f"{v:g}" for v in p]
    if bound is not None:
        # The bound is continuous in k_r while the cells are not: mark it in each row where it
        # falls, interpolating log k_r between the cell centres of the positive gains.
        b = np.asarray(bound, dtype=float)
        positive = np.where(k > 0)[0]
        label = "analytic stability bound on $k_r$"
        for i, value in enumerate(b):
            ylabels[i] += f"\n($k_r$ < {value:.3g})"
            if positive.size < 2 or not np.isfinite(value):
                continue
            lk = np.log(k[positive])
            if np.log(value) < lk[0] or np.log(value) > lk[-1]:
                continue
            x = np.interp(np.log(value), lk, positive + 0.5)
            ax.plot([x, x], [i + 0.05, i + 0.95], color="red", linewidth=2.0, label=label)
            label = None
        if label is None:
            ax.legend(fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.13), frameon=False)
    ax.set_xticks(np.arange(len(k)) + 0.5)
    ax.set_xticklabels([f"{v:g}" for v in k], fontsize=8)
    ax.set_yticks(np.arange(len(p)) + 0.5)
    ax.set_yticklabels(ylabels, fontsize=8)
    ax.set_xlabel(r"resonator gain $k_r$ [s/Nm]")
    ax.set_ylabel(r"resonator damping $\psi$ [-]")
    cbar = fig.colorbar(mesh, ax=ax)
    cbar.set_label(r"per-period RMS error [$10^{-3}$ Nm]")
    full = title
    if reference_rms is not None:
        full += f"\n(ILA, $k_r=0$: {1e3 * reference_rms:.1f}" + r"$\times 10^{-3}$ Nm)"
    if full:
        ax.set_title(full, fontsize=10)
    _layout(fig, left=0.17, right=0.99, bottom=0.17, top=0.89)
    return fig


def save(fig: plt.Figure, path: str, dpi: int = _DPI) -> None:
    """Writes a PNG and frees the figure."""
    fig.savefig(path, dpi=dpi)
    plt.close(fig)


# --- manifest-driven rendering (the `reproduce` entry point) -----------------------------------

def _trace(base: str, cache: Dict[str, Dict[str, np.ndarray]], name: str) -> Dict[str, np.ndarray]:
    if name not in cache:
        cache[name] = load_trace(os.path.join(base, name))
    return cache[name]


def render_figure(spec: Mapping, base: str, cache: Dict[str, Dict[str, np.ndarray]]) -> plt.Figure:
    """Builds one figure from its manifest entry (see docs/reproduction.md for the layout)."""
    kind = spec["kind"]
    title = spec.get("title", "")
    if kind == "four_panel":
        return four_panel(_trace(base, cache, spec["trace"]), release_time=spec.get("release_time"),
                          title=title, error_ylim=spec.get("error_ylim"))
    if kind == "step_grid":
        traces = [[_trace(base, cache, n) for n in row] for row in spec["traces"]]
        return step_grid(traces, spec["row_labels"], spec["column_labels"],
                         reaching_times=_none_to_nan(spec["reaching_times"])
                         if "reaching_times" in spec else None,
                         step_time=spec.get("step_time", 0.0),
                         annotations=spec.get("annotations"), title=title)
    if kind == "step_normalised":
        traces = [[_trace(base, cache, n) for n in row] for row in spec["traces"]]
        return step_normalised(traces, spec["row_labels"], spec["amplitudes"], title=title)
    if kind == "comparison":
        traces = [_trace(base, cache, n) for n in spec["traces"]]
        return comparison(traces, spec["labels"], quantity=spec.get("quantity", "error"),
                          title=title, annotations=spec.get("annotations"))
    if kind == "table4_bars":
        return table4_bars(spec["stats"], title=title, sigma=spec.get("sigma", 3.0),
                           paper=spec.get("paper"), order=spec.get("order"))
    if kind == "impact":
        traces = [_trace(base, cache, n) for n in spec["traces"]]
        return impact(traces, spec["labels"], peak_contact=spec.get("peak_contact"), title=title)
    if kind == "bode":
        return bode(spec["frequency_hz"], spec["magnitudes_db"], marker_hz=spec.get("marker_hz"),
                    title=title)
    if kind == "margins":
        return margins(spec["inertia"], spec["curves"], marker_inertia=spec.get("marker_inertia"),
                       title=title, ylabel=spec.get("ylabel", "gain margin [dB]"))
    if kind == "sweep_heatmap":
        return sweep_heatmap(spec["psi"], spec["k_r"], _none_to_nan(spec["rms"]),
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
        save(fig, os.path.join(directory, spec["file"]), dpi=int(manifest.get("dpi", _DPI)))
        count += 1
        if verbose:
            print(f"  plot {spec['file']:<28s} {time.perf_counter() - start:5.2f} s", flush=True)
    return count


def main(argv: Sequence[str]) -> int:
    if len(argv) != 3 or argv[1] != "reproduce":
        print("usage: plot.py reproduce DIR   (renders DIR/manifest.json)", file=sys.stderr)
        return 2
    # Headless and deterministic: the script never needs a display. (Importers keep their own
    # backend, e.g. a notebook's inline one.)
    plt.switch_backend("Agg")
    try:
        reproduce(argv[2])
    except (OSError, ValueError, KeyError) as error:
        print(f"plot.py: {error}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
