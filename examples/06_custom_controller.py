#!/usr/bin/python3
"""Example 06: a law added through the registry (docs/extending.md), the disturbance observer
(kind "dob"), used from Python in both ways a law can be: as its own class, which the module
derives from the registry with nothing written for it, and as a scenario's controller.kind like
every other kind. On the held 4 Hz sine of configs/sine_held.yaml the motor's Coulomb friction is
the disturbance: the observer removes most of the error that the same PD without it
(observer_bandwidth = 0) leaves, and that the paper's passive PD leaves too.

    PYTHONPATH=build/python /usr/bin/python3 examples/06_custom_controller.py
"""

import os
import sys

import seaforce

CONFIGS = os.environ.get("SEAFORCE_CONFIG_DIR",
                         os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "configs"))
SINE_HELD = os.path.join(CONFIGS, "sine_held.yaml")


def held_rms(result):
    """The mean of the per-period RMS errors over whole periods after the first [Nm]."""
    s = result.scenario
    period = 1.0 / s.reference.frequency
    stats = seaforce.periodic_error_statistics(result["t"], result["tau_d"], result["tau_s"],
                                               s.reference.frequency, (period, s.sim.duration))
    return stats.rms_mean


def main():
    base = seaforce.load_config(SINE_HELD, {"sim.duration": 3})

    # The law as a class: the attributes of its Parameters and State come from its visit().
    cls = seaforce.controller_class("dob")
    p = cls.Parameters(nominal=seaforce.NominalModel(**base.controller.nominal.to_dict()))
    dob = cls(p, 1.0 / base.sim.control_rate)
    print(f"{cls.__name__}: P = {p.p_gain:g}, D = {p.d_gain:g} s, "
          f"Q-filter at {p.observer_bandwidth:g} Hz")
    r = seaforce.simulate(base, dob)
    print(f"  as an object on {base.name}: held RMS error {1e3 * held_rms(r):.2f} mNm")

    # The same law as a scenario's controller.kind, against the PD it contains and the paper's PD.
    print(f"{'controller':<28} {'RMS error [mNm]':>22} {'RMS, no friction':>22}")
    runs = [("dob", {"controller.kind": "dob"}),
            ("dob, observer_bandwidth=0",
             {"controller.kind": "dob", "controller.observer_bandwidth": 0}),
            ("pd", {"controller.kind": "pd"})]
    for label, overrides in runs:
        rms = []
        for friction in (None, 0.0):
            settings = {"sim.duration": 3, **overrides}
            if friction is not None:
                settings["plant.motor_friction"] = friction
            rms.append(held_rms(seaforce.simulate(seaforce.load_config(SINE_HELD, settings))))
        print(f"{label:<28} {1e3 * rms[0]:22.2f} {1e3 * rms[1]:22.2f}")
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except seaforce.ConfigError as error:
        print(f"configuration error: {error}", file=sys.stderr)
        sys.exit(1)
