#include "run_metrics.hpp"

#include <cmath>

#include "seaforce/config/field_table.hpp"

namespace seaforce::cli {
namespace {

using nlohmann::json;

json number(double value) { return json_number(value); }

json window_json(const MetricWindow& w, const RunMetrics& m, bool periodic) {
  json j;
  j["description"] = w.description;
  j["begin"] = number(w.window.begin);
  j["end"] = number(w.window.end);
  j["samples"] = m.error.samples;
  j["error"] = {{"rms", number(m.error.rms)},
                {"max_abs", number(m.error.max_abs)},
                {"mean", number(m.error.mean)}};
  if (periodic) {
    j["periodic"] = {{"periods", m.periodic.periods},
                     {"rms_mean", number(m.periodic.rms_mean)},
                     {"rms_std", number(m.periodic.rms_std)},
                     {"max_mean", number(m.periodic.max_mean)},
                     {"max_std", number(m.periodic.max_std)}};
    j["tracking"] = {{"amplitude_ratio", number(m.tracking.amplitude_ratio)},
                     {"phase", number(m.tracking.phase)}};
  }
  j["chattering"] = {{"rms_above_cutoff", number(m.chattering.rms_above_cutoff)},
                     {"fraction_above", number(m.chattering.fraction_above)},
                     {"power_above_cutoff", number(m.chattering.power_above_cutoff)},
                     {"total_variation_rate", number(m.chattering.total_variation_rate)},
                     {"cutoff_frequency", number(ChatteringSettings{}.cutoff_frequency)}};
  j["effort"] = {{"rms", number(m.effort.rms)}, {"max_abs", number(m.effort.max_abs)}};
  j["contact"] = {{"peak", number(m.contact.peak)},
                  {"peak_time", number(m.contact.peak_time)},
                  {"impacts", m.contact.impacts.size()}};
  return j;
}

// A window too short for a metric: the reason in place of its numbers.
json failed_window_json(const WindowMetrics& w) {
  return {{"description", w.window.description},
          {"begin", number(w.window.window.begin)},
          {"end", number(w.window.window.end)},
          {"failure", w.failure}};
}

}  // namespace

json json_number(double value) {
  if (std::isfinite(value)) return value;
  if (std::isnan(value)) return "nan";
  return value > 0.0 ? "inf" : "-inf";
}

json run_metrics_json(const Scenario& s, const Trace& trace) {
  const ScenarioRunMetrics metrics = evaluate_run_metrics(s, trace);
  json j;
  j["scenario"] = s.name;
  j["controller"] = get_field(s, "controller.kind");
  j["error_definition"] = "e = tau_s - tau_d, tau_s the true spring torque";
  j["units"] = {{"time", "s"},
                {"error", "Nm"},
                {"effort", "Nm"},
                {"contact", "Nm"},
                {"phase", "rad"},
                {"chattering_rms", "Nm"},
                {"chattering_power", "Nm^2"},
                {"total_variation_rate", "Nm/s"}};
  j["samples"] = metrics.samples;
  j["duration"] = s.sim.duration;
  j["control_rate"] = s.sim.control_rate;
  j["reference_frequency"] = metrics.periodic ? json(s.reference.frequency) : json(nullptr);
  j["saturated_fraction"] =
      metrics.saturated_fraction ? json(*metrics.saturated_fraction) : json(nullptr);

  j["divergence"] = nullptr;
  json windows = json::object();
  for (const WindowMetrics& w : metrics.windows) {
    const json window =
        w.metrics ? window_json(w.window, *w.metrics, metrics.periodic) : failed_window_json(w);
    if (w.window.name != "whole_run") {
      windows[w.window.name] = window;
      continue;
    }
    j["whole_run"] = window;
    if (w.metrics) {
      const DivergenceReport& d = w.metrics->divergence;
      j["divergence"] = {{"diverged", d.diverged},
                         {"reason", to_string(d.reason)},
                         {"time", d.diverged ? number(d.time) : json(nullptr)},
                         {"growth_ratio", number(d.growth_ratio)},
                         {"saturated_share", number(d.saturated_share)},
                         {"error_to_reference", number(d.error_to_reference)}};
    }
  }
  j["windows"] = windows;
  return j;
}

}  // namespace seaforce::cli
