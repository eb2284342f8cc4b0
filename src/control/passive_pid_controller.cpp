#include "seaforce/control/passive_pid_controller.hpp"

#include "seaforce/control/bounded_state.hpp"
#include "seaforce/core/config_error.hpp"
#include "seaforce/core/field_checks.hpp"
#include "seaforce/core/validation.hpp"

namespace seaforce {

namespace {
/// The derivative state is bounded to this many times the rate at which D e_p' alone reaches the
/// torque limit: beyond it the command saturates anyway, and a glitch decays in a few samples.
constexpr double kDerivativeMargin = 10.0;
/// Bound of the (unused, logged) derivative state when D = 0 [Nm/s].
constexpr double kUnusedDerivativeLimit = 1.0e9;
}  // namespace

std::optional<std::string> PassivePidController::Parameters::validate(
    const std::string& prefix) const {
  if (auto error = check_fields(*this, prefix)) return error->message();
  return std::nullopt;
}

PassivePidController::PassivePidController() { configure(Parameters{}, 1.0 / 3000.0); }

PassivePidController::PassivePidController(const Parameters& parameters, double dt) {
  configure(parameters, dt);
}

void PassivePidController::configure(const Parameters& parameters, double dt) {
  if (auto error = parameters.validate()) throw ConfigError(*error);
  Validator v("controller");
  v.positive("dt", dt, law_fields::kControlPeriod.range.hi, "s").throw_if_invalid();

  parameters_ = parameters;
  dt_ = dt;
  integrator_ = FirstOrderFilter::leaky_integrator(parameters.integral_rolloff, dt);
  derivative_filter_ = FirstOrderFilter::low_pass(parameters.derivative_cutoff, dt);
  integral_limit_ = parameters.i_gain > 0.0 ? parameters.torque_limit / parameters.i_gain : 0.0;
  derivative_limit_ = parameters.d_gain > 0.0
                          ? kDerivativeMargin * parameters.torque_limit / parameters.d_gain
                          : kUnusedDerivativeLimit;
  reset();
}

void PassivePidController::reset() noexcept { state_ = State{}; }

ControllerOutput PassivePidController::update(const ControllerInput& in) noexcept {
  if (!input_is_finite(in)) return invalid_input_output();
  const MeasuredSpringTorque measured =
      measure_spring_torque(in, parameters_.nominal.spring_stiffness);
  const double error = in.tau_d - measured.tau_s;
  // e_p' from the measured velocities: no numerical differentiation.
  const double error_dot = in.tau_d_dot - measured.tau_s_dot;

  ControllerOutput out;
  State next = state_;
  const double derivative_input = commit_bounded(0.0, error_dot, derivative_limit_, out.status);
  next.derivative = state_.initialized
                        ? derivative_filter_.next(state_.derivative, derivative_input)
                        : derivative_input;
  // Leaky integral with anti-windup: |I x| <= torque_limit.
  next.integral = commit_saturated(state_.integral, integrator_.next(state_.integral, error),
                                   integral_limit_, out.status);
  next.initialized = true;

  const double raw = parameters_.feedforward_gain * in.tau_d + parameters_.p_gain * error +
                     parameters_.d_gain * next.derivative + parameters_.i_gain * next.integral;
  if (is_finite(raw)) {
    state_ = next;
    out.tau_m = finalize_torque(raw, parameters_.torque_limit, out.status);
  } else {
    out.tau_m = finalize_torque(kNaN, parameters_.torque_limit, out.status);
  }
  return out;
}

}  // namespace seaforce
