#include "seaforce/sim/sensor_parameters.hpp"

#include "seaforce/core/validation.hpp"
#include "seaforce/sim/actuation_delay.hpp"

namespace seaforce {

// Ranges that depend on the control rate (Nyquist, timer tick against the period) are checked
// by Scenario::validate.
std::optional<std::string> SensorParameters::validate(const std::string& prefix) const {
  Validator v(prefix);
  v.in_range("encoder_resolution_deg", encoder_resolution_deg, 0.0, 10.0, "deg")
      .require(velocity_estimator == VelocityEstimatorKind::kPulseTiming ||
                   velocity_estimator == VelocityEstimatorKind::kFiniteDifference,
               "velocity_estimator", "unknown value: allowed pulse_timing, finite_difference")
      .positive("pulse_timer_resolution", pulse_timer_resolution, 1.0e-3, "s")
      .positive("pulse_timeout", pulse_timeout, 10.0, "s")
      .positive("velocity_cutoff", velocity_cutoff, 5.0e4, "Hz")
      .positive("acceleration_cutoff", acceleration_cutoff, 5.0e4, "Hz")
      .in_range("angle_noise", angle_noise, 0.0, 0.1, "rad")
      .in_range_int("actuation_delay_samples", actuation_delay_samples, 0,
                    ActuationDelay::kCapacity);
  return v.error();
}

}  // namespace seaforce
