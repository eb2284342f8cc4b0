// The real-time half of SuperTwistingLaw: what a target without the configuration code compiles
// (the freestanding control core, docs/embedded.md). Configuration and validation are in
// super_twisting_controller.cpp, host only.
#include <cmath>

#include "seaforce/control/bounded_state.hpp"
#include "seaforce/control/integral_equivalent_control.hpp"
#include "seaforce/control/super_twisting_controller.hpp"
#include "seaforce/core/numeric.hpp"

namespace seaforce {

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

}  // namespace seaforce
