#!/usr/bin/python3
"""Example 03: tracking error against the stiffness of the human holding the link, on the
measurement chain of the hold-and-release run. The human is a pure spring K (no damping, no
added inertia) on the wood frame, K from 0 to 100 Nm/rad: the hardest load, since nothing damps
the spring-frame resonance sqrt(K / J_W) / 2 pi (5.5 Hz for K = 0.3 Nm/rad, near the 4 Hz task).
ISM is in a true sliding regime, e'' + lambda1 e' + lambda2 e = 0 whatever the load: its error
stays small and nearly the same for every K. ILA lets the residual disturbance through its boundary layer
(w / eta = 1 / (s + alpha), Eq. (25) with k_r = 0), so it is invariant only where the filtered
acceleration estimate follows the link; like the passive PID and PD, it degrades at the
resonance. The last column is the spread max/min over K.

    PYTHONPATH=build/python /usr/bin/python3 examples/03_human_stiffness_sweep.py
"""

import os
import sys

import seaforce

CONFIGS = os.environ.get("SEAFORCE_CONFIG_DIR",
                         os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "configs"))
STIFFNESS = (0.0, 0.3, 1.0, 3.0, 10.0, 30.0, 100.0)  # [Nm/rad]
WINDOW = (0.5, 2.0)  # whole 4 Hz periods after the start [s]


def main():
    base = seaforce.load_config(os.path.join(CONFIGS, "sine_hold_release.yaml"), {
        "human.schedule": "held", "human.damping": 0.0, "human.inertia": 0.0,
        "sim.duration": 2.0})
    print(f"per-period RMS error [1e-3 Nm] over {WINDOW[0]:g}-{WINDOW[1]:g} s, "
          f"human stiffness K [Nm/rad]:")
    print(f"{'law':<5}" + "".join(f"{k:>8g}" for k in STIFFNESS) + f"{'max/min':>9}")
    for kind in ("ism", "ila", "pid", "pd"):
        row = []
        for k in STIFFNESS:
            s = base.copy()
            s.update({"controller.kind": kind, "human.stiffness": k})
            r = seaforce.simulate(s)
            row.append(r.summarize(WINDOW).periodic.rms_mean)
        print(f"{kind.upper():<5}" + "".join(f"{1e3 * x:8.2f}" for x in row) +
              f"{max(row) / min(row):9.2f}")
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except seaforce.ConfigError as error:
        print(f"configuration error: {error}", file=sys.stderr)
        sys.exit(1)
