// TripleBuffer under real contention, built with -fsanitize=thread (tests/CMakeLists.txt): the
// writer fills and publishes values while the reader fetches and, like the runner with its live
// controller, keeps writing state into the front slot it owns. TSan reports any access the two
// sides make to the same slot without the buffer's acquire/release ordering; the values say
// whether a fetched one was torn, older than a previous one, or whether the newest was lost.
#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <cstdint>
#include <thread>

#include "seaforce/rt/triple_buffer.hpp"

namespace seaforce::rt {
namespace {

/// A published value (every word equal to its sequence number) plus state the reader writes
/// while it owns the slot.
struct Slot {
  std::array<std::uint64_t, 24> values{};
  std::uint64_t reader_state = 0;

  [[nodiscard]] bool consistent() const {
    for (const std::uint64_t v : values) {
      if (v != values[0]) return false;
    }
    return true;
  }
};

constexpr std::uint64_t kPublishes = 50000;

TEST(TripleBufferUnderTsan, ReaderSeesWholeNewerValuesAndFinallyTheNewest) {
  TripleBuffer<Slot> buffer;
  std::atomic<bool> done{false};
  std::thread writer([&] {
    for (std::uint64_t k = 1; k <= kPublishes; ++k) {
      Slot& back = buffer.back();
      back.values.fill(k);
      back.reader_state = 0;  // the writer prepares the whole slot, the reader's part included
      buffer.publish();
      if (k % 64 == 0) std::this_thread::yield();
    }
    done.store(true, std::memory_order_release);
  });

  std::uint64_t fetched = 0;
  std::uint64_t torn = 0;
  std::uint64_t not_newer = 0;
  std::uint64_t changed_while_owned = 0;
  std::uint64_t last = 0;
  std::uint64_t empty_polls = 0;
  for (;;) {
    const bool writer_done = done.load(std::memory_order_acquire);
    if (buffer.fetch()) {
      ++fetched;
      Slot& front = buffer.front();
      if (!front.consistent()) ++torn;
      if (front.values[0] <= last) ++not_newer;
      last = front.values[0];
      // Use the slot in place, then check that nobody else wrote it meanwhile.
      for (int step = 0; step < 8; ++step) front.reader_state += front.values[step];
      if (!front.consistent() || front.values[0] != last) ++changed_while_owned;
    } else if (writer_done) {
      break;  // done was set after the last publish, and that value has been fetched
    } else if (++empty_polls % 64 == 0) {
      std::this_thread::yield();
    }
  }
  writer.join();

  EXPECT_EQ(torn, 0u);
  EXPECT_EQ(not_newer, 0u) << "a fetch gave an older or the same value";
  EXPECT_EQ(changed_while_owned, 0u) << "the writer touched the reader's slot";
  EXPECT_EQ(last, kPublishes) << "the newest value was lost";
  EXPECT_GT(fetched, 0u);
  EXPECT_LE(fetched, kPublishes);
  EXPECT_EQ(buffer.published(), kPublishes);
}

}  // namespace
}  // namespace seaforce::rt
