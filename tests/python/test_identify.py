"""seaforce.identify(): the plant and the hand that made a quantised, noisy log are recovered
from the log alone (tests/identification/identification_test.cpp's cases, from Python), a field
the log cannot tell is reported as such and not written, and a log as a CSV file or as arrays
gives the same fit."""

import math

import numpy as np
import pytest

import seaforce

# A held hand, a chirp from 1 to 15 Hz, the prototype's encoders (0.018 deg) with 2e-5 rad of
# noise on top: two seconds of a bench log.
TRUTH = {"human.schedule": "held", "plant.spring_stiffness": 1.2, "plant.motor_inertia": 0.00045,
         "plant.motor_friction": 0.05, "plant.torque_constant": 0.4, "human.stiffness": 8.0,
         "human.damping": 0.12, "human.inertia": 0.002, "reference.kind": "chirp",
         "reference.amplitude": 0.2, "reference.frequency": 1.0, "reference.frequency_end": 15.0,
         "sensors.encoder_resolution_deg": 0.018, "sensors.angle_noise": 2e-5,
         "sim.duration": 2.0,
         # The controller (and the drive's current) use the datasheet values, not the truth.
         "controller.nominal.spring_stiffness": 1.04, "controller.nominal.motor_inertia": 0.00041,
         "controller.nominal.link_inertia": 0.00025, "controller.nominal.torque_constant": 0.42}


def scenario(**changes):
    fields = dict(TRUTH)
    fields.update({k.replace("__", "."): v for k, v in changes.items()})
    return seaforce.Scenario.from_dict(fields)


def started_off(truth, factors):
    start = truth.copy()
    start.update({path: truth.get(path) * f for path, f in factors.items()})
    return start


@pytest.fixture(scope="module")
def log():
    return seaforce.simulate_logged_run(scenario())


def test_the_log_is_what_the_encoders_read(log):
    assert sorted(log) == ["t", "tau_d", "tau_m", "theta_h", "theta_m"]
    assert log["t"].shape == (6000,)
    count = math.radians(0.018)
    # Readings are whole counts plus the noise: their distance to the count grid is at most a
    # few noise standard deviations, far below half a count.
    offset = np.abs(log["theta_m"] / count - np.round(log["theta_m"] / count)) * count
    assert np.max(offset) < 6 * 2e-5 < 0.5 * count


def test_recovers_the_plant_from_a_quantised_noisy_log(log):
    truth = scenario()
    start = started_off(truth, {"plant.spring_stiffness": 1.3, "plant.motor_inertia": 0.75,
                                "plant.motor_friction": 1.6, "plant.torque_constant": 1.15})
    r = seaforce.identify(start, log, {"plant.spring_stiffness": (0.3, 3),
                                       "plant.motor_inertia": None,
                                       "plant.motor_friction": (0, 0.5),
                                       "plant.torque_constant": None})
    assert r.converged, r.solver["message"]
    assert r.identified == list(r.values)
    for path, estimate in r.values.items():
        true = truth.get(path)
        # 1 % for the spring, inertia and torque constant, 5 % for the Coulomb friction.
        tolerance = 0.05 if path == "plant.motor_friction" else 0.01
        assert abs(estimate - true) < tolerance * true, path
        lo, hi = r.intervals[path]
        assert lo < estimate < hi
        assert r.scenario.get(path) == estimate
    # What is left is the encoder's quantisation (0.018 deg / sqrt(12) = 9.1e-5 rad) and noise.
    for signal, (initial, fitted) in r.residual.items():
        assert fitted < 1.0e-4 < 3 * fitted < initial, signal
    assert r.signals["theta_m"]["measured"].shape == r.t.shape == (6000,)
    assert r.scenario.controller.nominal.spring_stiffness == start.controller.nominal.spring_stiffness


