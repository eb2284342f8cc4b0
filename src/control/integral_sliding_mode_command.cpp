// The real-time half of IntegralSlidingModeLaw: what a target without the configuration code
// compiles (the freestanding control core, docs/embedded.md). Configuration and validation are in
// integral_sliding_mode_controller.cpp, host only.
#include "seaforce/control/bounded_state.hpp"
#include "seaforce/control/integral_equivalent_control.hpp"
#include "seaforce/control/integral_sliding_mode_controller.hpp"
#include "seaforce/core/numeric.hpp"

namespace seaforce {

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

}  // namespace seaforce
