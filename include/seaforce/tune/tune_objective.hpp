#pragma once
/// What a tuner minimises and what it must respect, over the Monte Carlo samples of one
/// candidate:
///
///   objective  a statistic of one per-sample metric (run_summary.hpp's names), in the metric's
///              own direction: mean; p95, the 95th percentile of the bad tail (the 5th for a
///              metric where higher is better), linear between order statistics; worst.
///   limits     `metric<=BOUND` or `metric>=BOUND`, e.g. chattering.rms_above_cutoff<=0.05:
///              a budget every sample must keep (a candidate that breaks it on any sample is
///              infeasible).
///
///   TuneStatistic s = parse_tune_statistic("p95");
///   double j = sample_statistic(values, s, higher_is_better("whole_run.rms"));
///   MetricLimit l = parse_metric_limit("chattering.rms_above_cutoff<=0.05");

#include <cstdint>
#include <span>
#include <string>
#include <string_view>

namespace seaforce {

enum class TuneStatistic : std::uint8_t { kMean, kP95, kWorst };

/// "mean", "p95", "worst"; parse throws ConfigError naming --statistic for anything else.
[[nodiscard]] std::string_view to_string(TuneStatistic s) noexcept;
[[nodiscard]] TuneStatistic parse_tune_statistic(std::string_view name);

/// The statistic of values (all finite, at least one); NaN when values is empty or holds a
/// non-finite value.
[[nodiscard]] double sample_statistic(std::span<const double> values, TuneStatistic statistic,
                                      bool higher_is_better);

struct MetricLimit {
  std::string spec;     ///< as given, for messages
  std::string metric;   ///< a per-sample metric name
  bool at_most = true;  ///< `<=` (else `>=`)
  double bound = 0.0;

  /// value <= bound (or >= bound); false for NaN.
  [[nodiscard]] bool holds(double value) const noexcept;
  /// How far value is on the wrong side, relative to max(|bound|, 1e-12); 0 when it holds.
  [[nodiscard]] double violation(double value) const noexcept;
};

/// Throws ConfigError naming --limit for a malformed limit (the metric name is checked against
/// the scenario's metrics by the tuner).
[[nodiscard]] MetricLimit parse_metric_limit(std::string_view spec);

}  // namespace seaforce
