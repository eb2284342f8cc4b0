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

EquivalentPdGains AdaptiveLaw::equivalent_pd_gains(const Parameters& /*p*/) const noexcept {
  return no_fixed_pd(
      "the adaptive law's feedback changes with its estimates b-hat and c-hat: Eq. (17) has no "
      "fixed PD to analyse");
}

}  // namespace seaforce
