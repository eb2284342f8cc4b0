"""The analysis code and the discrete filters against SciPy (Debian's python3-scipy), an
independent implementation of the same mathematics.

Tolerances (relative to the largest magnitude of the quantity compared unless stated):
  realisation:          transfer function of (A, B, C, D), coefficient by coefficient, and
                        the poles (eigenvalues of A)  1e-9 (1e-7 for a near-double pole)
  exact discretisation: Ad, Bd against cont2discrete(zoh) of the same (A, B, C, D)   1e-12
  Bode:                 magnitude 1e-11 dB, unwrapped phase 1e-10 degrees (absolute)
  step responses:       against scipy.signal.step / dlsim                 1e-12
  filters:              coefficients 1e-14 (first-order pole and gain 1e-12), outputs 1e-10
                        (lfilter on 3000 noise samples; a lightly damped pole pair amplifies
                        the different rounding of the two recursions to ~4e-11)
The plants cover a first-order lag, a lightly damped resonance, a proper transfer function
with feed-through, a third-order loop whose phase passes -180 degrees, and the fifth-order
boundary error transfer of the corrected Eq. (25), whose coefficients span nine decades.
"""

import math

import numpy as np
import pytest
import scipy.linalg
import scipy.signal

import seaforce

DT = 1.0 / 3000.0  # the control period of the shipped scenarios [s]


def boundary_error_transfer():
    s = seaforce.Scenario()
    s.controller.kind = "ilar"
    return seaforce.boundary_error_transfer(seaforce.boundary_dynamics_from(s.controller))


PLANTS = {
    "first_order_lag": seaforce.TransferFunction([2.0], [0.05, 1.0]),
    "light_resonance": seaforce.TransferFunction([400.0], [1.0, 2.0 * 0.05 * 20.0, 400.0]),
    "lead_with_feedthrough": seaforce.TransferFunction([3.0, 6.0], [1.0, 30.0]),
    # (s + 10)(s^2 + 2 s + 100): relative degree 3, its phase goes down to -270 degrees.
    "third_order_lag": seaforce.TransferFunction([1000.0], [1.0, 12.0, 120.0, 1000.0]),
    "eq25_error": boundary_error_transfer(),
}


def normalized(numerator, denominator):
    """(num, den) divided by den's leading coefficient, num padded to den's length."""
    numerator = np.trim_zeros(np.atleast_1d(np.asarray(numerator, float)).ravel(), "f")
    denominator = np.trim_zeros(np.asarray(denominator, float), "f")
    lead = denominator[0]
    padded = np.zeros(len(denominator))
    padded[len(denominator) - len(numerator):] = numerator
    return padded / lead, denominator / lead


def assert_close(actual, expected, rtol, what):
    """|actual - expected| <= rtol max|expected|, element-wise."""
    actual, expected = np.asarray(actual), np.asarray(expected)
    scale = np.max(np.abs(expected))
    error = np.max(np.abs(actual - expected)) / scale
    assert error <= rtol, f"{what}: relative error {error:.3g} > {rtol:g}"


@pytest.mark.parametrize("name", sorted(PLANTS))
def test_realisation_has_the_transfer_function_and_poles(name):
    g = PLANTS[name]
    ss = seaforce.realize(g)
    assert ss.order == len(np.trim_zeros(g.denominator, "f")) - 1
    numerator, denominator = scipy.signal.ss2tf(ss.a, ss.b.reshape(-1, 1), ss.c.reshape(1, -1),
                                                [[ss.d]])
    expected_num, expected_den = normalized(g.numerator, g.denominator)
    got_num, got_den = normalized(numerator[0], denominator)
    # Coefficient by coefficient: the denominator of Eq. (25) spans 1 to 1e9.
    np.testing.assert_allclose(got_den, expected_den, rtol=1e-9, atol=0)
    # ss2tf finds the numerator through eigenvalues (LAPACK), whose last digits depend on the
    # BLAS/LAPACK provider Debian selected (reference, OpenBLAS or ATLAS, which Ceres pulls in):
    # 1.2e-9 with ATLAS for Eq. (25). A wrong realisation is off by O(1).
    assert_close(got_num, expected_num, 1e-8, f"{name} numerator")
    expected_poles = np.roots(expected_den)
    for what, poles in (("eigenvalues of A", np.linalg.eigvals(ss.a)), ("poles()", g.poles())):
        np.testing.assert_allclose(np.poly(poles).real, expected_den, rtol=1e-9, atol=0)
        assert_poles_close(poles, expected_poles, f"{name} {what}")


