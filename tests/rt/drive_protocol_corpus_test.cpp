// A deterministic corpus of random, truncated, oversized, bit-corrupted, forged and replayed
// datagrams thrown at the parsers and at a live UdpActuator in a session: nothing crashes,
// nothing is accepted that should not be, and every dropped datagram is counted under its reason.

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <random>
#include <vector>

#include "protocol_test_support.hpp"
#include "seaforce/rt/drive_protocol.hpp"
#include "seaforce/rt/udp_actuator.hpp"
#include "seaforce/rt/udp_socket.hpp"

namespace seaforce::rt {
namespace {

using testing::fixed_key;

constexpr std::uint32_t kSession = 17;

struct Datagram {
  std::vector<std::uint8_t> bytes;
  bool intact = false;  ///< byte for byte a datagram the sender sealed (a replay included)
};

/// `seal` turns a packet into the valid datagram each entry starts from.
template <class Seal>
std::vector<Datagram> make_corpus(std::uint32_t seed, int count, Seal seal) {
  std::mt19937 random(seed);
  std::uniform_int_distribution<int> byte(0, 255);
  std::vector<Datagram> corpus;
  const PacketAuthenticator other(fixed_key(99).bytes());
  std::vector<std::uint8_t> previous;
  FeedbackPacket base;
  base.session = kSession;
  base.status = kFeedbackEnabled;
  for (int i = 0; i < count; ++i) {
    base.sequence = static_cast<std::uint32_t>(i + 1);
    const FeedbackBytes valid = seal(base);
    std::vector<std::uint8_t> d(valid.begin(), valid.end());
    switch (i % 9) {
      case 0:  // pure noise of random length 0..96
        d.assign(static_cast<std::size_t>(random() % 97), 0);
        for (auto& b : d) b = static_cast<std::uint8_t>(byte(random));
        break;
      case 1:  // truncated
        d.resize(static_cast<std::size_t>(random() % kFeedbackPacketSize));
        break;
      case 2:  // oversized
        d.resize(kFeedbackPacketSize + 1 + random() % 64, 0xAA);
        break;
      case 3: {  // 1..8 random bit flips
        const int flips = 1 + static_cast<int>(random() % 8);
        for (int f = 0; f < flips; ++f) {
          const std::size_t bit = random() % (d.size() * 8);
          d[bit / 8] = static_cast<std::uint8_t>(d[bit / 8] ^ (1u << (bit % 8)));
        }
        break;
      }
      case 4:  // a random byte replaced in the header
        d[random() % kHeaderSize] = static_cast<std::uint8_t>(byte(random));
        break;
      case 5:  // valid header, random payload, stale checksum
        for (std::size_t k = kHeaderSize; k < kFeedbackPacketSize - kTrailerSize; ++k)
          d[k] = static_cast<std::uint8_t>(byte(random));
        break;
      case 6:  // forged: random payload with a tag and checksum made with another key
        for (std::size_t k = kHeaderSize; k < kFeedbackPacketSize - kTrailerSize; ++k)
          d[k] = static_cast<std::uint8_t>(byte(random));
        reseal(d, other);
        break;
      case 7:  // intact
        previous = d;
        break;
      case 8:  // a replay of the intact one before
        d = previous;
        break;
    }
    const bool intact = std::equal(d.begin(), d.end(), valid.begin(), valid.end()) || i % 9 == 8;
    corpus.push_back({std::move(d), intact});
  }
  return corpus;
}

TEST(DriveProtocolCorpus, ParsersNeverAcceptCorruptedOrForgedPacketsAndNeverCrash) {
  initialize_crypto();
  const PacketAuthenticator auth(fixed_key(1).bytes());
  const auto corpus =
      make_corpus(2024, 36000, [&](const FeedbackPacket& p) { return encode(p, auth); });
  std::array<std::uint64_t, kParseStatusCount> feedback_status{};
  std::array<std::uint64_t, kParseStatusCount> command_status{};
  std::uint64_t intact = 0;
  for (std::size_t i = 0; i < corpus.size(); ++i) {
    if (i % 9 >= 7) continue;  // intact and replayed: the replay window's business
    FeedbackPacket f;
    CommandPacket c;
    const ParseStatus status = decode(corpus[i].bytes, auth, kSession, f);
    EXPECT_EQ(status == ParseStatus::kOk, corpus[i].intact) << "datagram " << i;
    intact += corpus[i].intact ? 1 : 0;
    ++feedback_status[static_cast<std::size_t>(status)];
    ++command_status[static_cast<std::size_t>(decode(corpus[i].bytes, auth, kSession, c))];
  }
  std::uint64_t total = 0;
  for (const auto n : feedback_status) total += n;
  EXPECT_EQ(total, corpus.size() / 9 * 7);
  // Intact only by chance: a header byte replaced by an equal one (rare, but possible). Passing
  // CRC-32 and the tag at random has odds of 2^-160.
  EXPECT_LE(feedback_status[0], 30u);
  EXPECT_EQ(feedback_status[0], intact);
  EXPECT_EQ(feedback_status[static_cast<std::size_t>(ParseStatus::kBadTag)], 4000u)
      << "every forged packet, and only those, fails on the tag";
  EXPECT_GT(feedback_status[static_cast<std::size_t>(ParseStatus::kWrongSize)], 0u);
  EXPECT_GT(feedback_status[static_cast<std::size_t>(ParseStatus::kBadChecksum)], 0u);
  EXPECT_GT(feedback_status[static_cast<std::size_t>(ParseStatus::kBadMagic)], 0u);
  EXPECT_GT(feedback_status[static_cast<std::size_t>(ParseStatus::kWrongVersion)], 0u);
  EXPECT_GT(feedback_status[static_cast<std::size_t>(ParseStatus::kWrongType)], 0u);
  EXPECT_EQ(command_status[0], 0u) << "no feedback-shaped datagram is a command";
}

TEST(DriveProtocolCorpus, SingleBitFlipsAreAlwaysRejectedAsCorruption) {
  initialize_crypto();
  const PacketAuthenticator auth(fixed_key(1).bytes());
  FeedbackPacket p;
  p.session = kSession;
  p.sequence = 77;
  const FeedbackBytes valid = encode(p, auth);
  for (std::size_t bit = 0; bit < valid.size() * 8; ++bit) {
    FeedbackBytes b = valid;
    b[bit / 8] = static_cast<std::uint8_t>(b[bit / 8] ^ (1u << (bit % 8)));
    FeedbackPacket out;
    const ParseStatus status = decode(b, auth, kSession, out);
    EXPECT_NE(status, ParseStatus::kOk) << "bit " << bit;
    // Past the header checks, CRC-32 catches it first: corruption, not forgery.
    if (bit >= 6 * 8) {
      EXPECT_EQ(status, ParseStatus::kBadChecksum) << "bit " << bit;
    }
  }
}

TEST(DriveProtocolCorpus, UdpBackendCountsEveryDroppedDatagramAndSurvives) {
  // A drive on loopback opens a session with a UdpActuator, then sends it the corpus, built
  // from datagrams sealed in that session.
  const ProtocolKey key = fixed_key(1);
  testing::LoopbackDrive drive(key);
  UdpActuatorOptions options;
  options.drive = {"127.0.0.1", drive.socket().local_port()};
  options.key = key;
  UdpActuator actuator(options);
  drive.open_session(actuator);
  UdpSocket& fake_drive = drive.socket();
  const LinkCounters before = actuator.link_counters();

  const auto corpus = make_corpus(99, 3600, [&](FeedbackPacket p) {
    FeedbackBytes b = drive.session().seal(p);
    return b;
  });
  std::uint64_t expected_dropped = 0;
  std::uint64_t expected_valid = 0;
  std::uint64_t sent = 0;
  SensorSample sample;
  for (std::size_t i = 0; i < corpus.size(); ++i) {
    const std::vector<std::uint8_t>& d = corpus[i].bytes;
    if (d.empty()) continue;  // a zero-length datagram is legal UDP but tells nothing: skip
    ASSERT_TRUE(fake_drive.send(d));
    ++sent;
    if (corpus[i].intact) {
      ++expected_valid;
    } else {
      ++expected_dropped;
    }
    if (i % 16 == 15) {
      actuator.socket().wait_readable(20'000'000);
      (void)actuator.read(sample);
    }
  }
  for (int i = 0; i < 100 && actuator.link_counters().datagrams < before.datagrams + sent; ++i) {
    actuator.socket().wait_readable(20'000'000);
    (void)actuator.read(sample);
  }
  const LinkCounters c = actuator.link_counters();
  EXPECT_EQ(c.datagrams - before.datagrams, sent);
  EXPECT_EQ(c.dropped_total() - before.dropped_total(), expected_dropped);
  EXPECT_EQ(c.foreign, 0u);
  EXPECT_EQ(c.accepted - before.accepted + c.duplicates + c.old, expected_valid);
  EXPECT_EQ(c.duplicates, 400u) << "each replay is counted as a second copy";
  EXPECT_GT(c.dropped_by(ParseStatus::kBadTag), 0u);
}

}  // namespace
}  // namespace seaforce::rt
