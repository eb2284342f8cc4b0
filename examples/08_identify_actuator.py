#!/usr/bin/python3
"""Example 08: identifying the actuator and the hand from a log. The "hardware" is a simulation
whose truth we know: a held hand driven by a 1-15 Hz chirp, the prototype's encoders (0.018 deg
a count) with 2e-5 rad of noise on top. From the log alone (command and encoder readings), six
plant and hand fields are fitted from starts 25-40 % off; then, with the hand holding the link
rigidly, the hand's inertia is reported as not identifiable instead of being given a number.

    PYTHONPATH=build/python /usr/bin/python3 examples/08_identify_actuator.py
"""

import seaforce

TRUTH = {"human.schedule": "held", "plant.spring_stiffness": 1.2, "plant.motor_inertia": 0.00045,
         "plant.motor_friction": 0.05, "plant.torque_constant": 0.4, "human.stiffness": 8.0,
         "human.damping": 0.12, "human.inertia": 0.002, "reference.kind": "chirp",
         "reference.amplitude": 0.2, "reference.frequency": 1.0, "reference.frequency_end": 15.0,
         "sensors.encoder_resolution_deg": 0.018, "sensors.angle_noise": 2e-5,
         "sim.duration": 2.0,
         # The controller (and the drive's current) use the datasheet values, not the truth.
         "controller.nominal.spring_stiffness": 1.04, "controller.nominal.motor_inertia": 0.00041,
         "controller.nominal.link_inertia": 0.00025, "controller.nominal.torque_constant": 0.42}
# The starting guesses: each fitted field off by this factor.
START = {"plant.spring_stiffness": 1.3, "plant.motor_inertia": 0.75, "plant.motor_friction": 1.6,
         "human.stiffness": 0.7, "human.damping": 1.4, "human.inertia": 0.6}
BOUNDS = {"plant.motor_friction": (0, 0.5)}  # the others: their fields' allowed ranges


def started_off(truth, factors):
    start = truth.copy()
    start.update({path: truth.get(path) * f for path, f in factors.items()})
    return start


def main():
    truth = seaforce.Scenario.from_dict(TRUTH)
    log = seaforce.simulate_logged_run(truth)  # the command and the quantised, noisy readings
    r = seaforce.identify(started_off(truth, START), log,
                          {path: BOUNDS.get(path) for path in START})
    print(f"{len(log['t'])} rows; {r.solver['termination']} after {r.solver['iterations']} "
          f"iterations, {r.solver['simulations']} replays")
    print(f"{'field':<24}{'true':>10}{'start':>10}{'estimate':>12}{'error':>9}  95 % interval")
    for path, estimate in r.values.items():
        true = truth.get(path)
        lo, hi = r.intervals[path]
        print(f"{path:<24}{true:>10.4g}{r.estimates[path]['initial']:>10.4g}{estimate:>12.6g}"
              f"{100 * (estimate / true - 1):>+8.4f}%  [{lo:.6g}, {hi:.6g}] "
              f"{r.identifiability[path]}")
    for signal, (initial, fitted) in r.residual.items():
        print(f"residual RMS {signal}: {initial:.4g} -> {fitted:.4g} {r.units[signal]}")

    # The hand holds the link rigidly: the link moves less than an encoder count.
    stiff = truth.copy()
    stiff.human.stiffness = 10000.0
    log = seaforce.simulate_logged_run(stiff)
    r = seaforce.identify(started_off(stiff, {"plant.spring_stiffness": 1.2,
                                              "human.inertia": 2.0}),
                          log, {"plant.spring_stiffness": None, "human.inertia": None})
    print("a hand that holds the link rigidly (human.stiffness = 10000 Nm/rad):")
    for path, label in r.identifiability.items():
        e = r.estimates[path]
        print(f"  {path}: {label} ({e['effect_counts']:.3g} counts for a 20 % change)"
              + (f", estimate {e['estimate']:.6g}" if label == "identified" else ""))
    print(f"  written to the identified scenario: {', '.join(r.identified)}; human.inertia "
          f"stays at its start {r.scenario.human.inertia:g}")


if __name__ == "__main__":
    main()
