#pragma once
/// The seaforce drive protocol, version 2: fixed-size binary datagrams between a controller and a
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

#include "seaforce/rt/drive_protocol_layout.hpp"
#include "seaforce/rt/packet_authenticator.hpp"
#include "seaforce/rt/session_key.hpp"

namespace seaforce::rt {

inline constexpr std::uint16_t kProtocolMagic = 0x4653;  // 'S' 'F' in little-endian order
inline constexpr std::uint8_t kProtocolVersion = 2;
inline constexpr std::size_t kCommandPacketSize = kCommandLayout.size;
inline constexpr std::size_t kFeedbackPacketSize = kFeedbackLayout.size;
inline constexpr std::size_t kHelloPacketSize = kHelloLayout.size;
inline constexpr std::size_t kAcceptPacketSize = kAcceptLayout.size;
static_assert(kHeaderSize == 16 && kCommandPacketSize == 60 && kFeedbackPacketSize == 76 &&
                  kHelloPacketSize == 52 && kAcceptPacketSize == 68,
              "the sizes of protocol version 2");
/// The largest datagram either side accepts; anything longer is dropped as kWrongSize.
inline constexpr std::size_t kMaxPacketSize = kFeedbackPacketSize;
static_assert(kMaxPacketSize >= kCommandPacketSize && kMaxPacketSize >= kAcceptPacketSize);

enum class PacketType : std::uint8_t { kCommand = 1, kFeedback = 2, kHello = 3, kAccept = 4 };

enum class CommandMode : std::uint8_t {
  kTorque = 1,   ///< setpoint is a motor torque [Nm]
  kCurrent = 2,  ///< setpoint is a motor current [A] (torque / torque constant)
};

/// Command flag bits.
inline constexpr std::uint16_t kCommandEnable = 1u << 0;  ///< power stage on; off = torque off
inline constexpr std::uint16_t kCommandClose = 1u << 1;   ///< ends the session after this command
inline constexpr std::uint16_t kCommandFlagsMask = kCommandEnable | kCommandClose;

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

/// Controller -> drive: opens a session.
struct HelloPacket {
  Nonce client_nonce{};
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

/// Recomputes tag and checksum of a datagram in place (no checks): how tests and fuzz targets
/// reach the field checks behind the tag. Does nothing to a datagram shorter than a trailer.
void reseal(std::span<std::uint8_t> bytes, const PacketAuthenticator& auth) noexcept;

}  // namespace seaforce::rt
