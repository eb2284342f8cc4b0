#include "seaforce/rt/replay_window.hpp"

#include <gtest/gtest.h>

#include <random>
#include <set>

namespace seaforce::rt {
namespace {

TEST(ReplayWindow, AcceptsOnlyNewerNumbersAndTellsDuplicatesFromLateOnes) {
  ReplayWindow w;
  EXPECT_EQ(w.observe(0), ReplayVerdict::kTooOld) << "0 is never sent";
  EXPECT_EQ(w.observe(1), ReplayVerdict::kFresh);
  EXPECT_EQ(w.observe(2), ReplayVerdict::kFresh);
  EXPECT_EQ(w.observe(5), ReplayVerdict::kFresh);  // 3 and 4 lost so far
  EXPECT_EQ(w.observe(5), ReplayVerdict::kDuplicate);
  EXPECT_EQ(w.observe(2), ReplayVerdict::kDuplicate);
  EXPECT_EQ(w.observe(4), ReplayVerdict::kLate);
  EXPECT_EQ(w.observe(4), ReplayVerdict::kDuplicate) << "a late one seen twice is a replay";
  EXPECT_EQ(w.newest(), 5u);
  const ReplayCounters& c = w.counters();
  EXPECT_EQ(c.accepted, 3u);
  EXPECT_EQ(c.lost, 2u);
  EXPECT_EQ(c.duplicates, 3u);
  EXPECT_EQ(c.old, 2u);
}

TEST(ReplayWindow, NoJumpBackwardsEverRestartsIt) {
  // The old sequence tracker took a jump back of more than 1024 as a restart of the sender and
  // accepted it. A session never restarts: anything below the newest is refused.
  ReplayWindow w;
  EXPECT_EQ(w.observe(100'000), ReplayVerdict::kFresh);
  EXPECT_EQ(w.observe(1), ReplayVerdict::kTooOld);
  EXPECT_EQ(w.observe(100'000 - 64), ReplayVerdict::kTooOld);
  EXPECT_EQ(w.observe(100'000 - 63), ReplayVerdict::kLate);
  EXPECT_EQ(w.observe(0xFFFFFFFFu), ReplayVerdict::kFresh);
  EXPECT_EQ(w.observe(0), ReplayVerdict::kTooOld) << "no wrap-around to 0";
  EXPECT_EQ(w.observe(100'001), ReplayVerdict::kTooOld);
}

TEST(ReplayWindow, AnyShuffledReplayedStreamIsAcceptedAtMostOnceInIncreasingOrder) {
  std::mt19937 random(3);
  for (int trial = 0; trial < 200; ++trial) {
    ReplayWindow w;
    std::set<std::uint32_t> accepted;
    std::uint32_t last = 0;
    for (int k = 0; k < 500; ++k) {
      const auto s = static_cast<std::uint32_t>(1 + random() % 300);
      if (w.observe(s) == ReplayVerdict::kFresh) {
        EXPECT_GT(s, last);
        EXPECT_TRUE(accepted.insert(s).second) << "accepted twice: " << s;
        last = s;
      }
    }
    const ReplayCounters& c = w.counters();
    EXPECT_EQ(c.accepted + c.duplicates + c.old, 500u);
  }
}

}  // namespace
}  // namespace seaforce::rt
