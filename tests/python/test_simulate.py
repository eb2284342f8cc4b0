"""seaforce.simulate: numpy columns by name, the metrics, other controllers, the GIL released."""

import gc
import sys
import threading
import time

import numpy as np
import pytest

import seaforce

COLUMNS = ["t", "tau_d", "tau_s", "tau_s_meas", "tau_m", "tau_m_delivered", "theta_m", "theta_h",
           "omega_m", "omega_h", "w", "tau_r", "tau_contact", "tau_human", "status"]


def test_columns_are_numpy_arrays_of_one_row_per_control_period(short_scenario):
    r = seaforce.simulate(short_scenario)
    rows = round(short_scenario.sim.duration * short_scenario.sim.control_rate)
    assert r.columns == COLUMNS and list(r) == COLUMNS and r.rows == rows == 1500
    for name in COLUMNS:
        column = r[name]
        assert isinstance(column, np.ndarray) and column.shape == (rows,), name
    assert r["t"].dtype == np.float64 and r["status"].dtype == np.uint16
    np.testing.assert_allclose(np.diff(r["t"]), 1.0 / 3000.0, rtol=1e-9)
    assert r["t"][0] == 0.0
    np.testing.assert_allclose(r["tau_d"], 0.2 * np.sin(2 * np.pi * 4.0 * r["t"]), atol=1e-12)
    assert np.all(np.isfinite(r["tau_s"])) and np.all(np.abs(r["tau_m"]) <= 2.0)


def test_columns_are_read_only_views_that_keep_the_result_alive(short_scenario):
    r = seaforce.simulate(short_scenario)
    tau_s = r["tau_s"]
    expected = tau_s.copy()
    with pytest.raises(ValueError):
        tau_s[0] = 1.0
    del r
    gc.collect()
    np.testing.assert_array_equal(tau_s, expected)


def test_missing_column_is_a_key_error_listing_the_columns(short_scenario):
    r = seaforce.simulate(short_scenario)
    with pytest.raises(KeyError, match="tau_x.*tau_d"):
        r["tau_x"]
    assert r.get("tau_x") is None and "tau_s" in r and "tau_x" not in r


def test_metrics_match_numpy_on_the_same_columns(short_scenario):
    r = seaforce.simulate(short_scenario)
    e = r["tau_s"] - r["tau_d"]
    m = r.metrics
    assert m.error.samples == r.rows
    assert m.error.rms == pytest.approx(np.sqrt(np.mean(e ** 2)), rel=1e-12)
    assert m.error.max_abs == pytest.approx(np.max(np.abs(e)), rel=1e-12)
    assert m.periodic.periods == 2  # 0.5 s of a 4 Hz reference
    np.testing.assert_array_equal(r.error, e)
    late = r.summarize((0.25, 0.5))
    assert late.periodic.periods == 1
    assert late.error.samples == 750


def test_simulate_accepts_a_path_a_dict_and_a_scenario(config_path):
    path = config_path("sine_hold_release.yaml")
    s = seaforce.load_config(path)
    a, b = seaforce.simulate(path), seaforce.simulate(s)
    np.testing.assert_array_equal(a["tau_s"], b["tau_s"])
    c = seaforce.simulate({"sim.duration": 0.1, "human.schedule": "held"})
    assert c.rows == 300 and c.scenario.sim.duration == 0.1


def test_a_cpp_controller_object_or_a_python_wrapper_reproduces_the_run(short_scenario):
    reference = seaforce.simulate(short_scenario)
    dt = 1.0 / short_scenario.sim.control_rate
    native = seaforce.simulate(short_scenario, seaforce.make_controller(short_scenario.controller, dt))
    np.testing.assert_array_equal(native["tau_s"], reference["tau_s"])

    class Wrapper:
        """A Python controller that delegates to the C++ law: the loop must be identical."""

        def __init__(self):
            self.law = seaforce.make_controller(short_scenario.controller, dt)
            self.calls = 0

        def reset(self):
            self.law.reset()

        def update(self, inp):
            self.calls += 1
            return self.law.update(inp)

    wrapper = Wrapper()
    wrapped = seaforce.simulate(short_scenario, wrapper)
    assert wrapper.calls == reference.rows
    for name in ("tau_s", "tau_m", "w", "status"):
        np.testing.assert_array_equal(wrapped[name], reference[name])


