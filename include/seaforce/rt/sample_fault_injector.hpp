#pragma once
/// Scheduled sensor-level faults on the drive's samples, the same for the `sim` backend and
/// `seaforce drive-sim`, so that every supervisor fault can be provoked through either backend:
/// a sample dropped, repeated whole (sequence number included), with a frozen timestamp, an
/// encoder spike or drift, a NaN velocity, an excessive velocity, a jump of the sequence
/// counter, the drive's fault bit, or a sudden feedback latency.
///
///   SampleFaultInjector faults;
///   faults.add({SampleFaultKind::kEncoderSpike, 1000, 1, 5000.0});  // sample 1000: +5000 counts
///   if (!faults.apply(index, sample)) { /* dropped */ }
///
/// Real-time safe: a fixed table of events, no allocation.

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>

#include "seaforce/rt/actuator_interface.hpp"

namespace seaforce::rt {

enum class SampleFaultKind : std::uint8_t {
  kDrop,             ///< the sample is not delivered
  kRepeat,           ///< the last sample before the event is delivered again, whole
  kFreezeTimestamp,  ///< the timestamp stays at its value before the event
  kEncoderSpike,     ///< motor counts + magnitude during the event only
  kEncoderDrift,     ///< motor counts + magnitude per sample during the event, then held [counts]
  kNotFinite,        ///< motor velocity NaN
  kMotorVelocity,    ///< motor velocity = magnitude [rad/s]
  kLinkVelocity,     ///< link velocity = magnitude [rad/s]
  kSequenceJump,     ///< sequence + magnitude from the event on
  kDriveFault,       ///< drive status fault bit set
  /// The feedback arrives magnitude samples late (at most kMaxFeedbackDelay): from the event's
  /// start, nothing for magnitude samples, then each sample latched during the event, answering
  /// the command of its time (command_age = magnitude), as a link whose latency grows at once.
  kFeedbackDelay,
};

[[nodiscard]] std::string_view to_string(SampleFaultKind kind) noexcept;
[[nodiscard]] std::optional<SampleFaultKind> parse_sample_fault_kind(
    std::string_view name) noexcept;

struct SampleFaultEvent {
  SampleFaultKind kind = SampleFaultKind::kDrop;
  std::uint64_t start = 0;   ///< first affected sample index [samples]
  std::uint64_t length = 1;  ///< affected samples [samples]
  double magnitude = 0.0;    ///< per kind (counts, rad/s)
};

/// Parses "KIND@START[+LENGTH][=MAGNITUDE]", e.g. "encoder_spike@3000+5=8000", START and LENGTH
/// in samples. Throws ConfigError naming `field`.
[[nodiscard]] SampleFaultEvent parse_sample_fault(const std::string& text,
                                                  const std::string& field);

class SampleFaultInjector {
 public:
  static constexpr std::size_t kMaxEvents = 8;
  static constexpr std::uint64_t kMaxFeedbackDelay = 63;  ///< [samples]

  /// Adds an event; false when the table is full. Not for the real-time thread (not needed
  /// there, but safe).
  bool add(const SampleFaultEvent& event) noexcept {
    if (count_ >= kMaxEvents) return false;
    events_[count_++] = event;
    return true;
  }
  [[nodiscard]] std::size_t size() const noexcept { return count_; }

  /// Applies the events active at sample `index` to `sample`; false when it must be dropped.
  bool apply(std::uint64_t index, SensorSample& sample) noexcept {
    bool deliver = delay(index, sample);
    for (std::size_t i = 0; i < count_; ++i) {
      const SampleFaultEvent& e = events_[i];
      const bool active = index >= e.start && index - e.start < e.length;
      const bool after = index >= e.start;
      switch (e.kind) {
        case SampleFaultKind::kDrop:
          if (active) deliver = false;
          break;
        case SampleFaultKind::kRepeat:
          if (active && has_last_) sample = last_delivered_;
          break;
        case SampleFaultKind::kFreezeTimestamp:
          if (index + 1 == e.start) frozen_timestamp_ = sample.timestamp_ns;
          if (active) sample.timestamp_ns = frozen_timestamp_;
          break;
        case SampleFaultKind::kEncoderSpike:
          if (active) sample.motor_counts += counts(e.magnitude);
          break;
        case SampleFaultKind::kEncoderDrift:
          if (after) {
            const std::uint64_t steps = active ? index - e.start + 1 : e.length;
            sample.motor_counts += counts(e.magnitude * static_cast<double>(steps));
          }
          break;
        case SampleFaultKind::kNotFinite:
          if (active) sample.motor_velocity = std::numeric_limits<double>::quiet_NaN();
          break;
        case SampleFaultKind::kMotorVelocity:
          if (active) sample.motor_velocity = e.magnitude;
          break;
        case SampleFaultKind::kLinkVelocity:
          if (active) sample.link_velocity = e.magnitude;
          break;
        case SampleFaultKind::kSequenceJump:
          if (after) sample.sequence += counts(e.magnitude);
          break;
        case SampleFaultKind::kDriveFault:
          if (active) sample.drive_status |= kFeedbackFault;
          break;
        case SampleFaultKind::kFeedbackDelay:
          break;  // delay(), first
      }
    }
    if (deliver) {
      last_delivered_ = sample;
      has_last_ = true;
    }
    return deliver;
  }

 private:
  // Keeps the sample as latched; during a kFeedbackDelay event replaces it by the one latched
  // `magnitude` samples before, once that one was latched inside the event (false before).
  bool delay(std::uint64_t index, SensorSample& sample) noexcept {
    history_[index % history_.size()] = sample;
    for (std::size_t i = 0; i < count_; ++i) {
      const SampleFaultEvent& e = events_[i];
      if (e.kind != SampleFaultKind::kFeedbackDelay) continue;
      if (index < e.start || index - e.start >= e.length) continue;
      const double clamped = e.magnitude < 0.0 ? 0.0 : e.magnitude;
      const auto lag = static_cast<std::uint64_t>(
          clamped > static_cast<double>(kMaxFeedbackDelay) ? kMaxFeedbackDelay : clamped);
      if (index - e.start < lag) return false;
      sample = history_[(index - lag) % history_.size()];
      sample.command_age += static_cast<std::uint32_t>(lag);
      return true;
    }
    return true;
  }

  // A signed amount as a wrapping counter increment (negative values wrap backwards).
  static std::uint32_t counts(double amount) noexcept {
    return static_cast<std::uint32_t>(static_cast<std::int64_t>(amount));
  }

  std::array<SampleFaultEvent, kMaxEvents> events_{};
  std::size_t count_ = 0;
  SensorSample last_delivered_{};
  bool has_last_ = false;
  std::uint64_t frozen_timestamp_ = 0;
  std::array<SensorSample, kMaxFeedbackDelay + 1> history_{};
};

}  // namespace seaforce::rt
