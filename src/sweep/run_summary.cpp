#include "seaforce/sweep/run_summary.hpp"

#include <cmath>

#include "seaforce/analysis/metrics.hpp"
#include "seaforce/core/field_values.hpp"
#include "seaforce/core/numeric.hpp"
#include "seaforce/sim/closed_loop.hpp"
#include "seaforce/sim/run_metrics.hpp"

namespace seaforce {
namespace {

void add(RunSummary& r, std::optional<double> value) {
  r.values.push_back(value.value_or(kNaN));
  r.defined.push_back(value.has_value());
}

// A window's metric, undefined when the window's metrics failed.
template <typename Member>
std::optional<double> of(const WindowMetrics& w, Member member) {
  if (!w.metrics) return std::nullopt;
  return member(*w.metrics);
}

}  // namespace

std::vector<std::string> summary_metric_names(const Scenario& s) {
  std::vector<std::string> names = {"whole_run.rms", "whole_run.max_abs"};
  const bool periodic = has_periodic_reference(s.reference);
  for (const MetricWindow& w : metric_windows(s)) {
    if (w.name == "whole_run") continue;
    if (periodic) {
      for (const char* m : {".rms_mean", ".rms_std", ".max_mean", ".max_std"}) {
        names.push_back(w.name + m);
      }
    } else {
      names.push_back(w.name + ".rms");
      names.push_back(w.name + ".max_abs");
    }
  }
  for (const char* m :
       {"chattering.rms_above_cutoff", "chattering.total_variation_rate", "effort.rms",
        "effort.max_abs", "saturated_fraction", "sliding.max_abs_w", "sliding.inside_boundary"}) {
    names.emplace_back(m);
  }
  return names;
}

RunSummary summarize_for_sweep(const Scenario& s, const Trace& trace) {
  const ScenarioRunMetrics m = evaluate_run_metrics(s, trace);
  RunSummary r;
  const WindowMetrics& whole = m.whole_run();
  add(r, of(whole, [](const RunMetrics& x) { return x.error.rms; }));
  add(r, of(whole, [](const RunMetrics& x) { return x.error.max_abs; }));
  for (std::size_t i = 1; i < m.windows.size(); ++i) {
    const WindowMetrics& w = m.windows[i];
    if (m.periodic) {
      add(r, of(w, [](const RunMetrics& x) { return x.periodic.rms_mean; }));
      add(r, of(w, [](const RunMetrics& x) { return x.periodic.rms_std; }));
      add(r, of(w, [](const RunMetrics& x) { return x.periodic.max_mean; }));
      add(r, of(w, [](const RunMetrics& x) { return x.periodic.max_std; }));
    } else {
      add(r, of(w, [](const RunMetrics& x) { return x.error.rms; }));
      add(r, of(w, [](const RunMetrics& x) { return x.error.max_abs; }));
    }
  }
  add(r, of(whole, [](const RunMetrics& x) { return x.chattering.rms_above_cutoff; }));
  add(r, of(whole, [](const RunMetrics& x) { return x.chattering.total_variation_rate; }));
  add(r, of(whole, [](const RunMetrics& x) { return x.effort.rms; }));
  add(r, of(whole, [](const RunMetrics& x) { return x.effort.max_abs; }));
  add(r, m.saturated_fraction);

  // The sliding variable: undefined for the controllers that have none (PID, PD); a NaN of a
  // controller that has one propagates.
  const std::span<const double> w = trace.column("w");
  const bool has_w = outputs_sliding_variable(s.controller.kind()) && !w.empty();
  std::size_t inside = 0;
  const double* boundary_layer = find_number(s.controller, "boundary_layer");
  for (const double x : w) {
    inside += boundary_layer != nullptr && std::abs(x) <= *boundary_layer ? 1 : 0;
  }
  add(r, has_w ? std::optional<double>(max_abs(w)) : std::nullopt);
  add(r, has_w && boundary_layer != nullptr
             ? std::optional<double>(static_cast<double>(inside) / static_cast<double>(w.size()))
             : std::nullopt);

  r.non_finite = describe_non_finite(trace);
  if (whole.metrics) {
    const DivergenceReport& d = whole.metrics->divergence;
    r.diverged = d.diverged;
    r.divergence_reason = std::string(to_string(d.reason));
    r.divergence_time = d.diverged ? d.time : kNaN;
  } else {
    r.divergence_time = kNaN;
  }
  if (r.non_finite && r.divergence_reason != "non_finite") {
    // A NaN outside tau_d, tau_s and tau_m (e.g. the human torque) is a failed run all the same.
    r.diverged = true;
    r.divergence_reason = "non_finite";
  }
  return r;
}

RunMetricsStreamSettings sweep_stream_settings(const Scenario& s) {
  RunMetricsStreamSettings settings;
  settings.sample_period = s.sim.control_period();
  settings.samples = s.sim.control_steps();
  settings.reference_frequency = has_periodic_reference(s.reference) ? s.reference.frequency : 0.0;
  for (const MetricWindow& w : metric_windows(s)) settings.windows.push_back(w.window);
  settings.command_window = settings.windows.front();  // whole_run
  settings.divergence.torque_limit = s.controller.torque_limit();
  return settings;
}

RunSummary summarize_for_sweep(const Scenario& s, const StreamedRun& run) {
  // The order and the rules of summarize_for_sweep(scenario, trace) above, from the streamed
  // numbers; every window has its metrics (the stream has at least 2 samples).
  const StreamedMetrics& m = run.metrics;
  const bool periodic = has_periodic_reference(s.reference);
  RunSummary r;
  add(r, m.error.front().rms);
  add(r, m.error.front().max_abs);
  for (std::size_t i = 1; i < m.error.size(); ++i) {
    if (periodic) {
      add(r, m.periodic[i].rms_mean);
      add(r, m.periodic[i].rms_std);
      add(r, m.periodic[i].max_mean);
      add(r, m.periodic[i].max_std);
    } else {
      add(r, m.error[i].rms);
      add(r, m.error[i].max_abs);
    }
  }
  add(r, m.chattering.rms_above_cutoff);
  add(r, m.chattering.total_variation_rate);
  add(r, m.effort.rms);
  add(r, m.effort.max_abs);
  const auto samples = static_cast<double>(run.samples);
  add(r, run.samples > 0 ? std::optional<double>(static_cast<double>(run.saturated) / samples)
                         : std::nullopt);
  const bool has_w = outputs_sliding_variable(s.controller.kind()) && run.samples > 0;
  const bool has_boundary_layer = find_number(s.controller, "boundary_layer") != nullptr;
  add(r, has_w ? std::optional<double>(run.max_abs_w) : std::nullopt);
  add(r, has_w && has_boundary_layer
             ? std::optional<double>(static_cast<double>(run.inside_boundary) / samples)
             : std::nullopt);

  if (run.first_non_finite) {
    const double t = static_cast<double>(run.first_non_finite->row) * s.sim.control_period();
    r.non_finite = describe_non_finite(*run.first_non_finite, t);
  }
  const DivergenceReport& d = m.divergence;
  r.diverged = d.diverged;
  r.divergence_reason = std::string(to_string(d.reason));
  r.divergence_time = d.diverged ? d.time : kNaN;
  if (r.non_finite && r.divergence_reason != "non_finite") {
    r.diverged = true;
    r.divergence_reason = "non_finite";
  }
  return r;
}

std::string metric_unit(std::string_view name) {
  if (name == "saturated_fraction" || name == "sliding.inside_boundary") return "-";
  if (name == "chattering.total_variation_rate" || name == "sliding.max_abs_w") return "Nm/s";
  return "Nm";
}

bool higher_is_better(std::string_view name) noexcept { return name == "sliding.inside_boundary"; }

}  // namespace seaforce
