#include "seaforce/rt/safety_fault.hpp"

namespace seaforce::rt {

std::string_view to_string(SafetyFault fault) noexcept {
  switch (fault) {
    case SafetyFault::kSampleMissing:
      return "sample_missing";
    case SafetyFault::kSampleRepeated:
      return "sample_repeated";
    case SafetyFault::kSampleStale:
      return "sample_stale";
    case SafetyFault::kSequenceJump:
      return "sequence_jump";
    case SafetyFault::kEncoderSpike:
      return "encoder_spike";
    case SafetyFault::kInputNotFinite:
      return "input_not_finite";
    case SafetyFault::kMotorVelocity:
      return "motor_velocity";
    case SafetyFault::kLinkVelocity:
      return "link_velocity";
    case SafetyFault::kSpringDeflection:
      return "spring_deflection";
    case SafetyFault::kDeadlineMissed:
      return "deadline_missed";
    case SafetyFault::kControllerAnomaly:
      return "controller_anomaly";
    case SafetyFault::kOutputNotFinite:
      return "output_not_finite";
    case SafetyFault::kTorqueSaturation:
      return "torque_saturation";
    case SafetyFault::kSlewSaturation:
      return "slew_saturation";
    case SafetyFault::kDriveFault:
      return "drive_fault";
    case SafetyFault::kOscillation:
      return "oscillation";
    case SafetyFault::kFeedbackLatency:
      return "feedback_latency";
    case SafetyFault::kLimitCycle:
      return "limit_cycle";
  }
  return "unknown";
}

std::optional<SafetyFault> parse_safety_fault(std::string_view name) noexcept {
  for (const SafetyFault f : kAllSafetyFaults) {
    if (to_string(f) == name) return f;
  }
  return std::nullopt;
}

std::optional<SafetyFault> FaultSet::first() const noexcept {
  for (const SafetyFault f : kAllSafetyFaults) {
    if (has(f)) return f;
  }
  return std::nullopt;
}

std::string to_string(FaultSet faults) {
  if (faults.empty()) return "none";
  std::string text;
  for (const SafetyFault f : kAllSafetyFaults) {
    if (!faults.has(f)) continue;
    if (!text.empty()) text += '|';
    text += to_string(f);
  }
  return text;
}

}  // namespace seaforce::rt
