"""The step-by-step plant: a controller written in Python drives the C++ SimulatedSea."""

import numpy as np
import pytest

import seaforce


def step_scenario(**changes):
    s = seaforce.Scenario.from_dict({
        "reference": {"kind": "step", "amplitude": 0.5, "start_time": 0.1},
        "human": {"schedule": "held"},
        "sim": {"duration": 0.6},
    })
    s.update(changes)
    return s


class PythonPd:
    """tau_m = tau_d + P (tau_d - tau_s) + D (tau_d' - tau_s'), tau_s and its rate measured
    through the nominal stiffness from the encoders and velocity estimates."""

    def __init__(self, stiffness, p_gain=10.0, d_gain=0.13):
        self.k, self.p, self.d = stiffness, p_gain, d_gain

    def update(self, inp):
        tau_s, tau_s_dot = inp.spring_torque(self.k)
        return inp.tau_d + self.p * (inp.tau_d - tau_s) + self.d * (inp.tau_d_dot - tau_s_dot)


def run(sea, reference, controller, periods):
    t, tau_d, tau_s = np.empty(periods), np.empty(periods), np.empty(periods)
    for i in range(periods):
        t[i] = sea.time
        r = reference.sample(sea.time)
        inp = sea.measure()
        inp.tau_d, inp.tau_d_dot, inp.tau_d_ddot = r.tau_d, r.tau_d_dot, r.tau_d_ddot
        out = controller.update(inp)
        tau_d[i], tau_s[i] = r.tau_d, sea.spring_torque
        sea.step(out if isinstance(out, float) else out.tau_m)
    return t, tau_d, tau_s


def test_python_pd_tracks_a_step_on_the_cpp_plant():
    s = step_scenario()
    sea, reference = seaforce.SimulatedSea(s), seaforce.ReferenceGenerator(s)
    pd = PythonPd(s.controller.nominal.spring_stiffness)
    t, tau_d, tau_s = run(sea, reference, pd, 1800)
    assert sea.steps == 1800 and sea.time == pytest.approx(0.6)

    step = seaforce.step_metrics(t, tau_d, tau_s, seaforce.StepMetricsSettings(step_time=0.1))
    # (Jm/k) s^2 + D s + (1 + P) with P = 10, D = 0.13: nearly critically damped at 167 rad/s,
    # 5 % settling in about 29 ms; the delay and friction may stretch it a little.
    assert step.reaching_time < 0.06
    assert step.overshoot < 0.05
    # In steady state the motor sticks once the command is within the Coulomb friction F_c of
    # the spring torque: |e| <= F_c / (1 + P), plus a few encoder quanta k * 0.018 deg.
    late = t > 0.4
    quantum = s.plant.spring_stiffness * np.deg2rad(s.sensors.encoder_resolution_deg)
    bound = s.plant.motor_friction / (1.0 + pd.p) + 3 * quantum
    assert np.max(np.abs(tau_s[late] - tau_d[late])) < bound


def test_without_feedback_the_same_loop_does_not_track():
    # The test above can fail: with P = D = 0 the step is only fed forward, and the held hand
    # (10 Nm/rad) and friction leave the torque off by more than the bound.
    s = step_scenario()
    sea, reference = seaforce.SimulatedSea(s), seaforce.ReferenceGenerator(s)
    t, tau_d, tau_s = run(sea, reference, PythonPd(1.04, p_gain=0.0, d_gain=0.0), 1800)
    late = t > 0.4
    assert np.max(np.abs(tau_s[late] - tau_d[late])) > s.plant.motor_friction / 11.0


def test_stepping_with_a_cpp_controller_from_python_reproduces_simulate(short_scenario):
    reference_run = seaforce.simulate(short_scenario)
    sea = seaforce.SimulatedSea(short_scenario)
    controller = seaforce.make_controller(short_scenario.controller, sea.period)
    t, tau_d, tau_s = run(sea, seaforce.ReferenceGenerator(short_scenario), controller,
                          reference_run.rows)
    np.testing.assert_array_equal(t, reference_run["t"])
    np.testing.assert_array_equal(tau_s, reference_run["tau_s"])


def test_measure_reset_and_state():
    s = step_scenario()
    sea = seaforce.SimulatedSea(s)
    first = sea.measure()
    assert (first.tau_d, first.theta_m, first.theta_h) == (0.0, 0.0, 0.0)
    for _ in range(30):
        sea.step(0.5)
    assert sea.true_state.theta_m > 0.0 and sea.spring_torque > 0.0
    assert sea.delivered_motor_torque == pytest.approx(0.5)
    sea.reset()
    assert sea.time == 0.0 and sea.steps == 0 and sea.true_state == seaforce.SeaState()


def test_reference_generator_matches_the_trace(short_scenario):
    r = seaforce.simulate(short_scenario)
    reference = seaforce.ReferenceGenerator(short_scenario)
    np.testing.assert_array_equal(reference(r["t"]), r["tau_d"])
    assert reference.sample(1.0 / 48.0).tau_d == pytest.approx(0.2 * np.sin(np.pi / 6.0))


def test_simulated_sea_validates_its_scenario():
    with pytest.raises(seaforce.ConfigError, match="sim.duration"):
        seaforce.SimulatedSea({"sim.duration": 0.0})
