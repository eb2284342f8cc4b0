#include "seaforce/control/disturbance_observer_controller.hpp"

#include <cmath>

#include "seaforce/control/bounded_state.hpp"
#include "seaforce/core/field_checks.hpp"
#include "seaforce/core/numeric.hpp"

namespace seaforce {

namespace {
/// Bound of the stored momentum Jm/k tau_s' [Nm s]: far beyond any physical spring-torque rate,
/// only there so that one wild sample cannot leave a non-finite state.
constexpr double kMomentumLimit = 1.0e6;
}  // namespace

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

EquivalentPdGains DisturbanceObserverLaw::equivalent_pd_gains(const Parameters& p) const noexcept {
  return fixed_pd(p.p_gain, p.d_gain, "disturbance observer: P and D once d-hat has converged");
}

}  // namespace seaforce
