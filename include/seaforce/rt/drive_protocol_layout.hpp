#pragma once
/// The byte layout of every datagram of the drive protocol (drive_protocol.hpp), declared once:
/// the header every type shares, each type's body, and the trailer (tag, CRC). The encoder and
/// the decoder read their offsets from here (offset_of, at compile time), and
/// `seaforce config-doc --protocol` writes docs/drive_protocol.md from the same declarations
/// (protocol_layout_markdown()); a test checks that document against encoded datagrams.

#include <cstddef>
#include <string>
#include <string_view>

#include "seaforce/rt/packet_authenticator.hpp"
#include "seaforce/rt/session_key.hpp"
#include "seaforce/rt/wire_layout.hpp"

namespace seaforce::rt {

inline constexpr WireField kHeaderFields[] = {
    u16("magic", "0x4653, the bytes 'S' 'F'"),
    u8("version", "the protocol version"),
    u8("type", "1 command, 2 feedback, 3 hello, 4 accept, 5 challenge"),
    u16("size", "the whole datagram [bytes]; see each type"),
    u16("flags", "per type, below; 0 where a type has none"),
    u32("session", "the session number (never 0); 0 in a hello"),
    u32("sequence",
        "1, 2, 3, ... per datagram that side sends in the session; 0 in a hello and "
        "an accept"),
};
inline constexpr auto kHeaderLayout = make_layout(kHeaderFields);
inline constexpr std::size_t kHeaderSize = kHeaderLayout.size;
inline constexpr std::size_t kTrailerSize = kTagSize + 4;

/// The header, the body and the trailer of one type, in wire order.
template <std::size_t B>
[[nodiscard]] constexpr auto packet_layout(const WireField (&body)[B]) noexcept {
  constexpr std::size_t kHeaderCount = std::size(kHeaderFields);
  WireField all[kHeaderCount + B + 2];
  for (std::size_t i = 0; i < kHeaderCount; ++i) all[i] = kHeaderFields[i];
  for (std::size_t i = 0; i < B; ++i) all[kHeaderCount + i] = body[i];
  all[kHeaderCount + B] = bytes("tag", kTagSize, "keyed BLAKE2b-128 of every byte before it");
  all[kHeaderCount + B + 1] = u32("crc32", "CRC-32 of every byte before it, the tag included");
  return make_layout(all);
}

inline constexpr WireField kCommandBody[] = {
    u64("host_time_ns", "the controller's CLOCK_MONOTONIC when it sent the command [ns]"),
    f32("setpoint", "torque [Nm] (mode 1) or current [A] (mode 2)"),
    u8("mode", "1 torque, 2 current"),
    reserved("reserved", 3),
    u32("feedback_ack",
        "the sequence (header field) of the newest feedback datagram the command "
        "was computed from; 0 before the first"),
    reserved("reserved_end", 4),
};
inline constexpr WireField kFeedbackBody[] = {
    u64("drive_time_ns", "the drive's clock when it latched the encoders [ns]"),
    u32("sample_sequence", "the drive's sample counter (wraps at its width, --sequence-bits)"),
    u32("motor_counts", "encoder E1, free-running [counts]"),
    u32("link_counts", "encoder E2, free-running [counts]"),
    f32("motor_velocity", "[rad/s], from pulse timing in the drive"),
    f32("link_velocity", "[rad/s]"),
    f32("applied_torque", "the torque the drive applies now [Nm]"),
    u32("command_ack", "the sequence of the command being applied"),
    reserved("reserved_end", 4),
};
inline constexpr WireField kHelloBody[] = {
    bytes("client_nonce", kNonceSize, "the controller's fresh random nonce"),
    bytes("challenge", kNonceSize,
          "zero in the first hello; then the drive's challenge to this nonce, echoed"),
};
inline constexpr WireField kChallengeBody[] = {
    bytes("client_nonce", kNonceSize, "echoed from the hello"),
    bytes("challenge", kNonceSize,
          "keyed BLAKE2b-128, under a secret of the drive process, of the client nonce, the "
          "hello's source address and port, and the drive's current 100 ms epoch"),
};
inline constexpr WireField kAcceptBody[] = {
    bytes("client_nonce", kNonceSize, "echoed from the hello"),
    bytes("drive_nonce", kNonceSize, "the drive's fresh random nonce"),
};

inline constexpr auto kCommandLayout = packet_layout(kCommandBody);
inline constexpr auto kFeedbackLayout = packet_layout(kFeedbackBody);
inline constexpr auto kHelloLayout = packet_layout(kHelloBody);
inline constexpr auto kAcceptLayout = packet_layout(kAcceptBody);
inline constexpr auto kChallengeLayout = packet_layout(kChallengeBody);

/// The Markdown reference of the wire format (docs/drive_protocol.md), from the layouts above.
[[nodiscard]] std::string protocol_layout_markdown();

}  // namespace seaforce::rt
