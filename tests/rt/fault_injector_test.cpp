#include <gtest/gtest.h>

#include <vector>

#include "seaforce/core/config_error.hpp"
#include "seaforce/rt/drive_protocol.hpp"
#include "seaforce/rt/link_fault_injector.hpp"
#include "seaforce/rt/sample_fault_injector.hpp"

namespace seaforce::rt {
namespace {

// The injector acts on bytes: any sealed datagram will do.
const PacketAuthenticator& auth() {
  static const PacketAuthenticator a = [] {
    initialize_crypto();
    return PacketAuthenticator(ProtocolKey::generate().bytes());
  }();
  return a;
}

std::vector<std::vector<std::uint8_t>> pass(LinkFaultInjector& injector, int packets) {
  std::vector<std::vector<std::uint8_t>> out;
  const auto sink = [&](std::span<const std::uint8_t> b) { out.emplace_back(b.begin(), b.end()); };
  for (int i = 0; i < packets; ++i) {
    FeedbackPacket p;
    p.sequence = static_cast<std::uint32_t>(i);
    injector.submit(encode(p, auth()), sink);
    injector.tick(sink);
  }
  for (int i = 0; i < 10; ++i) injector.tick(sink);
  return out;
}

TEST(LinkFaultInjector, TheSameSeedGivesTheSameFaults) {
  const LinkFaultOptions o{.loss = 0.1, .duplicate = 0.1, .corrupt = 0.1, .delay = 0.1, .seed = 42};
  LinkFaultInjector a(o);
  LinkFaultInjector b(o);
  EXPECT_EQ(pass(a, 2000), pass(b, 2000));
  LinkFaultInjector c(
      LinkFaultOptions{.loss = 0.1, .duplicate = 0.1, .corrupt = 0.1, .delay = 0.1, .seed = 43});
  EXPECT_NE(pass(c, 2000), pass(a, 2000));
}

TEST(LinkFaultInjector, RatesMatchTheProbabilities) {
  LinkFaultInjector injector({.loss = 0.2, .duplicate = 0.1, .seed = 1});
  const auto out = pass(injector, 20000);
  const LinkFaultCounters& c = injector.counters();
  EXPECT_NEAR(static_cast<double>(c.lost) / 20000.0, 0.2, 0.015);
  EXPECT_NEAR(static_cast<double>(c.duplicated) / static_cast<double>(20000 - c.lost), 0.1, 0.015);
  EXPECT_EQ(out.size(), 20000 - c.lost + c.duplicated);
}

TEST(LinkFaultInjector, CorruptionFlipsExactlyOneBit) {
  LinkFaultInjector injector({.corrupt = 1.0, .seed = 3});
  FeedbackPacket p;
  const FeedbackBytes original = encode(p, auth());
  std::vector<std::uint8_t> got;
  injector.submit(original,
                  [&](std::span<const std::uint8_t> b) { got.assign(b.begin(), b.end()); });
  ASSERT_EQ(got.size(), original.size());
  int flipped = 0;
  for (std::size_t i = 0; i < got.size(); ++i) flipped += __builtin_popcount(got[i] ^ original[i]);
  EXPECT_EQ(flipped, 1);
}

TEST(LinkFaultInjector, DelayedPacketsLeaveAfterTheirDelayInOrder) {
  LinkFaultInjector injector({.delay = 1.0, .delay_periods = 3, .seed = 3});
  std::vector<int> arrivals;
  int tick = 0;
  const auto sink = [&](std::span<const std::uint8_t>) { arrivals.push_back(tick); };
  FeedbackPacket p;
  injector.submit(encode(p, auth()), sink);
  for (tick = 1; tick <= 5; ++tick) injector.tick(sink);
  ASSERT_EQ(arrivals.size(), 1u);
  EXPECT_EQ(arrivals[0], 3);
}

TEST(LinkFaultOptions, ValidatesProbabilities) {
  EXPECT_FALSE(LinkFaultOptions{}.validate().has_value());
  LinkFaultOptions o;
  o.loss = 1.5;
  ASSERT_TRUE(o.validate().has_value());
  EXPECT_NE(o.validate()->find("faults.loss"), std::string::npos);
}

TEST(SampleFaultInjector, AppliesEachKindInItsWindowOnly) {
  SampleFaultInjector f;
  f.add({SampleFaultKind::kEncoderSpike, 5, 2, 100.0});
  f.add({SampleFaultKind::kDrop, 10, 1, 0.0});
  f.add({SampleFaultKind::kSequenceJump, 20, 1, 1000.0});
  for (std::uint64_t i = 0; i < 25; ++i) {
    SensorSample s;
    s.sequence = static_cast<std::uint32_t>(i);
    const bool delivered = f.apply(i, s);
    EXPECT_EQ(delivered, i != 10) << i;
    EXPECT_EQ(s.motor_counts, (i == 5 || i == 6) ? 100u : 0u) << i;
    EXPECT_EQ(s.sequence, i >= 20 ? i + 1000 : i) << i;
  }
}

TEST(SampleFaultInjector, RepeatDeliversTheLastSampleWhole) {
  SampleFaultInjector f;
  f.add({SampleFaultKind::kRepeat, 3, 2, 0.0});
  SensorSample s;
  for (std::uint64_t i = 0; i < 6; ++i) {
    s.sequence = static_cast<std::uint32_t>(i);
    s.timestamp_ns = i * 10;
    f.apply(i, s);
    const std::uint64_t expected = (i == 3 || i == 4) ? 2 : i;
    EXPECT_EQ(s.sequence, expected) << i;
    EXPECT_EQ(s.timestamp_ns, expected * 10) << i;
  }
}

TEST(SampleFaultInjector, ParsesTheCommandLineForm) {
  const SampleFaultEvent e = parse_sample_fault("encoder_spike@3000+5=8000", "--inject");
  EXPECT_EQ(e.kind, SampleFaultKind::kEncoderSpike);
  EXPECT_EQ(e.start, 3000u);
  EXPECT_EQ(e.length, 5u);
  EXPECT_EQ(e.magnitude, 8000.0);
  const SampleFaultEvent d = parse_sample_fault("drop@10", "--inject");
  EXPECT_EQ(d.kind, SampleFaultKind::kDrop);
  EXPECT_EQ(d.length, 1u);
  EXPECT_THROW((void)parse_sample_fault("spike@10", "--inject"), ConfigError);
  EXPECT_THROW((void)parse_sample_fault("drop", "--inject"), ConfigError);
  EXPECT_THROW((void)parse_sample_fault("drop@x", "--inject"), ConfigError);
  EXPECT_THROW((void)parse_sample_fault("drop@1+0", "--inject"), ConfigError);
  EXPECT_THROW((void)parse_sample_fault("motor_velocity@1=nan", "--inject"), ConfigError);
}

}  // namespace
}  // namespace seaforce::rt
