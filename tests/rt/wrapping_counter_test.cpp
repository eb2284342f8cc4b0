#include "seaforce/rt/wrapping_counter.hpp"

#include <gtest/gtest.h>

#include <cstdint>

namespace seaforce::rt {
namespace {

TEST(WrappingDifference, CrossesTheWrapInBothDirectionsAt16Bits) {
  EXPECT_EQ(wrapping_difference(2, 65534, 16), 4);   // forwards through 2^16
  EXPECT_EQ(wrapping_difference(65534, 2, 16), -4);  // backwards through 0
  EXPECT_EQ(wrapping_difference(0, 65535, 16), 1);
  EXPECT_EQ(wrapping_difference(65535, 0, 16), -1);
  EXPECT_EQ(wrapping_difference(32767, 0, 16), 32767);   // the largest forward step
  EXPECT_EQ(wrapping_difference(32768, 0, 16), -32768);  // half a range reads as backwards
}

TEST(WrappingDifference, CrossesTheWrapInBothDirectionsAt32Bits) {
  EXPECT_EQ(wrapping_difference(3u, 0xFFFFFFFDu, 32), 6);
  EXPECT_EQ(wrapping_difference(0xFFFFFFFDu, 3u, 32), -6);
  EXPECT_EQ(wrapping_difference(0x7FFFFFFFu, 0u, 32), 0x7FFFFFFFll);
  EXPECT_EQ(wrapping_difference(0x80000000u, 0u, 32), -0x80000000ll);
}

TEST(WrappingDifference, IgnoresBitsAboveTheCounterWidth) {
  EXPECT_EQ(wrapping_difference(0x10002u, 0x2FFFEu, 16), 4);
}

TEST(CounterUnwrapper, FollowsManyTurnsForwardsAndBackAt16Bits) {
  CounterUnwrapper u(16);
  u.update(0);
  std::uint32_t raw = 0;
  std::int64_t truth = 0;
  // 300000 counts forwards (4.6 wraps) in steps of 1000, then 700000 back.
  for (int i = 0; i < 300; ++i) {
    truth += 1000;
    raw = static_cast<std::uint32_t>(truth) & 0xFFFFu;
    EXPECT_EQ(u.update(raw), 1000);
  }
  EXPECT_EQ(u.position(), 300000);
  for (int i = 0; i < 700; ++i) {
    truth -= 1000;
    raw = static_cast<std::uint32_t>(truth) & 0xFFFFu;
    EXPECT_EQ(u.update(raw), -1000);
  }
  EXPECT_EQ(u.position(), -400000);
  EXPECT_EQ(u.position(), truth);
}

TEST(CounterUnwrapper, FollowsTheWrapAt32BitsBothWays) {
  CounterUnwrapper u(32, 0xFFFFFF00u);  // zero placed 256 counts below the wrap
  EXPECT_EQ(u.update(0xFFFFFF00u), 0);
  EXPECT_EQ(u.position(), 0);
  u.update(0x00000100u);  // +512 through 2^32
  EXPECT_EQ(u.position(), 512);
  u.update(0xFFFFFE00u);  // -768 back through 0
  EXPECT_EQ(u.position(), -256);
}

TEST(CounterUnwrapper, PlacesTheFirstReadingWithinHalfARangeOfZero) {
  CounterUnwrapper u(16);
  u.update(65535);
  EXPECT_EQ(u.position(), -1);
  u.reset();
  u.update(100);
  EXPECT_EQ(u.position(), 100);
}

TEST(CounterUnwrapper, PeekDoesNotTakeTheReading) {
  CounterUnwrapper u(16);
  u.update(10);
  EXPECT_EQ(u.peek_difference(5), -5);
  EXPECT_EQ(u.position(), 10);
  EXPECT_EQ(u.last_raw(), 10u);
}

}  // namespace
}  // namespace seaforce::rt
