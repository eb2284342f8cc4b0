// The real-time half of AdaptiveLaw: what a target without the configuration code compiles
// (the freestanding control core, docs/embedded.md). Configuration and validation are in
// adaptive_controller.cpp, host only.
#include "seaforce/control/adaptive_controller.hpp"
#include "seaforce/control/bounded_state.hpp"
#include "seaforce/core/numeric.hpp"

namespace seaforce {

namespace {
/// One forward-Euler adaptation step of Eq. (28), rate-limited and clipped.
double adapt(double estimate, double rate, double regressor_product, double forgetting, double dt,
             double max_step, double limit, ControllerStatus& status) noexcept {
  const double step = -dt * rate * (regressor_product + forgetting * estimate);
  if (!is_finite(step)) {
    status.set(kStatusStateClamped);
    return estimate;
  }
  const double bounded_step = clamp_symmetric(step, max_step);
  if (bounded_step != step) status.set(kStatusStateClamped);
  return commit_bounded(estimate, estimate + bounded_step, limit, status);
}
}  // namespace

AdaptiveLaw::State AdaptiveLaw::initial_state(const Parameters& p) const noexcept {
  State state;
  state.b_hat = p.initial_b;
  state.c_hat = p.initial_c;
  return state;
}

double AdaptiveLaw::command(const LawStep<Parameters, State>& step) const noexcept {
  const auto& [p, in, measured, next, out] = step;
  const State previous = next;
  const double envelope = kReferenceEnvelope * p.torque_limit;
  if (!previous.initialized) {
    // Bumpless start: the reference model begins where the spring torque is.
    next.reference.tau_r = commit_bounded(0.0, measured.tau_s, envelope, out.status);
    next.reference.tau_r_dot =
        commit_bounded(0.0, measured.tau_s_dot, envelope * 2.0 * reference.lambda1(), out.status);
    next.initialized = true;
  }
  const double r = clamp_symmetric(in.tau_d, envelope);
  const ReferenceModel::Sample sample = reference.evaluate(next.reference, r);

  const double e = measured.tau_s - sample.tau_r;
  const double e_dot = measured.tau_s_dot - sample.tau_r_dot;
  const double s = e_dot + lambda * e;
  const double delta = p.robust_gain * s * in.omega_h;
  // Eq. (27).
  const double raw = jm_over_k * (sample.tau_r_ddot - 2.0 * lambda * e_dot - lambda * lambda * e) +
                     previous.b_hat * measured.tau_s_dot + previous.c_hat * measured.tau_s - delta;

  // Eq. (28), then the reference model one sample ahead.
  const double max_step = kMaxEstimateStep * p.estimate_limit;
  next.b_hat = adapt(previous.b_hat, p.adaptation_rate_b, s * measured.tau_s_dot, p.forgetting, dt,
                     max_step, p.estimate_limit, out.status);
  next.c_hat = adapt(previous.c_hat, p.adaptation_rate_c, s * measured.tau_s, p.forgetting, dt,
                     max_step, p.estimate_limit, out.status);
  next.reference = reference.advance(next.reference, r);
  next.s = s;
  out.tau_r = sample.tau_r;
  return raw;
}

}  // namespace seaforce
