// The real-time half of PassivePidLaw: what a target without the configuration code compiles
// (the freestanding control core, docs/embedded.md). Configuration and validation are in
// passive_pid_controller.cpp, host only.
#include "seaforce/control/bounded_state.hpp"
#include "seaforce/control/passive_pid_controller.hpp"
#include "seaforce/core/numeric.hpp"

namespace seaforce {

double PassivePidLaw::command(const LawStep<Parameters, State>& step) const noexcept {
  const auto& [p, in, measured, next, out] = step;
  const double error = in.tau_d - measured.tau_s;
  // e_p' from the measured velocities: no numerical differentiation.
  const double error_dot = in.tau_d_dot - measured.tau_s_dot;

  const State previous = next;
  const double derivative_input = commit_bounded(0.0, error_dot, derivative_limit, out.status);
  next.derivative = previous.initialized
                        ? derivative_filter.next(previous.derivative, derivative_input)
                        : derivative_input;
  // Leaky integral with anti-windup: |I x| <= torque_limit.
  next.integral = commit_saturated(previous.integral, integrator.next(previous.integral, error),
                                   integral_limit, out.status);
  next.initialized = true;

  return p.feedforward_gain * in.tau_d + p.p_gain * error + p.d_gain * next.derivative +
         p.i_gain * next.integral;
}

}  // namespace seaforce
