#include "seaforce/sim/run_metrics.hpp"

#include <cmath>
#include <exception>

#include "seaforce/control/controller.hpp"
#include "seaforce/core/validation.hpp"

namespace seaforce {
namespace {

constexpr double kNonPeriodicSettle = 0.1;  // [s]

}  // namespace

bool has_periodic_reference(const ReferenceParameters& r) noexcept {
  return (r.kind == ReferenceKind::kSine || r.kind == ReferenceKind::kSquare) && r.frequency > 0;
}

std::vector<MetricWindow> metric_windows(const Scenario& s) {
  const ReferenceParameters& r = s.reference;
  const bool periodic = has_periodic_reference(r);
  const double period = periodic ? 1.0 / r.frequency : kNonPeriodicSettle;
  const double start = r.start_time;
  const double end = s.sim.duration;
  std::vector<MetricWindow> windows;
  windows.push_back({"whole_run", "every sample of the run", {0.0, end}});
  const std::string skip = periodic ? "one reference period" : "0.1 s";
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

ScenarioRunMetrics evaluate_run_metrics(const Scenario& s, const Trace& trace) {
  ScenarioRunMetrics result;
  result.periodic = has_periodic_reference(s.reference);
  result.samples = trace.size();
  RunMetricsSettings settings;
  settings.reference_frequency = result.periodic ? s.reference.frequency : 0.0;
  settings.divergence.torque_limit = s.controller.torque_limit();
  const RunSignals signals{trace.column("t"), trace.column("tau_d"), trace.column("tau_s"),
                           trace.column("tau_m"), trace.column("tau_contact")};

  if (!trace.empty()) {
    std::size_t saturated = 0;
    for (const std::uint16_t flags : trace.status())
      saturated += (flags & kStatusSaturated) ? 1 : 0;
    result.saturated_fraction = static_cast<double>(saturated) / static_cast<double>(trace.size());
  }
  for (const MetricWindow& w : metric_windows(s)) {
    settings.window = w.window;
    WindowMetrics window{w, std::nullopt, {}};
    try {
      window.metrics = summarize_run(signals, settings);
    } catch (const std::exception& e) {
      window.failure = e.what();
    }
    result.windows.push_back(std::move(window));
  }
  return result;
}

std::optional<std::string> describe_non_finite(const Trace& trace) {
  const auto bad = trace.first_non_finite();
  if (!bad) return std::nullopt;
  return describe_non_finite(*bad, trace.column(std::size_t{0})[bad->row]);
}

std::string describe_non_finite(const Trace::NonFiniteValue& bad, double t) {
  const std::string value = std::isnan(bad.value) ? "nan" : (bad.value > 0.0 ? "inf" : "-inf");
  return std::string(Trace::column_names()[bad.column]) + " = " + value +
         " at t = " + format_number(t) + " s (row " + std::to_string(bad.row) + ")";
}

}  // namespace seaforce
