#include "seaforce/control/integral_sliding_mode_controller.hpp"

#include "seaforce/control/bounded_state.hpp"
#include "seaforce/control/integral_equivalent_control.hpp"
#include "seaforce/core/config_error.hpp"
#include "seaforce/core/field_checks.hpp"
#include "seaforce/core/validation.hpp"

namespace seaforce {

std::optional<std::string> IntegralSlidingModeLaw::Parameters::validate(
    const std::string& prefix) const {
  Validator v(prefix);
  v.require(boundary == BoundaryKind::kSign || boundary == BoundaryKind::kLinear ||
                boundary == BoundaryKind::kLinearResonator,
            "boundary", "unknown boundary kind");
  if (!v.ok()) return v.error();
  if (auto error = check_fields(*this, prefix)) return error->message();
  return std::nullopt;
}

IntegralSlidingModeLaw::Parameters IntegralSlidingModeLaw::configure(const Parameters& parameters,
                                                                     double dt) {
  Parameters resolved = parameters;
  feedback.configure(resolved, dt);
  // Only ILAR declares (and validates) the resonator: the other boundaries never run it.
  if (resolved.boundary == BoundaryKind::kLinearResonator) {
    resonator.configure(resolved.resonator.frequency, resolved.resonator.damping, dt);
  }
  linear = LinearBoundary{resolved.boundary_layer};
  return resolved;
}

EquivalentPdGains IntegralSlidingModeLaw::equivalent_pd_gains(
    const Parameters& /*p*/) const noexcept {
  return fixed_pd(feedback.gains().k_p, feedback.gains().k_d, "equivalent control (19)");
}

}  // namespace seaforce
