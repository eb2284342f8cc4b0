#pragma once
/// The summary metrics of one simulated run, as the columns of `seaforce sweep`'s sweep.csv.
/// They are read from the same metrics as `seaforce simulate`'s metrics.json
/// (sim/run_metrics.hpp: e = tau_s - tau_d with the true spring torque, the same windows), so
/// a sweep row and a simulate run of that point agree.
///
/// Metric names, in column order ([Nm] unless stated):
///   whole_run.rms, whole_run.max_abs          every sample of the run
///   W.rms_mean, W.rms_std, W.max_mean, W.max_std
///                                             per-period RMS / max |e| across the whole
///                                             reference periods of window W (Table 4), for
///                                             each window of the schedule (before_release and
///                                             after_release, or held, or free); W.rms and
///                                             W.max_abs instead for a non-periodic reference
///   chattering.rms_above_cutoff               RMS of tau_m above 50 Hz, whole run
///   chattering.total_variation_rate           [Nm/s], whole run
///   effort.rms, effort.max_abs                tau_m, whole run
///   saturated_fraction                        [-] share of periods at the torque limit
///   sliding.max_abs_w                         max |w| [Nm/s]; NaN without a sliding variable
///   sliding.inside_boundary                   [-] share of samples with |w| <= Phi (ILA, ILAR;
///                                             NaN for the others)
/// plus `diverged` and `divergence_reason` (analysis/metrics.hpp's detect_divergence).

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "seaforce/analysis/run_metrics_stream.hpp"
#include "seaforce/sim/scenario.hpp"
#include "seaforce/sim/streamed_run.hpp"
#include "seaforce/sim/trace.hpp"

namespace seaforce {

struct RunSummary {
  std::vector<double> values;  ///< one per summary_metric_names(); NaN where undefined or NaN
  /// false where a metric does not apply to the run (sliding.* without a sliding variable, a
  /// window too short for its statistics): written as an empty cell / null, not as nan.
  std::vector<bool> defined;
  /// The first non-finite value of the run's trace (sim/run_metrics.hpp
  /// describe_non_finite()).
  std::optional<std::string> non_finite;
  bool diverged = false;
  /// none, non_finite, error_bound, envelope_growth, saturated_oscillation
  std::string divergence_reason = "none";
  double divergence_time = 0.0;  ///< [s]; NaN when not diverged
};

/// The metric names of a scenario's runs (they depend on its schedule and reference kind).
[[nodiscard]] std::vector<std::string> summary_metric_names(const Scenario& scenario);

/// The metrics of one run, in the order of summary_metric_names(scenario).
[[nodiscard]] RunSummary summarize_for_sweep(const Scenario& scenario, const Trace& trace);

/// What a streamed run (sim/streamed_run.hpp) must compute for summarize_for_sweep(scenario,
/// run): the error statistics of metric_windows(scenario), effort and chattering over the whole
/// run, divergence with the controller's torque limit. Needs at least 2 control periods
/// (ConfigError otherwise: such a run's metrics fail, and only the stored trace says how).
[[nodiscard]] RunMetricsStreamSettings sweep_stream_settings(const Scenario& scenario);
/// The same summary as from the run's stored trace, to the last bit (tested), from a run
/// streamed with sweep_stream_settings(scenario).
[[nodiscard]] RunSummary summarize_for_sweep(const Scenario& scenario, const StreamedRun& run);

/// The unit of a metric, for printing ("Nm", "Nm/s", "-").
[[nodiscard]] std::string metric_unit(std::string_view name);

/// True for the metrics where more is better (sliding.inside_boundary); for all the others the
/// worst value is the largest.
[[nodiscard]] bool higher_is_better(std::string_view name) noexcept;

}  // namespace seaforce
