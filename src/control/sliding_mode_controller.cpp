#include "seaforce/control/sliding_mode_controller.hpp"

#include "seaforce/control/bounded_state.hpp"
#include "seaforce/control/surface_gains.hpp"
#include "seaforce/core/config_error.hpp"
#include "seaforce/core/field_checks.hpp"
#include "seaforce/core/validation.hpp"

namespace seaforce {

std::optional<std::string> SlidingModeLaw::Parameters::validate(const std::string& prefix) const {
  if (auto error = check_fields(*this, prefix)) return error->message();
  return std::nullopt;
}

SlidingModeLaw::Parameters SlidingModeLaw::configure(const Parameters& parameters, double /*dt*/) {
  Parameters resolved = parameters;
  if (resolved.lambda1 != resolved.lambda1) {
    resolved.lambda1 = surface_gains_without_proportional_action(parameters.nominal).lambda1;
  }
  // A derived lambda1 must be in range too (a tiny Jm makes 2 sqrt(k/Jm) absurd).
  if (auto error = check_fields(resolved, "controller")) throw ConfigError(error->message());
  surface = SlidingSurface(resolved.lambda1);
  jm_over_k = resolved.nominal.motor_time_constant_sq();
  return resolved;
}

EquivalentPdGains SlidingModeLaw::equivalent_pd_gains(const Parameters& p) const noexcept {
  // tau_eq of Eq. (14) holds tau_s: k_p = -1 on e = tau_d - tau_s; k_d = Jm/k lambda.
  return fixed_pd(-1.0, p.nominal.motor_inertia / p.nominal.spring_stiffness * p.lambda1,
                  "equivalent control (14)");
}

}  // namespace seaforce
