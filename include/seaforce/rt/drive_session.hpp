#pragma once
/// The drive's side of a protocol session: the handshake, the authentication of every command,
/// the replay window, and who may command the drive.
///
/// Handshake (protocol version 3), each step tagged under the long-term key:
///   1. hello {client_nonce, challenge = 0}          -> challenge {client_nonce, challenge}
///   2. hello {client_nonce, challenge}               -> accept {session, client_nonce,
///   drive_nonce}
///   3. the first command, tagged under the key derived from both nonces (session_key.hpp),
///      completes it: only then does the new session replace the current one.
/// The challenge is stateless: keyed BLAKE2b-128, under a random secret of this DriveSession, of
/// the client nonce, the sender's address and port, and the drive's epoch (now / 100 ms); it is
/// valid in its epoch and the next (100 to 200 ms), on the drive's own clock, so no clock is
/// shared with the controller. A hello is fresh only with a valid challenge, and a fresh hello's
/// nonce is remembered (the last kRememberedHellos): a second copy is refused as a replay. So a
/// recorded hello, whether from an earlier run (its challenge is not this drive's, or expired) or
/// from this one (its nonce was seen), is answered at most with a challenge and never touches
/// the pending handshake; without the key nobody can answer a challenge. Step 3 is checked as in
/// version 2: a pending session that nobody completes never disturbs the current one.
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
/// exception); an accepted hello costs a getrandom() call for the nonce.

#include <netinet/in.h>

#include <array>
#include <cstdint>
#include <span>

#include "seaforce/rt/actuator_interface.hpp"
#include "seaforce/rt/drive_protocol.hpp"
#include "seaforce/rt/protocol_key.hpp"
#include "seaforce/rt/replay_window.hpp"

namespace seaforce::rt {

/// A challenge is valid in the epoch it was made in and the next [ns].
inline constexpr std::int64_t kChallengeEpochNs = 100'000'000;
/// How many fresh hellos' nonces the drive remembers to refuse their replays.
inline constexpr std::size_t kRememberedHellos = 64;

struct DriveSessionCounters {
  std::uint64_t hellos = 0;              ///< authentic hellos received
  std::uint64_t challenges = 0;          ///< hellos answered with a challenge (none or not valid)
  std::uint64_t stale_challenges = 0;    ///< of those: a challenge not this drive's, another
                                         ///< sender's or expired (a hello recorded earlier)
  std::uint64_t replayed_hellos = 0;     ///< valid challenge, nonce seen before: refused
  std::uint64_t handshakes_refused = 0;  ///< hellos refused: a live session holds the drive
  std::uint64_t closes = 0;              ///< sessions closed by their controller
};

enum class DriveDatagram : std::uint8_t {
  kDropped,       ///< counted and ignored
  kReply,         ///< an authentic hello: send `reply` (a challenge or an accept) to its sender
  kCommand,       ///< a fresh, authentic command of the current session
  kFirstCommand,  ///< the same, and it has just started a new session
};

class DriveSession {
 public:
  /// idle_limit: drive periods without an authentic command after which the session may be
  /// replaced [periods]. Calls initialize_crypto() and draws the challenge secret.
  DriveSession(const ProtocolKey& key, int idle_limit, bool allow_non_loopback);

  /// Classifies one datagram received at now_ns (the drive's CLOCK_MONOTONIC [ns]). `command` is
  /// written for kCommand and kFirstCommand, `reply` for kReply.
  DriveDatagram handle(std::span<const std::uint8_t> bytes, const sockaddr_in& from,
                       std::int64_t now_ns, CommandPacket& command, HandshakeReply& reply) noexcept;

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
  DriveDatagram handle_hello(std::span<const std::uint8_t> bytes, const sockaddr_in& from,
                             std::int64_t now_ns, HandshakeReply& reply) noexcept;
  [[nodiscard]] Nonce challenge_for(const Nonce& client_nonce, const sockaddr_in& from,
                                    std::int64_t epoch) const noexcept;
  [[nodiscard]] bool challenge_valid(const HelloPacket& hello, const sockaddr_in& from,
                                     std::int64_t now_ns) const noexcept;
  /// True when the nonce was seen before; else remembers it.
  bool seen_before(const Nonce& client_nonce) noexcept;

  ProtocolKey key_;
  PacketAuthenticator handshake_auth_;
  PacketAuthenticator challenge_auth_;  // keyed with a secret of this drive only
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

  std::array<Nonce, kRememberedHellos> remembered_{};
  std::size_t remembered_count_ = 0;
  std::size_t remembered_next_ = 0;

  LinkCounters link_;
  ReplayCounters past_windows_;  // the windows of earlier sessions, for the totals
  DriveSessionCounters counters_;
};

}  // namespace seaforce::rt
