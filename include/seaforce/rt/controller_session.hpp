#pragma once
/// The controller's side of a protocol session (drive_session.hpp has the drive's): it opens the
/// session with a hello, answers the drive's challenge with the hello again, checks the drive's
/// accept, then numbers and seals each command and authenticates each feedback datagram through
/// the session's replay window.
///
/// Every handshake starts with a new nonce, and only the challenge and the accept that echo the
/// newest one are taken, so a replayed or late answer cannot steer the controller into another
/// session. A session carries at
/// most 2^32 - 1 commands (16.6 days at 3 kHz); after that seal() refuses and the drive's
/// watchdog stops the actuator. Real-time safe after construction, except hello() (a getrandom()
/// call), which belongs to start-up.

#include <cstdint>
#include <span>

#include "seaforce/rt/drive_protocol.hpp"
#include "seaforce/rt/protocol_key.hpp"
#include "seaforce/rt/replay_window.hpp"

namespace seaforce::rt {

class ControllerSession {
 public:
  /// Calls initialize_crypto().
  explicit ControllerSession(const ProtocolKey& key);

  /// A new hello, with a new nonce and no challenge; forgets any session or handshake before it.
  [[nodiscard]] HelloBytes hello() noexcept;
  /// Takes the drive's challenge to the newest hello: kOk, and `out` is that hello again with
  /// the challenge; kWrongSession for an authentic challenge to another hello.
  ParseStatus challenge(std::span<const std::uint8_t> bytes, HelloBytes& out) noexcept;
  /// Takes the drive's answer to the newest hello: kOk when the session is now established;
  /// kWrongSession for an authentic accept of another hello (replayed or late).
  ParseStatus accept(std::span<const std::uint8_t> bytes) noexcept;
  [[nodiscard]] bool established() const noexcept { return established_; }
  [[nodiscard]] std::uint32_t session() const noexcept { return session_; }

  /// Numbers and seals a command of this session; false when there is no session or its
  /// sequence numbers are used up.
  bool seal(CommandPacket& packet, CommandBytes& out) noexcept;
  /// Authenticates a feedback datagram of this session; on kOk, `verdict` says whether it is
  /// fresh (the window counts the others).
  ParseStatus open(std::span<const std::uint8_t> bytes, FeedbackPacket& out,
                   ReplayVerdict& verdict) noexcept;

  [[nodiscard]] const ReplayWindow& window() const noexcept { return window_; }
  /// The sequence number of the newest command sealed (0 before the first).
  [[nodiscard]] std::uint32_t newest_command() const noexcept { return sequence_; }

 private:
  ProtocolKey key_;
  PacketAuthenticator handshake_auth_;
  Nonce nonce_{};
  bool hello_sent_ = false;
  bool established_ = false;
  std::uint32_t session_ = 0;
  PacketAuthenticator session_auth_;
  std::uint32_t sequence_ = 0;  // of the last command sealed
  ReplayWindow window_;
};

}  // namespace seaforce::rt
