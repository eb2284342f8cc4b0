#include "seaforce/control/integral_sliding_mode_controller.hpp"

#include "parameter_checks.hpp"
#include "seaforce/control/bounded_state.hpp"
#include "seaforce/control/integral_equivalent_control.hpp"
#include "seaforce/core/config_error.hpp"
#include "seaforce/core/validation.hpp"

namespace seaforce {

std::optional<std::string> IntegralSlidingModeController::Parameters::validate(
    const std::string& prefix) const {
  if (auto error = nominal.validate(control_checks::nominal_prefix(prefix))) return error;
  Validator v(prefix);
  v.require(boundary == BoundaryKind::kSign || boundary == BoundaryKind::kLinear ||
                boundary == BoundaryKind::kLinearResonator,
            "boundary", "unknown boundary kind");
  control_checks::surface_gains(v, "lambda1", lambda1, "lambda2", lambda2);
  v.in_range("switching_gain", switching_gain, 0.0, control_checks::kMaxSwitchingGain, "Nm");
  v.positive("boundary_layer", boundary_layer, control_checks::kMaxSurfaceRate, "Nm/s");
  v.positive("reset_threshold", reset_threshold, control_checks::kMaxSurfaceRate, "Nm/s");
  control_checks::torque_limit(v, torque_limit);
  control_checks::resonator(v, "resonator.", resonator.frequency, resonator.damping,
                            resonator.gain);
  return v.error();
}

IntegralSlidingModeController::IntegralSlidingModeController() {
  configure(Parameters{}, 1.0 / 3000.0);
}

IntegralSlidingModeController::IntegralSlidingModeController(const Parameters& parameters,
                                                             double dt) {
  configure(parameters, dt);
}

void IntegralSlidingModeController::configure(const Parameters& parameters, double dt) {
  if (auto error = parameters.validate()) throw ConfigError(*error);
  Parameters resolved = parameters;
  const SurfaceGains gains =
      resolve_surface_gains(parameters.lambda1, parameters.lambda2, parameters.nominal);
  resolved.lambda1 = gains.lambda1;
  resolved.lambda2 = gains.lambda2;

  // Configure into temporaries first: on a ConfigError nothing of *this has changed.
  IntegralSlidingSurface surface;
  surface.configure(gains, resolved.reset_threshold, resolved.reinitialize, dt);
  Resonator resonator;
  resonator.configure(resolved.resonator.frequency, resolved.resonator.damping, dt);

  parameters_ = resolved;
  dt_ = dt;
  surface_ = surface;
  resonator_ = resonator;
  linear_ = LinearBoundary{resolved.boundary_layer};
  pd_ = seaforce::equivalent_control_gains(gains, resolved.nominal);
  reset();
}

void IntegralSlidingModeController::reset() noexcept { state_ = State{}; }

ControllerOutput IntegralSlidingModeController::update(const ControllerInput& in) noexcept {
  if (!input_is_finite(in)) return invalid_input_output();
  const MeasuredSpringTorque measured =
      measure_spring_torque(in, parameters_.nominal.spring_stiffness);
  const double e = measured.tau_s - in.tau_d;
  const double e_dot = measured.tau_s_dot - in.tau_d_dot;

  ControllerOutput out;
  State next = state_;
  const IntegralSlidingSurface::Result surface =
      surface_.update(next.surface, e, e_dot, out.status);
  const double w = surface.w;
  out.w = w;
  if (surface.reinitialized) out.status.set(kStatusSurfaceReset);

  const double tau_eq = integral_equivalent_control(pd_, parameters_.nominal, in, e, e_dot,
                                                    parameters_.acceleration_feedforward);

  double h = 0.0;
  switch (parameters_.boundary) {
    case BoundaryKind::kSign:
      h = SignBoundary{}(w);
      break;
    case BoundaryKind::kLinear:
      h = linear_(w);
      if (!linear_.inside(w)) out.status.set(kStatusOutsideBoundary);
      break;
    case BoundaryKind::kLinearResonator:
      // Eq. (21) inside the boundary; the resonator always sees the clipped surface, so its
      // state stays bounded and continuous (see the class comment).
      next.resonator_output = resonator_.step(next.resonator, linear_.clip(w));
      h = linear_(w) + parameters_.resonator.gain * next.resonator_output;
      if (!linear_.inside(w)) out.status.set(kStatusOutsideBoundary);
      break;
  }
  const double raw = tau_eq - parameters_.switching_gain * h;

  if (is_finite(raw) && is_finite(w) && is_finite(next.resonator_output)) {
    next.w = w;
    next.tau_eq = tau_eq;
    state_ = next;
    out.tau_m = finalize_torque(raw, parameters_.torque_limit, out.status);
  } else {
    out.tau_m = finalize_torque(kNaN, parameters_.torque_limit, out.status);
  }
  return out;
}

}  // namespace seaforce
