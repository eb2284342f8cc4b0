#include "seaforce/control/super_twisting_controller.hpp"

#include <cmath>

#include "seaforce/control/bounded_state.hpp"
#include "seaforce/control/integral_equivalent_control.hpp"
#include "seaforce/core/config_error.hpp"
#include "seaforce/core/field_checks.hpp"
#include "seaforce/core/numeric.hpp"
#include "seaforce/core/validation.hpp"

namespace seaforce {

std::optional<std::string> SuperTwistingController::Parameters::validate(
    const std::string& prefix) const {
  if (auto error = check_fields(*this, prefix)) return error->message();
  return std::nullopt;
}

SuperTwistingController::SuperTwistingController() { configure(Parameters{}, 1.0 / 3000.0); }

SuperTwistingController::SuperTwistingController(const Parameters& parameters, double dt) {
  configure(parameters, dt);
}

void SuperTwistingController::configure(const Parameters& parameters, double dt) {
  if (auto error = parameters.validate()) throw ConfigError(*error);
  Parameters resolved = parameters;
  const SurfaceGains gains =
      resolve_surface_gains(parameters.lambda1, parameters.lambda2, parameters.nominal);
  resolved.lambda1 = gains.lambda1;
  resolved.lambda2 = gains.lambda2;
  IntegralSlidingSurface surface;
  surface.configure(gains, resolved.reset_threshold, resolved.reinitialize, dt);

  parameters_ = resolved;
  dt_ = dt;
  surface_ = surface;
  pd_ = seaforce::equivalent_control_gains(gains, resolved.nominal);
  reset();
}

void SuperTwistingController::reset() noexcept { state_ = State{}; }

ControllerOutput SuperTwistingController::update(const ControllerInput& in) noexcept {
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
  const double sign_w = sign(w);
  const double raw =
      tau_eq - parameters_.proportional_gain * std::sqrt(std::abs(w)) * sign_w + state_.z;
  // z' = -beta sign(w), clipped to the amplitude of Table 2. The clip is the law's own
  // anti-windup, not a safety event, so it raises no status flag.
  next.z = clamp_symmetric(state_.z - parameters_.integral_gain * dt_ * sign_w,
                           parameters_.integral_limit);

  if (is_finite(raw) && is_finite(w)) {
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
