#pragma once
/// A gain change asked for while a run is live, by `controller.FIELD` and a value: checked and
/// handed over exactly as `seaforce run --watch` does with an edited file (the key and its type
/// by apply_override, the whole scenario by validate(), the controller built and configured off
/// the real-time thread by Runner::set_controller_config, taken by the loop at a period
/// boundary). Refused, with nothing changed, for a field outside controller.*, while the
/// supervisor is in fault or has faults latched, and for any value validation rejects; the reason
/// names the field, the value and the allowed range.
///
///   GainChange change = change_gain(runner, live, "controller.switching_gain", "0.3");
///   if (!change.applied) show(change.error);

#include <string>

#include "seaforce/config/scenario_yaml.hpp"
#include "seaforce/core/config_error.hpp"
#include "seaforce/rt/safety_supervisor.hpp"
#include "seaforce/sim/scenario.hpp"

namespace seaforce::monitor {

struct GainChange {
  bool applied = false;
  std::string error;          ///< why not, naming the field; empty when applied
  std::uint64_t version = 0;  ///< the runner's parameter version published (when applied)
};

/// Checks what any runner allows before the change is tried; empty when it may go ahead.
[[nodiscard]] std::string gain_change_refusal(const std::string& field, rt::SupervisorState state,
                                              rt::FaultSet latched);

/// `runner` is an rt::Runner (state(), latched(), set_controller_config()); `live` the scenario
/// it runs, updated when the change is applied. Call from one thread at a time (the one that
/// also handles --watch and --commands).
template <class Runner>
GainChange change_gain(Runner& runner, Scenario& live, const std::string& field,
                       const std::string& value) {
  GainChange change;
  change.error = gain_change_refusal(field, runner.state(), runner.latched());
  if (!change.error.empty()) return change;
  try {
    Scenario next = live;
    apply_override(next, field + "=" + value);
    if (auto problem = next.validate()) throw ConfigError(*problem);
    change.version = runner.set_controller_config(next.controller);
    live = next;
    change.applied = true;
  } catch (const ConfigError& e) {
    change.error = e.what();
  }
  return change;
}

}  // namespace seaforce::monitor