def test_update_nominal_hands_the_identified_plant_to_the_controller(log):
    start = started_off(scenario(), {"plant.spring_stiffness": 1.3})
    r = seaforce.identify(start, log, ["plant.spring_stiffness"], update_nominal=True)
    assert r.nominal_updated == ["controller.nominal.spring_stiffness"]
    assert r.scenario.controller.nominal.spring_stiffness == r.values["plant.spring_stiffness"]


def test_hand_inertia_of_a_link_that_never_moves_is_not_given_a_number():
    # Held rigidly (K = 10^4 Nm/rad) the link moves less than one encoder count: nothing in the
    # log depends on the hand's inertia, the spring still shows.
    truth = scenario(human__stiffness=10000.0)
    log = seaforce.simulate_logged_run(truth)
    start = started_off(truth, {"plant.spring_stiffness": 1.2, "human.inertia": 2.0})
    r = seaforce.identify(start, log, {"plant.spring_stiffness": None, "human.inertia": None})
    assert r.converged
    assert r.identifiability == {"plant.spring_stiffness": "identified",
                                 "human.inertia": "below_resolution"}
    assert abs(r.values["plant.spring_stiffness"] - 1.2) < 0.012
    e = r.estimates["human.inertia"]
    assert e["effect_counts"] < 1 and math.isnan(e["standard_error"]) and e["reason"]
    assert r.identified == ["plant.spring_stiffness"]
    # Not written as if it were known: the scenario keeps the starting value.
    assert r.scenario.human.inertia == start.human.inertia


def test_a_run_without_motion_identifies_nothing():
    truth = scenario(reference__kind="zero", sensors__angle_noise=0.0)
    r = seaforce.identify(truth, seaforce.simulate_logged_run(truth),
                          ["human.inertia", "plant.motor_inertia"])
    assert set(r.identifiability.values()) == {"no_effect"}
    assert r.identified == []


def test_a_csv_log_gives_the_fit_of_its_arrays(tmp_path, log):
    # The column names of `seaforce run`, in a file.
    path = tmp_path / "log.csv"
    columns = ["time", "tau_command", "theta_m", "theta_h"]
    data = np.column_stack([log["t"], log["tau_m"], log["theta_m"], log["theta_h"]])
    np.savetxt(path, data, delimiter=",", header=",".join(columns), comments="", fmt="%.17g")
    read = seaforce.read_logged_run(str(path))
    for name in ("t", "tau_m", "theta_m", "theta_h"):
        assert np.array_equal(read[name], log[name]), name
    start = started_off(scenario(), {"plant.spring_stiffness": 1.3})
    a = seaforce.identify(start, path, ["plant.spring_stiffness"])
    b = seaforce.identify(start, log, ["plant.spring_stiffness"])
    assert a.values == b.values and a.intervals == b.intervals


def test_bad_logs_and_options_are_refused(log):
    s = scenario()
    broken = dict(log)
    broken["theta_m"] = log["theta_m"].copy()
    broken["theta_m"][7] = np.nan
    with pytest.raises(ValueError, match="theta_m is not finite at row 7"):
        seaforce.identify(s, broken, ["plant.spring_stiffness"])
    with pytest.raises(ValueError, match="no column 'tau_m' or 'tau_command'"):
        seaforce.identify(s, {k: v for k, v in log.items() if k != "tau_m"},
                          ["plant.spring_stiffness"])
    short = dict(log, theta_h=log["theta_h"][:-1])
    with pytest.raises(ValueError, match="theta_h has 5999 rows"):
        seaforce.identify(s, short, ["plant.spring_stiffness"])
    with pytest.raises(seaforce.ConfigError, match="controller"):
        seaforce.identify(s, log, ["controller.switching_gain"])
    with pytest.raises(seaforce.ConfigError, match="angles, spring_torque"):
        seaforce.identify(s, log, ["plant.spring_stiffness"], output="torque")
    other_rate = s.copy()
    other_rate.sim.control_rate = 2000.0
    with pytest.raises(seaforce.ConfigError, match="does not match the log"):
        seaforce.identify(other_rate, log, ["plant.spring_stiffness"])
