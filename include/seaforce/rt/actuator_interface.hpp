#pragma once
/// The hardware seen by the real-time loop: read the sensors, write a torque or current, enable
/// and disable the power stage. One small interface for every backend (the in-process `sim`, the
/// `udp` drive protocol, and, as docs/realtime.md explains, EtherCAT or CAN), so that the runner
/// and the safety supervisor never know which one is behind it.
///
/// read() and write() are called once per period from the real-time thread: they must not
/// allocate, lock, block or throw. start() and stop() run outside the loop (open sockets, send a
/// first packet, flush). Virtual dispatch costs a few nanoseconds per period; it buys run-time
/// choice of the backend (`--hardware NAME`) without templating the whole runner on it.

#include <cstdint>
#include <string_view>

#include "seaforce/rt/drive_protocol.hpp"
#include "seaforce/rt/replay_window.hpp"

namespace seaforce::rt {

/// How a backend's encoders are read: needed to turn counts into angles and to unwrap them.
struct EncoderSpec {
  double counts_per_revolution = 20000.0;  ///< [counts/rev]: 0.018 deg resolution (Section 5)
  int counter_bits = 32;                   ///< width of the free-running counters [bits], 1..32
  std::uint32_t motor_zero = 0;            ///< raw count that means theta_m = 0 [counts]
  std::uint32_t link_zero = 0;             ///< raw count that means theta_h = 0 [counts]
};

/// One reading of the drive, as it arrives (nothing checked yet).
struct SensorSample {
  std::uint32_t sequence = 0;      ///< the drive's sample counter (wraps)
  std::uint64_t timestamp_ns = 0;  ///< drive clock when the encoders were latched [ns]
  std::uint32_t motor_counts = 0;  ///< encoder E1 [counts], free-running
  std::uint32_t link_counts = 0;   ///< encoder E2 [counts], free-running
  double motor_velocity = 0.0;     ///< [rad/s], from pulse timing in the drive
  double link_velocity = 0.0;      ///< [rad/s]
  double applied_torque = 0.0;     ///< torque the drive applies [Nm]
  std::uint16_t drive_status = 0;  ///< kFeedback* bits (drive_protocol.hpp)
  /// Commands the backend sent after the one this sample answers [commands]: 0 when it answers
  /// the newest. The udp backend compares the feedback's command_ack with its newest command's
  /// sequence; the in-process `sim` answers every command at once; a backend without
  /// acknowledgements reports 0.
  std::uint32_t command_age = 0;
};

enum class ReadStatus : std::uint8_t {
  kSample,    ///< `out` holds the newest sample received this period (maybe a repeat)
  kNoSample,  ///< nothing arrived this period; `out` untouched
};

/// What the loop sends each period.
struct ActuatorCommand {
  CommandMode mode = CommandMode::kTorque;
  double setpoint = 0.0;  ///< [Nm] in torque mode, [A] in current mode
};

/// Transport counters of a backend, for the report (all zero for a backend without a link).
struct LinkCounters {
  std::uint64_t sent = 0;                         ///< commands sent
  std::uint64_t send_errors = 0;                  ///< sendto() failures (e.g. no listener yet)
  std::uint64_t datagrams = 0;                    ///< datagrams received, valid or not
  std::uint64_t accepted = 0;                     ///< valid packets with new data
  std::uint64_t dropped[kParseStatusCount] = {};  ///< by ParseStatus (index 0, kOk, unused)
  std::uint64_t foreign = 0;                      ///< datagrams from an unexpected address
  std::uint64_t lost = 0;                         ///< sequence numbers skipped
  std::uint64_t duplicates = 0;
  std::uint64_t old = 0;       ///< arrived after a newer packet
  std::uint64_t sessions = 0;  ///< protocol sessions started (handshakes completed)
  /// Handshakes begun (hellos with a new nonce): 1 when the first succeeds.
  std::uint64_t handshake_attempts = 0;

  /// Takes accepted, lost, duplicates and old from the replay window that judged the sequence
  /// numbers.
  void set_sequence_counts(const ReplayCounters& window) noexcept {
    accepted = window.accepted;
    lost = window.lost;
    duplicates = window.duplicates;
    old = window.old;
  }

  [[nodiscard]] std::uint64_t dropped_total() const noexcept {
    std::uint64_t total = 0;
    for (std::size_t i = 1; i < kParseStatusCount; ++i) total += dropped[i];
    return total;
  }
  [[nodiscard]] std::uint64_t dropped_by(ParseStatus s) const noexcept {
    return dropped[static_cast<std::size_t>(s)];
  }
};

class ActuatorInterface {
 public:
  virtual ~ActuatorInterface() = default;

  /// "sim", "udp", ...
  [[nodiscard]] virtual std::string_view name() const noexcept = 0;
  [[nodiscard]] virtual EncoderSpec encoders() const noexcept = 0;

  /// Outside the loop, before the first read(). May throw (e.g. a socket error).
  virtual void start() {}
  /// Outside the loop, after the last write(): leaves the power stage disabled.
  virtual void stop() noexcept {}

  /// Real-time. The newest sample received since the previous call.
  virtual ReadStatus read(SensorSample& out) noexcept = 0;
  /// Real-time. Sends the setpoint with the current enable state.
  virtual void write(const ActuatorCommand& command) noexcept = 0;
  /// Real-time. Power stage on / off from the next write() on.
  virtual void enable() noexcept = 0;
  virtual void disable() noexcept = 0;
  [[nodiscard]] virtual bool enabled() const noexcept = 0;

  [[nodiscard]] virtual LinkCounters link_counters() const noexcept { return {}; }
};

}  // namespace seaforce::rt
