#pragma once
/// The metrics of metrics.hpp in streaming form: fed one sample at a time, in time order, they
/// keep a few sums instead of the signals. The functions on stored signals (error_summary,
/// periodic_error_statistics, control_effort, detect_divergence) are written with these same
/// accumulators, so a run summarised while it runs and the same run summarised from its stored
/// trace give the same numbers bit for bit (the sums are taken in the same order).
///
///   ErrorAccumulator e;
///   for (...) e.add(tau_s - tau_d);            // no allocation
///   ErrorSummary s = e.summary();
///
///   DivergenceAccumulator d(settings);          // validates (ConfigError)
///   d.reset(t_first);
///   for (...) d.add(t, tau_d, tau_s, tau_m);    // allocates beyond reserve() only
///   DivergenceReport r = d.report(t_last, n);

#include <cmath>
#include <cstddef>
#include <vector>

#include "seaforce/analysis/metrics.hpp"
#include "seaforce/core/numeric.hpp"

namespace seaforce {

/// max(m, |v|) that keeps a NaN: a signal with a NaN sample has no maximum.
[[nodiscard]] inline double max_abs_keeping_nan(double m, double v) noexcept {
  return std::isnan(m) || std::isnan(v) ? kNaN : (std::fabs(v) > m ? std::fabs(v) : m);
}

/// RMS, max |x| and mean of a signal (error_summary's e, or control_effort's tau_m).
class ErrorAccumulator {
 public:
  void reset() noexcept { *this = {}; }
  void add(double x) noexcept {
    squares_ += x * x;
    sum_ += x;
    max_abs_ = max_abs_keeping_nan(max_abs_, x);
    ++samples_;
  }
  /// NaN statistics for no samples.
  [[nodiscard]] ErrorSummary summary() const noexcept {
    ErrorSummary s;
    s.samples = samples_;
    if (samples_ == 0) return s;
    s.rms = std::sqrt(squares_ / static_cast<double>(samples_));
    s.mean = sum_ / static_cast<double>(samples_);
    s.max_abs = max_abs_;
    return s;
  }
  [[nodiscard]] ControlEffort effort() const noexcept {
    const ErrorSummary s = summary();
    return {s.rms, s.max_abs};
  }
  [[nodiscard]] std::size_t samples() const noexcept { return samples_; }

 private:
  double squares_ = 0.0;
  double sum_ = 0.0;
  double max_abs_ = 0.0;
  std::size_t samples_ = 0;
};

/// RMS and max |e| per reference period, then their mean and spread across periods
/// (periodic_error_statistics). The caller says which period a sample belongs to.
class PeriodicErrorAccumulator {
 public:
  /// Room for `periods` periods starting at `start` [s], each `period` [s] long; keeps the
  /// memory of earlier runs.
  void reset(std::size_t periods, double start, double period);
  /// A sample of period k < periods.
  void add(std::size_t k, double e) noexcept {
    squares_[k] += e * e;
    ++counts_[k];
    max_abs_[k] = max_abs_keeping_nan(max_abs_[k], e);
  }
  [[nodiscard]] PeriodicErrorStatistics statistics() const;

 private:
  double start_ = 0.0;
  double period_ = 0.0;
  std::vector<double> squares_;
  std::vector<std::size_t> counts_;
  std::vector<double> max_abs_;
};

/// detect_divergence() one sample at a time.
class DivergenceAccumulator {
 public:
  /// Validates the settings: ConfigError naming the field.
  explicit DivergenceAccumulator(const DivergenceSettings& settings);

  /// A new run whose first sample is at t_first [s]; keeps the memory of earlier runs.
  void reset(double t_first) noexcept;
  /// Room for the envelopes of a run that ends at t_last [s]: add() then never allocates.
  void reserve(double t_last);
  void add(double t, double tau_d, double tau_s, double tau_m) {
    const double e = tau_s - tau_d;
    // The envelope's segment of t: segment() is the one definition, for reserve() too.
    if (!all_finite(tau_d, tau_s, tau_m)) {
      flag(DivergenceReason::kNonFinite, t);
      return;
    }
    saturated_ += std::fabs(tau_m) >= saturated_level_ ? 1 : 0;
    error_squares_ += e * e;
    reference_squares_ += tau_d * tau_d;
    if (std::fabs(e) > settings_.error_bound) flag(DivergenceReason::kErrorBound, t);
    const auto k =
        static_cast<std::size_t>(std::floor((t - t_first_) / settings_.segment_duration + 1.0e-9));
    if (k >= envelope_.size()) envelope_.resize(k + 1, 0.0);
    envelope_[k] = std::max(envelope_[k], std::fabs(e));
  }
  /// The report of the samples added, the last at t_last [s], n of them in all.
  [[nodiscard]] DivergenceReport report(double t_last, std::size_t samples) const;

 private:
  [[nodiscard]] std::size_t segment(double t) const noexcept {
    return static_cast<std::size_t>(
        std::floor((t - t_first_) / settings_.segment_duration + 1.0e-9));
  }
  void flag(DivergenceReason reason, double time) noexcept {
    if (!diverged_ || time < time_) {
      diverged_ = true;
      reason_ = reason;
      time_ = time;
    }
  }

  DivergenceSettings settings_;
  double saturated_level_;
  double t_first_ = 0.0;
  bool diverged_ = false;
  DivergenceReason reason_ = DivergenceReason::kNone;
  double time_ = kNaN;
  std::size_t saturated_ = 0;
  double error_squares_ = 0.0;
  double reference_squares_ = 0.0;
  std::vector<double> envelope_;
};

}  // namespace seaforce
