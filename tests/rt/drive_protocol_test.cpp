#include "seaforce/rt/drive_protocol.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "protocol_test_support.hpp"
#include "seaforce/rt/crc32.hpp"

namespace seaforce::rt {
namespace {

using testing::fixed_key;

class DriveProtocol : public ::testing::Test {
 protected:
  void SetUp() override { initialize_crypto(); }
  const ProtocolKey key_ = fixed_key(1);
  const PacketAuthenticator auth_{key_.bytes()};
  const PacketAuthenticator other_{fixed_key(2).bytes()};
  static constexpr std::uint32_t kSession = 0xA1B2C3D4u;
};

FeedbackPacket sample_feedback() {
  FeedbackPacket p;
  p.session = 0xA1B2C3D4u;
  p.sequence = 0xFFFFFFFEu;
  p.status = kFeedbackEnabled | kFeedbackSaturated;
  p.drive_time_ns = 0x0123456789ABCDEFull;
  p.sample_sequence = 0x00010203u;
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
  c.session = 0xA1B2C3D4u;
  c.sequence = 65536;
  c.flags = kCommandEnable;
  c.host_time_ns = 123456789012ull;
  c.setpoint = -1.5f;
  c.mode = CommandMode::kCurrent;
  c.feedback_ack = 99;
  return c;
}

std::uint32_t le32(const std::uint8_t* p) {
  return static_cast<std::uint32_t>(p[0] | (p[1] << 8) | (p[2] << 16)) |
         (static_cast<std::uint32_t>(p[3]) << 24);
}

TEST_F(DriveProtocol, FeedbackRoundTripsExactly) {
  const FeedbackPacket p = sample_feedback();
  FeedbackPacket q;
  ASSERT_EQ(decode(encode(p, auth_), auth_, kSession, q), ParseStatus::kOk);
  EXPECT_EQ(q.session, p.session);
  EXPECT_EQ(q.sequence, p.sequence);
  EXPECT_EQ(q.status, p.status);
  EXPECT_EQ(q.drive_time_ns, p.drive_time_ns);
  EXPECT_EQ(q.sample_sequence, p.sample_sequence);
  EXPECT_EQ(q.motor_counts, p.motor_counts);
  EXPECT_EQ(q.link_counts, p.link_counts);
  EXPECT_EQ(q.motor_velocity, p.motor_velocity);
  EXPECT_EQ(q.link_velocity, p.link_velocity);
  EXPECT_EQ(q.applied_torque, p.applied_torque);
  EXPECT_EQ(q.command_ack, p.command_ack);
}

TEST_F(DriveProtocol, CommandHelloAndAcceptRoundTripExactly) {
  const CommandPacket c = sample_command();
  CommandPacket d;
  ASSERT_EQ(decode(encode(c, auth_), auth_, kSession, d), ParseStatus::kOk);
  EXPECT_EQ(d.sequence, c.sequence);
  EXPECT_TRUE(d.enabled());
  EXPECT_FALSE(d.closes());
  EXPECT_EQ(d.host_time_ns, c.host_time_ns);
  EXPECT_EQ(d.setpoint, c.setpoint);
  EXPECT_EQ(d.mode, CommandMode::kCurrent);
  EXPECT_EQ(d.feedback_ack, c.feedback_ack);

  const HelloPacket hello{random_nonce()};
  HelloPacket h;
  ASSERT_EQ(decode(encode(hello, auth_), auth_, h), ParseStatus::kOk);
  EXPECT_EQ(h.client_nonce, hello.client_nonce);

  const AcceptPacket accept{7, random_nonce(), random_nonce()};
  AcceptPacket a;
  ASSERT_EQ(decode(encode(accept, auth_), auth_, a), ParseStatus::kOk);
  EXPECT_EQ(a.session, 7u);
  EXPECT_EQ(a.client_nonce, accept.client_nonce);
  EXPECT_EQ(a.drive_nonce, accept.drive_nonce);
}

TEST_F(DriveProtocol, ByteLayoutIsTheDocumentedLittleEndianOne) {
  const FeedbackBytes b = encode(sample_feedback(), auth_);
  ASSERT_EQ(b.size(), 76u);
  EXPECT_EQ(b[0], 'S');
  EXPECT_EQ(b[1], 'F');
  EXPECT_EQ(b[2], 3);  // version
  EXPECT_EQ(b[3], 2);  // feedback
  EXPECT_EQ(b[4] | (b[5] << 8), 76);
  EXPECT_EQ(b[6], kFeedbackEnabled | kFeedbackSaturated);
  EXPECT_EQ(le32(&b[8]), 0xA1B2C3D4u);  // session
  EXPECT_EQ(b[12], 0xFE);               // sequence, least significant byte first
  EXPECT_EQ(b[15], 0xFF);
  EXPECT_EQ(b[16], 0xEF);  // drive_time_ns
  EXPECT_EQ(b[23], 0x01);
  EXPECT_EQ(le32(&b[24]), 0x00010203u);  // sample_sequence
  EXPECT_EQ(le32(&b[28]), 0xDEADBEEFu);  // motor_counts
  EXPECT_EQ(le32(&b[48]), 41u);          // command_ack
  const Tag tag = auth_.tag(std::span<const std::uint8_t>(b.data(), 56));
  EXPECT_TRUE(std::equal(tag.begin(), tag.end(), b.begin() + 56));
  EXPECT_EQ(le32(&b[72]), crc32(std::span<const std::uint8_t>(b.data(), 72)));

  const CommandBytes c = encode(sample_command(), auth_);
  ASSERT_EQ(c.size(), 60u);
  EXPECT_EQ(c[3], 1);  // command
  EXPECT_EQ(c[4], 60);
  EXPECT_EQ(c[28], 2);  // current mode
  EXPECT_EQ(c[29] | c[30] | c[31], 0);
  EXPECT_EQ(le32(&c[32]), 99u);  // feedback_ack
  EXPECT_EQ(le32(&c[56]), crc32(std::span<const std::uint8_t>(c.data(), 56)));

  const HelloPacket hello{random_nonce(), random_nonce()};
  const HelloBytes h = encode(hello, auth_);
  ASSERT_EQ(h.size(), 68u);
  EXPECT_EQ(h[3], 3);
  EXPECT_EQ(le32(&h[8]) | le32(&h[12]), 0u);
  EXPECT_TRUE(std::equal(hello.client_nonce.begin(), hello.client_nonce.end(), h.begin() + 16));
  EXPECT_TRUE(std::equal(hello.challenge.begin(), hello.challenge.end(), h.begin() + 32));
  const AcceptPacket accept{0x01020304u, random_nonce(), random_nonce()};
  const AcceptBytes a = encode(accept, auth_);
  ASSERT_EQ(a.size(), 68u);
  EXPECT_EQ(a[3], 4);
  EXPECT_EQ(le32(&a[8]), 0x01020304u);
  EXPECT_TRUE(std::equal(accept.drive_nonce.begin(), accept.drive_nonce.end(), a.begin() + 32));
}

TEST_F(DriveProtocol, RejectsEachKindOfBadPacketWithItsReason) {
  const FeedbackBytes good = encode(sample_feedback(), auth_);
  FeedbackPacket out;
  const auto decode_mutated = [&](auto mutate, bool reseal_after = false) {
    FeedbackBytes b = good;
    mutate(b);
    if (reseal_after) reseal(b, auth_);
    return decode(b, auth_, kSession, out);
  };
  EXPECT_EQ(decode(std::span<const std::uint8_t>(good.data(), 75), auth_, kSession, out),
            ParseStatus::kWrongSize);
  EXPECT_EQ(decode(std::span<const std::uint8_t>(good.data(), 3), auth_, kSession, out),
            ParseStatus::kWrongSize);
  EXPECT_EQ(decode(std::span<const std::uint8_t>(), auth_, kSession, out), ParseStatus::kWrongSize);
  EXPECT_EQ(decode_mutated([](FeedbackBytes& b) { b[0] = 'X'; }), ParseStatus::kBadMagic);
  EXPECT_EQ(decode_mutated([](FeedbackBytes& b) { b[2] = 1; }), ParseStatus::kWrongVersion);
  EXPECT_EQ(decode_mutated([](FeedbackBytes& b) { b[3] = 9; }), ParseStatus::kWrongType);
  EXPECT_EQ(decode_mutated([](FeedbackBytes& b) { b[4] = 40; }), ParseStatus::kWrongSize);
  EXPECT_EQ(decode_mutated([](FeedbackBytes& b) { b[30] ^= 0x10; }), ParseStatus::kBadChecksum);
  EXPECT_EQ(decode_mutated([](FeedbackBytes& b) { b[75] ^= 0x80; }), ParseStatus::kBadChecksum);
  EXPECT_EQ(decode(good, auth_, kSession + 1, out), ParseStatus::kWrongSession);
  // A valid checksum over a changed body: forged (or made with another key).
  EXPECT_EQ(decode_mutated([](FeedbackBytes& b) {
              b[36] ^= 0x01;
              const std::uint32_t crc = crc32(std::span<const std::uint8_t>(b.data(), 72));
              for (int i = 0; i < 4; ++i) b[72 + i] = static_cast<std::uint8_t>(crc >> (8 * i));
            }),
            ParseStatus::kBadTag);
  EXPECT_EQ(decode(good, other_, kSession, out), ParseStatus::kBadTag);
  EXPECT_EQ(decode(good, PacketAuthenticator(), kSession, out), ParseStatus::kBadTag)
      << "no key: nothing authenticates";

  // Another type where this one is expected, whatever the key.
  const CommandBytes command = encode(sample_command(), auth_);
  EXPECT_EQ(decode(command, auth_, kSession, out), ParseStatus::kWrongType);
  CommandPacket c;
  EXPECT_EQ(decode(good, auth_, kSession, c), ParseStatus::kWrongType);
  HelloPacket h;
  EXPECT_EQ(decode(command, auth_, h), ParseStatus::kWrongType);

  // Unknown flag bits, an unknown mode, reserved bytes, a hello with a session: invalid fields,
  // found only behind a valid tag.
  EXPECT_EQ(decode_mutated([](FeedbackBytes& b) { b[7] = 0x80; }, true),
            ParseStatus::kInvalidField);
  CommandPacket bad_mode = sample_command();
  bad_mode.mode = static_cast<CommandMode>(7);
  EXPECT_EQ(decode(encode(bad_mode, auth_), auth_, kSession, c), ParseStatus::kInvalidField);
  CommandBytes reserved = command;
  reserved[30] = 1;
  reseal(reserved, auth_);
  EXPECT_EQ(decode(reserved, auth_, kSession, c), ParseStatus::kInvalidField);
  HelloBytes hello = encode(HelloPacket{random_nonce()}, auth_);
  hello[8] = 1;
  reseal(hello, auth_);
  EXPECT_EQ(decode(hello, auth_, h), ParseStatus::kInvalidField);
}

TEST_F(DriveProtocol, TheTagCoversEveryByteBeforeIt) {
  // Flip each bit of the authenticated part, then make the checksum right again: the only
  // thing left to notice is the tag, and it does, for every bit.
  const CommandBytes good = encode(sample_command(), auth_);
  for (std::size_t bit = 0; bit < (good.size() - kTrailerSize) * 8; ++bit) {
    CommandBytes b = good;
    b[bit / 8] = static_cast<std::uint8_t>(b[bit / 8] ^ (1u << (bit % 8)));
    const std::uint32_t crc = crc32(std::span<const std::uint8_t>(b.data(), b.size() - 4));
    for (int i = 0; i < 4; ++i) b[b.size() - 4 + i] = static_cast<std::uint8_t>(crc >> (8 * i));
    CommandPacket out;
    const ParseStatus status = decode(b, auth_, kSession, out);
    EXPECT_NE(status, ParseStatus::kOk) << "bit " << bit;
    if (bit >= 16 * 8) {
      EXPECT_EQ(status, ParseStatus::kBadTag) << "payload bit " << bit;
    }
  }
}

TEST_F(DriveProtocol, LeavesTheOutputUntouchedOnFailure) {
  FeedbackBytes b = encode(sample_feedback(), auth_);
  b[10] ^= 1;
  FeedbackPacket out;
  out.sequence = 1234;
  EXPECT_EQ(decode(b, auth_, kSession, out), ParseStatus::kBadChecksum);
  EXPECT_EQ(out.sequence, 1234u);
}

TEST_F(DriveProtocol, CarriesNonFiniteValuesForTheSupervisorToJudge) {
  FeedbackPacket p = sample_feedback();
  p.motor_velocity = std::numeric_limits<float>::quiet_NaN();
  p.link_velocity = std::numeric_limits<float>::infinity();
  FeedbackPacket q;
  ASSERT_EQ(decode(encode(p, auth_), auth_, kSession, q), ParseStatus::kOk);
  EXPECT_TRUE(std::isnan(q.motor_velocity));
  EXPECT_TRUE(std::isinf(q.link_velocity));
}

TEST_F(DriveProtocol, SessionKeysDependOnEveryInput) {
  const Nonce a = random_nonce();
  const Nonce b = random_nonce();
  const auto same = [](const ProtocolKey& x, const ProtocolKey& y) {
    return std::equal(x.bytes().begin(), x.bytes().end(), y.bytes().begin());
  };
  const ProtocolKey k = derive_session_key(key_, a, b, 5);
  EXPECT_TRUE(same(k, derive_session_key(key_, a, b, 5)));
  EXPECT_FALSE(same(k, derive_session_key(key_, b, a, 5)));
  EXPECT_FALSE(same(k, derive_session_key(key_, a, b, 6)));
  EXPECT_FALSE(same(k, derive_session_key(fixed_key(2), a, b, 5)));
  EXPECT_FALSE(same(k, key_));
}

TEST(DriveProtocolNames, EveryStatusHasAName) {
  for (std::size_t i = 0; i < kParseStatusCount; ++i) {
    EXPECT_NE(to_string(static_cast<ParseStatus>(i)), "unknown");
  }
}

}  // namespace
}  // namespace seaforce::rt
