// The real-time half of SlidingModeLaw: what a target without the configuration code compiles
// (the freestanding control core, docs/embedded.md). Configuration and validation are in
// sliding_mode_controller.cpp, host only.
#include "seaforce/control/bounded_state.hpp"
#include "seaforce/control/sliding_mode_controller.hpp"
#include "seaforce/core/numeric.hpp"

namespace seaforce {

double SlidingModeLaw::command(const LawStep<Parameters, State>& step) const noexcept {
  const auto& [p, in, measured, next, out] = step;
  const double e = measured.tau_s - in.tau_d;
  const double e_dot = measured.tau_s_dot - in.tau_d_dot;
  out.w = surface.evaluate(e, e_dot);
  // Eq. (13): the effort that keeps w' = 0 on the nominal plant (10).
  double tau_eq = measured.tau_s + jm_over_k * (in.tau_d_ddot - p.lambda1 * e_dot);
  if (p.acceleration_feedforward) tau_eq += p.nominal.motor_inertia * in.alpha_h;
  next.w = out.w;
  next.tau_eq = tau_eq;
  return tau_eq - p.switching_gain * sign(out.w);
}

}  // namespace seaforce
