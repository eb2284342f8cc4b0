#pragma once
/// The seaforce drive protocol: fixed-size binary datagrams between a controller and a drive
/// (the `udp` backend and `seaforce drive-sim`). Every field is little-endian; floats are IEEE 754
/// binary32; the last four bytes are the CRC-32 (crc32.hpp) of all the bytes before them. The
/// byte layout is tabulated in docs/realtime.md.
///
///   header (12 bytes), both directions
///     0  u16 magic     0x4653, the bytes 'S' 'F'
///     2  u8  version   kProtocolVersion
///     3  u8  type      1 = command (controller -> drive), 2 = feedback (drive -> controller)
///     4  u16 size      the whole packet [bytes]: 36 for a command, 48 for feedback
///     6  u16 flags     command: kCommandEnable; feedback: kFeedback* status bits
///     8  u32 sequence  +1 per packet sent by that side, wraps at 2^32
///   command payload
///    12  u64 host_time_ns   the controller's CLOCK_MONOTONIC when it sent the command [ns]
///    20  f32 setpoint       [Nm] in torque mode, [A] in current mode
///    24  u8  mode           1 = torque, 2 = current
///    25  u8  reserved[3]    zero
///    28  u32 feedback_ack   sequence of the newest feedback the controller accepted
///    32  u32 crc32
///   feedback payload
///    12  u64 drive_time_ns  the drive's clock when it latched the encoders [ns]
///    20  u32 motor_counts   encoder E1, free-running (wraps at 2^encoder bits)
///    24  u32 link_counts    encoder E2, free-running
///    28  f32 motor_velocity [rad/s], from encoder pulse timing
///    32  f32 link_velocity  [rad/s]
///    36  f32 applied_torque the torque the drive applies now [Nm]
///    40  u32 command_ack    sequence of the command being applied
///    44  u32 crc32
///
/// Decoding checks, in order: length, magic, version, type, size, checksum, then fields (mode,
/// reserved bytes, unknown flag bits). Any failure drops the packet with a ParseStatus that the
/// receiver counts; decoding never reads outside the given span and never throws. Float fields
/// are not checked for NaN/Inf here: a drive may legitimately report a failed sensor that way,
/// and the safety supervisor owns that decision.

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

namespace seaforce::rt {

inline constexpr std::uint16_t kProtocolMagic = 0x4653;  // 'S' 'F' in little-endian order
inline constexpr std::uint8_t kProtocolVersion = 1;
inline constexpr std::size_t kHeaderSize = 12;
inline constexpr std::size_t kCommandPacketSize = 36;
inline constexpr std::size_t kFeedbackPacketSize = 48;
/// The largest datagram either side accepts; anything longer is dropped as kWrongSize.
inline constexpr std::size_t kMaxPacketSize = kFeedbackPacketSize;

enum class PacketType : std::uint8_t { kCommand = 1, kFeedback = 2 };

enum class CommandMode : std::uint8_t {
  kTorque = 1,   ///< setpoint is a motor torque [Nm]
  kCurrent = 2,  ///< setpoint is a motor current [A] (torque / torque constant)
};

/// Command flag bits.
inline constexpr std::uint16_t kCommandEnable = 1u << 0;  ///< power stage on; off = torque off
inline constexpr std::uint16_t kCommandFlagsMask = kCommandEnable;

/// Feedback status bits.
inline constexpr std::uint16_t kFeedbackEnabled = 1u << 0;    ///< power stage on
inline constexpr std::uint16_t kFeedbackFault = 1u << 1;      ///< the drive has latched a fault
inline constexpr std::uint16_t kFeedbackSaturated = 1u << 2;  ///< setpoint beyond the drive limit
inline constexpr std::uint16_t kFeedbackWatchdog = 1u << 3;   ///< no valid command in time
inline constexpr std::uint16_t kFeedbackFlagsMask = 0x000F;

struct CommandPacket {
  std::uint32_t sequence = 0;
  std::uint16_t flags = 0;         ///< kCommand* bits
  std::uint64_t host_time_ns = 0;  ///< [ns]
  float setpoint = 0.0f;           ///< [Nm] or [A], per mode
  CommandMode mode = CommandMode::kTorque;
  std::uint32_t feedback_ack = 0;
  [[nodiscard]] constexpr bool enabled() const noexcept { return (flags & kCommandEnable) != 0; }
};

struct FeedbackPacket {
  std::uint32_t sequence = 0;
  std::uint16_t status = 0;         ///< kFeedback* bits
  std::uint64_t drive_time_ns = 0;  ///< [ns]
  std::uint32_t motor_counts = 0;   ///< [counts]
  std::uint32_t link_counts = 0;    ///< [counts]
  float motor_velocity = 0.0f;      ///< [rad/s]
  float link_velocity = 0.0f;       ///< [rad/s]
  float applied_torque = 0.0f;      ///< [Nm]
  std::uint32_t command_ack = 0;
};

/// Why a datagram was dropped (or kOk).
enum class ParseStatus : std::uint8_t {
  kOk,
  kWrongSize,     ///< datagram length or the size field do not match the type
  kBadMagic,      ///< not a seaforce packet
  kWrongVersion,  ///< another protocol version
  kWrongType,     ///< a command where feedback was expected, or an unknown type
  kBadChecksum,   ///< CRC-32 mismatch: corrupted in transit
  kInvalidField,  ///< unknown mode, non-zero reserved bytes or unknown flag bits
};
inline constexpr std::size_t kParseStatusCount = 7;

[[nodiscard]] std::string_view to_string(ParseStatus status) noexcept;

using CommandBytes = std::array<std::uint8_t, kCommandPacketSize>;
using FeedbackBytes = std::array<std::uint8_t, kFeedbackPacketSize>;

/// Serialises a packet, checksum included.
[[nodiscard]] CommandBytes encode(const CommandPacket& packet) noexcept;
[[nodiscard]] FeedbackBytes encode(const FeedbackPacket& packet) noexcept;

/// Parses a datagram; `out` is written only when the result is kOk.
[[nodiscard]] ParseStatus decode(std::span<const std::uint8_t> bytes, CommandPacket& out) noexcept;
[[nodiscard]] ParseStatus decode(std::span<const std::uint8_t> bytes, FeedbackPacket& out) noexcept;

}  // namespace seaforce::rt
