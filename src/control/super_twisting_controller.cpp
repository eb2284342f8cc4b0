#include "seaforce/control/super_twisting_controller.hpp"

#include <cmath>

#include "parameter_checks.hpp"
#include "seaforce/control/bounded_state.hpp"
#include "seaforce/core/numeric.hpp"
#include "seaforce/core/validation.hpp"

namespace seaforce {

std::optional<std::string> SuperTwistingLaw::Parameters::validate(const std::string& prefix) const {
  if (auto error = nominal.validate(control_checks::nominal_prefix(prefix))) return error;
  Validator v(prefix);
  control_checks::surface_gains(v, "lambda1", lambda1, "lambda2", lambda2);
  control_checks::super_twisting(v, "stw.", proportional_gain, integral_gain, integral_limit);
  v.positive("reset_threshold", reset_threshold, control_checks::kMaxSurfaceRate, "Nm/s");
  control_checks::torque_limit(v, torque_limit);
  return v.error();
}

SuperTwistingLaw::Parameters SuperTwistingLaw::configure(const Parameters& parameters,
                                                         double period) {
  Parameters resolved = parameters;
  feedback.configure(resolved, period);
  dt = period;
  return resolved;
}

double SuperTwistingLaw::command(const LawStep<Parameters, State>& step) const noexcept {
  const auto& [p, in, measured, next, out] = step;
  const double z = next.z;
  const auto [w, tau_eq] = feedback.update(next.surface, in, measured, out);
  const double sign_w = sign(w);
  // z' = -beta sign(w), clipped to the amplitude of Table 2. The clip is the law's own
  // anti-windup, not a safety event, so it raises no status flag.
  next.z = clamp_symmetric(z - p.integral_gain * dt * sign_w, p.integral_limit);
  next.w = w;
  next.tau_eq = tau_eq;
  return tau_eq - p.proportional_gain * std::sqrt(std::abs(w)) * sign_w + z;
}

EquivalentPdGains SuperTwistingLaw::equivalent_pd_gains(const Parameters& /*p*/) const noexcept {
  return fixed_pd(feedback.gains().k_p, feedback.gains().k_d, "equivalent control (19)");
}

}  // namespace seaforce
