#pragma once
/// The seaforce drive protocol, version 3: fixed-size binary datagrams between a controller and a
/// drive (the `udp` backend and `seaforce drive-sim`), in authenticated sessions. Every field is
/// little-endian; floats are IEEE 754 binary32. The byte layout of every type is declared once,
/// in drive_protocol_layout.hpp: the encoder and decoder take their offsets from it, and
/// docs/drive_protocol.md is generated from it. Every datagram is a 16-byte header, a body, and
/// a 20-byte trailer: a tag, keyed BLAKE2b-128 of every byte before it (the session key for
/// commands and feedback, the long-term key for hello and accept; packet_authenticator.hpp),
/// then a CRC-32 of every byte before it (crc32.hpp), which tells corruption in transit apart
/// from forgery. docs/realtime.md describes the handshake.
///
/// Decoding checks, in order: length, magic, version, type, size, checksum, session, tag, then
/// fields. Any failure drops the datagram with a ParseStatus that the receiver counts; decoding
/// never reads outside the given span and never throws. Float fields are not checked for NaN/Inf
/// here: a drive may legitimately report a failed sensor that way, and the safety supervisor owns
/// that decision. The replay window (replay_window.hpp) runs after decoding, on authentic
/// datagrams only.

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <type_traits>

#include "seaforce/rt/drive_protocol_layout.hpp"
#include "seaforce/rt/packet_authenticator.hpp"
#include "seaforce/rt/session_key.hpp"

