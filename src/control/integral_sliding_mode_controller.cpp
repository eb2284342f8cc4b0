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

double IntegralSlidingModeLaw::command(const LawStep<Parameters, State>& step) const noexcept {
  const auto& [p, in, measured, next, out] = step;
  const auto [w, tau_eq] = feedback.update(next.surface, in, measured, out);

  double h = 0.0;
  switch (p.boundary) {
    case BoundaryKind::kSign:
      h = SignBoundary{}(w);
      break;
    case BoundaryKind::kLinear:
      h = linear(w);
      if (!linear.inside(w)) out.status.set(kStatusOutsideBoundary);
      break;
    case BoundaryKind::kLinearResonator:
      // Eq. (21) inside the boundary; the resonator always sees the clipped surface, so its
      // state stays bounded and continuous (see the class comment).
      next.resonator_output = resonator.step(next.resonator, linear.clip(w));
      h = linear(w) + p.resonator.gain * next.resonator_output;
      if (!linear.inside(w)) out.status.set(kStatusOutsideBoundary);
      break;
  }
  next.w = w;
  next.tau_eq = tau_eq;
  return tau_eq - p.switching_gain * h;
}

EquivalentPdGains IntegralSlidingModeLaw::equivalent_pd_gains(
    const Parameters& /*p*/) const noexcept {
  return fixed_pd(feedback.gains().k_p, feedback.gains().k_d, "equivalent control (19)");
}

}  // namespace seaforce