def test_a_python_controller_may_return_a_plain_torque(short_scenario):
    r = seaforce.simulate(short_scenario, type("Zero", (), {"update": lambda self, inp: 0.0})())
    assert np.all(r["tau_m"] == 0.0) and np.all(np.isnan(r["w"]))


def test_an_exception_in_a_python_controller_propagates_after_the_loop(short_scenario):
    class Failing:
        def __init__(self):
            self.calls = 0

        def update(self, inp):
            self.calls += 1
            if self.calls == 10:
                raise RuntimeError("controller broke at call 10")
            return 0.0

    failing = Failing()
    with pytest.raises(RuntimeError, match="controller broke at call 10"):
        seaforce.simulate(short_scenario, failing)
    assert failing.calls == 10  # not called again after the failure


def test_a_controller_with_another_period_is_rejected(short_scenario):
    c = seaforce.make_controller(short_scenario.controller, 1.0 / 1000.0)
    with pytest.raises(seaforce.ConfigError, match="does not match the scenario's control period"):
        seaforce.simulate(short_scenario, c)


def test_an_invalid_scenario_raises_config_error_before_running():
    with pytest.raises(seaforce.ConfigError, match="sim.duration"):
        seaforce.simulate({"sim.duration": -1.0})


def test_threads_can_simulate_at_once_with_the_same_results():
    scenarios = []
    for kind in ("ila", "ilar", "stw", "adaptive"):
        s = seaforce.Scenario()
        s.update({"controller.kind": kind, "sim.duration": 1.0, "human.release_time": 0.5})
        scenarios.append(s)
    sequential = [seaforce.simulate(s)["tau_s"].copy() for s in scenarios]
    parallel = [None] * len(scenarios)

    def run(i):
        parallel[i] = seaforce.simulate(scenarios[i])["tau_s"].copy()

    threads = [threading.Thread(target=run, args=(i,)) for i in range(len(scenarios))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for a, b in zip(sequential, parallel):
        np.testing.assert_array_equal(a, b)


@pytest.mark.skipif("mujoco" not in seaforce.plant_engines(), reason="built without MuJoCo")
def test_the_mujoco_engine_runs_from_python(short_scenario):
    builtin = seaforce.simulate(short_scenario)
    short_scenario.sim.engine = "mujoco"
    mujoco = seaforce.simulate(short_scenario)
    assert mujoco.scenario.sim.engine == "mujoco" and mujoco.rows == builtin.rows
    assert np.all(np.isfinite(mujoco["tau_s"]))
    # The same actuator in another engine: the tracking error is of the same size.
    assert 0.5 < mujoco.metrics.error.rms / builtin.metrics.error.rms < 2.0


def test_the_gil_is_released_while_the_cpp_loop_runs():
    # A second thread counts while the main thread is inside simulate(). It gives the GIL back at
    # every iteration (time.sleep(0)), so if simulate() held the GIL the counter could advance at
    # most a few times (forced switches before and after the call; a 2 s GIL-holding call let it
    # advance once); with the GIL released it counts for the whole run (over a thousand times
    # here, even on a loaded machine).
    s = seaforce.Scenario()
    s.update({"sim.duration": 30.0, "human.release_time": 1.0})
    counter = [0]
    stop = threading.Event()
    started = threading.Event()

    def count():
        started.set()
        while not stop.is_set():
            counter[0] += 1
            time.sleep(0)

    worker = threading.Thread(target=count)
    old_interval = sys.getswitchinterval()
    sys.setswitchinterval(1.0)  # no preemption of the main thread within the measured window
    try:
        worker.start()
        started.wait()
        before = counter[0]
        r = seaforce.simulate(s)
        during = counter[0] - before
    finally:
        stop.set()
        worker.join()
        sys.setswitchinterval(old_interval)
    assert r.rows == 90000
    assert during > 100, f"the counting thread advanced only {during} times during simulate()"
