#!/usr/bin/python3
"""Example 02: every controller on the hold-and-release run of Figs. 4-9 (4 Hz, 0.2 Nm sine; the
wood frame held by hand, then released). Prints the RMS tracking error of each reference period,
held and released, in 1e-3 Nm. The adaptive controller (AD) tracks its reference model (26) by
design, so its error is taken against tau_r (marked *).

    PYTHONPATH=build/python /usr/bin/python3 examples/02_hold_release_comparison.py [--plot f.png]
"""

import argparse
import math
import os
import sys

import seaforce

CONFIGS = os.environ.get("SEAFORCE_CONFIG_DIR",
                         os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "configs"))
KINDS = ("sm", "ism", "ila", "ilar", "stw", "pid", "pd", "adaptive")


def windows(s):
    """Whole reference periods before the release (after the first) and after it [s]."""
    period = 1.0 / s.reference.frequency
    release = s.human.release_time
    held = (period, period * math.floor(release / period))
    released = (period * math.ceil(release / period), s.sim.duration)
    return held, released


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--plot", help="write the four-panel figure of ILAR to this PNG")
    args = parser.parse_args()

    base = seaforce.load_config(os.path.join(CONFIGS, "sine_hold_release.yaml"))
    held, released = windows(base)
    print(f"{base.name}: release at {base.human.release_time:g} s; per-period RMS error "
          f"[1e-3 Nm], held {held[0]:g}-{held[1]:g} s | released {released[0]:g}-{released[1]:g} s")
    print(f"{'law':<9}{'held':>13}{'released':>13}   per period")
    for kind in KINDS:
        s = base.copy()
        s.controller.kind = kind
        r = seaforce.simulate(s)
        # AD's error is e = tau_s - tau_r (Appendix B), the others' e = tau_s - tau_d.
        target = r["tau_r"] if kind == "adaptive" else r["tau_d"]
        f = s.reference.frequency
        before = seaforce.periodic_error_statistics(r["t"], target, r["tau_s"], f, held)
        after = seaforce.periodic_error_statistics(r["t"], target, r["tau_s"], f, released)
        periods = " ".join(f"{1e3 * x:.1f}" for x in before.rms) + " | " + \
            " ".join(f"{1e3 * x:.1f}" for x in after.rms)
        label = kind.upper() + ("*" if kind == "adaptive" else "")
        print(f"{label:<9}{1e3 * before.rms_mean:7.1f} +-{1e3 * before.rms_std:4.1f}"
              f"{1e3 * after.rms_mean:7.1f} +-{1e3 * after.rms_std:4.1f}   {periods}")
        if args.plot and kind == "ilar":
            seaforce.plot.save(r.plot(), args.plot)
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except seaforce.ConfigError as error:
        print(f"configuration error: {error}", file=sys.stderr)
        sys.exit(1)
