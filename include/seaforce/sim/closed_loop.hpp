#pragma once
/// The closed loop of Section 5 in simulation: at every control period
///
///   reference -> measure -> controller.update -> record -> plant step
///
/// run_closed_loop() takes any type satisfying the Controller concept (no virtual calls) and
/// runs as many periods as the trace has room for, starting from the simulator's and the
/// controller's current state (reset them first for a fresh run). Each row holds the true state
/// and the sensor-derived torque at t, the command computed at t and the torque the motor
/// delivered over [t, t + T). simulate() does the whole run from a Scenario.
///
///   SimulationResult r = simulate(scenario);   // throws ConfigError
///   std::span<const double> e = r.trace.column("tau_s");

#include <array>
#include <concepts>
#include <cstddef>
#include <utility>

#include "seaforce/control/controller.hpp"
#include "seaforce/sim/reference.hpp"
#include "seaforce/sim/scenario.hpp"
#include "seaforce/sim/simulated_sea.hpp"
#include "seaforce/sim/trace.hpp"

namespace seaforce {

/// Where run_closed_loop() puts its rows: a Trace, or anything that takes rows the same way
/// (a metrics stream, sim/streamed_run.hpp). record() must be real-time safe.
template <class S>
concept TraceSink = requires(S sink, const TraceRow& row) {
  sink.record(row);
  { sink.size() } -> std::convertible_to<std::size_t>;
  { sink.capacity() } -> std::convertible_to<std::size_t>;
};

/// What run_closed_loop() reads the reference from: a ReferenceGenerator, or a table of its
/// samples (sim/tabulated_reference.hpp).
template <class R>
concept ReferenceSource = requires(const R reference, double t) {
  { reference.sample(t) }
  noexcept->std::same_as<ReferenceSample>;
};

/// The reference at time t of control period `step`: through sample_at(step, t) where the
/// source has it (the same value as sample(t), found without a search), else sample(t).
template <ReferenceSource R>
[[nodiscard]] ReferenceSample reference_at(const R& reference, std::size_t step,
                                           double t) noexcept {
  if constexpr (requires { reference.sample_at(step, t); }) {
    return reference.sample_at(step, t);
  } else {
    return reference.sample(t);
  }
}

template <Controller C, TraceSink S, ReferenceSource R = ReferenceGenerator>
void run_closed_loop(SimulatedSea& sea, C& controller, const R& reference, S& trace) noexcept {
  const std::size_t periods = trace.capacity() - trace.size();
  for (std::size_t i = 0; i < periods; ++i) {
    const double t = sea.time();
    const ReferenceSample r = reference_at(reference, sea.steps(), t);
    ControllerInput in = sea.measure();
    in.tau_d = r.tau_d;
    in.tau_d_dot = r.tau_d_dot;
    in.tau_d_ddot = r.tau_d_ddot;
    const ControllerOutput out = controller.update(in);

    const SeaState& x = sea.true_state();
    TraceRow row;
    row.t = t;
    row.tau_d = r.tau_d;
    row.tau_s = sea.spring_torque();
    row.tau_s_meas = sea.measured_spring_torque();
    row.tau_m = out.tau_m;
    row.theta_m = x.theta_m;
    row.theta_h = x.theta_h;
    row.omega_m = x.omega_m;
    row.omega_h = x.omega_h;
    row.w = out.w;
    row.tau_r = out.tau_r;
    row.tau_contact = sea.contact_torque();
    row.tau_human = sea.human_torque();
    row.status = out.status.flags;

    sea.step(out.tau_m);
    row.tau_m_delivered = sea.delivered_motor_torque();
    trace.record(row);
  }
}

/// Which trace columns a controller kind defines (simulate() marks the others undefined): w
/// only for outputs_sliding_variable(), tau_r only for outputs_reference_model_torque()
/// (controller_registry.hpp).
[[nodiscard]] std::array<bool, Trace::kDoubleColumns> defined_columns(ControllerKind kind) noexcept;

struct SimulationResult {
  Scenario scenario;  ///< what was run
  Trace trace;        ///< one row per control period
};

/// Validates the scenario, builds the simulator, the reference and the controller
/// (make_controller(scenario.controller, control period)), resets them and runs the whole
/// duration. Throws ConfigError on a bad scenario (a plant integrator that would be unstable
/// included: plant_stability.hpp); the run itself cannot fail. The trace's w and tau_r columns
/// are marked undefined for a controller that does not output them.
[[nodiscard]] SimulationResult simulate(const Scenario& scenario);

/// simulate() with a controller of the caller's instead of make_controller()'s, configured for
/// the scenario's control period (the processor-in-the-loop run puts the firmware's here). It
/// is reset first. The same plant, reference and trace, with the columns of
/// scenario.controller.kind() defined. Throws ConfigError on a bad scenario.
template <Controller C>
[[nodiscard]] SimulationResult simulate_with(const Scenario& scenario, C& controller) {
  scenario.validate_or_throw();
  SimulatedSea sea(scenario);
  const ReferenceGenerator reference(scenario.reference, scenario.sim.duration);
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
