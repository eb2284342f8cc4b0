"""Figures of seaforce runs (pure matplotlib + numpy): the paper's Section 5 and the sweeps.

Every function takes traces as dicts of numpy arrays keyed by the Trace column names (``t``,
``tau_d``, ``tau_s``, ``tau_m``, ...) or plain sequences of numbers, and returns a matplotlib
Figure; nothing here imports the compiled module. The seaforce commands draw through
``plot_commands.py`` beside this file (``simulate --plot``, ``sweep --plot``, ``reproduce``).

Units on the axes follow the paper: torques in Nm, their rates in Nm/s, errors in 1e-3 Nm.
"""

from __future__ import annotations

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
    """Stacked panels of one quantity ("error" = tau_s - tau_d in 1e-3 Nm, or any column, in the
    unit a trace file gives it) for several runs: used for the zero-switching-gain test."""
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
            # A trace file knows its columns' units; a plain mapping of arrays does not.
            unit = getattr(tr, "units", {}).get(quantity, "")
            ax.set_ylabel(f"{quantity} [{unit}]" if unit else quantity)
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


def _metric_scale(unit: str, values: np.ndarray) -> tuple:
    """(factor, axis unit): small torques read better in 1e-3 Nm, as in the paper's figures."""
    finite = np.abs(values[np.isfinite(values)])
    if unit not in ("", "-") and finite.size and finite.max() < 0.1:
        return 1e3, f"$10^{{-3}}$ {unit}"
    return 1.0, unit


def _parameter_ticks(values: Sequence[float]) -> list:
    return [f"{v:.3g}" for v in values]


def _parameter_label(parameter: Mapping) -> str:
    unit = parameter.get("unit", "")
    return f"{parameter['key']} [{unit}]" if unit else parameter["key"]


def sweep_distribution(values: Mapping[str, Sequence[float]], metric: str, unit: str,
                       diverged: Optional[Mapping[str, int]] = None,
                       title: str = "") -> plt.Figure:
    """The spread of one metric per controller over all its runs of a sweep (every grid point
    and Monte Carlo sample): a box (quartiles, whiskers at 1.5 IQR) over the individual runs.

    values[controller] holds the metric of its runs that did not diverge [unit]; diverged
    [controller] counts the others, written under the controller's name. Controllers keep the
    mapping's order."""
    names = list(values.keys())
    data = [np.asarray(values[n], dtype=float) for n in names]
    data = [d[np.isfinite(d)] for d in data]
    factor, axis_unit = _metric_scale(unit, np.concatenate(data) if data else np.zeros(0))
    fig, ax = plt.subplots(figsize=(max(4.5, 1.6 * len(names) + 2.0), 4.2))
    positions = np.arange(1, len(names) + 1)
    drawn = [i for i, d in enumerate(data) if d.size]
    if drawn:
        ax.boxplot([factor * data[i] for i in drawn], positions=positions[drawn], widths=0.5,
                   showfliers=False, medianprops={"color": _DESIRED},
                   boxprops={"color": _MEASURED}, whiskerprops={"color": _MEASURED},
                   capprops={"color": _MEASURED})
    for i in drawn:
        # Evenly spread, not random: the same sweep always gives the same picture.
        offsets = np.linspace(-0.15, 0.15, data[i].size) if data[i].size > 1 else np.zeros(1)
        ax.plot(positions[i] + offsets, factor * data[i], "o", color=_MEASURED, alpha=0.45,
                markersize=3.5, markeredgewidth=0)
    labels = []
    for n, d in zip(names, data):
        count = 0 if diverged is None else int(diverged.get(n, 0))
        labels.append(f"{n}\n({d.size} run{'s' if d.size != 1 else ''}"
                      + (f", {count} diverged)" if count else ")"))
    ax.set_xticks(positions)
    ax.set_xticklabels(labels, fontsize=9)
    ax.set_xlim(0.4, len(names) + 0.6)
    ax.set_ylabel(f"{metric} [{axis_unit}]" if axis_unit else metric)
    ax.grid(True, axis="y", linewidth=0.3, alpha=0.6)
    if title:
        ax.set_title(title, fontsize=10)
    _layout(fig, left=0.14, right=0.97, bottom=0.16, top=0.9)
    return fig


