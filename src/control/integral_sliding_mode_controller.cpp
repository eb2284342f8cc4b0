#include "seaforce/control/integral_sliding_mode_controller.hpp"

#include "seaforce/control/bounded_state.hpp"
#include "seaforce/control/integral_equivalent_control.hpp"
#include "seaforce/core/config_error.hpp"
#include "seaforce/core/field_checks.hpp"
#include "seaforce/core/validation.hpp"

namespace seaforce {

std::optional<std::string> IntegralSlidingModeController::Parameters::validate(
    const std::string& prefix) const {
  Validator v(prefix);
  v.require(boundary == BoundaryKind::kSign || boundary == BoundaryKind::kLinear ||
                boundary == BoundaryKind::kLinearResonator,
            "boundary", "unknown boundary kind");
  if (!v.ok()) return v.error();
  if (auto error = check_fields(*this, prefix)) return error->message();
  return std::nullopt;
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
  // Only ILAR declares (and validates) the resonator: the other boundaries never run it.
  Resonator resonator;
  if (resolved.boundary == BoundaryKind::kLinearResonator) {
    resonator.configure(resolved.resonator.frequency, resolved.resonator.damping, dt);
  }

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
