#include "seaforce/rt/spsc_ring.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <thread>

namespace seaforce::rt {
namespace {

struct Item {
  std::uint64_t index;
  std::uint64_t check;  // a function of index: a torn or reordered copy would not match
};

TEST(SpscRing, RoundsCapacityUpAndRejectsWhenFull) {
  SpscRing<int> ring(5);
  EXPECT_EQ(ring.capacity(), 8u);
  for (int i = 0; i < 8; ++i) EXPECT_TRUE(ring.try_push(i));
  EXPECT_FALSE(ring.try_push(8));
  EXPECT_EQ(ring.size(), 8u);
  for (int i = 0; i < 8; ++i) EXPECT_EQ(ring.try_pop().value(), i);
  EXPECT_FALSE(ring.try_pop().has_value());
  EXPECT_TRUE(ring.try_push(9));
  EXPECT_EQ(ring.try_pop().value(), 9);
}

TEST(SpscRing, TwoThreadsSeeEveryRecordInOrderExactlyOnce) {
  constexpr std::uint64_t kCount = 200000;
  SpscRing<Item> ring(256);
  // The consumer gives up at the deadline and tells the producer, so that a loaded machine makes
  // the test fail, never hang.
  std::atomic<bool> consumer_done{false};
  std::thread producer([&] {
    for (std::uint64_t i = 0; i < kCount && !consumer_done.load(); ++i) {
      int attempts = 0;
      while (!ring.try_push({i, i * 2654435761u + 1}) && !consumer_done.load()) {
        if (++attempts % 64 == 0) std::this_thread::yield();
      }
    }
  });
  std::uint64_t expected = 0;
  bool ordered = true;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (expected < kCount && std::chrono::steady_clock::now() < deadline) {
    if (auto item = ring.try_pop()) {
      ordered = ordered && item->index == expected && item->check == expected * 2654435761u + 1;
      ++expected;
    } else {
      std::this_thread::yield();
    }
  }
  consumer_done.store(true);
  producer.join();
  EXPECT_EQ(expected, kCount);
  EXPECT_TRUE(ordered);
  EXPECT_FALSE(ring.try_pop().has_value());
}

}  // namespace
}  // namespace seaforce::rt
