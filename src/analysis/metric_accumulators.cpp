#include "seaforce/analysis/metric_accumulators.hpp"

#include <algorithm>

#include "seaforce/core/validation.hpp"

namespace seaforce {

namespace {

struct MeanStd {
  double mean = kNaN;
  double std = kNaN;
};
// Sample mean and standard deviation (n - 1) of the first n values.
MeanStd mean_std(const double* x, std::size_t n) noexcept {
  MeanStd r;
  if (n == 0) return r;
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) sum += x[i];
  r.mean = sum / static_cast<double>(n);
  if (n < 2) return r;
  double squares = 0.0;
  for (std::size_t i = 0; i < n; ++i) squares += (x[i] - r.mean) * (x[i] - r.mean);
  r.std = std::sqrt(squares / static_cast<double>(n - 1));
  return r;
}

double period_rms(double squares, std::size_t count) noexcept {
  return count == 0 ? kNaN : std::sqrt(squares / static_cast<double>(count));
}

}  // namespace

void PeriodicErrorAccumulator::reset(std::size_t periods, double start, double period) {
  start_ = start;
  period_ = period;
  squares_.assign(periods, 0.0);
  counts_.assign(periods, 0);
  max_abs_.assign(periods, 0.0);
}

PeriodicErrorStatistics PeriodicErrorAccumulator::statistics() const {
  PeriodicErrorStatistics s;
  const std::size_t n = squares_.size();
  s.periods = n;
  s.period_start.resize(n);
  s.rms.resize(n);
  s.max_abs = max_abs_;
  for (std::size_t k = 0; k < n; ++k) {
    s.period_start[k] = start_ + static_cast<double>(k) * period_;
    s.rms[k] = period_rms(squares_[k], counts_[k]);
    if (counts_[k] == 0) s.max_abs[k] = kNaN;
  }
  const MeanStd rms = mean_std(s.rms.data(), n);
  const MeanStd max = mean_std(s.max_abs.data(), n);
  s.rms_mean = rms.mean;
  s.rms_std = rms.std;
  s.max_mean = max.mean;
  s.max_std = max.std;
  return s;
}

DivergenceAccumulator::DivergenceAccumulator(const DivergenceSettings& settings)
    : settings_(settings), saturated_level_((1.0 - 1.0e-9) * settings.torque_limit) {
  Validator v("divergence");
  v.positive("error_bound", settings.error_bound, kInf, "Nm")
      .positive("segment_duration", settings.segment_duration, 1.0e9, "s")
      .positive("growth_factor", settings.growth_factor, 1.0e12)
      .positive("envelope_floor", settings.envelope_floor, 1.0e9, "Nm")
      .in_range_int("rising_segments", settings.rising_segments, 1, 1000000)
      .require(settings.torque_limit > 0.0, "torque_limit",
               "= " + format_number(settings.torque_limit) + " Nm must be > 0 (inf: not checked)")
      .in_range("saturated_fraction", settings.saturated_fraction, 0.0, 1.0)
      .positive("error_to_reference", settings.error_to_reference, 1.0e12)
      .positive("reference_floor", settings.reference_floor, 1.0e9, "Nm")
      .throw_if_invalid();
}

void DivergenceAccumulator::reset(double t_first) noexcept {
  t_first_ = t_first;
  diverged_ = false;
  reason_ = DivergenceReason::kNone;
  time_ = kNaN;
  saturated_ = 0;
  error_squares_ = 0.0;
  reference_squares_ = 0.0;
  envelope_.clear();
}

void DivergenceAccumulator::reserve(double t_last) {
  if (t_last >= t_first_) envelope_.reserve(segment(t_last) + 1);
}

DivergenceReport DivergenceAccumulator::report(double t_last, std::size_t samples) const {
  DivergenceReport report;
  report.diverged = diverged_;
  report.reason = reason_;
  report.time = time_;
  report.envelope = envelope_;
  const auto flag = [&](DivergenceReason reason, double time) {
    if (!report.diverged || time < report.time) {
      report.diverged = true;
      report.reason = reason;
      report.time = time;
    }
  };

  const auto rises = static_cast<std::size_t>(settings_.rising_segments);
  double smallest = kInf;  // smallest envelope before segment k
  for (std::size_t k = 0; k < envelope_.size(); ++k) {
    const double reference = std::max(settings_.envelope_floor, smallest);
    if (k >= 1) report.growth_ratio = envelope_[k] / reference;
    if (k >= rises && envelope_[k] > settings_.growth_factor * reference) {
      bool rising = true;
      for (std::size_t j = k - rises + 1; j <= k; ++j) {
        rising = rising && envelope_[j] > envelope_[j - 1];
      }
      // A transient such as the release of a held hand jumps past the threshold and decays;
      // divergence is growth the loop does not recover from, so the run's last envelope must
      // still be above the threshold (a run that ends inside a transient is flagged).
      if (rising && envelope_.back() > settings_.growth_factor * reference) {
        const double end = t_first_ + static_cast<double>(k + 1) * settings_.segment_duration;
        flag(DivergenceReason::kEnvelopeGrowth, std::min(end, t_last));
      }
    }
    smallest = std::min(smallest, envelope_[k]);
  }

  const auto n = static_cast<double>(samples);
  report.saturated_share = static_cast<double>(saturated_) / n;
  report.error_to_reference =
      std::sqrt(error_squares_ / n) /
      std::max(std::sqrt(reference_squares_ / n), settings_.reference_floor);
  if (is_finite(settings_.torque_limit) && report.saturated_share >= settings_.saturated_fraction &&
      report.error_to_reference >= settings_.error_to_reference) {
    flag(DivergenceReason::kSaturatedOscillation, t_last);
  }
  return report;
}

}  // namespace seaforce
