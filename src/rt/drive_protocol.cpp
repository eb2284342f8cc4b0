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

void put_header(std::uint8_t* p, PacketType type, std::size_t size, std::uint16_t flags,
                std::uint32_t session, std::uint32_t sequence) noexcept {
  put_u16(p + 0, kProtocolMagic);
  p[2] = kProtocolVersion;
  p[3] = static_cast<std::uint8_t>(type);
  put_u16(p + 4, static_cast<std::uint16_t>(size));
  put_u16(p + 6, flags);
  put_u32(p + 8, session);
  put_u32(p + 12, sequence);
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
  if (get_u16(p + 0) != kProtocolMagic) return ParseStatus::kBadMagic;
  if (p[2] != kProtocolVersion) return ParseStatus::kWrongVersion;
  if (p[3] != static_cast<std::uint8_t>(type)) return ParseStatus::kWrongType;
  if (bytes.size() != size || get_u16(p + 4) != size) return ParseStatus::kWrongSize;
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
  if (get_u32(bytes.data() + 8) != session) return ParseStatus::kWrongSession;
  if (!tag_matches(bytes, auth)) return ParseStatus::kBadTag;
  return ParseStatus::kOk;
}

}  // namespace

std::uint8_t peek_type(std::span<const std::uint8_t> bytes) noexcept {
  if (bytes.size() < kHeaderSize) return 0;
  if (get_u16(bytes.data()) != kProtocolMagic || bytes[2] != kProtocolVersion) return 0;
  return bytes[3];
}

CommandBytes encode(const CommandPacket& packet, const PacketAuthenticator& auth) noexcept {
  CommandBytes b{};
  std::uint8_t* p = b.data();
  put_header(p, PacketType::kCommand, b.size(), packet.flags, packet.session, packet.sequence);
  put_u64(p + 16, packet.host_time_ns);
  put_f32(p + 24, packet.setpoint);
  p[28] = static_cast<std::uint8_t>(packet.mode);
  put_u32(p + 32, packet.feedback_ack);
  put_trailer(p, b.size(), auth);
  return b;
}

FeedbackBytes encode(const FeedbackPacket& packet, const PacketAuthenticator& auth) noexcept {
  FeedbackBytes b{};
  std::uint8_t* p = b.data();
  put_header(p, PacketType::kFeedback, b.size(), packet.status, packet.session, packet.sequence);
  put_u64(p + 16, packet.drive_time_ns);
  put_u32(p + 24, packet.sample_sequence);
  put_u32(p + 28, packet.motor_counts);
  put_u32(p + 32, packet.link_counts);
  put_f32(p + 36, packet.motor_velocity);
  put_f32(p + 40, packet.link_velocity);
  put_f32(p + 44, packet.applied_torque);
  put_u32(p + 48, packet.command_ack);
  put_trailer(p, b.size(), auth);
  return b;
}

HelloBytes encode(const HelloPacket& packet, const PacketAuthenticator& auth) noexcept {
  HelloBytes b{};
  std::uint8_t* p = b.data();
  put_header(p, PacketType::kHello, b.size(), 0, 0, 0);
  put_nonce(p + 16, packet.client_nonce);
  put_trailer(p, b.size(), auth);
  return b;
}

AcceptBytes encode(const AcceptPacket& packet, const PacketAuthenticator& auth) noexcept {
  AcceptBytes b{};
  std::uint8_t* p = b.data();
  put_header(p, PacketType::kAccept, b.size(), 0, packet.session, 0);
  put_nonce(p + 16, packet.client_nonce);
  put_nonce(p + 32, packet.drive_nonce);
  put_trailer(p, b.size(), auth);
  return b;
}

ParseStatus decode(std::span<const std::uint8_t> bytes, const PacketAuthenticator& auth,
                   std::uint32_t session, CommandPacket& out) noexcept {
  const ParseStatus checked =
      check_session_datagram(bytes, PacketType::kCommand, kCommandPacketSize, auth, session);
  if (checked != ParseStatus::kOk) return checked;
  const std::uint8_t* p = bytes.data();
  const std::uint16_t flags = get_u16(p + 6);
  const std::uint8_t mode = p[28];
  if ((flags & ~kCommandFlagsMask) != 0 || p[29] != 0 || p[30] != 0 || p[31] != 0 ||
      (mode != static_cast<std::uint8_t>(CommandMode::kTorque) &&
       mode != static_cast<std::uint8_t>(CommandMode::kCurrent))) {
    return ParseStatus::kInvalidField;
  }
  out.session = session;
  out.sequence = get_u32(p + 12);
  out.flags = flags;
  out.host_time_ns = get_u64(p + 16);
  out.setpoint = get_f32(p + 24);
  out.mode = static_cast<CommandMode>(mode);
  out.feedback_ack = get_u32(p + 32);
  return ParseStatus::kOk;
}

ParseStatus decode(std::span<const std::uint8_t> bytes, const PacketAuthenticator& auth,
                   std::uint32_t session, FeedbackPacket& out) noexcept {
  const ParseStatus checked =
      check_session_datagram(bytes, PacketType::kFeedback, kFeedbackPacketSize, auth, session);
  if (checked != ParseStatus::kOk) return checked;
  const std::uint8_t* p = bytes.data();
  const std::uint16_t status = get_u16(p + 6);
  if ((status & ~kFeedbackFlagsMask) != 0) return ParseStatus::kInvalidField;
  out.session = session;
  out.sequence = get_u32(p + 12);
  out.status = status;
  out.drive_time_ns = get_u64(p + 16);
  out.sample_sequence = get_u32(p + 24);
  out.motor_counts = get_u32(p + 28);
  out.link_counts = get_u32(p + 32);
  out.motor_velocity = get_f32(p + 36);
  out.link_velocity = get_f32(p + 40);
  out.applied_torque = get_f32(p + 44);
  out.command_ack = get_u32(p + 48);
  return ParseStatus::kOk;
}

ParseStatus decode(std::span<const std::uint8_t> bytes, const PacketAuthenticator& auth,
                   HelloPacket& out) noexcept {
  const ParseStatus frame = check_frame(bytes, PacketType::kHello, kHelloPacketSize);
  if (frame != ParseStatus::kOk) return frame;
  if (!tag_matches(bytes, auth)) return ParseStatus::kBadTag;
  const std::uint8_t* p = bytes.data();
  if (get_u16(p + 6) != 0 || get_u32(p + 8) != 0 || get_u32(p + 12) != 0) {
    return ParseStatus::kInvalidField;
  }
  out.client_nonce = get_nonce(p + 16);
  return ParseStatus::kOk;
}

ParseStatus decode(std::span<const std::uint8_t> bytes, const PacketAuthenticator& auth,
                   AcceptPacket& out) noexcept {
  const ParseStatus frame = check_frame(bytes, PacketType::kAccept, kAcceptPacketSize);
  if (frame != ParseStatus::kOk) return frame;
  if (!tag_matches(bytes, auth)) return ParseStatus::kBadTag;
  const std::uint8_t* p = bytes.data();
  if (get_u16(p + 6) != 0 || get_u32(p + 8) == 0 || get_u32(p + 12) != 0) {
    return ParseStatus::kInvalidField;
  }
  out.session = get_u32(p + 8);
  out.client_nonce = get_nonce(p + 16);
  out.drive_nonce = get_nonce(p + 32);
  return ParseStatus::kOk;
}

void reseal(std::span<std::uint8_t> bytes, const PacketAuthenticator& auth) noexcept {
  if (bytes.size() < kTrailerSize) return;
  put_trailer(bytes.data(), bytes.size(), auth);
}

}  // namespace seaforce::rt
