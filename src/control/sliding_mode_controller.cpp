#include "seaforce/control/sliding_mode_controller.hpp"

#include "seaforce/control/bounded_state.hpp"
#include "seaforce/control/surface_gains.hpp"
#include "seaforce/core/config_error.hpp"
#include "seaforce/core/field_checks.hpp"
#include "seaforce/core/validation.hpp"

namespace seaforce {

std::optional<std::string> SlidingModeController::Parameters::validate(
    const std::string& prefix) const {
  if (auto error = check_fields(*this, prefix)) return error->message();
  return std::nullopt;
}

SlidingModeController::SlidingModeController() { configure(Parameters{}, 1.0 / 3000.0); }

SlidingModeController::SlidingModeController(const Parameters& parameters, double dt) {
  configure(parameters, dt);
}

void SlidingModeController::configure(const Parameters& parameters, double dt) {
  if (auto error = parameters.validate()) throw ConfigError(*error);
  Validator v("controller");
  v.positive("dt", dt, law_fields::kControlPeriod.range.hi, "s").throw_if_invalid();

  Parameters resolved = parameters;
  if (resolved.lambda1 != resolved.lambda1) {
    resolved.lambda1 = surface_gains_without_proportional_action(parameters.nominal).lambda1;
  }
  // A derived lambda1 must be in range too (a tiny Jm makes 2 sqrt(k/Jm) absurd).
  if (auto error = check_fields(resolved, "controller")) throw ConfigError(error->message());
  parameters_ = resolved;
  dt_ = dt;
  surface_ = SlidingSurface(parameters_.lambda1);
  jm_over_k_ = parameters_.nominal.motor_time_constant_sq();
  reset();
}

void SlidingModeController::reset() noexcept { state_ = State{}; }

ControllerOutput SlidingModeController::update(const ControllerInput& in) noexcept {
  if (!input_is_finite(in)) return invalid_input_output();
  const MeasuredSpringTorque measured =
      measure_spring_torque(in, parameters_.nominal.spring_stiffness);
  const double e = measured.tau_s - in.tau_d;
  const double e_dot = measured.tau_s_dot - in.tau_d_dot;

  ControllerOutput out;
  out.w = surface_.evaluate(e, e_dot);
  // Eq. (13): the effort that keeps w' = 0 on the nominal plant (10).
  double tau_eq = measured.tau_s + jm_over_k_ * (in.tau_d_ddot - parameters_.lambda1 * e_dot);
  if (parameters_.acceleration_feedforward) {
    tau_eq += parameters_.nominal.motor_inertia * in.alpha_h;
  }
  const double raw = tau_eq - parameters_.switching_gain * sign(out.w);
  if (is_finite(raw) && is_finite(out.w)) {
    state_.w = out.w;
    state_.tau_eq = tau_eq;
    out.tau_m = finalize_torque(raw, parameters_.torque_limit, out.status);
  } else {
    out.tau_m = finalize_torque(kNaN, parameters_.torque_limit, out.status);
  }
  return out;
}

}  // namespace seaforce