def sweep_over_grid(parameters: Sequence[Mapping], surfaces: Mapping[str, Sequence],
                    metric: str, unit: str,
                    diverged: Optional[Mapping[str, Sequence]] = None,
                    title: str = "") -> plt.Figure:
    """The metric over a one- or two-parameter grid, per controller.

    parameters: one or two dicts with ``key``, ``values``, ``log`` and optionally ``unit``
    (sweep.json's "parameters"). surfaces[controller] holds one value per grid point [unit], shaped like the
    grid (first parameter first); NaN where no run gave a value. diverged[controller], shaped
    the same, is true where every run diverged. One parameter: a line per controller with the
    diverged points marked on the axis. Two: a heat map per controller on a shared colour
    scale, the first parameter on the vertical axis, diverged cells hatched."""
    names = list(surfaces.keys())
    z = {n: np.asarray(surfaces[n], dtype=float) for n in names}
    factor, axis_unit = _metric_scale(unit, np.concatenate([v.ravel() for v in z.values()]))
    label = f"{metric} [{axis_unit}]" if axis_unit else metric
    div = {n: (np.zeros(z[n].shape, dtype=bool) if diverged is None or n not in diverged
               else np.asarray(diverged[n], dtype=bool)) for n in names}
    if len(parameters) == 1:
        p = parameters[0]
        x = np.asarray(p["values"], dtype=float)
        fig, ax = plt.subplots(figsize=(7.0, 4.2))
        markers = ["o", "s", "^", "D", "v", "P"]
        for k, n in enumerate(names):
            line, = ax.plot(x, factor * z[n], marker=markers[k % len(markers)], markersize=4,
                            linewidth=1.2, label=n)
            if div[n].any():
                ax.plot(x[div[n]], np.zeros(int(div[n].sum())), "x", color=line.get_color(),
                        markersize=8, clip_on=False, transform=ax.get_xaxis_transform())
        if any(d.any() for d in div.values()):
            ax.plot([], [], "x", color="black", label="diverged (on the axis)")
        if p.get("log"):
            ax.set_xscale("log")
        ax.set_xlabel(_parameter_label(p))
        ax.set_ylabel(label)
        ax.grid(True, which="both", linewidth=0.3, alpha=0.6)
        ax.legend(fontsize=8)
        if title:
            ax.set_title(title, fontsize=10)
        _layout(fig, left=0.13, right=0.97, bottom=0.13, top=0.9)
        return fig
    if len(parameters) != 2:
        raise ValueError(f"sweep_over_grid: {len(parameters)} parameters; it draws one or two")
    rows, cols = (np.asarray(p["values"], dtype=float) for p in parameters)
    finite = np.concatenate([factor * v[np.isfinite(v)] for v in z.values()])
    vmin, vmax = (finite.min(), finite.max()) if finite.size else (0.0, 1.0)
    width = 4.2 * len(names) + 1.4
    fig, axes = plt.subplots(1, len(names), figsize=(width, 4.6), squeeze=False)
    # Room on the right for the colour bar, in its own axes so that it never overlaps a map.
    fig.subplots_adjust(left=0.6 / width * 2.2, right=1.0 - 1.3 / width, bottom=0.22, top=0.85,
                        wspace=0.3)
    mesh = None
    for ax, n in zip(axes[0], names):
        values = factor * z[n].reshape(len(rows), len(cols))
        mesh = ax.pcolormesh(np.arange(len(cols) + 1), np.arange(len(rows) + 1),
                             np.ma.masked_invalid(values), cmap="viridis_r", vmin=vmin, vmax=vmax,
                             shading="flat")
        cells = div[n].reshape(len(rows), len(cols))
        for i in range(len(rows)):
            for j in range(len(cols)):
                if np.isfinite(values[i, j]):
                    if values.size <= 64:
                        dark = values[i, j] > 0.5 * (vmin + vmax)
                        ax.text(j + 0.5, i + 0.5, f"{values[i, j]:.3g}", ha="center",
                                va="center", fontsize=7, color="white" if dark else "black")
                    continue
                ax.add_patch(plt.Rectangle((j, i), 1, 1, fill=False, hatch="xx",
                                           edgecolor="#aa0000", linewidth=0.0))
                ax.text(j + 0.5, i + 0.5, "div." if cells[i, j] else "n/a", ha="center",
                        va="center", fontsize=7, color="#aa0000",
                        bbox={"facecolor": "white", "edgecolor": "none", "pad": 1.0})
        ax.set_xticks(np.arange(len(cols)) + 0.5)
        ax.set_xticklabels(_parameter_ticks(cols), fontsize=7, rotation=45)
        ax.set_yticks(np.arange(len(rows)) + 0.5)
        ax.set_yticklabels(_parameter_ticks(rows), fontsize=7)
        ax.set_xlabel(_parameter_label(parameters[1]))
        ax.set_title(n, fontsize=10)
    axes[0][0].set_ylabel(_parameter_label(parameters[0]))
    right = axes[0][-1].get_position()
    bar = fig.add_axes([right.x1 + 0.25 / width, right.y0, 0.18 / width, right.height])
    fig.colorbar(mesh, cax=bar).set_label(label)
    if title:
        fig.suptitle(title, fontsize=11)
    return fig


def save(fig: plt.Figure, path: str, dpi: int = _DPI) -> None:
    """Writes a PNG and frees the figure."""
    fig.savefig(path, dpi=dpi)
    plt.close(fig)
