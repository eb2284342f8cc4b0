#include "seaforce/rt/drive_protocol.hpp"

#include <bit>
#include <cstring>

#include "seaforce/rt/crc32.hpp"

namespace seaforce::rt {

std::string_view to_string(ParseStatus status) noexcept {
  switch (status) {
    case ParseStatus::kOk:
      return "ok";
    case ParseStatus::kWrongSize:
      return "wrong_size";
    case ParseStatus::kBadMagic:
      return "bad_magic";
    case ParseStatus::kWrongVersion:
      return "wrong_version";
    case ParseStatus::kWrongType:
      return "wrong_type";
    case ParseStatus::kBadChecksum:
      return "bad_checksum";
    case ParseStatus::kWrongSession:
      return "wrong_session";
    case ParseStatus::kBadTag:
      return "bad_tag";
    case ParseStatus::kInvalidField:
      return "invalid_field";
  }
  return "unknown";
}

namespace {

// Explicit little-endian byte access: the wire format does not depend on the host's byte order
// or on struct layout, and no unaligned access is ever made.
void put_u16(std::uint8_t* p, std::uint16_t v) noexcept {
  p[0] = static_cast<std::uint8_t>(v);
  p[1] = static_cast<std::uint8_t>(v >> 8);
}
void put_u32(std::uint8_t* p, std::uint32_t v) noexcept {
  for (int i = 0; i < 4; ++i) p[i] = static_cast<std::uint8_t>(v >> (8 * i));
}
void put_u64(std::uint8_t* p, std::uint64_t v) noexcept {
  for (int i = 0; i < 8; ++i) p[i] = static_cast<std::uint8_t>(v >> (8 * i));
}
void put_f32(std::uint8_t* p, float v) noexcept { put_u32(p, std::bit_cast<std::uint32_t>(v)); }
void put_nonce(std::uint8_t* p, const Nonce& n) noexcept { std::memcpy(p, n.data(), n.size()); }

std::uint16_t get_u16(const std::uint8_t* p) noexcept {
  return static_cast<std::uint16_t>(p[0] | (p[1] << 8));
}
std::uint32_t get_u32(const std::uint8_t* p) noexcept {
  std::uint32_t v = 0;
  for (int i = 3; i >= 0; --i) v = (v << 8) | p[i];
  return v;
}
std::uint64_t get_u64(const std::uint8_t* p) noexcept {
  std::uint64_t v = 0;
  for (int i = 7; i >= 0; --i) v = (v << 8) | p[i];
  return v;
}
float get_f32(const std::uint8_t* p) noexcept { return std::bit_cast<float>(get_u32(p)); }
Nonce get_nonce(const std::uint8_t* p) noexcept {
  Nonce n{};
  std::memcpy(n.data(), p, n.size());
  return n;
}

// Every offset, from the one declaration of the layouts (drive_protocol_layout.hpp); a field
// renamed or retyped there is a compile error here.
constexpr std::size_t kMagicAt = offset_of(kHeaderLayout, "magic", WireType::kU16);
constexpr std::size_t kVersionAt = offset_of(kHeaderLayout, "version", WireType::kU8);
constexpr std::size_t kTypeAt = offset_of(kHeaderLayout, "type", WireType::kU8);
constexpr std::size_t kSizeAt = offset_of(kHeaderLayout, "size", WireType::kU16);
constexpr std::size_t kFlagsAt = offset_of(kHeaderLayout, "flags", WireType::kU16);
constexpr std::size_t kSessionAt = offset_of(kHeaderLayout, "session", WireType::kU32);
constexpr std::size_t kSequenceAt = offset_of(kHeaderLayout, "sequence", WireType::kU32);

namespace command {
constexpr std::size_t kHostTime = offset_of(kCommandLayout, "host_time_ns", WireType::kU64);
constexpr std::size_t kSetpoint = offset_of(kCommandLayout, "setpoint", WireType::kF32);
constexpr std::size_t kMode = offset_of(kCommandLayout, "mode", WireType::kU8);
constexpr std::size_t kFeedbackAck = offset_of(kCommandLayout, "feedback_ack", WireType::kU32);
}  // namespace command

namespace feedback {
constexpr std::size_t kDriveTime = offset_of(kFeedbackLayout, "drive_time_ns", WireType::kU64);
constexpr std::size_t kSampleSequence =
    offset_of(kFeedbackLayout, "sample_sequence", WireType::kU32);
constexpr std::size_t kMotorCounts = offset_of(kFeedbackLayout, "motor_counts", WireType::kU32);
constexpr std::size_t kLinkCounts = offset_of(kFeedbackLayout, "link_counts", WireType::kU32);
constexpr std::size_t kMotorVelocity = offset_of(kFeedbackLayout, "motor_velocity", WireType::kF32);
constexpr std::size_t kLinkVelocity = offset_of(kFeedbackLayout, "link_velocity", WireType::kF32);
constexpr std::size_t kAppliedTorque = offset_of(kFeedbackLayout, "applied_torque", WireType::kF32);
constexpr std::size_t kCommandAck = offset_of(kFeedbackLayout, "command_ack", WireType::kU32);
}  // namespace feedback

constexpr std::size_t kHelloClientNonce = offset_of(kHelloLayout, "client_nonce", WireType::kBytes);
constexpr std::size_t kHelloChallenge = offset_of(kHelloLayout, "challenge", WireType::kBytes);
constexpr std::size_t kChallengeClientNonce =
    offset_of(kChallengeLayout, "client_nonce", WireType::kBytes);
constexpr std::size_t kChallengeChallenge =
    offset_of(kChallengeLayout, "challenge", WireType::kBytes);
constexpr std::size_t kAcceptClientNonce =
    offset_of(kAcceptLayout, "client_nonce", WireType::kBytes);
constexpr std::size_t kAcceptDriveNonce = offset_of(kAcceptLayout, "drive_nonce", WireType::kBytes);

// The trailer the code writes at size - kTrailerSize is where the layouts declare it.
template <std::size_t N>
constexpr bool trailer_declared(const WireLayout<N>& layout) {
  const std::size_t tag = layout.index_of("tag");
  const std::size_t crc = layout.index_of("crc32");
  return tag < N && crc < N && layout.fields[tag].offset == layout.size - kTrailerSize &&
         layout.fields[tag].size == kTagSize && layout.fields[crc].offset == layout.size - 4 &&
         layout.fields[crc].type == WireType::kU32;
}
static_assert(trailer_declared(kCommandLayout) && trailer_declared(kFeedbackLayout) &&
              trailer_declared(kHelloLayout) && trailer_declared(kAcceptLayout) &&
              trailer_declared(kChallengeLayout));

// Every byte a layout declares reserved is zero.
template <std::size_t N>
bool reserved_are_zero(const std::uint8_t* p, const WireLayout<N>& layout) noexcept {
  for (const WireField& f : layout.fields) {
    if (!f.reserved) continue;
    for (std::size_t i = 0; i < f.size; ++i) {
      if (p[f.offset + i] != 0) return false;
    }
  }
  return true;
}

void put_header(std::uint8_t* p, PacketType type, std::size_t size, std::uint16_t flags,
                std::uint32_t session, std::uint32_t sequence) noexcept {
  put_u16(p + kMagicAt, kProtocolMagic);
  p[kVersionAt] = kProtocolVersion;
  p[kTypeAt] = static_cast<std::uint8_t>(type);
  put_u16(p + kSizeAt, static_cast<std::uint16_t>(size));
  put_u16(p + kFlagsAt, flags);
  put_u32(p + kSessionAt, session);
  put_u32(p + kSequenceAt, sequence);
}

void put_trailer(std::uint8_t* p, std::size_t size, const PacketAuthenticator& auth) noexcept {
  const std::size_t tag_at = size - kTrailerSize;
  const Tag tag = auth.tag(std::span<const std::uint8_t>(p, tag_at));
  std::memcpy(p + tag_at, tag.data(), tag.size());
  put_u32(p + size - 4, crc32(std::span<const std::uint8_t>(p, size - 4)));
}

// The checks shared by every type up to the checksum, in the documented order.
ParseStatus check_frame(std::span<const std::uint8_t> bytes, PacketType type,
                        std::size_t size) noexcept {
  if (bytes.size() < kHeaderSize || bytes.size() > kMaxPacketSize) return ParseStatus::kWrongSize;
  const std::uint8_t* p = bytes.data();
  if (get_u16(p + kMagicAt) != kProtocolMagic) return ParseStatus::kBadMagic;
  if (p[kVersionAt] != kProtocolVersion) return ParseStatus::kWrongVersion;
  if (p[kTypeAt] != static_cast<std::uint8_t>(type)) return ParseStatus::kWrongType;
  if (bytes.size() != size || get_u16(p + kSizeAt) != size) return ParseStatus::kWrongSize;
  if (get_u32(p + size - 4) != crc32(bytes.first(size - 4))) return ParseStatus::kBadChecksum;
  return ParseStatus::kOk;
}

bool tag_matches(std::span<const std::uint8_t> bytes, const PacketAuthenticator& auth) noexcept {
  const std::size_t tag_at = bytes.size() - kTrailerSize;
  return auth.verify(bytes.first(tag_at), bytes.subspan(tag_at).first<kTagSize>());
}

// Frame, session and tag of a session datagram (command or feedback).
ParseStatus check_session_datagram(std::span<const std::uint8_t> bytes, PacketType type,
                                   std::size_t size, const PacketAuthenticator& auth,
                                   std::uint32_t session) noexcept {
  const ParseStatus frame = check_frame(bytes, type, size);
  if (frame != ParseStatus::kOk) return frame;
  if (get_u32(bytes.data() + kSessionAt) != session) return ParseStatus::kWrongSession;
  if (!tag_matches(bytes, auth)) return ParseStatus::kBadTag;
  return ParseStatus::kOk;
}

}  // namespace

std::uint8_t peek_type(std::span<const std::uint8_t> bytes) noexcept {
  if (bytes.size() < kHeaderSize) return 0;
  if (get_u16(bytes.data() + kMagicAt) != kProtocolMagic || bytes[kVersionAt] != kProtocolVersion) {
    return 0;
  }
  return bytes[kTypeAt];
}

CommandBytes encode(const CommandPacket& packet, const PacketAuthenticator& auth) noexcept {
  CommandBytes b{};
  std::uint8_t* p = b.data();
  put_header(p, PacketType::kCommand, b.size(), packet.flags, packet.session, packet.sequence);
  put_u64(p + command::kHostTime, packet.host_time_ns);
  put_f32(p + command::kSetpoint, packet.setpoint);
  p[command::kMode] = static_cast<std::uint8_t>(packet.mode);
  put_u32(p + command::kFeedbackAck, packet.feedback_ack);
  put_trailer(p, b.size(), auth);
  return b;
}

FeedbackBytes encode(const FeedbackPacket& packet, const PacketAuthenticator& auth) noexcept {
  FeedbackBytes b{};
  std::uint8_t* p = b.data();
  put_header(p, PacketType::kFeedback, b.size(), packet.status, packet.session, packet.sequence);
  put_u64(p + feedback::kDriveTime, packet.drive_time_ns);
  put_u32(p + feedback::kSampleSequence, packet.sample_sequence);
  put_u32(p + feedback::kMotorCounts, packet.motor_counts);
  put_u32(p + feedback::kLinkCounts, packet.link_counts);
  put_f32(p + feedback::kMotorVelocity, packet.motor_velocity);
  put_f32(p + feedback::kLinkVelocity, packet.link_velocity);
  put_f32(p + feedback::kAppliedTorque, packet.applied_torque);
  put_u32(p + feedback::kCommandAck, packet.command_ack);
  put_trailer(p, b.size(), auth);
  return b;
}

HelloBytes encode(const HelloPacket& packet, const PacketAuthenticator& auth) noexcept {
  HelloBytes b{};
  std::uint8_t* p = b.data();
  put_header(p, PacketType::kHello, b.size(), 0, 0, 0);
  put_nonce(p + kHelloClientNonce, packet.client_nonce);
  put_nonce(p + kHelloChallenge, packet.challenge);
  put_trailer(p, b.size(), auth);
  return b;
}

ChallengeBytes encode(const ChallengePacket& packet, const PacketAuthenticator& auth) noexcept {
  ChallengeBytes b{};
  std::uint8_t* p = b.data();
  put_header(p, PacketType::kChallenge, b.size(), 0, 0, 0);
  put_nonce(p + kChallengeClientNonce, packet.client_nonce);
  put_nonce(p + kChallengeChallenge, packet.challenge);
  put_trailer(p, b.size(), auth);
  return b;
}

AcceptBytes encode(const AcceptPacket& packet, const PacketAuthenticator& auth) noexcept {
  AcceptBytes b{};
  std::uint8_t* p = b.data();
  put_header(p, PacketType::kAccept, b.size(), 0, packet.session, 0);
  put_nonce(p + kAcceptClientNonce, packet.client_nonce);
  put_nonce(p + kAcceptDriveNonce, packet.drive_nonce);
  put_trailer(p, b.size(), auth);
  return b;
}

ParseStatus decode(std::span<const std::uint8_t> bytes, const PacketAuthenticator& auth,
                   std::uint32_t session, CommandPacket& out) noexcept {
  const ParseStatus checked =
      check_session_datagram(bytes, PacketType::kCommand, kCommandPacketSize, auth, session);
  if (checked != ParseStatus::kOk) return checked;
  const std::uint8_t* p = bytes.data();
  const std::uint16_t flags = get_u16(p + kFlagsAt);
  const std::uint8_t mode = p[command::kMode];
  if ((flags & ~kCommandFlagsMask) != 0 || !reserved_are_zero(p, kCommandLayout) ||
      (mode != static_cast<std::uint8_t>(CommandMode::kTorque) &&
       mode != static_cast<std::uint8_t>(CommandMode::kCurrent))) {
    return ParseStatus::kInvalidField;
  }
  out.session = session;
  out.sequence = get_u32(p + kSequenceAt);
  out.flags = flags;
  out.host_time_ns = get_u64(p + command::kHostTime);
  out.setpoint = get_f32(p + command::kSetpoint);
  out.mode = static_cast<CommandMode>(mode);
  out.feedback_ack = get_u32(p + command::kFeedbackAck);
  return ParseStatus::kOk;
}

ParseStatus decode(std::span<const std::uint8_t> bytes, const PacketAuthenticator& auth,
                   std::uint32_t session, FeedbackPacket& out) noexcept {
  const ParseStatus checked =
      check_session_datagram(bytes, PacketType::kFeedback, kFeedbackPacketSize, auth, session);
  if (checked != ParseStatus::kOk) return checked;
  const std::uint8_t* p = bytes.data();
  const std::uint16_t status = get_u16(p + kFlagsAt);
  if ((status & ~kFeedbackFlagsMask) != 0 || !reserved_are_zero(p, kFeedbackLayout)) {
    return ParseStatus::kInvalidField;
  }
  out.session = session;
  out.sequence = get_u32(p + kSequenceAt);
  out.status = status;
  out.drive_time_ns = get_u64(p + feedback::kDriveTime);
  out.sample_sequence = get_u32(p + feedback::kSampleSequence);
  out.motor_counts = get_u32(p + feedback::kMotorCounts);
  out.link_counts = get_u32(p + feedback::kLinkCounts);
  out.motor_velocity = get_f32(p + feedback::kMotorVelocity);
  out.link_velocity = get_f32(p + feedback::kLinkVelocity);
  out.applied_torque = get_f32(p + feedback::kAppliedTorque);
  out.command_ack = get_u32(p + feedback::kCommandAck);
  return ParseStatus::kOk;
}

ParseStatus decode(std::span<const std::uint8_t> bytes, const PacketAuthenticator& auth,
                   HelloPacket& out) noexcept {
  const ParseStatus frame = check_frame(bytes, PacketType::kHello, kHelloPacketSize);
  if (frame != ParseStatus::kOk) return frame;
  if (!tag_matches(bytes, auth)) return ParseStatus::kBadTag;
  const std::uint8_t* p = bytes.data();
  if (get_u16(p + kFlagsAt) != 0 || get_u32(p + kSessionAt) != 0 || get_u32(p + kSequenceAt) != 0) {
    return ParseStatus::kInvalidField;
  }
  out.client_nonce = get_nonce(p + kHelloClientNonce);
  out.challenge = get_nonce(p + kHelloChallenge);
  return ParseStatus::kOk;
}

ParseStatus decode(std::span<const std::uint8_t> bytes, const PacketAuthenticator& auth,
                   ChallengePacket& out) noexcept {
  const ParseStatus frame = check_frame(bytes, PacketType::kChallenge, kChallengePacketSize);
  if (frame != ParseStatus::kOk) return frame;
  if (!tag_matches(bytes, auth)) return ParseStatus::kBadTag;
  const std::uint8_t* p = bytes.data();
  if (get_u16(p + kFlagsAt) != 0 || get_u32(p + kSessionAt) != 0 || get_u32(p + kSequenceAt) != 0) {
    return ParseStatus::kInvalidField;
  }
  out.client_nonce = get_nonce(p + kChallengeClientNonce);
  out.challenge = get_nonce(p + kChallengeChallenge);
  return ParseStatus::kOk;
}

ParseStatus decode(std::span<const std::uint8_t> bytes, const PacketAuthenticator& auth,
                   AcceptPacket& out) noexcept {
  const ParseStatus frame = check_frame(bytes, PacketType::kAccept, kAcceptPacketSize);
  if (frame != ParseStatus::kOk) return frame;
  if (!tag_matches(bytes, auth)) return ParseStatus::kBadTag;
  const std::uint8_t* p = bytes.data();
  if (get_u16(p + kFlagsAt) != 0 || get_u32(p + kSessionAt) == 0 || get_u32(p + kSequenceAt) != 0) {
    return ParseStatus::kInvalidField;
  }
  out.session = get_u32(p + kSessionAt);
  out.client_nonce = get_nonce(p + kAcceptClientNonce);
  out.drive_nonce = get_nonce(p + kAcceptDriveNonce);
  return ParseStatus::kOk;
}

void reseal(std::span<std::uint8_t> bytes, const PacketAuthenticator& auth) noexcept {
  if (bytes.size() < kTrailerSize) return;
  put_trailer(bytes.data(), bytes.size(), auth);
}

}  // namespace seaforce::rt
