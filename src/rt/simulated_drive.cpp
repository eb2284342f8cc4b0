#include "seaforce/rt/simulated_drive.hpp"

#include <cmath>

#include "seaforce/core/numeric.hpp"
#include "seaforce/core/validation.hpp"
#include "seaforce/rt/wrapping_counter.hpp"

namespace seaforce::rt {

namespace {
constexpr double kFineCountsPerRevolution = 1048576.0;  // 2^20: a virtual encoder, no quantiser
}

EncoderSpec encoder_spec_for(const Scenario& scenario, int counter_bits,
                             std::uint32_t counter_offset) noexcept {
  EncoderSpec spec;
  const double resolution = scenario.sensors.encoder_resolution_deg;
  spec.counts_per_revolution =
      resolution > 0.0 ? std::round(360.0 / resolution * 1e6) / 1e6 : kFineCountsPerRevolution;
  spec.counter_bits = counter_bits;
  spec.motor_zero = counter_offset & counter_mask(counter_bits);
  spec.link_zero = spec.motor_zero;
  return spec;
}

SimulatedDrive::SimulatedDrive(const Scenario& scenario, const SimulatedDriveOptions& options)
    : sea_(scenario),
      options_(options),
      encoders_(encoder_spec_for(scenario, options.counter_bits, options.counter_offset)),
      torque_constant_(scenario.controller.nominal().torque_constant),
      torque_limit_(scenario.plant.motor_torque_limit),
      rad_per_count_(2.0 * kPi / encoders_.counts_per_revolution) {
  Validator("drive")
      .in_range_int("counter_bits", options.counter_bits, 8, 32)
      .in_range_int("sequence_bits", options.sequence_bits, 8, 32)
      .throw_if_invalid();
  latch();
}

void SimulatedDrive::step(CommandMode mode, double setpoint) noexcept {
  double torque = mode == CommandMode::kCurrent ? setpoint * torque_constant_ : setpoint;
  if (!enabled_ || !is_finite(torque)) torque = 0.0;
  saturated_ = std::abs(torque) > torque_limit_;
  sea_.step(clamp_symmetric(torque, torque_limit_));
  ++index_;
  latch();
}

void SimulatedDrive::latch() noexcept {
  const ControllerInput m = sea_.measure();
  const auto to_counts = [this](double angle) {
    const auto counts = static_cast<std::int64_t>(std::llround(angle / rad_per_count_));
    return (static_cast<std::uint32_t>(counts) + options_.counter_offset) &
           counter_mask(options_.counter_bits);
  };
  SensorSample s;
  s.sequence = (static_cast<std::uint32_t>(index_) + options_.sequence_offset) &
               counter_mask(options_.sequence_bits);
  s.timestamp_ns = static_cast<std::uint64_t>(std::llround(sea_.time() * 1e9));
  s.motor_counts = to_counts(m.theta_m);
  s.link_counts = to_counts(m.theta_h);
  s.motor_velocity = m.omega_m;
  s.link_velocity = m.omega_h;
  s.applied_torque = sea_.delivered_motor_torque();
  s.drive_status = static_cast<std::uint16_t>(
      (enabled_ ? kFeedbackEnabled : 0) | (saturated_ ? kFeedbackSaturated : 0) | extra_status_);
  delivered_ = options_.faults.apply(index_, s);
  sample_ = s;
}

}  // namespace seaforce::rt
