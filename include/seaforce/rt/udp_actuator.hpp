#pragma once
/// The `udp` backend: the controller's side of the drive protocol (drive_protocol.hpp) over a
/// loopback UDP socket, talking to `seaforce drive-sim` or to any drive that speaks it.
///
/// start() opens an authenticated session (controller_session.hpp, drive_session.hpp): a hello,
/// the drive's challenge, the hello again with it, the drive's accept, then a confirming command
/// (kCommandHandshake: the drive answers it with its newest sample and runs no period, so the
/// drive still runs no period before the loop does). The session is established when that
/// feedback arrives; a handshake that has not got there within kHandshakeRetryNs (20 ms; a lost
/// datagram, an accept whose pending session another key holder replaced) starts again with a
/// new nonce, until handshake_timeout. The confirming feedback is the loop's first sample.
/// write() sends one command per period (sequence
/// +1, enable bit, setpoint, and as acknowledgement the sequence of the newest feedback accepted,
/// i.e. the one the command was computed from). read() drains every queued datagram (bounded per
/// call), drops and counts those from another address, of the wrong size, magic, version, type,
/// checksum, session, tag or fields, passes the rest through the session's replay window, and
/// returns the newest fresh feedback; when only duplicates or late packets arrived it returns the
/// last of them, so that the supervisor sees the repetition. stop() sends disabled commands, the
/// last one closing the session. Never throws, never allocates after start().

#include <cstdint>
#include <optional>

#include "seaforce/rt/actuator_interface.hpp"
#include "seaforce/rt/controller_session.hpp"
#include "seaforce/rt/protocol_key.hpp"
#include "seaforce/rt/udp_socket.hpp"

namespace seaforce::rt {

/// The port `seaforce drive-sim` listens on unless told otherwise.
inline constexpr std::uint16_t kDefaultDrivePort = 47300;
/// A handshake that has not been confirmed this long after its hello starts again [ns].
inline constexpr std::int64_t kHandshakeRetryNs = 20'000'000;

struct UdpActuatorOptions {
  UdpEndpoint local{"127.0.0.1", 0};                  ///< where the controller listens
  UdpEndpoint drive{"127.0.0.1", kDefaultDrivePort};  ///< where the drive listens
  bool allow_non_loopback = false;                    ///< permit addresses outside 127.0.0.0/8
  std::optional<ProtocolKey> key;  ///< the shared key (read_key_file()); required
  double handshake_timeout = 2.0;  ///< how long start() waits for the drive's accept [s]
  EncoderSpec encoders;            ///< must match the drive's (counts/rev, width, zero)
  CommandMode mode = CommandMode::kTorque;
  int max_datagrams_per_read = 64;  ///< bound on the work of one read() [datagrams]
};

class UdpActuator final : public ActuatorInterface {
 public:
  /// Validates and binds the socket (throws ConfigError, e.g. without a key, or
  /// std::system_error).
  explicit UdpActuator(const UdpActuatorOptions& options);

  [[nodiscard]] std::string_view name() const noexcept override { return "udp"; }
  [[nodiscard]] EncoderSpec encoders() const noexcept override { return options_.encoders; }

  /// Opens the session unless one is open already (std::runtime_error when the drive does not
  /// answer in time).
  void start() override;
  /// Sends three disabled zero-torque commands; the last closes the session.
  void stop() noexcept override;

  /// The steps of the handshake that start() runs, for a caller that services the drive in the
  /// same thread (lock-step tests): send_hello() starts a handshake with a new nonce;
  /// poll_handshake() takes what has arrived and sends the next step (the hello with the
  /// challenge, the confirming command); true once the drive has confirmed the session.
  void send_hello() noexcept;
  bool poll_handshake() noexcept;
  [[nodiscard]] bool established() const noexcept { return confirmed_; }

  ReadStatus read(SensorSample& out) noexcept override;
  void write(const ActuatorCommand& command) noexcept override;
  void enable() noexcept override { enabled_ = true; }
  void disable() noexcept override { enabled_ = false; }
  [[nodiscard]] bool enabled() const noexcept override { return enabled_; }

  [[nodiscard]] LinkCounters link_counters() const noexcept override;
  [[nodiscard]] std::uint16_t local_port() const noexcept { return socket_.local_port(); }
  [[nodiscard]] UdpSocket& socket() noexcept { return socket_; }

 private:
  void send_command(double setpoint, std::uint16_t extra_flags = 0) noexcept;
  void take_handshake_datagram(std::span<const std::uint8_t> bytes) noexcept;

  UdpActuatorOptions options_;
  UdpSocket socket_;
  sockaddr_in drive_address_{};
  ControllerSession session_;
  LinkCounters counters_;
  bool enabled_ = false;
  bool confirmed_ = false;           // the drive answered the confirming command
  bool first_sample_ready_ = false;  // that answer, not yet read by the loop
  FeedbackPacket first_sample_;
};

}  // namespace seaforce::rt
