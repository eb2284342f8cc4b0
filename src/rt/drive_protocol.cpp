#include "seaforce/rt/drive_protocol.hpp"

#include <bit>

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
    case ParseStatus::kInvalidField:
      return "invalid_field";
  }
  return "unknown";
}

namespace {

// Explicit little-endian byte access: the wire format does not depend on the host's byte order
// or on struct layout, and no unaligned access is ever made.
void put_u8(std::uint8_t* p, std::uint8_t v) noexcept { p[0] = v; }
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

void put_header(std::uint8_t* p, PacketType type, std::size_t size, std::uint16_t flags,
                std::uint32_t sequence) noexcept {
  put_u16(p + 0, kProtocolMagic);
  put_u8(p + 2, kProtocolVersion);
  put_u8(p + 3, static_cast<std::uint8_t>(type));
  put_u16(p + 4, static_cast<std::uint16_t>(size));
  put_u16(p + 6, flags);
  put_u32(p + 8, sequence);
}

void put_checksum(std::uint8_t* p, std::size_t size) noexcept {
  put_u32(p + size - 4, crc32(std::span<const std::uint8_t>(p, size - 4)));
}

// The checks shared by both packet types, in the documented order.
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

}  // namespace

CommandBytes encode(const CommandPacket& packet) noexcept {
  CommandBytes b{};
  std::uint8_t* p = b.data();
  put_header(p, PacketType::kCommand, kCommandPacketSize, packet.flags, packet.sequence);
  put_u64(p + 12, packet.host_time_ns);
  put_f32(p + 20, packet.setpoint);
  put_u8(p + 24, static_cast<std::uint8_t>(packet.mode));
  put_u32(p + 28, packet.feedback_ack);
  put_checksum(p, kCommandPacketSize);
  return b;
}

FeedbackBytes encode(const FeedbackPacket& packet) noexcept {
  FeedbackBytes b{};
  std::uint8_t* p = b.data();
  put_header(p, PacketType::kFeedback, kFeedbackPacketSize, packet.status, packet.sequence);
  put_u64(p + 12, packet.drive_time_ns);
  put_u32(p + 20, packet.motor_counts);
  put_u32(p + 24, packet.link_counts);
  put_f32(p + 28, packet.motor_velocity);
  put_f32(p + 32, packet.link_velocity);
  put_f32(p + 36, packet.applied_torque);
  put_u32(p + 40, packet.command_ack);
  put_checksum(p, kFeedbackPacketSize);
  return b;
}

ParseStatus decode(std::span<const std::uint8_t> bytes, CommandPacket& out) noexcept {
  const ParseStatus frame = check_frame(bytes, PacketType::kCommand, kCommandPacketSize);
  if (frame != ParseStatus::kOk) return frame;
  const std::uint8_t* p = bytes.data();
  const std::uint16_t flags = get_u16(p + 6);
  const std::uint8_t mode = p[24];
  if ((flags & ~kCommandFlagsMask) != 0 || p[25] != 0 || p[26] != 0 || p[27] != 0 ||
      (mode != static_cast<std::uint8_t>(CommandMode::kTorque) &&
       mode != static_cast<std::uint8_t>(CommandMode::kCurrent))) {
    return ParseStatus::kInvalidField;
  }
  out.flags = flags;
  out.sequence = get_u32(p + 8);
  out.host_time_ns = get_u64(p + 12);
  out.setpoint = get_f32(p + 20);
  out.mode = static_cast<CommandMode>(mode);
  out.feedback_ack = get_u32(p + 28);
  return ParseStatus::kOk;
}

ParseStatus decode(std::span<const std::uint8_t> bytes, FeedbackPacket& out) noexcept {
  const ParseStatus frame = check_frame(bytes, PacketType::kFeedback, kFeedbackPacketSize);
  if (frame != ParseStatus::kOk) return frame;
  const std::uint8_t* p = bytes.data();
  const std::uint16_t status = get_u16(p + 6);
  if ((status & ~kFeedbackFlagsMask) != 0) return ParseStatus::kInvalidField;
  out.status = status;
  out.sequence = get_u32(p + 8);
  out.drive_time_ns = get_u64(p + 12);
  out.motor_counts = get_u32(p + 20);
  out.link_counts = get_u32(p + 24);
  out.motor_velocity = get_f32(p + 28);
  out.link_velocity = get_f32(p + 32);
  out.applied_torque = get_f32(p + 36);
  out.command_ack = get_u32(p + 40);
  return ParseStatus::kOk;
}

}  // namespace seaforce::rt
