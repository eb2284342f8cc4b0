"""The metrics on numpy arrays against closed-form answers."""

import math

import numpy as np
import pytest

import seaforce

RATE = 3000.0


def grid(duration):
    return np.arange(round(duration * RATE)) / RATE


def test_rms_and_max_of_a_sine_over_whole_periods():
    t = grid(1.0)
    x = 0.3 * np.sin(2 * np.pi * 4.0 * t)
    assert seaforce.rms(x) == pytest.approx(0.3 / math.sqrt(2.0), rel=1e-12)
    # The largest sample misses the crest by at most A (w T)^2 / 8 = 2.6e-6 Nm.
    assert seaforce.max_abs(x) == pytest.approx(0.3, abs=3e-6)
    assert seaforce.rms([3.0, -4.0]) == pytest.approx(math.sqrt(12.5))  # lists are accepted
    assert math.isnan(seaforce.rms(np.array([])))


def test_periodic_statistics_of_a_piecewise_constant_error():
    # e = c_k on period k of a 4 Hz reference: per-period RMS and max are |c_k| exactly.
    t = grid(2.0)
    offsets = np.array([0.01, -0.02, 0.015, 0.03, -0.005, 0.02, 0.01, -0.01])
    k = np.minimum((t * 4.0 + 1e-9).astype(int), len(offsets) - 1)
    tau_d = 0.2 * np.sin(2 * np.pi * 4.0 * t)
    tau_s = tau_d + offsets[k]
    stats = seaforce.periodic_error_statistics(t, tau_d, tau_s, 4.0)
    assert stats.periods == 8
    np.testing.assert_allclose(stats.rms, np.abs(offsets), rtol=1e-9)
    np.testing.assert_allclose(stats.max_abs, np.abs(offsets), rtol=1e-9)
    np.testing.assert_allclose(stats.period_start, np.arange(8) / 4.0, atol=1e-12)
    assert stats.rms_mean == pytest.approx(np.mean(np.abs(offsets)))
    assert stats.rms_std == pytest.approx(np.std(np.abs(offsets), ddof=1))
    later = seaforce.periodic_error_statistics(t, tau_d, tau_s, 4.0, (1.0, 2.0))
    np.testing.assert_allclose(later.rms, np.abs(offsets[4:]), rtol=1e-9)
    windowed = seaforce.periodic_error_statistics(t, tau_d, tau_s, 4.0,
                                                  seaforce.TimeWindow(begin=1.0, end=2.0))
    assert windowed == later


def test_step_metrics_of_a_first_order_response():
    tau, amplitude, step_time = 0.01, 0.5, 0.1
    t = np.arange(0, 0.4, 1e-5)
    tau_d = np.where(t >= step_time, amplitude, 0.0)
    tau_s = np.where(t >= step_time, amplitude * (1 - np.exp(-(t - step_time) / tau)), 0.0)
    m = seaforce.step_metrics(t, tau_d, tau_s, seaforce.StepMetricsSettings(step_time=step_time))
    assert m.amplitude == amplitude and m.overshoot == 0.0
    assert m.rise_time == pytest.approx(tau * math.log(9.0), rel=1e-4)
    assert m.reaching_time == pytest.approx(tau * math.log(20.0), rel=1e-3)


def test_fit_sine_recovers_amplitude_phase_and_offset():
    t = grid(1.0)
    y = 0.7 * np.sin(2 * np.pi * 4.0 * t + 0.4) + 0.05
    fit = seaforce.fit_sine(t, y, 4.0)
    assert (fit.amplitude, fit.phase, fit.offset) == pytest.approx((0.7, 0.4, 0.05), abs=1e-9)
    response = seaforce.tracking_response(t, np.sin(2 * np.pi * 4.0 * t), y, 4.0)
    assert response.amplitude_ratio == pytest.approx(0.7) and response.phase == pytest.approx(0.4)


def test_contact_peaks_find_each_impact():
    t = grid(1.0)
    contact = np.zeros_like(t)
    for start, peak in ((0.2, 0.3), (0.6, 0.5)):
        inside = (t >= start) & (t < start + 0.05)
        contact[inside] = peak * np.sin(np.pi * (t[inside] - start) / 0.05)
    peaks = seaforce.contact_peaks(t, contact)
    assert len(peaks.impacts) == 2
    assert peaks.peak == pytest.approx(0.5, rel=1e-3)
    assert [i.peak for i in peaks.impacts] == pytest.approx([0.3, 0.5], rel=1e-3)


def test_divergence_and_effort():
    t = grid(2.0)
    tau_d = np.zeros_like(t)
    growing = 1e-3 * np.exp(3.0 * t) * np.sin(2 * np.pi * 10 * t)
    report = seaforce.detect_divergence(t, tau_d, growing, growing)
    assert report.diverged and report.reason == seaforce.DivergenceReason.ENVELOPE_GROWTH
    assert not seaforce.detect_divergence(t, tau_d, 0.01 * np.sin(t), tau_d).diverged
    effort = seaforce.control_effort(t, np.full_like(t, -0.25))
    assert (effort.rms, effort.max_abs) == pytest.approx((0.25, 0.25))


def test_summarize_run_and_tracking_error():
    t = grid(1.0)
    tau_d = 0.2 * np.sin(2 * np.pi * 4.0 * t)
    tau_s = tau_d + 0.01
    np.testing.assert_allclose(seaforce.tracking_error(tau_d, tau_s), 0.01, atol=1e-15)
    m = seaforce.summarize_run(t, tau_d, tau_s, tau_d)
    assert m.error.mean == pytest.approx(0.01) and m.periodic.periods == 4
    assert m.contact.peak == 0.0


def test_bad_arrays_are_rejected():
    with pytest.raises(ValueError, match="one-dimensional"):
        seaforce.rms(np.zeros((2, 2)))
    with pytest.raises(ValueError):
        seaforce.error_summary(grid(1.0), np.zeros(10), np.zeros(11))