def assert_poles_close(actual, expected, what):
    """Each expected pole has an actual one within 1e-9 of the largest |pole|; 1e-7 for a pole
    with a neighbour closer than 1e-3 of it, since a double root moves by the square root of
    the rounding of the coefficients (Eq. (25)'s error transfer has such a pair near -50.36)."""
    scale = np.max(np.abs(expected))
    for p in expected:
        neighbours = np.abs(expected - p)
        clustered = np.sort(neighbours)[1] < 1e-3 * abs(p) if len(expected) > 1 else False
        tolerance = (1e-7 if clustered else 1e-9) * scale
        assert np.min(np.abs(actual - p)) <= tolerance, f"{what}: no pole near {p}"


@pytest.mark.parametrize("name", sorted(PLANTS))
@pytest.mark.parametrize("sample_time", [DT, 1e-2])
def test_exact_discretisation_matches_cont2discrete(name, sample_time):
    ss = seaforce.realize(PLANTS[name])
    d = seaforce.discretize_zoh(ss, sample_time)
    ad, bd, cd, dd, _ = scipy.signal.cont2discrete(
        (ss.a, ss.b.reshape(-1, 1), ss.c.reshape(1, -1), [[ss.d]]), sample_time, method="zoh")
    assert d.sample_time == sample_time
    assert_close(d.a, ad, 1e-12, f"{name} Ad")
    assert_close(d.b, bd.ravel(), 1e-12, f"{name} Bd")
    np.testing.assert_array_equal(d.c, cd.ravel())
    assert d.d == np.asarray(dd).item()


@pytest.mark.parametrize("name", sorted(PLANTS))
def test_bode_magnitude_and_unwrapped_phase_match_scipy(name):
    g = PLANTS[name]
    omega = seaforce.log_grid(0.1, 1e4, 400)
    ours = g.frequency_response(omega)
    _, magnitude_db, phase_deg = scipy.signal.bode((g.numerator, g.denominator), w=omega)
    np.testing.assert_allclose(ours["magnitude_db"], magnitude_db, rtol=0, atol=1e-11)
    np.testing.assert_allclose(np.degrees(ours["phase"]), phase_deg, rtol=0, atol=1e-10)
    np.testing.assert_allclose(ours["magnitude"], 10 ** (magnitude_db / 20), rtol=1e-10)


def test_bode_phase_of_the_third_order_lag_passes_minus_180_degrees_continuously():
    phase = PLANTS["third_order_lag"].frequency_response(seaforce.log_grid(0.1, 1e4, 400))["phase"]
    assert phase[-1] == pytest.approx(-1.5 * math.pi, abs=0.01)  # unwrapped, not +90 degrees
    assert np.all(np.diff(phase) < 0) and np.max(np.abs(np.diff(phase))) < 0.5


@pytest.mark.parametrize("name", sorted(PLANTS))
def test_step_response_matches_scipy_step(name):
    g = PLANTS[name]
    duration = 0.5
    t, y = g.step_response(duration, DT)
    t_scipy, y_scipy = scipy.signal.step((g.numerator, g.denominator), T=t)
    np.testing.assert_allclose(t, np.arange(len(t)) * DT, rtol=1e-12)
    assert_close(y, y_scipy, 1e-12, f"{name} step")


@pytest.mark.parametrize("name", sorted(PLANTS))
def test_response_to_a_held_input_matches_dlsim(name):
    g = PLANTS[name]
    u = np.random.default_rng(7).normal(size=3000)
    ss = seaforce.realize(g)
    system = scipy.signal.cont2discrete(
        (ss.a, ss.b.reshape(-1, 1), ss.c.reshape(1, -1), [[ss.d]]), DT, method="zoh")
    expected = scipy.signal.dlsim(system, u)[1]
    assert_close(g.simulate(u, DT), expected.ravel(), 1e-12, f"{name} simulate")
    ours = seaforce.simulate_discrete(seaforce.discretize_zoh(ss, DT), u)
    assert_close(ours, expected.ravel(), 1e-12, f"{name} simulate_discrete")


NOISE = np.random.default_rng(11).normal(size=3000)


