#include "seaforce/rt/drive_protocol.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "seaforce/rt/crc32.hpp"

namespace seaforce::rt {
namespace {

FeedbackPacket sample_feedback() {
  FeedbackPacket p;
  p.sequence = 0xFFFFFFFEu;
  p.status = kFeedbackEnabled | kFeedbackSaturated;
  p.drive_time_ns = 0x0123456789ABCDEFull;
  p.motor_counts = 0xDEADBEEFu;
  p.link_counts = 7;
  p.motor_velocity = -12.5f;
  p.link_velocity = 3.25f;
  p.applied_torque = 0.75f;
  p.command_ack = 41;
  return p;
}

CommandPacket sample_command() {
  CommandPacket c;
  c.sequence = 65536;
  c.flags = kCommandEnable;
  c.host_time_ns = 123456789012ull;
  c.setpoint = -1.5f;
  c.mode = CommandMode::kCurrent;
  c.feedback_ack = 99;
  return c;
}

TEST(DriveProtocol, FeedbackRoundTripsExactly) {
  const FeedbackPacket p = sample_feedback();
  const FeedbackBytes bytes = encode(p);
  FeedbackPacket q;
  ASSERT_EQ(decode(bytes, q), ParseStatus::kOk);
  EXPECT_EQ(q.sequence, p.sequence);
  EXPECT_EQ(q.status, p.status);
  EXPECT_EQ(q.drive_time_ns, p.drive_time_ns);
  EXPECT_EQ(q.motor_counts, p.motor_counts);
  EXPECT_EQ(q.link_counts, p.link_counts);
  EXPECT_EQ(q.motor_velocity, p.motor_velocity);
  EXPECT_EQ(q.link_velocity, p.link_velocity);
  EXPECT_EQ(q.applied_torque, p.applied_torque);
  EXPECT_EQ(q.command_ack, p.command_ack);
}

TEST(DriveProtocol, CommandRoundTripsExactly) {
  const CommandPacket c = sample_command();
  const CommandBytes bytes = encode(c);
  CommandPacket d;
  ASSERT_EQ(decode(bytes, d), ParseStatus::kOk);
  EXPECT_EQ(d.sequence, c.sequence);
  EXPECT_TRUE(d.enabled());
  EXPECT_EQ(d.host_time_ns, c.host_time_ns);
  EXPECT_EQ(d.setpoint, c.setpoint);
  EXPECT_EQ(d.mode, CommandMode::kCurrent);
  EXPECT_EQ(d.feedback_ack, c.feedback_ack);
}

TEST(DriveProtocol, ByteLayoutIsTheDocumentedLittleEndianOne) {
  const FeedbackBytes b = encode(sample_feedback());
  ASSERT_EQ(b.size(), 48u);
  EXPECT_EQ(b[0], 'S');
  EXPECT_EQ(b[1], 'F');
  EXPECT_EQ(b[2], kProtocolVersion);
  EXPECT_EQ(b[3], 2);  // feedback
  EXPECT_EQ(b[4] | (b[5] << 8), 48);
  EXPECT_EQ(b[6], kFeedbackEnabled | kFeedbackSaturated);
  EXPECT_EQ(b[8], 0xFE);  // sequence, least significant byte first
  EXPECT_EQ(b[11], 0xFF);
  EXPECT_EQ(b[12], 0xEF);  // drive_time_ns
  EXPECT_EQ(b[19], 0x01);
  EXPECT_EQ(b[20], 0xEF);  // motor_counts 0xDEADBEEF
  EXPECT_EQ(b[23], 0xDE);
  const std::uint32_t crc = crc32(std::span<const std::uint8_t>(b.data(), 44));
  EXPECT_EQ(b[44] | (b[45] << 8) | (b[46] << 16) | (static_cast<std::uint32_t>(b[47]) << 24), crc);

  const CommandBytes c = encode(sample_command());
  ASSERT_EQ(c.size(), 36u);
  EXPECT_EQ(c[3], 1);  // command
  EXPECT_EQ(c[4], 36);
  EXPECT_EQ(c[24], 2);  // current mode
  EXPECT_EQ(c[25] | c[26] | c[27], 0);
}

TEST(DriveProtocol, RejectsEachKindOfBadPacketWithItsReason) {
  const FeedbackBytes good = encode(sample_feedback());
  FeedbackPacket out;
  const auto decode_mutated = [&](auto mutate) {
    FeedbackBytes b = good;
    mutate(b);
    return decode(b, out);
  };
  EXPECT_EQ(decode(std::span<const std::uint8_t>(good.data(), 47), out), ParseStatus::kWrongSize);
  EXPECT_EQ(decode(std::span<const std::uint8_t>(good.data(), 3), out), ParseStatus::kWrongSize);
  EXPECT_EQ(decode(std::span<const std::uint8_t>(), out), ParseStatus::kWrongSize);
  EXPECT_EQ(decode_mutated([](FeedbackBytes& b) { b[0] = 'X'; }), ParseStatus::kBadMagic);
  EXPECT_EQ(decode_mutated([](FeedbackBytes& b) { b[2] = 2; }), ParseStatus::kWrongVersion);
  EXPECT_EQ(decode_mutated([](FeedbackBytes& b) { b[3] = 9; }), ParseStatus::kWrongType);
  EXPECT_EQ(decode_mutated([](FeedbackBytes& b) { b[4] = 40; }), ParseStatus::kWrongSize);
  EXPECT_EQ(decode_mutated([](FeedbackBytes& b) { b[30] ^= 0x10; }), ParseStatus::kBadChecksum);
  EXPECT_EQ(decode_mutated([](FeedbackBytes& b) { b[47] ^= 0x80; }), ParseStatus::kBadChecksum);

  // A command handed to the feedback parser is of the wrong type, and vice versa.
  const CommandBytes command = encode(sample_command());
  EXPECT_EQ(decode(command, out), ParseStatus::kWrongType);
  CommandPacket c;
  EXPECT_EQ(decode(good, c), ParseStatus::kWrongType);

  // Unknown flag bits or an unknown mode with a valid checksum are invalid fields.
  FeedbackPacket unknown_flag = sample_feedback();
  unknown_flag.status = 0x8000;
  EXPECT_EQ(decode(encode(unknown_flag), out), ParseStatus::kInvalidField);
  CommandPacket bad_mode = sample_command();
  bad_mode.mode = static_cast<CommandMode>(7);
  EXPECT_EQ(decode(encode(bad_mode), c), ParseStatus::kInvalidField);
}

TEST(DriveProtocol, LeavesTheOutputUntouchedOnFailure) {
  FeedbackBytes b = encode(sample_feedback());
  b[10] ^= 1;
  FeedbackPacket out;
  out.sequence = 1234;
  EXPECT_EQ(decode(b, out), ParseStatus::kBadChecksum);
  EXPECT_EQ(out.sequence, 1234u);
}

TEST(DriveProtocol, CarriesNonFiniteValuesForTheSupervisorToJudge) {
  FeedbackPacket p = sample_feedback();
  p.motor_velocity = std::numeric_limits<float>::quiet_NaN();
  p.link_velocity = std::numeric_limits<float>::infinity();
  FeedbackPacket q;
  ASSERT_EQ(decode(encode(p), q), ParseStatus::kOk);
  EXPECT_TRUE(std::isnan(q.motor_velocity));
  EXPECT_TRUE(std::isinf(q.link_velocity));
}

TEST(DriveProtocol, EveryStatusHasAName) {
  for (std::size_t i = 0; i < kParseStatusCount; ++i) {
    EXPECT_NE(to_string(static_cast<ParseStatus>(i)), "unknown");
  }
}

}  // namespace
}  // namespace seaforce::rt