namespace seaforce::rt {

inline constexpr std::uint16_t kProtocolMagic = 0x4653;  // 'S' 'F' in little-endian order
/// 3: hellos carry the drive's challenge (a stateless cookie), so that a recorded hello can no
/// longer take over a pending handshake; the handshake ends with a confirming command.
inline constexpr std::uint8_t kProtocolVersion = 3;
inline constexpr std::size_t kCommandPacketSize = kCommandLayout.size;
inline constexpr std::size_t kFeedbackPacketSize = kFeedbackLayout.size;
inline constexpr std::size_t kHelloPacketSize = kHelloLayout.size;
inline constexpr std::size_t kAcceptPacketSize = kAcceptLayout.size;
inline constexpr std::size_t kChallengePacketSize = kChallengeLayout.size;
static_assert(kHeaderSize == 16 && kCommandPacketSize == 60 && kFeedbackPacketSize == 76 &&
                  kHelloPacketSize == 68 && kAcceptPacketSize == 68 && kChallengePacketSize == 68,
              "the sizes of protocol version 3");
/// The largest datagram either side accepts; anything longer is dropped as kWrongSize.
inline constexpr std::size_t kMaxPacketSize = kFeedbackPacketSize;
static_assert(kMaxPacketSize >= kCommandPacketSize && kMaxPacketSize >= kAcceptPacketSize);

enum class PacketType : std::uint8_t {
  kCommand = 1,
  kFeedback = 2,
  kHello = 3,
  kAccept = 4,
  kChallenge = 5,
};

enum class CommandMode : std::uint8_t {
  kTorque = 1,   ///< setpoint is a motor torque [Nm]
  kCurrent = 2,  ///< setpoint is a motor current [A] (torque / torque constant)
};

/// Command flag bits.
inline constexpr std::uint16_t kCommandEnable = 1u << 0;  ///< power stage on; off = torque off
inline constexpr std::uint16_t kCommandClose = 1u << 1;   ///< ends the session after this command
/// Confirms the handshake: the drive answers with its newest sample, runs no period and applies
/// nothing (the controller's start()-time command; the loop never sets it).
inline constexpr std::uint16_t kCommandHandshake = 1u << 2;
inline constexpr std::uint16_t kCommandFlagsMask =
    kCommandEnable | kCommandClose | kCommandHandshake;

/// Feedback status bits.
inline constexpr std::uint16_t kFeedbackEnabled = 1u << 0;    ///< power stage on
inline constexpr std::uint16_t kFeedbackFault = 1u << 1;      ///< the drive has latched a fault
inline constexpr std::uint16_t kFeedbackSaturated = 1u << 2;  ///< setpoint beyond the drive limit
inline constexpr std::uint16_t kFeedbackWatchdog = 1u << 3;   ///< no valid command in time
inline constexpr std::uint16_t kFeedbackAckLag = 1u << 4;     ///< feedback not acknowledged in time
inline constexpr std::uint16_t kFeedbackFlagsMask = 0x001F;

struct CommandPacket {
  std::uint32_t session = 0;
  std::uint32_t sequence = 0;
  std::uint16_t flags = 0;         ///< kCommand* bits
  std::uint64_t host_time_ns = 0;  ///< the controller's CLOCK_MONOTONIC when sent [ns]
  float setpoint = 0.0f;           ///< [Nm] or [A], per mode
  CommandMode mode = CommandMode::kTorque;
  /// The sequence (header field) of the newest feedback datagram this command was computed
  /// from; 0 before the first. The drive stops when it lags (drive_simulator.hpp).
  std::uint32_t feedback_ack = 0;
  [[nodiscard]] constexpr bool enabled() const noexcept { return (flags & kCommandEnable) != 0; }
  [[nodiscard]] constexpr bool closes() const noexcept { return (flags & kCommandClose) != 0; }
};

struct FeedbackPacket {
  std::uint32_t session = 0;
  std::uint32_t sequence = 0;         ///< datagram number in the session
  std::uint16_t status = 0;           ///< kFeedback* bits
  std::uint64_t drive_time_ns = 0;    ///< the drive's clock when it latched the encoders [ns]
  std::uint32_t sample_sequence = 0;  ///< the drive's sample counter (wraps at its width)
  std::uint32_t motor_counts = 0;     ///< encoder E1, free-running [counts]
  std::uint32_t link_counts = 0;      ///< encoder E2, free-running [counts]
  float motor_velocity = 0.0f;        ///< [rad/s], from encoder pulse timing
  float link_velocity = 0.0f;         ///< [rad/s]
  float applied_torque = 0.0f;        ///< the torque the drive applies now [Nm]
  std::uint32_t command_ack = 0;      ///< sequence of the command being applied
};

/// Controller -> drive: opens a session. The first hello of a handshake carries no challenge;
/// the drive answers it with one, and the controller sends the hello again with it.
struct HelloPacket {
  Nonce client_nonce{};
  Nonce challenge{};  ///< zero, or the drive's challenge to client_nonce
};

/// Drive -> controller: the answer to a hello without a valid challenge. The drive keeps no state
/// for it: the challenge is a MAC of the nonce, the sender and the time (drive_session.hpp).
struct ChallengePacket {
  Nonce client_nonce{};  ///< echoed from the hello
  Nonce challenge{};
};

/// Drive -> controller: the answer to a hello.
struct AcceptPacket {
  std::uint32_t session = 0;  ///< the new session's number, never 0
  Nonce client_nonce{};       ///< echoed from the hello
  Nonce drive_nonce{};
};

/// Why a datagram was dropped (or kOk).
enum class ParseStatus : std::uint8_t {
  kOk,
  kWrongSize,     ///< datagram length or the size field do not match the type
  kBadMagic,      ///< not a seaforce packet
  kWrongVersion,  ///< another protocol version
  kWrongType,     ///< another type than expected here, or an unknown type
  kBadChecksum,   ///< CRC-32 mismatch: corrupted in transit
  kWrongSession,  ///< not of the session in progress (an old or foreign session)
  kBadTag,        ///< valid checksum, wrong tag: forged, or made with another key
  kInvalidField,  ///< unknown mode, non-zero reserved bytes or unknown flag bits
};
inline constexpr std::size_t kParseStatusCount = 9;

[[nodiscard]] std::string_view to_string(ParseStatus status) noexcept;

using CommandBytes = std::array<std::uint8_t, kCommandPacketSize>;
using FeedbackBytes = std::array<std::uint8_t, kFeedbackPacketSize>;
using HelloBytes = std::array<std::uint8_t, kHelloPacketSize>;
using AcceptBytes = std::array<std::uint8_t, kAcceptPacketSize>;
using ChallengeBytes = std::array<std::uint8_t, kChallengePacketSize>;
/// What the drive sends back to a hello: an accept or a challenge (of the same size).
using HandshakeReply = AcceptBytes;
static_assert(std::is_same_v<ChallengeBytes, HandshakeReply>);

/// The type byte of a datagram that has a seaforce header of this version, else 0.
[[nodiscard]] std::uint8_t peek_type(std::span<const std::uint8_t> bytes) noexcept;

/// Serialises a packet, tag and checksum included. Commands and feedback take the session's
/// authenticator, hello and accept the long-term key's.
[[nodiscard]] CommandBytes encode(const CommandPacket& packet,
                                  const PacketAuthenticator& auth) noexcept;
[[nodiscard]] FeedbackBytes encode(const FeedbackPacket& packet,
                                   const PacketAuthenticator& auth) noexcept;
[[nodiscard]] HelloBytes encode(const HelloPacket& packet,
                                const PacketAuthenticator& auth) noexcept;
[[nodiscard]] AcceptBytes encode(const AcceptPacket& packet,
                                 const PacketAuthenticator& auth) noexcept;
[[nodiscard]] ChallengeBytes encode(const ChallengePacket& packet,
                                    const PacketAuthenticator& auth) noexcept;

/// Parses and authenticates a datagram of the given session; `out` is written only for kOk.
[[nodiscard]] ParseStatus decode(std::span<const std::uint8_t> bytes,
                                 const PacketAuthenticator& auth, std::uint32_t session,
                                 CommandPacket& out) noexcept;
[[nodiscard]] ParseStatus decode(std::span<const std::uint8_t> bytes,
                                 const PacketAuthenticator& auth, std::uint32_t session,
                                 FeedbackPacket& out) noexcept;
[[nodiscard]] ParseStatus decode(std::span<const std::uint8_t> bytes,
                                 const PacketAuthenticator& auth, HelloPacket& out) noexcept;
[[nodiscard]] ParseStatus decode(std::span<const std::uint8_t> bytes,
                                 const PacketAuthenticator& auth, AcceptPacket& out) noexcept;
[[nodiscard]] ParseStatus decode(std::span<const std::uint8_t> bytes,
                                 const PacketAuthenticator& auth, ChallengePacket& out) noexcept;

/// Recomputes tag and checksum of a datagram in place (no checks): how tests and fuzz targets
/// reach the field checks behind the tag. Does nothing to a datagram shorter than a trailer.
void reseal(std::span<std::uint8_t> bytes, const PacketAuthenticator& auth) noexcept;

}  // namespace seaforce::rt
