#include "seaforce/rt/sequence_tracker.hpp"

#include <gtest/gtest.h>

namespace seaforce::rt {
namespace {

TEST(SequenceTracker, ClassifiesNextGapDuplicateOldAndRestart) {
  SequenceTracker t(32, 100);
  EXPECT_EQ(t.observe(10), SequenceVerdict::kFirst);
  EXPECT_EQ(t.observe(11), SequenceVerdict::kNext);
  EXPECT_EQ(t.observe(11), SequenceVerdict::kDuplicate);
  EXPECT_EQ(t.observe(15), SequenceVerdict::kGap);
  EXPECT_EQ(t.last_gap(), 3u);
  EXPECT_EQ(t.observe(13), SequenceVerdict::kOld);
  EXPECT_EQ(t.observe(16), SequenceVerdict::kNext);
  EXPECT_EQ(t.observe(5000), SequenceVerdict::kGap);   // forwards: a long gap, not a restart
  EXPECT_EQ(t.observe(2), SequenceVerdict::kRestart);  // far back: the sender restarted
  EXPECT_EQ(t.observe(3), SequenceVerdict::kNext);
  const SequenceCounters& c = t.counters();
  EXPECT_EQ(c.accepted, 7u);
  EXPECT_EQ(c.lost, 3u + 4983u);
  EXPECT_EQ(c.duplicates, 1u);
  EXPECT_EQ(c.old, 1u);
  EXPECT_EQ(c.restarts, 1u);
}

class SequenceWrap : public ::testing::TestWithParam<int> {};

TEST_P(SequenceWrap, ForwardThroughTheWrapIsNextAndBackwardIsOld) {
  const int bits = GetParam();
  const std::uint32_t max = counter_mask(bits);
  SequenceTracker t(bits, 100);
  t.observe(max - 1);
  EXPECT_EQ(t.observe(max), SequenceVerdict::kNext);
  EXPECT_EQ(t.observe(0), SequenceVerdict::kNext);  // 2^bits - 1 -> 0
  EXPECT_EQ(t.observe(2), SequenceVerdict::kGap);
  EXPECT_EQ(t.last_gap(), 1u);
  EXPECT_EQ(t.observe(max), SequenceVerdict::kOld);  // a late packet from before the wrap
  EXPECT_EQ(t.observe(2), SequenceVerdict::kDuplicate);
  EXPECT_EQ(t.newest(), 2u);
}

TEST_P(SequenceWrap, BackwardThroughTheWrapBeyondTheWindowIsARestart) {
  const int bits = GetParam();
  SequenceTracker t(bits, 100);
  t.observe(50);
  EXPECT_EQ(t.observe(counter_mask(bits) - 200), SequenceVerdict::kRestart);
  EXPECT_EQ(t.observe(counter_mask(bits) - 199), SequenceVerdict::kNext);
}

INSTANTIATE_TEST_SUITE_P(Widths, SequenceWrap, ::testing::Values(16, 32));

}  // namespace
}  // namespace seaforce::rt
