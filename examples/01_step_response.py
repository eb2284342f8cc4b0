#!/usr/bin/python3
"""Example 01: torque steps with the frame held (Fig. 10). SM has a reaching phase whose length
grows with the step; ISM and ILA start on their integral surface (Eq. (20)), so their response
has the same shape, and the same reaching time, whatever the amplitude.

    PYTHONPATH=build/python /usr/bin/python3 examples/01_step_response.py
"""

import os
import sys

import seaforce

CONFIGS = os.environ.get("SEAFORCE_CONFIG_DIR",
                         os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "configs"))


def main():
    print(f"{'law':<4} {'step [Nm]':>9} {'reaching [ms]':>14} {'rise [ms]':>10} {'overshoot [%]':>14}")
    for kind in ("sm", "ism", "ila"):
        for amplitude in (0.5, 1.0):
            s = seaforce.load_config(os.path.join(CONFIGS, "step.yaml"),
                                     {"controller.kind": kind, "reference.amplitude": amplitude})
            r = seaforce.simulate(s)
            settings = seaforce.StepMetricsSettings(step_time=s.reference.start_time)
            m = seaforce.step_metrics(r["t"], r["tau_d"], r["tau_s"], settings)
            print(f"{kind.upper():<4} {amplitude:9.1f} {1e3 * m.reaching_time:14.1f} "
                  f"{1e3 * m.rise_time:10.1f} {100 * m.overshoot:14.2f}")
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except seaforce.ConfigError as error:
        print(f"configuration error: {error}", file=sys.stderr)
        sys.exit(1)
