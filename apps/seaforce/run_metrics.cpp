#include "run_metrics.hpp"

#include <cmath>
#include <exception>
#include <span>

#include "seaforce/config/field_table.hpp"
#include "seaforce/control/controller.hpp"
#include "seaforce/core/validation.hpp"

namespace seaforce::cli {
namespace {

using nlohmann::json;

json number(double value) { return json_number(value); }

bool is_periodic(const ReferenceParameters& r) {
  return (r.kind == ReferenceKind::kSine || r.kind == ReferenceKind::kSquare) && r.frequency > 0;
}

constexpr double kNonPeriodicSettle = 0.1;  // [s]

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

}  // namespace

json json_number(double value) {
  if (std::isfinite(value)) return value;
  if (std::isnan(value)) return "nan";
  return value > 0.0 ? "inf" : "-inf";
}

std::optional<std::string> describe_non_finite(const Trace& trace) {
  const auto bad = trace.first_non_finite();
  if (!bad) return std::nullopt;
  const std::string value = std::isnan(bad->value) ? "nan" : (bad->value > 0.0 ? "inf" : "-inf");
  return std::string(Trace::column_names()[bad->column]) + " = " + value +
         " at t = " + format_number(trace.column(std::size_t{0})[bad->row]) + " s (row " +
         std::to_string(bad->row) + ")";
}

std::vector<MetricWindow> metric_windows(const Scenario& s) {
  const ReferenceParameters& r = s.reference;
  const double period = is_periodic(r) ? 1.0 / r.frequency : kNonPeriodicSettle;
  const double start = r.start_time;
  const double end = s.sim.duration;
  std::vector<MetricWindow> windows;
  windows.push_back({"whole_run", "every sample of the run", {0.0, end}});
  const std::string skip = is_periodic(r) ? "one reference period" : "0.1 s";
  switch (s.human.schedule) {
    case HumanSchedule::kHoldRelease: {
      const double release = s.human.release_time;
      const double k = std::ceil((release + period - start) / period - 1e-9);
      windows.push_back({"before_release",
                         "held: from " + skip + " after the reference starts to the release",
                         {start + period, release}});
      windows.push_back({"after_release",
                         "released: from the first reference period that begins " + skip +
                             " or more after the release, to the end",
                         {start + k * period, end}});
      break;
    }
    case HumanSchedule::kHeld:
      windows.push_back({"held",
                         "held: from " + skip + " after the reference starts to the end",
                         {start + period, end}});
      break;
    case HumanSchedule::kFree:
      windows.push_back({"free",
                         "free: from " + skip + " after the reference starts to the end",
                         {start + period, end}});
      break;
  }
  return windows;
}

json run_metrics_json(const Scenario& s, const Trace& trace) {
  const bool periodic = is_periodic(s.reference);
  RunMetricsSettings settings;
  settings.reference_frequency = periodic ? s.reference.frequency : 0.0;
  settings.divergence.torque_limit = s.controller.torque_limit();
  const RunSignals signals{trace.column("t"), trace.column("tau_d"), trace.column("tau_s"),
                           trace.column("tau_m"), trace.column("tau_contact")};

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
  j["samples"] = trace.size();
  j["duration"] = s.sim.duration;
  j["control_rate"] = s.sim.control_rate;
  j["reference_frequency"] = periodic ? json(s.reference.frequency) : json(nullptr);

  std::size_t saturated = 0;
  for (const std::uint16_t flags : trace.status()) saturated += (flags & kStatusSaturated) ? 1 : 0;
  j["saturated_fraction"] =
      trace.empty() ? json(nullptr)
                    : json(static_cast<double>(saturated) / static_cast<double>(trace.size()));

  j["divergence"] = nullptr;
  json windows = json::object();
  for (const MetricWindow& w : metric_windows(s)) {
    settings.window = w.window;
    try {
      const RunMetrics m = summarize_run(signals, settings);
      if (w.name == "whole_run") {
        j["whole_run"] = window_json(w, m, periodic);
        const DivergenceReport& d = m.divergence;
        j["divergence"] = {{"diverged", d.diverged},
                           {"reason", to_string(d.reason)},
                           {"time", d.diverged ? number(d.time) : json(nullptr)},
                           {"growth_ratio", number(d.growth_ratio)},
                           {"saturated_share", number(d.saturated_share)},
                           {"error_to_reference", number(d.error_to_reference)}};
      } else {
        windows[w.name] = window_json(w, m, periodic);
      }
    } catch (const std::exception& e) {
      // A window too short for a metric: say so in place of its numbers.
      json failed = {{"description", w.description},
                     {"begin", number(w.window.begin)},
                     {"end", number(w.window.end)},
                     {"failure", e.what()}};
      if (w.name == "whole_run") {
        j["whole_run"] = failed;
      } else {
        windows[w.name] = failed;
      }
    }
  }
  j["windows"] = windows;
  return j;
}

}  // namespace seaforce::cli
