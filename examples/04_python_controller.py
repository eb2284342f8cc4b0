#!/usr/bin/python3
"""Example 04: a force controller written in Python drives the C++ plant. The controller is a
PD on the spring-torque error with the reference fed forward,

    tau_m = tau_d + P (tau_d - tau_s) + D (tau_d' - tau_s'),

tau_s and tau_s' measured through the nominal stiffness from the encoders and the velocity
estimates. It runs twice: stepped by hand on seaforce.SimulatedSea (the loop a real-time
program would run), and handed to seaforce.simulate, which records the full trace. Both give the
same torques; examples/04_python_controller.cpp is the same controller as a C++ class.

    PYTHONPATH=build/python /usr/bin/python3 examples/04_python_controller.py [--plot f.png]
"""

import argparse
import os
import sys

import numpy as np

import seaforce

CONFIGS = os.environ.get("SEAFORCE_CONFIG_DIR",
                         os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "configs"))


class PdController:
    """Any object with update(ControllerInput) -> ControllerOutput (or a torque) will do."""

    def __init__(self, nominal_stiffness, p_gain=10.0, d_gain=0.13, torque_limit=2.0):
        self.k, self.p, self.d, self.limit = nominal_stiffness, p_gain, d_gain, torque_limit

    def reset(self):
        pass  # no state

    def update(self, inp):
        tau_s, tau_s_dot = inp.spring_torque(self.k)
        tau = inp.tau_d + self.p * (inp.tau_d - tau_s) + self.d * (inp.tau_d_dot - tau_s_dot)
        return seaforce.ControllerOutput(tau_m=min(max(tau, -self.limit), self.limit))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--plot", help="write the four-panel figure to this PNG")
    args = parser.parse_args()

    s = seaforce.load_config(os.path.join(CONFIGS, "step.yaml"))
    pd = PdController(s.controller.nominal.spring_stiffness)

    # 1. By hand: measure, add the reference, update, step.
    sea = seaforce.SimulatedSea(s)
    reference = seaforce.ReferenceGenerator(s)
    periods = round(s.sim.duration * s.sim.control_rate)
    by_hand = np.empty(periods)
    for i in range(periods):
        r = reference.sample(sea.time)
        inp = sea.measure()
        inp.tau_d, inp.tau_d_dot, inp.tau_d_ddot = r.tau_d, r.tau_d_dot, r.tau_d_ddot
        by_hand[i] = sea.spring_torque
        sea.step(pd.update(inp).tau_m)

    # 2. Through simulate(): the same loop, recorded as a trace.
    result = seaforce.simulate(s, controller=pd)
    assert np.array_equal(by_hand, result["tau_s"]), "the two loops must agree"

    m = seaforce.step_metrics(result["t"], result["tau_d"], result["tau_s"],
                              seaforce.StepMetricsSettings(step_time=s.reference.start_time))
    late = result["t"] >= s.sim.duration - 0.1
    steady = np.mean(result.error[late])
    print(f"Python PD (P = {pd.p:g}, D = {pd.d:g} s) on '{s.name}': "
          f"{s.reference.amplitude:g} Nm step at {s.reference.start_time:g} s")
    print(f"  reaching time (5 % band) {1e3 * m.reaching_time:.1f} ms, "
          f"rise time {1e3 * m.rise_time:.1f} ms, overshoot {100 * m.overshoot:.2f} %")
    print(f"  steady error over the last 0.1 s {1e3 * steady:.2f}e-3 Nm "
          f"(friction bound F_c / (1 + P) = {1e3 * s.plant.motor_friction / (1 + pd.p):.2f}e-3 Nm)")
    print(f"  stepped by hand and through simulate(): {periods} identical periods")
    if args.plot:
        seaforce.plot.save(result.plot(title="Python PD"), args.plot)
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except seaforce.ConfigError as error:
        print(f"configuration error: {error}", file=sys.stderr)
        sys.exit(1)
