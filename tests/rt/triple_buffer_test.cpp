#include "seaforce/rt/triple_buffer.hpp"

#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <thread>

namespace seaforce::rt {
namespace {

/// A parameter set large enough to tear if copied unsafely: all fields must agree.
struct Params {
  std::array<std::uint64_t, 32> values{};
  [[nodiscard]] bool consistent() const {
    for (const auto v : values) {
      if (v != values[0]) return false;
    }
    return true;
  }
};

TEST(TripleBuffer, ReaderSeesTheNewestPublishedValueOnlyAfterFetch) {
  TripleBuffer<int> b(1);
  EXPECT_FALSE(b.fetch());
  EXPECT_EQ(b.front(), 1);
  b.back() = 2;
  b.publish();
  b.back() = 3;
  b.publish();
  EXPECT_EQ(b.front(), 1) << "nothing changes before the reader fetches";
  EXPECT_TRUE(b.fetch());
  EXPECT_EQ(b.front(), 3) << "the newest wins; 2 was superseded";
  EXPECT_FALSE(b.fetch());
  EXPECT_EQ(b.published(), 2u);
}

TEST(TripleBuffer, TheReadersSlotIsItsOwnUntilTheNextFetch) {
  TripleBuffer<int> b(0);
  b.front() = 42;  // the reader keeps live state in place
  b.back() = 7;
  b.publish();
  EXPECT_EQ(b.front(), 42);
  b.back() = 8;  // the writer writes another slot, never the front
  b.publish();
  EXPECT_EQ(b.front(), 42);
  EXPECT_TRUE(b.fetch());
  EXPECT_EQ(b.front(), 8);
}

TEST(TripleBuffer, ConcurrentWriterAndReaderNeverSeeATornValue) {
  TripleBuffer<Params> b;
  std::atomic<bool> done{false};
  std::thread writer([&] {
    for (std::uint64_t k = 1; k <= 100000; ++k) {
      b.back().values.fill(k);
      b.publish();
    }
    done = true;
  });
  std::uint64_t last = 0;
  bool consistent = true;
  bool monotonic = true;
  std::uint64_t fetched = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (std::chrono::steady_clock::now() < deadline) {
    const bool finished = done.load();
    if (b.fetch()) {
      ++fetched;
      consistent = consistent && b.front().consistent();
      monotonic = monotonic && b.front().values[0] > last;
      last = b.front().values[0];
    }
    if (finished && !b.fetch()) break;
  }
  writer.join();
  b.fetch();
  EXPECT_TRUE(consistent);
  EXPECT_TRUE(monotonic);
  EXPECT_GT(fetched, 0u);
  EXPECT_EQ(b.front().values[0], 100000u) << "the last value is never lost";
}

}  // namespace
}  // namespace seaforce::rt
