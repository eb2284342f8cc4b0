#pragma once
/// A lock-free triple buffer: one writer publishes whole values, one reader takes the newest at
/// a time of its choosing (the real-time loop, at a period boundary). Neither side ever waits.
///
/// Three slots: the writer owns one (back), the reader owns one (front), the third (middle) holds
/// the latest published value. publish() swaps back and middle and marks middle fresh; fetch()
/// swaps front and middle when it is fresh. The slot a side owns is touched by that side alone,
/// so the reader may use its front value in place for as long as it likes, with no copy: the
/// runner keeps its live controller, state included, in the front slot, and a newly published
/// controller is constructed and configured entirely on the writer's thread (allocation and
/// validation stay off the real-time path).
///
///   TripleBuffer<Params> buffer(initial);
///   buffer.back() = new_params; buffer.publish();      // writer thread
///   if (buffer.fetch()) apply(buffer.front());           // reader thread, never blocks

#include <atomic>
#include <cstdint>
#include <utility>

namespace seaforce::rt {

template <class T>
class TripleBuffer {
 public:
  /// Every slot starts as a copy of `initial`. Not real-time.
  explicit TripleBuffer(const T& initial = T{}) : slots_{initial, initial, initial} {}

  TripleBuffer(const TripleBuffer&) = delete;
  TripleBuffer& operator=(const TripleBuffer&) = delete;

  // ---- writer side --------------------------------------------------------------------------
  /// The writer's slot: fill it, then publish().
  [[nodiscard]] T& back() noexcept { return slots_[back_]; }
  /// Makes back() the newest value; the writer gets a stale slot to fill next time.
  void publish() noexcept {
    const std::uint8_t previous =
        middle_.exchange(static_cast<std::uint8_t>(back_ | kFresh), std::memory_order_acq_rel);
    back_ = previous & kIndexMask;
    published_.fetch_add(1, std::memory_order_relaxed);
  }

  // ---- reader side --------------------------------------------------------------------------
  /// Takes the newest published value into front() if there is one; true when it changed.
  bool fetch() noexcept {
    if ((middle_.load(std::memory_order_relaxed) & kFresh) == 0) return false;
    const std::uint8_t previous = middle_.exchange(front_, std::memory_order_acq_rel);
    front_ = previous & kIndexMask;
    return true;
  }
  /// The reader's current value; stays valid and unshared until the next fetch().
  [[nodiscard]] T& front() noexcept { return slots_[front_]; }
  [[nodiscard]] const T& front() const noexcept { return slots_[front_]; }

  /// How many values the writer has published (a statistic; any thread).
  [[nodiscard]] std::uint64_t published() const noexcept {
    return published_.load(std::memory_order_relaxed);
  }

 private:
  static constexpr std::uint8_t kFresh = 0x4;
  static constexpr std::uint8_t kIndexMask = 0x3;

  T slots_[3];
  std::uint8_t back_ = 0;   // writer only
  std::uint8_t front_ = 1;  // reader only
  std::atomic<std::uint8_t> middle_{2};
  std::atomic<std::uint64_t> published_{0};
};

}  // namespace seaforce::rt
