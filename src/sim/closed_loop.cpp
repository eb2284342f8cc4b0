#include "seaforce/sim/closed_loop.hpp"

#include <utility>

#include "seaforce/control/any_controller.hpp"
#include "seaforce/control/controller_registry.hpp"

namespace seaforce {

std::array<bool, Trace::kDoubleColumns> defined_columns(ControllerKind kind) noexcept {
  std::array<bool, Trace::kDoubleColumns> defined{};
  defined.fill(true);
  defined[Trace::column_index("w")] = outputs_sliding_variable(kind);
  defined[Trace::column_index("tau_r")] = outputs_reference_model_torque(kind);
  return defined;
}

SimulationResult simulate(const Scenario& scenario) {
  scenario.validate_or_throw();
  SimulatedSea sea(scenario);
  const ReferenceGenerator reference(scenario.reference, scenario.sim.duration);
  AnyController controller = make_controller(scenario.controller, scenario.sim.control_period());
  Trace trace(scenario.sim);
  const std::array<bool, Trace::kDoubleColumns> defined =
      defined_columns(scenario.controller.kind());
  for (std::size_t c = 0; c < defined.size(); ++c) {
    if (!defined[c]) trace.mark_undefined(c);
  }
  sea.reset();
  controller.reset();
  run_closed_loop(sea, controller, reference, trace);
  return {scenario, std::move(trace)};
}

}  // namespace seaforce
