#pragma once
/// metrics.json of `seaforce simulate`: the metrics of analysis/metrics.hpp over the whole run
/// and over the windows that matter for the scenario's human schedule.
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

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "json_number.hpp"
#include "seaforce/analysis/metrics.hpp"
#include "seaforce/sim/scenario.hpp"
#include "seaforce/sim/trace.hpp"

namespace seaforce::cli {

struct MetricWindow {
  std::string name;         ///< "before_release", ...
  std::string description;  ///< how it is chosen, for the JSON reader
  TimeWindow window;        ///< [s]
};

/// The windows above for a scenario (whole_run first).
[[nodiscard]] std::vector<MetricWindow> metric_windows(const Scenario& scenario);

/// The metrics of a run as JSON (json_number(), NaN written as "nan"). divergence is judged with
/// the controller's torque limit (saturated oscillation, analysis/metrics.hpp).
[[nodiscard]] nlohmann::json run_metrics_json(const Scenario& scenario, const Trace& trace);

/// "tau_s = nan at t = 0.0123 s (row 37)" for the first non-finite value of a trace's defined
/// columns, or nullopt when there is none.
[[nodiscard]] std::optional<std::string> describe_non_finite(const Trace& trace);

}  // namespace seaforce::cli
