#include "seaforce/control/disturbance_observer_controller.hpp"

#include <cmath>

#include "seaforce/control/bounded_state.hpp"
#include "seaforce/core/field_checks.hpp"
#include "seaforce/core/numeric.hpp"

namespace seaforce {

std::optional<std::string> DisturbanceObserverLaw::Parameters::validate(
    const std::string& prefix) const {
  if (auto error = check_fields(*this, prefix)) return error->message();
  return std::nullopt;
}

DisturbanceObserverLaw::Parameters DisturbanceObserverLaw::configure(const Parameters& parameters,
                                                                     double dt) {
  const double w_q = hz_to_rad_per_s(parameters.observer_bandwidth);
  pole = std::exp(-w_q * dt);
  observer_gain = w_q * pole;
  return parameters;
}

EquivalentPdGains DisturbanceObserverLaw::equivalent_pd_gains(const Parameters& p) const noexcept {
  return fixed_pd(p.p_gain, p.d_gain, "disturbance observer: P and D once d-hat has converged");
}

}  // namespace seaforce
