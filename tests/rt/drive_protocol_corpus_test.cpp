// A deterministic corpus of random, truncated, oversized and bit-corrupted datagrams thrown at
// the parsers and at a live UdpActuator: nothing crashes, nothing is accepted that should not
// be, and every dropped datagram is counted under its reason.

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <random>
#include <vector>

#include "seaforce/rt/drive_protocol.hpp"
#include "seaforce/rt/udp_actuator.hpp"
#include "seaforce/rt/udp_socket.hpp"

namespace seaforce::rt {
namespace {

std::vector<std::vector<std::uint8_t>> make_corpus(std::uint32_t seed, int count) {
  std::mt19937 random(seed);
  std::uniform_int_distribution<int> byte(0, 255);
  std::vector<std::vector<std::uint8_t>> corpus;
  FeedbackPacket base;
  base.status = kFeedbackEnabled;
  for (int i = 0; i < count; ++i) {
    base.sequence = static_cast<std::uint32_t>(i);
    const FeedbackBytes valid = encode(base);
    std::vector<std::uint8_t> d(valid.begin(), valid.end());
    switch (i % 6) {
      case 0:  // pure noise of random length 0..96
        d.assign(static_cast<std::size_t>(random() % 97), 0);
        for (auto& b : d) b = static_cast<std::uint8_t>(byte(random));
        break;
      case 1:  // truncated
        d.resize(static_cast<std::size_t>(random() % 48));
        break;
      case 2:  // oversized
        d.resize(48 + 1 + random() % 64, 0xAA);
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
        for (std::size_t k = kHeaderSize; k < 44; ++k)
          d[k] = static_cast<std::uint8_t>(byte(random));
        break;
    }
    corpus.push_back(std::move(d));
  }
  return corpus;
}

TEST(DriveProtocolCorpus, ParsersNeverAcceptCorruptedPacketsAndNeverCrash) {
  const auto corpus = make_corpus(2024, 30000);
  std::array<std::uint64_t, kParseStatusCount> feedback_status{};
  std::array<std::uint64_t, kParseStatusCount> command_status{};
  for (const auto& d : corpus) {
    FeedbackPacket f;
    CommandPacket c;
    ++feedback_status[static_cast<std::size_t>(decode(d, f))];
    ++command_status[static_cast<std::size_t>(decode(d, c))];
  }
  std::uint64_t total = 0;
  for (const auto n : feedback_status) total += n;
  EXPECT_EQ(total, corpus.size());
  // The corpus holds no intact packet: a random packet passing CRC-32 has odds of 2^-32, and a
  // header byte replaced by an equal one is the only way to stay intact (rare, but possible).
  EXPECT_LE(feedback_status[0], 30u);
  EXPECT_GT(feedback_status[static_cast<std::size_t>(ParseStatus::kWrongSize)], 0u);
  EXPECT_GT(feedback_status[static_cast<std::size_t>(ParseStatus::kBadChecksum)], 0u);
  EXPECT_GT(feedback_status[static_cast<std::size_t>(ParseStatus::kBadMagic)], 0u);
  EXPECT_GT(feedback_status[static_cast<std::size_t>(ParseStatus::kWrongVersion)], 0u);
  EXPECT_GT(feedback_status[static_cast<std::size_t>(ParseStatus::kWrongType)], 0u);
  EXPECT_EQ(command_status[0], 0u) << "no feedback-shaped datagram is a command";
}

TEST(DriveProtocolCorpus, SingleBitFlipsAreAlwaysRejected) {
  FeedbackPacket p;
  p.sequence = 77;
  const FeedbackBytes valid = encode(p);
  for (std::size_t bit = 0; bit < valid.size() * 8; ++bit) {
    FeedbackBytes b = valid;
    b[bit / 8] = static_cast<std::uint8_t>(b[bit / 8] ^ (1u << (bit % 8)));
    FeedbackPacket out;
    EXPECT_NE(decode(b, out), ParseStatus::kOk) << "bit " << bit;
  }
}

TEST(DriveProtocolCorpus, UdpBackendCountsEveryDroppedDatagramAndSurvives) {
  // A fake drive on loopback sends the corpus to a UdpActuator, which drains it.
  UdpSocket fake_drive({"127.0.0.1", 0});
  UdpActuatorOptions options;
  options.drive = {"127.0.0.1", fake_drive.local_port()};
  UdpActuator actuator(options);
  fake_drive.set_peer(UdpEndpoint{"127.0.0.1", actuator.local_port()});

  const auto corpus = make_corpus(99, 3000);
  std::uint64_t expected_dropped = 0;
  std::uint64_t expected_valid = 0;
  std::uint64_t sent = 0;
  SensorSample sample;
  for (std::size_t i = 0; i < corpus.size(); ++i) {
    FeedbackPacket f;
    std::vector<std::uint8_t> d = corpus[i];
    if (d.empty()) continue;  // a zero-length datagram is legal UDP but tells nothing: skip
    ASSERT_TRUE(fake_drive.send(d));
    ++sent;
    if (decode(d, f) == ParseStatus::kOk) {
      ++expected_valid;
    } else {
      ++expected_dropped;
    }
    if (i % 16 == 15) {
      actuator.socket().wait_readable(20'000'000);
      (void)actuator.read(sample);
    }
  }
  for (int i = 0; i < 100 && actuator.link_counters().datagrams < sent; ++i) {
    actuator.socket().wait_readable(20'000'000);
    (void)actuator.read(sample);
  }
  const LinkCounters c = actuator.link_counters();
  EXPECT_EQ(c.datagrams, sent);
  EXPECT_EQ(c.dropped_total(), expected_dropped);
  EXPECT_EQ(c.foreign, 0u);
  EXPECT_EQ(c.accepted + c.duplicates + c.old, expected_valid);
}

}  // namespace
}  // namespace seaforce::rt
