"""Every controller steppable from Python, through make_controller and the specific classes."""

import math

import numpy as np
import pytest

import seaforce

DT = 1.0 / 3000.0
KINDS = list(seaforce.controller_kinds())
LAW_OF = {kind: seaforce.controller_class(kind) for kind in KINDS}


def inputs(n, seed=3):
    """A seeded sequence of plausible measurements around a 4 Hz reference."""
    rng = np.random.default_rng(seed)
    for i in range(n):
        t = i * DT
        w = 2 * math.pi * 4.0
        yield seaforce.ControllerInput(
            tau_d=0.2 * math.sin(w * t), tau_d_dot=0.2 * w * math.cos(w * t),
            tau_d_ddot=-0.2 * w * w * math.sin(w * t), theta_m=0.15 * math.sin(w * t - 0.1) +
            rng.normal(0, 1e-3), theta_h=rng.normal(0, 1e-3), omega_m=rng.normal(0, 0.5),
            omega_h=rng.normal(0, 0.5), alpha_h=rng.normal(0, 50.0))


def test_controller_kinds_lists_every_law():
    assert list(seaforce.controller_kinds()) == KINDS


@pytest.mark.parametrize("kind", KINDS)
def test_each_law_class_has_the_fields_its_kinds_declare(kind):
    # Derived from the registry and the laws' visit(): every controller.* field of the kind is
    # an attribute of its law's Parameters with the declared unit in its doc, and from_config
    # gives a law configured with the scenario's values.
    cls = LAW_OF[kind]
    s = seaforce.Scenario()
    s.controller.kind = kind
    s.controller.torque_limit = 1.5
    names = [f.path.split(".", 1)[1] for f in seaforce.scenario_fields()
             if f.path.startswith("controller.") and kind in f.kinds and f.path.count(".") == 1]
    assert "torque_limit" in names and "nominal" not in names
    units = {f.path.split(".", 1)[1]: f.unit for f in seaforce.scenario_fields()
             if f.path.startswith("controller.") and kind in f.kinds}
    for name in names:
        doc = getattr(cls.Parameters, name).__doc__
        assert not units[name] or f"[{units[name]}]" in doc, (kind, name, doc)
    law = cls.from_config(s.controller, DT)
    assert set(names) <= set(law.parameters.to_dict())
    assert law.parameters.torque_limit == 1.5


@pytest.mark.parametrize("kind", KINDS)
def test_each_law_state_shows_every_declared_field_finite_after_stepping(kind):
    c = LAW_OF[kind].from_config({"kind": kind}, DT)
    for inp in inputs(100):
        c.update(inp)
    state = c.state.to_dict()
    assert state, kind

    def finite(value):
        if isinstance(value, dict):
            return all(finite(v) for v in value.values())
        return isinstance(value, bool) or math.isfinite(value)

    assert finite(state), (kind, state)


def test_controller_class_rejects_an_unknown_kind():
    with pytest.raises(ValueError, match="unknown controller kind 'pdd'"):
        seaforce.controller_class("pdd")


@pytest.mark.parametrize("kind", KINDS)
def test_make_controller_gives_bounded_finite_commands(kind):
    s = seaforce.Scenario()
    s.controller.kind = kind
    c = seaforce.make_controller(s.controller, DT)
    assert c.kind == kind and c.dt == DT
    for inp in inputs(300):
        out = c.update(inp)
        assert math.isfinite(out.tau_m) and abs(out.tau_m) <= s.controller.torque_limit
    assert isinstance(c.state, LAW_OF[kind].State)


@pytest.mark.parametrize("kind", KINDS)
def test_specific_class_from_config_steps_exactly_like_make_controller(kind):
    s = seaforce.Scenario()
    s.controller.kind = kind
    any_controller = seaforce.make_controller(s, DT)
    law = LAW_OF[kind].from_config(s.controller, DT)
    for inp in inputs(200):
        a, b = any_controller.update(inp), law.update(inp)
        assert a.tau_m == b.tau_m and a.status == b.status
        assert (math.isnan(a.w) and math.isnan(b.w)) or a.w == b.w


