"""The loop analyses against their closed forms: Eq. (17) and the corrected Eq. (25)."""

import cmath
import math

import numpy as np
import pytest

import seaforce

K, JM, JL = 1.04, 0.00041, 0.00025


def test_transfer_function_of_a_first_order_lag():
    g = seaforce.TransferFunction([1.0], [1.0, 1.0])
    t, y = g.step_response(2.0, 1e-3)
    np.testing.assert_allclose(y, 1.0 - np.exp(-t), atol=1e-12)
    np.testing.assert_allclose(g.poles(), [-1.0])
    assert g.dc_gain() == 1.0 and g.is_stable()
    f = g.frequency_response([1.0])
    assert f["magnitude"][0] == pytest.approx(1 / math.sqrt(2)) and f["phase"][0] == pytest.approx(-math.pi / 4)
    assert g(1j) == pytest.approx(1 / (1 + 1j))
    assert not seaforce.TransferFunction([1.0], [1.0, -1.0]).is_stable()


@pytest.mark.parametrize("human_inertia", [0.0, 0.0015, 0.05])
def test_sm_equivalent_loop_has_the_paper_gain_margin(human_inertia):
    s = seaforce.Scenario()
    lam = 2.0 * math.sqrt(K / JM)
    loop = seaforce.sm_equivalent_loop(s.controller.nominal, human_inertia, lam)
    c0 = 1.0 + JM / (JL + human_inertia)
    assert (loop.proportional_gain, loop.derivative_gain) == pytest.approx((-1.0, JM * lam / K))
    assert loop.load_coefficient() == pytest.approx(c0)
    assert seaforce.paper_gain_margin(loop) == pytest.approx(JM / (JL + human_inertia))
    assert seaforce.classical_gain_margin(loop) == pytest.approx(c0)
    expected = np.roots([JM / K, JM * lam / K, c0 - 1.0])
    np.testing.assert_allclose(np.sort_complex(seaforce.closed_loop_poles(loop)),
                               np.sort_complex(expected), rtol=1e-9)
    # F(s) of Eq. (17) evaluated against its formula.
    s_test = 30j
    f = seaforce.closed_loop_transfer(loop)
    kp, kd = -1.0, JM * lam / K
    assert f(s_test) == pytest.approx((kp + s_test * kd) / (JM / K * s_test ** 2 + s_test * kd + kp + c0))


def test_ism_equivalent_loop_has_no_proportional_action_and_is_stable():
    loop = seaforce.ism_equivalent_loop(seaforce.Scenario(), 0.01)
    assert loop.proportional_gain == 0.0
    assert loop.derivative_gain == pytest.approx(2.0 * math.sqrt(JM / K))
    assert seaforce.continuous_stable(loop)
    assert seaforce.classical_gain_margin(loop) == math.inf
    unstable = seaforce.PdLoop(human_inertia=0.01, derivative_gain=0.01)
    unstable.proportional_gain = -unstable.load_coefficient() - 0.1  # k_p < -c0
    assert not seaforce.continuous_stable(unstable)
    assert max(p.real for p in seaforce.closed_loop_poles(unstable)) > 0.0


def test_crossovers_have_unit_loop_gain():
    loop = seaforce.sm_equivalent_loop(seaforce.Scenario(), 0.0015, 2.0 * math.sqrt(K / JM))
    analysis = seaforce.crossover_analysis(loop)
    assert analysis.crossovers
    l_of_s = seaforce.loop_transfer(loop)
    for c in analysis.crossovers:
        assert abs(l_of_s(1j * c.omega)) == pytest.approx(1.0, rel=1e-9)
    assert analysis.delay_margin == min(c.delay for c in analysis.crossovers)


def test_fast_sampling_recovers_the_continuous_decay_rate():
    loop = seaforce.ism_equivalent_loop(seaforce.Scenario(), 0.01)
    fast = seaforce.SampledLoopSettings(control_rate=1e6, delay_samples=0,
                                        derivative=seaforce.DerivativeKind.SAMPLED_RATE)
    stability = seaforce.sampled_stability(loop, fast)
    dominant = max(p.real for p in seaforce.closed_loop_poles(loop))
    assert stability.stable and stability.decay_rate == pytest.approx(dominant, rel=1e-2)
    assert seaforce.sampled_state_matrix(loop).shape[0] == seaforce.sampled_state_matrix(loop).shape[1]
    assert seaforce.sampled_stability(loop).spectral_radius < 1.0


