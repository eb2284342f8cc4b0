#include "seaforce/control/sliding_mode_controller.hpp"

#include "parameter_checks.hpp"
#include "seaforce/control/bounded_state.hpp"
#include "seaforce/control/surface_gains.hpp"
#include "seaforce/core/validation.hpp"

namespace seaforce {

std::optional<std::string> SlidingModeLaw::Parameters::validate(const std::string& prefix) const {
  if (auto error = nominal.validate(control_checks::nominal_prefix(prefix))) return error;
  Validator v(prefix);
  control_checks::positive_or_auto(v, "lambda", lambda, control_checks::kMaxLambda1, "rad/s");
  v.in_range("switching_gain", switching_gain, 0.0, control_checks::kMaxSwitchingGain, "Nm");
  control_checks::torque_limit(v, torque_limit);
  return v.error();
}

SlidingModeLaw::Parameters SlidingModeLaw::configure(const Parameters& parameters, double /*dt*/) {
  Parameters resolved = parameters;
  if (resolved.lambda != resolved.lambda) {
    resolved.lambda = surface_gains_without_proportional_action(parameters.nominal).lambda1;
  }
  surface = SlidingSurface(resolved.lambda);
  jm_over_k = resolved.nominal.motor_time_constant_sq();
  return resolved;
}

double SlidingModeLaw::command(const LawStep<Parameters, State>& step) const noexcept {
  const auto& [p, in, measured, next, out] = step;
  const double e = measured.tau_s - in.tau_d;
  const double e_dot = measured.tau_s_dot - in.tau_d_dot;
  out.w = surface.evaluate(e, e_dot);
  // Eq. (13): the effort that keeps w' = 0 on the nominal plant (10).
  double tau_eq = measured.tau_s + jm_over_k * (in.tau_d_ddot - p.lambda * e_dot);
  if (p.acceleration_feedforward) tau_eq += p.nominal.motor_inertia * in.alpha_h;
  next.w = out.w;
  next.tau_eq = tau_eq;
  return tau_eq - p.switching_gain * sign(out.w);
}

EquivalentPdGains SlidingModeLaw::equivalent_pd_gains(const Parameters& p) const noexcept {
  // tau_eq of Eq. (14) holds tau_s: k_p = -1 on e = tau_d - tau_s; k_d = Jm/k lambda.
  return fixed_pd(-1.0, p.nominal.motor_inertia / p.nominal.spring_stiffness * p.lambda,
                  "equivalent control (14)");
}

}  // namespace seaforce
