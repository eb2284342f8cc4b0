#include "seaforce/control/super_twisting_controller.hpp"

#include <cmath>

#include "seaforce/control/bounded_state.hpp"
#include "seaforce/control/integral_equivalent_control.hpp"
#include "seaforce/core/config_error.hpp"
#include "seaforce/core/field_checks.hpp"
#include "seaforce/core/numeric.hpp"
#include "seaforce/core/validation.hpp"

namespace seaforce {

std::optional<std::string> SuperTwistingLaw::Parameters::validate(const std::string& prefix) const {
  if (auto error = check_fields(*this, prefix)) return error->message();
  return std::nullopt;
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
