#include "seaforce/control/adaptive_controller.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "seaforce/control/bounded_state.hpp"
#include "seaforce/core/config_error.hpp"
#include "seaforce/core/field_checks.hpp"
#include "seaforce/core/validation.hpp"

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

// Four significant digits: enough to act on, short enough to read.
std::string rounded(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", value);
  return text;
}
}  // namespace

std::optional<std::string> adaptive_law_scale_error(const NominalModel& nominal,
                                                    double tracking_bandwidth,
                                                    const std::string& prefix) {
  const double motor_spring_frequency =
      std::sqrt(nominal.spring_stiffness / nominal.motor_inertia) / (2.0 * kPi);
  const double lowest = kMinTrackingBandwidthRatio * motor_spring_frequency;
  if (!(tracking_bandwidth < lowest)) return std::nullopt;
  const double gain = nominal.motor_time_constant_sq() * hz_to_rad_per_s(tracking_bandwidth) *
                      hz_to_rad_per_s(tracking_bandwidth);
  const std::string nominal_prefix = prefix + ".nominal";
  return prefix + ".tracking_bandwidth = " + format_number(tracking_bandwidth) + " Hz is below " +
         format_number(kMinTrackingBandwidthRatio) +
         " times the nominal motor-spring frequency sqrt(k/Jm) / 2 pi = " +
         rounded(motor_spring_frequency) + " Hz (" + nominal_prefix +
         ".spring_stiffness = " + format_number(nominal.spring_stiffness) + " Nm/rad, " +
         nominal_prefix + ".motor_inertia = " + format_number(nominal.motor_inertia) +
         " kg m^2): the error feedback of law (27), (Jm/k) lambda^2 = " + rounded(gain) +
         " Nm per Nm of error, is too weak to move the motor against its friction, so the "
         "estimates of (28) never adapt and the command stays near zero; raise " +
         prefix + ".tracking_bandwidth to at least " + rounded(lowest) +
         " Hz or use another controller";
}

std::optional<std::string> AdaptiveLaw::Parameters::validate(const std::string& prefix) const {
  if (auto error = check_fields(*this, prefix)) return error->message();
  Validator v(prefix);
  v.in_range("initial_b", initial_b, -estimate_limit, estimate_limit, "s");
  v.in_range("initial_c", initial_c, -estimate_limit, estimate_limit);
  if (!v.ok()) return v.error();
  return adaptive_law_scale_error(nominal, tracking_bandwidth, prefix);
}

AdaptiveLaw::Parameters AdaptiveLaw::configure(const Parameters& parameters, double period) {
  reference.configure(parameters.reference_bandwidth, period);
  lambda = hz_to_rad_per_s(parameters.tracking_bandwidth);
  jm_over_k = parameters.nominal.motor_time_constant_sq();
  dt = period;
  return parameters;
}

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

EquivalentPdGains AdaptiveLaw::equivalent_pd_gains(const Parameters& /*p*/) const noexcept {
  return no_fixed_pd(
      "the adaptive law's feedback changes with its estimates b-hat and c-hat: Eq. (17) has no "
      "fixed PD to analyse");
}

}  // namespace seaforce
