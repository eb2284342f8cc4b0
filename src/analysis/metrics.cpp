#include "seaforce/analysis/metrics.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "seaforce/analysis/metric_accumulators.hpp"
#include "seaforce/core/config_error.hpp"
#include "seaforce/core/validation.hpp"
#include "signal_checks.hpp"

namespace seaforce {

namespace {

using detail::check_length;
using detail::check_time;
using detail::IndexRange;
using detail::select;

double wrap_pi(double angle) {
  double wrapped = std::remainder(angle, 2.0 * kPi);
  if (wrapped <= -kPi) wrapped += 2.0 * kPi;
  return wrapped;
}

// Linear interpolation of the time at which a signal going from y0 (at t0) to y1 (at t1) meets
// level.
double crossing_time(double t0, double y0, double t1, double y1, double level) {
  if (y1 == y0) return t1;
  const double fraction = std::clamp((level - y0) / (y1 - y0), 0.0, 1.0);
  return t0 + fraction * (t1 - t0);
}

}  // namespace

std::vector<double> tracking_error(std::span<const double> tau_d, std::span<const double> tau_s) {
  if (tau_d.size() != tau_s.size()) {
    throw ConfigError("tracking_error: tau_s has " + std::to_string(tau_s.size()) +
                      " samples, tau_d has " + std::to_string(tau_d.size()));
  }
  std::vector<double> e(tau_s.size());
  for (std::size_t i = 0; i < e.size(); ++i) e[i] = tau_s[i] - tau_d[i];
  return e;
}

double rms(std::span<const double> x) {
  if (x.empty()) return kNaN;
  double sum = 0.0;
  for (double v : x) sum += v * v;
  return std::sqrt(sum / static_cast<double>(x.size()));
}

double max_abs(std::span<const double> x) {
  if (x.empty()) return kNaN;
  double m = 0.0;
  for (double v : x) m = max_abs_keeping_nan(m, v);
  return m;
}

ErrorSummary error_summary(std::span<const double> t, std::span<const double> tau_d,
                           std::span<const double> tau_s, TimeWindow window) {
  check_time(t, 1, "error_summary");
  check_length(t, tau_d, "tau_d", "error_summary");
  check_length(t, tau_s, "tau_s", "error_summary");
  const IndexRange r = select(t, window);
  ErrorAccumulator e;
  for (std::size_t i = r.first; i < r.last; ++i) e.add(tau_s[i] - tau_d[i]);
  return e.summary();
}

PeriodicErrorStatistics periodic_error_statistics(std::span<const double> t,
                                                  std::span<const double> tau_d,
                                                  std::span<const double> tau_s, double frequency,
                                                  TimeWindow window) {
  const detail::PeriodGrid grid =
      detail::whole_periods(t, frequency, window, "periodic_error_statistics");
  check_length(t, tau_d, "tau_d", "periodic_error_statistics");
  check_length(t, tau_s, "tau_s", "periodic_error_statistics");

  PeriodicErrorAccumulator periods;
  periods.reset(grid.count, grid.start, grid.period);
  const IndexRange r = select(t, window);
  for (std::size_t i = r.first; i < r.last; ++i) {
    const std::size_t k = grid.index(t[i]);
    if (k < grid.count) periods.add(k, tau_s[i] - tau_d[i]);
  }
  return periods.statistics();
}

StepMetrics step_metrics(std::span<const double> t, std::span<const double> tau_d,
                         std::span<const double> tau_s, const StepMetricsSettings& settings) {
  check_time(t, 2, "step_metrics");
  check_length(t, tau_d, "tau_d", "step_metrics");
  check_length(t, tau_s, "tau_s", "step_metrics");
  Validator v("step_metrics");
  v.in_range("step_time", settings.step_time, -1.0e12, 1.0e12, "s")
      .positive("band", settings.band, 1.0)
      .in_range("rise_low", settings.rise_low, 0.0, 1.0)
      .in_range("rise_high", settings.rise_high, 0.0, 1.0)
      .require(settings.rise_high > settings.rise_low, "rise_high", "must exceed rise_low")
      .throw_if_invalid();

  StepMetrics m;
  const IndexRange r = select(t, settings.window);
  const IndexRange after = select(t, {settings.step_time, settings.window.end});
  const std::size_t step = std::max(after.first, r.first);
  if (step == 0 || step <= r.first || step >= r.last) return m;  // no sample before or after
  const std::size_t last = r.last - 1;
  m.initial = tau_d[step - 1];
  m.final = tau_d[last];
  m.amplitude = m.final - m.initial;
  if (m.amplitude == 0.0 || !is_finite(m.amplitude)) return m;

  // Reaching: the last sample outside the band, then the interpolated entry into it.
  const double band = settings.band * std::abs(m.amplitude);
  std::size_t outside = r.last;
  for (std::size_t i = last + 1; i-- > step;) {
    if (!(std::abs(tau_s[i] - tau_d[i]) <= band)) {
      outside = i;
      break;
    }
  }
  if (outside == r.last) {
    m.reaching_time = t[step] - settings.step_time;
  } else if (outside < last) {
    const double e0 = tau_s[outside] - tau_d[outside];
    const double e1 = tau_s[outside + 1] - tau_d[outside + 1];
    m.reaching_time = crossing_time(t[outside], e0, t[outside + 1], e1, std::copysign(band, e0)) -
                      settings.step_time;
  }

  // Rise, overshoot and peak on the normalised response y = (tau_s - initial) / amplitude.
  const auto y = [&](std::size_t i) { return (tau_s[i] - m.initial) / m.amplitude; };
  double t_low = kNaN;
  double t_high = kNaN;
  double peak = -kInf;
  for (std::size_t i = step; i <= last; ++i) {
    const double yi = y(i);
    if (std::isnan(t_low) && yi >= settings.rise_low) {
      t_low = crossing_time(t[i - 1], y(i - 1), t[i], yi, settings.rise_low);
    }
    if (std::isnan(t_high) && yi >= settings.rise_high) {
      t_high = crossing_time(t[i - 1], y(i - 1), t[i], yi, settings.rise_high);
    }
    if (yi > peak) {
      peak = yi;
      m.peak_time = t[i] - settings.step_time;
    }
  }
  m.rise_time = t_high - t_low;
  m.overshoot = std::max(0.0, peak - 1.0);
  return m;
}

SineFit fit_sine(std::span<const double> t, std::span<const double> y, double frequency,
                 TimeWindow window) {
  const detail::PeriodGrid grid = detail::whole_periods(t, frequency, window, "fit_sine");
  check_length(t, y, "y", "fit_sine");
  SineFit fit;
  fit.periods = grid.count;
  if (grid.count == 0) return fit;
  const double omega = 2.0 * kPi * frequency;
  // Normal equations of y ~ a sin(w (t - t0)) + b cos(w (t - t0)) + c; times taken from the
  // window start keep the regressors well conditioned for long runs.
  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  std::size_t samples = 0;
  const IndexRange r = select(t, window);
  for (std::size_t i = r.first; i < r.last; ++i) {
    if (grid.index(t[i]) >= grid.count) continue;
    const double phase = omega * (t[i] - grid.start);
    const Eigen::Vector3d row{std::sin(phase), std::cos(phase), 1.0};
    normal += row * row.transpose();
    rhs += row * y[i];
    ++samples;
  }
  if (samples < 3) return fit;
  const Eigen::Vector3d x = normal.ldlt().solve(rhs);
  double residual = 0.0;
  for (std::size_t i = r.first; i < r.last; ++i) {
    if (grid.index(t[i]) >= grid.count) continue;
    const double phase = omega * (t[i] - grid.start);
    const double model = x[0] * std::sin(phase) + x[1] * std::cos(phase) + x[2];
    residual += (y[i] - model) * (y[i] - model);
  }
  fit.amplitude = std::hypot(x[0], x[1]);
  fit.phase = wrap_pi(std::atan2(x[1], x[0]) - omega * grid.start);
  fit.offset = x[2];
  fit.residual_rms = std::sqrt(residual / static_cast<double>(samples));
  return fit;
}

TrackingResponse tracking_response(std::span<const double> t, std::span<const double> tau_d,
                                   std::span<const double> tau_s, double frequency,
                                   TimeWindow window) {
  TrackingResponse r;
  r.reference = fit_sine(t, tau_d, frequency, window);
  r.response = fit_sine(t, tau_s, frequency, window);
  r.amplitude_ratio = r.response.amplitude / r.reference.amplitude;
  r.phase = wrap_pi(r.response.phase - r.reference.phase);
  return r;
}

ContactPeaks contact_peaks(std::span<const double> t, std::span<const double> tau_contact,
                           double zero_threshold, TimeWindow window) {
  check_time(t, 1, "contact_peaks");
  check_length(t, tau_contact, "tau_contact", "contact_peaks");
  Validator("contact_peaks")
      .in_range("zero_threshold", zero_threshold, 0.0, 1.0e9, "Nm")
      .throw_if_invalid();
  ContactPeaks peaks;
  const IndexRange r = select(t, window);
  bool in_contact = false;
  for (std::size_t i = r.first; i < r.last; ++i) {
    const double magnitude = std::abs(tau_contact[i]);
    if (magnitude > zero_threshold) {
      if (!in_contact) {
        peaks.impacts.push_back({t[i], t[i], t[i], magnitude});
        in_contact = true;
      }
      ContactImpact& impact = peaks.impacts.back();
      impact.end_time = t[i];
      if (magnitude > impact.peak) {
        impact.peak = magnitude;
        impact.peak_time = t[i];
      }
      if (magnitude > peaks.peak) {
        peaks.peak = magnitude;
        peaks.peak_time = t[i];
      }
    } else {
      in_contact = false;
    }
  }
  return peaks;
}

ControlEffort control_effort(std::span<const double> t, std::span<const double> tau_m,
                             TimeWindow window) {
  check_time(t, 1, "control_effort");
  check_length(t, tau_m, "tau_m", "control_effort");
  const IndexRange r = select(t, window);
  ErrorAccumulator effort;
  for (std::size_t i = r.first; i < r.last; ++i) effort.add(tau_m[i]);
  return effort.effort();
}

const char* to_string(DivergenceReason reason) noexcept {
  switch (reason) {
    case DivergenceReason::kNone:
      return "none";
    case DivergenceReason::kNonFinite:
      return "non_finite";
    case DivergenceReason::kErrorBound:
      return "error_bound";
    case DivergenceReason::kEnvelopeGrowth:
      return "envelope_growth";
    case DivergenceReason::kSaturatedOscillation:
      return "saturated_oscillation";
  }
  return "unknown";
}

DivergenceReport detect_divergence(std::span<const double> t, std::span<const double> tau_d,
                                   std::span<const double> tau_s, std::span<const double> tau_m,
                                   const DivergenceSettings& settings) {
  check_time(t, 1, "detect_divergence");
  check_length(t, tau_d, "tau_d", "detect_divergence");
  check_length(t, tau_s, "tau_s", "detect_divergence");
  check_length(t, tau_m, "tau_m", "detect_divergence");
  DivergenceAccumulator divergence(settings);
  divergence.reset(t.front());
  for (std::size_t i = 0; i < t.size(); ++i) divergence.add(t[i], tau_d[i], tau_s[i], tau_m[i]);
  return divergence.report(t.back(), t.size());
}

RunMetrics summarize_run(const RunSignals& signals, const RunMetricsSettings& settings) {
  const auto& t = signals.time;
  check_time(t, 2, "summarize_run");
  check_length(t, signals.tau_d, "tau_d", "summarize_run");
  check_length(t, signals.tau_s, "tau_s", "summarize_run");
  check_length(t, signals.tau_m, "tau_m", "summarize_run");
  if (!signals.tau_contact.empty()) {
    check_length(t, signals.tau_contact, "tau_contact", "summarize_run");
  }
  Validator("summarize_run")
      .in_range("reference_frequency", settings.reference_frequency, 0.0, 1.0e9, "Hz")
      .throw_if_invalid();

  RunMetrics m;
  m.error = error_summary(t, signals.tau_d, signals.tau_s, settings.window);
  if (settings.reference_frequency > 0.0) {
    m.periodic = periodic_error_statistics(t, signals.tau_d, signals.tau_s,
                                           settings.reference_frequency, settings.window);
    m.tracking = tracking_response(t, signals.tau_d, signals.tau_s, settings.reference_frequency,
                                   settings.window);
  }
  ChatteringSettings chattering = settings.chattering;
  chattering.window = settings.window;
  m.chattering = chattering_index(t, signals.tau_m, chattering);
  m.effort = control_effort(t, signals.tau_m, settings.window);
  if (!signals.tau_contact.empty()) {
    m.contact = contact_peaks(t, signals.tau_contact, 0.0, settings.window);
  }
  m.divergence =
      detect_divergence(t, signals.tau_d, signals.tau_s, signals.tau_m, settings.divergence);
  return m;
}

}  // namespace seaforce
