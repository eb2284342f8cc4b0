// The real-time half of DisturbanceObserverLaw: what a target without the configuration code
// compiles (the freestanding control core, docs/embedded.md). Configuration and validation are in
// disturbance_observer_controller.cpp, host only.
#include "seaforce/control/bounded_state.hpp"
#include "seaforce/control/disturbance_observer_controller.hpp"
#include "seaforce/core/numeric.hpp"

namespace seaforce {

namespace {
/// Bound of the stored momentum Jm/k tau_s' [Nm s]: far beyond any physical spring-torque rate,
/// only there so that one wild sample cannot leave a non-finite state.
constexpr double kMomentumLimit = 1.0e6;
}  // namespace

double DisturbanceObserverLaw::command(const LawStep<Parameters, State>& step) const noexcept {
  const auto& [p, in, measured, next, out] = step;
  const double jm_over_k = p.nominal.motor_time_constant_sq();
  const double error = in.tau_d - measured.tau_s;
  const double error_dot = in.tau_d_dot - measured.tau_s_dot;
  const double momentum =
      commit_bounded(next.momentum, jm_over_k * measured.tau_s_dot, kMomentumLimit, out.status);

  // d-hat = Q (tau_s - tau_m) + Q s (Jm/k tau_s'), Q discretised by its exact pole; the first
  // sample has no momentum increment to use.
  const State previous = next;
  const double increment = previous.initialized ? momentum - previous.momentum : 0.0;
  const double observed = pole * previous.disturbance +
                          (1.0 - pole) * (measured.tau_s - previous.command) +
                          observer_gain * increment;
  next.disturbance = commit_saturated(previous.disturbance, observed, p.torque_limit, out.status);
  next.momentum = momentum;
  next.initialized = true;

  const double raw = in.tau_d + jm_over_k * in.tau_d_ddot + p.p_gain * error +
                     p.d_gain * error_dot - next.disturbance;
  next.command = clamp_symmetric(is_finite(raw) ? raw : 0.0, p.torque_limit);
  return raw;
}

}  // namespace seaforce