def test_integral_surface_starts_on_the_surface_with_equivalent_control_19():
    # ILA at its first update re-initialises the integral (Eq. (20)), so w = 0 and the command is
    # the equivalent control (19) with k_p = 0 (lambda2 = k/Jm): tau_d - k_d e' + Jm alpha_h.
    s = seaforce.Scenario()
    c = seaforce.make_controller(s.controller, DT)
    k, jm = 1.04, 0.00041
    lambda1 = 2.0 * math.sqrt(k / jm)
    out = c.update(seaforce.ControllerInput(tau_d=0.2, theta_m=0.1, omega_m=0.5, alpha_h=10.0))
    e_dot = k * 0.5
    expected = 0.2 - (jm / k) * lambda1 * e_dot + jm * 10.0
    assert out.w == 0.0
    assert out.tau_m == pytest.approx(expected, abs=1e-12)
    assert out.status.surface_reset


def test_equivalent_control_gains_follow_appendix_a():
    ism = seaforce.IntegralSlidingModeController()
    gains = ism.equivalent_control_gains
    assert gains.k_p == 0.0
    assert gains.k_d == pytest.approx(0.00041 / 1.04 * 2.0 * math.sqrt(1.04 / 0.00041), rel=1e-12)


def test_non_finite_input_gives_zero_torque_and_a_status_flag():
    for kind in KINDS:
        c = seaforce.make_controller({"kind": kind}, DT)
        out = c.update(seaforce.ControllerInput(tau_d=float("nan"), theta_m=0.1))
        assert out.tau_m == 0.0 and out.status.invalid_input, kind
        assert out.status.has(seaforce.StatusFlag.INVALID_INPUT)


def test_parameters_are_plain_structs_with_defaults_and_validation():
    p = seaforce.IntegralSlidingModeController.Parameters(
        boundary=seaforce.BoundaryKind.LINEAR_RESONATOR, switching_gain=0.4)
    assert p.resonator.frequency == 4.0 and p.nominal.spring_stiffness == 1.04
    ilar = seaforce.IntegralSlidingModeController(p, DT)
    assert ilar.parameters.boundary == seaforce.BoundaryKind.LINEAR_RESONATOR
    assert ilar.parameters.lambda2 == pytest.approx(1.04 / 0.00041)  # resolved from NaN
    bad = seaforce.IntegralSlidingModeController.Parameters(switching_gain=-1.0)
    with pytest.raises(seaforce.ConfigError, match="controller.switching_gain = -1"):
        seaforce.IntegralSlidingModeController(bad, DT)
    with pytest.raises(TypeError, match="unexpected keyword argument 'switching_gian'"):
        seaforce.SlidingModeController.Parameters(switching_gian=1.0)
    assert seaforce.PassivePidController.Parameters(p_gain=1.3).to_dict()["p_gain"] == 1.3


def test_configuration_errors_name_the_controller_field():
    with pytest.raises(seaforce.ConfigError, match="controller.boundary_layer"):
        seaforce.make_controller({"boundary_layer": -5.0}, DT)
    with pytest.raises(seaforce.ConfigError, match="unknown key 'controller.switching_gian'"):
        seaforce.make_controller({"switching_gian": 1.0}, DT)
    with pytest.raises(TypeError, match="controller section"):
        seaforce.make_controller(seaforce.Scenario().plant, DT)


def test_reset_returns_the_controller_to_its_initial_behaviour():
    c = seaforce.make_controller({"kind": "adaptive"}, DT)
    first = [c.update(inp).tau_m for inp in inputs(50)]
    c.reset()
    again = [c.update(inp).tau_m for inp in inputs(50)]
    assert first == again
    assert c.state.initialized
