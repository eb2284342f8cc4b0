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
  AnyController controller = make_controller(scenario.controller, scenario.sim.control_period());
  return simulate_with(scenario, controller);
}

}  // namespace seaforce
