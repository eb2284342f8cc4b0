#include "seaforce/sim/experiment_measures.hpp"

#include <cmath>

#include "seaforce/control/controller_config.hpp"
#include "seaforce/core/field_values.hpp"
#include "seaforce/core/numeric.hpp"

namespace seaforce {

const char* error_reference_column(const Scenario& scenario) noexcept {
  return scenario.controller.kind() == ControllerKind::kAdaptive ? "tau_r" : "tau_d";
}

RunSignals error_signals(const Trace& trace, const Scenario& scenario) {
  return {trace.column("t"), trace.column(error_reference_column(scenario)), trace.column("tau_s"),
          trace.column("tau_m"), trace.column("tau_contact")};
}

RunMetrics settled_run_metrics(const Scenario& scenario, const Trace& trace, double settle_time) {
  RunMetricsSettings settings;
  settings.window.begin = settle_time;
  settings.reference_frequency =
      scenario.reference.kind == ReferenceKind::kSine ? scenario.reference.frequency : 0.0;
  settings.divergence.torque_limit = scenario.controller.torque_limit();
  return summarize_run(error_signals(trace, scenario), settings);
}

double surface_reaching_band(const Scenario& scenario) {
  if (const double* phi = find_number(scenario.controller, "boundary_layer")) {
    return kSurfaceBandFraction * *phi;
  }
  ControllerConfig ila = scenario.controller;
  ila.set_kind(ControllerKind::kIla);
  const double* phi = find_number(ila, "boundary_layer");
  return phi != nullptr ? kSurfaceBandFraction * *phi : kNaN;
}

double surface_reaching_time(const Trace& trace, double step_time, double band) {
  const auto t = trace.column("t");
  const auto w = trace.column("w");
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < step_time) continue;
    if (!std::isfinite(w[i])) return kNaN;
    if (std::abs(w[i]) <= band) return t[i] - step_time;
  }
  return kNaN;
}

}  // namespace seaforce
