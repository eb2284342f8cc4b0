// SpscRing under real contention, built with -fsanitize=thread (tests/CMakeLists.txt): a missing
// acquire/release pair between the slot copy and the index store is a data race that TSan reports
// (the test then exits non-zero), and the records themselves say whether one was lost, torn,
// duplicated or reordered. Each test stops after a fixed number of records.
#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <cstdint>
#include <thread>

#include "seaforce/rt/spsc_ring.hpp"

namespace seaforce::rt {
namespace {

/// A record wide enough to be copied in several stores; every word is derived from the index, so
/// a copy interleaved with the producer's next write of the slot does not check out.
struct Record {
  std::uint64_t index = 0;
  std::array<std::uint64_t, 7> words{};

  static Record make(std::uint64_t i) {
    Record r;
    r.index = i;
    for (std::size_t k = 0; k < r.words.size(); ++k) r.words[k] = (i + 1) * 0x9e3779b97f4a7c15u ^ k;
    return r;
  }
  [[nodiscard]] bool intact() const {
    const Record expected = make(index);
    return words == expected.words;
  }
};

/// What one side saw; compared after both threads have joined.
struct Tally {
  std::uint64_t count = 0;
  std::uint64_t index_sum = 0;
  std::uint64_t index_xor = 0;
  void add(std::uint64_t i) {
    ++count;
    index_sum += i;
    index_xor ^= i * 0xff51afd7ed558ccdu;
  }
  bool operator==(const Tally&) const = default;
};

/// What the consumer checks on every record it pops.
struct ConsumerView {
  Tally received;
  std::uint64_t torn = 0;
  std::uint64_t out_of_order = 0;  // an index not above the previous one: duplicate or reorder
};

// Pops until the producer has finished and the ring is empty. Waiting spins, yielding now and
// then, so that the two threads interleave on a busy machine without a yield per empty poll.
ConsumerView consume(SpscRing<Record>& ring, const std::atomic<bool>& producer_done) {
  ConsumerView view;
  bool first = true;
  std::uint64_t previous = 0;
  std::uint64_t empty_polls = 0;
  for (;;) {
    const bool done = producer_done.load(std::memory_order_acquire);
    const std::optional<Record> r = ring.try_pop();
    if (!r) {
      if (done) return view;
      if (++empty_polls % 64 == 0) std::this_thread::yield();
      continue;
    }
    if (!r->intact()) ++view.torn;
    if (!first && r->index <= previous) ++view.out_of_order;
    first = false;
    previous = r->index;
    view.received.add(r->index);
  }
}

constexpr std::uint64_t kRecords = 100000;

// The real-time loop's use: it never waits, so a full ring drops the record and the caller counts
// it. The consumer must get exactly the accepted records, each once, intact, in push order.
TEST(SpscRingUnderTsan, ConsumerGetsExactlyTheAcceptedRecordsInOrder) {
  SpscRing<Record> ring(16);  // small, so that both the full and the empty case occur often
  std::atomic<bool> done{false};
  Tally accepted;
  std::uint64_t rejected = 0;
  std::thread producer([&] {
    for (std::uint64_t i = 0; i < kRecords; ++i) {
      if (ring.try_push(Record::make(i))) {
        accepted.add(i);
      } else {
        ++rejected;
      }
      if (i % 256 == 0) std::this_thread::yield();
    }
    done.store(true, std::memory_order_release);
  });
  const ConsumerView view = consume(ring, done);
  producer.join();

  EXPECT_EQ(view.torn, 0u);
  EXPECT_EQ(view.out_of_order, 0u);
  EXPECT_EQ(view.received, accepted) << "a record was lost or duplicated";
  EXPECT_EQ(accepted.count + rejected, kRecords);
  EXPECT_GT(accepted.count, 0u);
}

// A producer that retries until the push is accepted loses nothing: every index arrives.
TEST(SpscRingUnderTsan, RetryingProducerDeliversEveryRecord) {
  SpscRing<Record> ring(8);
  std::atomic<bool> done{false};
  std::uint64_t full = 0;
  std::thread producer([&] {
    for (std::uint64_t i = 0; i < kRecords; ++i) {
      while (!ring.try_push(Record::make(i))) {
        if (++full % 64 == 0) std::this_thread::yield();
      }
    }
    done.store(true, std::memory_order_release);
  });
  const ConsumerView view = consume(ring, done);
  producer.join();

  Tally all;
  for (std::uint64_t i = 0; i < kRecords; ++i) all.add(i);
  EXPECT_EQ(view.torn, 0u);
  EXPECT_EQ(view.out_of_order, 0u);
  EXPECT_EQ(view.received, all);
  EXPECT_FALSE(ring.try_pop().has_value());
  RecordProperty("full_retries", static_cast<int>(full));
}

}  // namespace
}  // namespace seaforce::rt
