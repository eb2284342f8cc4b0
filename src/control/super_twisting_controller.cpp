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

EquivalentPdGains SuperTwistingLaw::equivalent_pd_gains(const Parameters& /*p*/) const noexcept {
  return fixed_pd(feedback.gains().k_p, feedback.gains().k_d, "equivalent control (19)");
}

}  // namespace seaforce
