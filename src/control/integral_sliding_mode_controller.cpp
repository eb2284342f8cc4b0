#include "seaforce/control/integral_sliding_mode_controller.hpp"

#include "parameter_checks.hpp"
#include "seaforce/control/bounded_state.hpp"
#include "seaforce/core/validation.hpp"

namespace seaforce {

std::optional<std::string> IntegralSlidingModeLaw::Parameters::validate(
    const std::string& prefix) const {
  if (auto error = nominal.validate(control_checks::nominal_prefix(prefix))) return error;
  Validator v(prefix);
  v.require(boundary == BoundaryKind::kSign || boundary == BoundaryKind::kLinear ||
                boundary == BoundaryKind::kLinearResonator,
            "boundary", "unknown boundary kind");
  control_checks::surface_gains(v, "lambda1", lambda1, "lambda2", lambda2);
  v.in_range("switching_gain", switching_gain, 0.0, control_checks::kMaxSwitchingGain, "Nm");
  v.positive("boundary_layer", boundary_layer, control_checks::kMaxSurfaceRate, "Nm/s");
  v.positive("reset_threshold", reset_threshold, control_checks::kMaxSurfaceRate, "Nm/s");
  control_checks::torque_limit(v, torque_limit);
  control_checks::resonator(v, "resonator.", resonator.frequency, resonator.damping,
                            resonator.gain);
  return v.error();
}

IntegralSlidingModeLaw::Parameters IntegralSlidingModeLaw::configure(const Parameters& parameters,
                                                                     double dt) {
  Parameters resolved = parameters;
  feedback.configure(resolved, dt);
  resonator.configure(resolved.resonator.frequency, resolved.resonator.damping, dt);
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
