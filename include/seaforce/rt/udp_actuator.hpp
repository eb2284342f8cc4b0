#pragma once
/// The `udp` backend: the controller's side of the drive protocol (drive_protocol.hpp) over a
/// loopback UDP socket, talking to `seaforce drive-sim` or to any drive that speaks it.
///
/// write() sends one command datagram per period (sequence +1, enable bit, setpoint, the newest
/// accepted feedback sequence as an acknowledgement). read() drains every queued datagram
/// (bounded per call), drops and counts those from another address or of the wrong size,
/// magic, version, type, checksum or fields, tracks sequence numbers (lost, duplicate, old,
/// restart) and returns the newest valid feedback; when only duplicates or old packets arrived
/// it returns the last of them, so that the supervisor sees the repetition. Never throws, never
/// allocates after start().

#include <cstdint>

#include "seaforce/rt/actuator_interface.hpp"
#include "seaforce/rt/sequence_tracker.hpp"
#include "seaforce/rt/udp_socket.hpp"

namespace seaforce::rt {

/// The port `seaforce drive-sim` listens on unless told otherwise.
inline constexpr std::uint16_t kDefaultDrivePort = 47300;

struct UdpActuatorOptions {
  UdpEndpoint local{"127.0.0.1", 0};                  ///< where the controller listens
  UdpEndpoint drive{"127.0.0.1", kDefaultDrivePort};  ///< where the drive listens
  bool allow_non_loopback = false;                    ///< permit addresses outside 127.0.0.0/8
  EncoderSpec encoders;  ///< must match the drive's (counts/rev, width, zero)
  CommandMode mode = CommandMode::kTorque;
  int sequence_bits = 32;           ///< width of the drive's sample counter [bits]
  int max_datagrams_per_read = 64;  ///< bound on the work of one read() [datagrams]
};

class UdpActuator final : public ActuatorInterface {
 public:
  /// Binds the socket (throws ConfigError or std::system_error).
  explicit UdpActuator(const UdpActuatorOptions& options);

  [[nodiscard]] std::string_view name() const noexcept override { return "udp"; }
  [[nodiscard]] EncoderSpec encoders() const noexcept override { return options_.encoders; }

  /// Sends a first (disabled) command so that the drive learns where to answer.
  void start() override;
  /// Sends a few disabled zero-torque commands.
  void stop() noexcept override;

  ReadStatus read(SensorSample& out) noexcept override;
  void write(const ActuatorCommand& command) noexcept override;
  void enable() noexcept override { enabled_ = true; }
  void disable() noexcept override { enabled_ = false; }
  [[nodiscard]] bool enabled() const noexcept override { return enabled_; }

  [[nodiscard]] LinkCounters link_counters() const noexcept override;
  [[nodiscard]] std::uint16_t local_port() const noexcept { return socket_.local_port(); }
  [[nodiscard]] UdpSocket& socket() noexcept { return socket_; }

 private:
  void send_command(double setpoint) noexcept;

  UdpActuatorOptions options_;
  UdpSocket socket_;
  sockaddr_in drive_address_{};
  SequenceTracker tracker_;
  LinkCounters counters_;
  std::uint32_t sequence_ = 0;
  bool enabled_ = false;
};

}  // namespace seaforce::rt