def zoh_acting_at_once(numerator, denominator, dt):
    """cont2discrete's zero-order hold, advanced by one sample: the filters of the controllers
    apply the input held over (t[n-1], t[n]] at t[n] (no extra sample of delay), so their
    numerator is the ZOH numerator without its leading zero."""
    num, den, _ = scipy.signal.cont2discrete((numerator, denominator), dt, method="zoh")
    num = num.ravel()
    assert abs(num[0]) < 1e-15 * np.max(np.abs(num))  # strictly proper: b0 = 0
    return num[1:], den


@pytest.mark.parametrize("cutoff", [0.5, 15.0, 300.0])
def test_first_order_low_pass_is_the_zero_order_hold_of_its_lag(cutoff):
    wc = 2 * math.pi * cutoff
    f = seaforce.FirstOrderFilter.low_pass(cutoff, DT)
    num, den = zoh_acting_at_once([wc], [1.0, wc], DT)
    assert f.pole == pytest.approx(-den[1], rel=1e-12)
    assert f.input_gain == pytest.approx(num[0], rel=1e-12)
    assert_close(f.filter(NOISE), scipy.signal.lfilter(num, den, NOISE), 1e-10, "low-pass")


@pytest.mark.parametrize("rolloff", [0.01, 1.0, 50.0])
def test_leaky_integrator_is_the_zero_order_hold_of_its_lag(rolloff):
    wr = 2 * math.pi * rolloff
    f = seaforce.FirstOrderFilter.leaky_integrator(rolloff, DT)
    num, den = zoh_acting_at_once([1.0], [1.0, wr], DT)
    assert f.pole == pytest.approx(-den[1], rel=1e-12)
    assert f.input_gain == pytest.approx(num[0], rel=1e-12)
    assert_close(f.filter(NOISE), scipy.signal.lfilter(num, den, NOISE), 1e-10, "integrator")


@pytest.mark.parametrize("cutoff, damping", [(15.0, 1.0), (60.0, 1 / math.sqrt(2)), (400.0, 0.3)])
def test_second_order_low_pass_is_the_zero_order_hold_of_its_prototype(cutoff, damping):
    wn = 2 * math.pi * cutoff
    f = seaforce.SecondOrderLowPass(wn, damping, DT)
    num, den = zoh_acting_at_once([wn * wn], [1.0, 2 * damping * wn, wn * wn], DT)
    assert_close(f.filter(NOISE), scipy.signal.lfilter(num, den, NOISE), 1e-10, "low-pass")


@pytest.mark.parametrize("frequency, damping", [(4.0, 0.9), (4.0, 0.05), (120.0, 2.0)])
def test_resonator_is_the_prewarped_bilinear_transform_of_eq_22(frequency, damping):
    wr = 2 * math.pi * frequency
    r = seaforce.Resonator(frequency, damping, DT)
    # Tustin pre-warped at wr: s = K (z - 1) / (z + 1), K = wr / tan(wr T / 2) = 2 fs.
    fs = wr / math.tan(wr * DT / 2) / 2
    b, a = scipy.signal.bilinear([wr * wr], [1.0, 2 * damping * wr, wr * wr], fs=fs)
    c = r.coefficients
    assert_close([c.b0, c.b1, c.b2], b / a[0], 1e-14, "numerator")
    assert_close([1.0, c.a1, c.a2], a / a[0], 1e-14, "denominator")
    assert_close(r.filter(NOISE), scipy.signal.lfilter(b, a, NOISE), 1e-10, "output")
    # Exact at wr: |R| = 1 / (2 psi), phase -90 degrees, as the continuous R(j wr).
    _, h = scipy.signal.freqz(b, a, worN=[wr * DT])
    assert r.frequency_response(wr) == pytest.approx(h[0], rel=1e-10)
    assert r.frequency_response(wr) == pytest.approx(-1j / (2 * damping), rel=1e-9)
    assert r.continuous_response(wr) == pytest.approx(-1j / (2 * damping), rel=1e-12)


@pytest.mark.parametrize("cutoff", [15.0, 60.0])
def test_link_acceleration_estimate_is_a_backward_difference_through_the_low_pass(cutoff):
    wc = 2 * math.pi * cutoff
    velocity = np.cumsum(NOISE) * 1e-2
    estimator = seaforce.LinkAccelerationEstimator(cutoff, DT)
    num, den = zoh_acting_at_once([wc * wc], [1.0, 2 * wc, wc * wc], DT)
    difference = scipy.signal.lfilter([1.0, -1.0], [DT], velocity)
    expected = scipy.signal.lfilter(num, den, difference)
    assert_close(estimator.filter(velocity), expected, 1e-10, "acceleration")
