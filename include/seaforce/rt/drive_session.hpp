#pragma once
/// The drive's side of a protocol session: the handshake, the authentication of every command,
/// the replay window, and who may command the drive.
///
/// A hello with a valid tag (long-term key) is answered with an accept that carries a fresh drive
/// nonce and session number. The new session stays *pending* until its first command arrives with
/// a valid tag under the derived key; only then does it replace the current one. So a replayed
/// hello is answered, but without the key nobody can complete it, and the current session goes
/// on undisturbed.
///
/// While the current session is live (an authentic command within `idle_limit` drive periods, and
/// not closed), every hello is refused and counted: a second client, even one holding the key,
/// cannot take over a drive that is being commanded. Once the controller closes the session
/// (kCommandClose) or falls silent for idle_limit periods (by then the drive's watchdog has
/// turned the torque off), a new handshake may begin: a restart is a new handshake, never a
/// jump of the sequence numbers.
///
/// Datagrams from an address that is neither the session's nor the pending handshake's are
/// counted as foreign and not parsed. Real-time safe after construction (no allocation, no
/// exception); a hello costs a getrandom() call for the nonce.

#include <netinet/in.h>

#include <cstdint>
#include <span>

#include "seaforce/rt/actuator_interface.hpp"
#include "seaforce/rt/drive_protocol.hpp"
#include "seaforce/rt/protocol_key.hpp"
#include "seaforce/rt/replay_window.hpp"

namespace seaforce::rt {

struct DriveSessionCounters {
  std::uint64_t hellos = 0;              ///< authentic hellos received
  std::uint64_t handshakes_refused = 0;  ///< hellos refused: a live session holds the drive
  std::uint64_t closes = 0;              ///< sessions closed by their controller
};

enum class DriveDatagram : std::uint8_t {
  kDropped,       ///< counted and ignored
  kReply,         ///< an authentic hello, accepted: send `reply` to its sender
  kCommand,       ///< a fresh, authentic command of the current session
  kFirstCommand,  ///< the same, and it has just started a new session
};

class DriveSession {
 public:
  /// idle_limit: drive periods without an authentic command after which the session may be
  /// replaced [periods]. Calls initialize_crypto().
  DriveSession(const ProtocolKey& key, int idle_limit, bool allow_non_loopback);

  /// Classifies one received datagram. `command` is written for kCommand and kFirstCommand,
  /// `reply` for kReply.
  DriveDatagram handle(std::span<const std::uint8_t> bytes, const sockaddr_in& from,
                       CommandPacket& command, AcceptBytes& reply) noexcept;

  /// One drive period ran without a fresh command.
  void note_idle_period() noexcept { ++idle_periods_; }
  /// Ends the current session (after its controller asked to).
  void close() noexcept;

  /// Numbers the packet as the session's next feedback datagram and seals it.
  [[nodiscard]] FeedbackBytes seal(FeedbackPacket& packet) noexcept;

  [[nodiscard]] bool active() const noexcept { return active_; }
  [[nodiscard]] bool replaceable() const noexcept {
    return !active_ || idle_periods_ > idle_limit_;
  }
  [[nodiscard]] const sockaddr_in& peer() const noexcept { return peer_; }
  [[nodiscard]] std::uint32_t session() const noexcept { return session_; }
  /// The sequence of the newest feedback datagram sealed in this session (0 before the first).
  [[nodiscard]] std::uint32_t feedback_sequence() const noexcept { return feedback_sequence_; }

  /// datagrams, accepted, dropped by reason, foreign, lost, duplicates, old, sessions.
  [[nodiscard]] LinkCounters link_counters() const noexcept;
  [[nodiscard]] const DriveSessionCounters& counters() const noexcept { return counters_; }

 private:
  DriveDatagram drop(ParseStatus status) noexcept;

  ProtocolKey key_;
  PacketAuthenticator handshake_auth_;
  int idle_limit_;
  bool allow_non_loopback_;

  bool active_ = false;
  std::uint32_t session_ = 0;
  PacketAuthenticator session_auth_;
  sockaddr_in peer_{};
  ReplayWindow window_;
  std::uint32_t feedback_sequence_ = 0;
  int idle_periods_ = 0;

  bool pending_ = false;
  std::uint32_t pending_session_ = 0;
  PacketAuthenticator pending_auth_;
  sockaddr_in pending_from_{};

  LinkCounters link_;
  ReplayCounters past_windows_;  // the windows of earlier sessions, for the totals
  DriveSessionCounters counters_;
};

}  // namespace seaforce::rt
