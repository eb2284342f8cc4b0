#include "seaforce/sim/closed_loop.hpp"

#include <utility>

#include "seaforce/control/any_controller.hpp"

namespace seaforce {

SimulationResult simulate(const Scenario& scenario) {
  scenario.validate_or_throw();
  SimulatedSea sea(scenario);
  const ReferenceGenerator reference(scenario.reference, scenario.sim.duration);
  AnyController controller = make_controller(scenario.controller, scenario.sim.control_period());
  Trace trace(scenario.sim);
  if (!outputs_sliding_variable(scenario.controller.kind())) {
    trace.mark_undefined(Trace::column_index("w"));
  }
  if (!outputs_reference_model_torque(scenario.controller.kind())) {
    trace.mark_undefined(Trace::column_index("tau_r"));
  }
  sea.reset();
  controller.reset();
  run_closed_loop(sea, controller, reference, trace);
  return {scenario, std::move(trace)};
}

}  // namespace seaforce
