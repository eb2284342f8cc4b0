#pragma once
/// The named faults of the safety supervisor (safety_supervisor.hpp). Each is one check; the
/// table in docs/realtime.md gives its trip condition and default limit.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace seaforce::rt {

enum class SafetyFault : std::uint8_t {
  kSampleMissing,      ///< no sample arrived for more than missing_limit periods
  kSampleRepeated,     ///< only old or repeated sequence numbers for more than repeat_limit periods
  kSampleStale,        ///< sequence advances, drive timestamp does not (frozen acquisition)
  kSequenceJump,       ///< more than max_sequence_gap samples lost at once, or the drive restarted
  kEncoderSpike,       ///< encoder jumps beyond the physical bound, more than spike_limit in a row
  kInputNotFinite,     ///< NaN or Inf in a measured velocity or torque
  kMotorVelocity,      ///< |omega_m| above max_motor_velocity
  kLinkVelocity,       ///< |omega_h| above max_link_velocity
  kSpringDeflection,   ///< |theta_m - theta_h| above max_deflection
  kDeadlineMissed,     ///< watchdog: a wake-up later than watchdog_timeout, or overruns in a row
  kControllerAnomaly,  ///< |w| far past its threshold for too long, or alarming status flags
  kOutputNotFinite,    ///< the controller returned NaN or Inf torque
  kTorqueSaturation,   ///< command at the torque limit for more than saturation_limit samples
  kSlewSaturation,     ///< command rate-limited for more than slew_saturation_limit samples
  kDriveFault,         ///< the drive reports a fault or watchdog, or did not enable in time
  kOscillation,        ///< bang-bang saturation or a growing error oscillation (unstable loop)
  kFeedbackLatency,    ///< samples answering a command older than max_feedback_age, in a row
  kLimitCycle,         ///< sustained command power above limit_cycle_frequency (chatter)
};
inline constexpr std::size_t kSafetyFaultCount = 18;

/// Every fault, in declaration order (for tables, loops and tests).
inline constexpr std::array<SafetyFault, kSafetyFaultCount> kAllSafetyFaults = {
    SafetyFault::kSampleMissing,    SafetyFault::kSampleRepeated,    SafetyFault::kSampleStale,
    SafetyFault::kSequenceJump,     SafetyFault::kEncoderSpike,      SafetyFault::kInputNotFinite,
    SafetyFault::kMotorVelocity,    SafetyFault::kLinkVelocity,      SafetyFault::kSpringDeflection,
    SafetyFault::kDeadlineMissed,   SafetyFault::kControllerAnomaly, SafetyFault::kOutputNotFinite,
    SafetyFault::kTorqueSaturation, SafetyFault::kSlewSaturation,    SafetyFault::kDriveFault,
    SafetyFault::kOscillation,      SafetyFault::kFeedbackLatency,   SafetyFault::kLimitCycle,
};

/// "sample_missing", "encoder_spike", ...
[[nodiscard]] std::string_view to_string(SafetyFault fault) noexcept;
[[nodiscard]] std::optional<SafetyFault> parse_safety_fault(std::string_view name) noexcept;

/// A set of faults as a bit mask (bit i = fault i); trivially copyable for the trace ring.
class FaultSet {
 public:
  constexpr FaultSet() noexcept = default;
  constexpr explicit FaultSet(std::uint32_t bits) noexcept : bits_(bits) {}

  constexpr void set(SafetyFault f) noexcept { bits_ |= bit(f); }
  constexpr void clear() noexcept { bits_ = 0; }
  [[nodiscard]] constexpr bool has(SafetyFault f) const noexcept { return (bits_ & bit(f)) != 0; }
  [[nodiscard]] constexpr bool empty() const noexcept { return bits_ == 0; }
  [[nodiscard]] constexpr std::uint32_t bits() const noexcept { return bits_; }
  constexpr FaultSet& operator|=(FaultSet other) noexcept {
    bits_ |= other.bits_;
    return *this;
  }
  friend constexpr bool operator==(FaultSet, FaultSet) noexcept = default;

  /// The lowest-numbered fault in the set, if any.
  [[nodiscard]] std::optional<SafetyFault> first() const noexcept;

  [[nodiscard]] static constexpr std::uint32_t bit(SafetyFault f) noexcept {
    return 1u << static_cast<unsigned>(f);
  }

 private:
  std::uint32_t bits_ = 0;
};

/// "sample_missing|encoder_spike", or "none". Not real-time (allocates).
[[nodiscard]] std::string to_string(FaultSet faults);

}  // namespace seaforce::rt
