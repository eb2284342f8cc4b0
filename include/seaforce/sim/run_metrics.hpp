#pragma once
/// The metrics of one simulated run over the whole run and over the windows that matter for the
/// scenario's human schedule: what `seaforce simulate` writes to metrics.json and `seaforce sweep`
/// summarises per run.
///
/// The tracking error is e = tau_s - tau_d with the true spring torque tau_s [Nm]. Windows, for a
/// reference of frequency f starting at t_r (P = 1/f for sine and square references; P = 0.1 s
/// for the others, whose periodic statistics are not computed):
///   whole_run       [0, duration)
///   before_release  [t_r + P, release_time)                      (schedule hold_release)
///   after_release   [t_r + k P, duration), the first k with t_r + k P >= release_time + P
///   held / free     [t_r + P, duration)                          (schedule held / free)
/// Skipping the first period leaves out the start-up transient, and the one after the release
/// the transient of the impedance change; windows begin on reference periods so that each
/// period of the statistics is one reference cycle. Whole periods only (partial ones dropped).
///
///   const ScenarioRunMetrics m = evaluate_run_metrics(result.scenario, result.trace);
///   m.whole_run().metrics->error.rms;       // [Nm]
///   for (const WindowMetrics& w : m.windows) { w.window.name; w.metrics; w.failure; }

#include <optional>
#include <string>
#include <vector>

#include "seaforce/analysis/metrics.hpp"
#include "seaforce/sim/scenario.hpp"
#include "seaforce/sim/trace.hpp"

namespace seaforce {

struct MetricWindow {
  std::string name;         ///< "whole_run", "before_release", ...
  std::string description;  ///< how it is chosen, for the reader of the outputs
  TimeWindow window;        ///< [s]
};

/// True for a sine or square reference of positive frequency: the periodic statistics apply.
[[nodiscard]] bool has_periodic_reference(const ReferenceParameters& reference) noexcept;

/// The windows above for a scenario (whole_run first).
[[nodiscard]] std::vector<MetricWindow> metric_windows(const Scenario& scenario);

/// The metrics of one window, or why there are none (a window too short for a metric).
struct WindowMetrics {
  MetricWindow window;
  std::optional<RunMetrics> metrics;  ///< nullopt when the metrics failed
  std::string failure;                ///< the reason when they did
};

struct ScenarioRunMetrics {
  bool periodic = false;                     ///< has_periodic_reference()
  std::size_t samples = 0;                   ///< rows of the trace
  std::optional<double> saturated_fraction;  ///< [-] share of periods at the torque limit
  std::vector<WindowMetrics> windows;        ///< metric_windows() order, whole_run first

  [[nodiscard]] const WindowMetrics& whole_run() const { return windows.front(); }
};

/// Every window's metrics. Divergence is judged on the whole run with the controller's torque
/// limit (saturated oscillation, analysis/metrics.hpp).
[[nodiscard]] ScenarioRunMetrics evaluate_run_metrics(const Scenario& scenario, const Trace& trace);

/// "tau_s = nan at t = 0.0123 s (row 37)" for the first non-finite value of a trace's defined
/// columns, or nullopt when there is none.
[[nodiscard]] std::optional<std::string> describe_non_finite(const Trace& trace);
/// The same for a value found elsewhere (a streamed run), at time t [s] of its row.
[[nodiscard]] std::string describe_non_finite(const Trace::NonFiniteValue& value, double t);

}  // namespace seaforce