def corrected_coefficients(d):
    wr = 2 * math.pi * d.resonator_frequency
    alpha = d.switching_gain * (d.spring_stiffness / d.motor_inertia) / d.boundary_layer
    beta = d.switching_gain * (d.spring_stiffness / d.motor_inertia) * d.resonator_gain
    psi = d.resonator_damping
    return wr, alpha, beta, psi, (alpha + 2 * psi * wr, wr ** 2 + 2 * psi * wr * alpha, wr ** 2 * (alpha + beta))


def test_boundary_dynamics_follow_the_corrected_eq_25():
    s = seaforce.Scenario()
    assert seaforce.boundary_dynamics_from(s.controller).resonator_gain == 0.0  # ILA: no resonator
    s.controller.kind = "ilar"
    d = seaforce.boundary_dynamics_from(s.controller)
    assert (d.switching_gain, d.boundary_layer, d.resonator_gain) == (0.5, 20.0, 0.2)
    wr, alpha, beta, psi, (a, b, c) = corrected_coefficients(d)
    assert (d.alpha, d.beta, d.omega_r) == pytest.approx((alpha, beta, wr))
    coefficients = seaforce.boundary_denominator(d)
    assert (coefficients.a, coefficients.b, coefficients.c) == pytest.approx((a, b, c), rel=1e-12)
    g = seaforce.boundary_transfer(d)
    for s in (0.5j, 1j * wr, 3.0 + 40j):
        n = s * s + 2 * psi * wr * s + wr * wr
        assert g(s) == pytest.approx(n / (s ** 3 + a * s ** 2 + b * s + c), rel=1e-10)
    assert seaforce.ila_boundary_transfer(d)(5j) == pytest.approx(1 / (5j + alpha))
    assert seaforce.notch_depth(d) == pytest.approx(2 * psi * wr ** 2)
    assert abs(seaforce.resonator_notch(d)(1j * wr)) == pytest.approx(2 * psi * wr ** 2)


def test_resonator_gain_bound_is_the_routh_hurwitz_limit():
    d = seaforce.BoundaryDynamics(resonator_damping=0.3)
    wr, alpha, _, psi, _ = corrected_coefficients(d)
    bound = seaforce.resonator_gain_bound(d)
    k_over_jm = d.spring_stiffness / d.motor_inertia
    assert bound.lower == pytest.approx(-1.0 / d.boundary_layer)
    assert bound.upper == pytest.approx(
        2 * psi * (alpha ** 2 + 2 * psi * wr * alpha + wr ** 2) / (wr * d.switching_gain * k_over_jm))
    inside = seaforce.BoundaryDynamics(resonator_damping=0.3, resonator_gain=0.99 * bound.upper)
    outside = seaforce.BoundaryDynamics(resonator_damping=0.3, resonator_gain=1.01 * bound.upper)
    assert seaforce.boundary_stable(inside) and not seaforce.boundary_stable(outside)
    assert not seaforce.boundary_transfer(outside).is_stable()


def test_error_gain_at_resonance_compares_ilar_with_ila():
    d = seaforce.BoundaryDynamics()
    gain = seaforce.error_gain_at_resonance(d)
    wr = d.omega_r
    ilar = abs(seaforce.boundary_error_transfer(d)(1j * wr))
    ila = abs(seaforce.boundary_error_transfer(seaforce.BoundaryDynamics(resonator_gain=0.0))(1j * wr))
    assert gain.ilar == pytest.approx(ilar, rel=1e-9) and gain.ila == pytest.approx(ila, rel=1e-9)
    assert gain.relative == pytest.approx(ilar / ila, rel=1e-9)
    sweep = seaforce.boundary_sweep(d, [0.1, 0.9], [0.0, 0.2, 100.0])
    assert len(sweep) == 6 and sweep[0].resonator_damping == 0.1 and sweep[2].resonator_gain == 100.0
    assert not sweep[2].stable  # k_r = 100 is far beyond the bound


def test_pd_margin_sweep_sm_margin_vanishes_with_human_inertia():
    points = seaforce.pd_margin_sweep(seaforce.PdMarginSweepSettings(points=5))
    assert len(points) == 5
    mu = [p.sm.paper_gain_margin for p in points]
    assert all(x > y for x, y in zip(mu, mu[1:]))
    for p in points:
        assert p.sm.paper_gain_margin == pytest.approx(JM / (JL + p.human_inertia))
        assert p.ism.continuous_stable
