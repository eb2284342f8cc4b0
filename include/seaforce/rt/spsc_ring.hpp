#pragma once
/// A bounded single-producer single-consumer ring of trivially copyable records, lock-free and
/// wait-free on both sides: the real-time loop pushes its trace, the logging thread pops it.
///
/// Storage is allocated once in the constructor; push() and pop() never allocate, lock or block.
/// A full ring rejects the push (the caller counts a dropped record) rather than overwrite data
/// the consumer may be reading. Head and tail live on separate cache lines so that the two
/// threads do not false-share; each side caches the other's index to touch the shared line only
/// when the cached view says full (producer) or empty (consumer).
///
///   SpscRing<Record> ring(4096);           // capacity rounded up to a power of two
///   ring.try_push(r);                      // producer thread only
///   while (auto r = ring.try_pop()) ...    // consumer thread only

#include <atomic>
#include <bit>
#include <cstddef>
#include <memory>
#include <optional>
#include <type_traits>

namespace seaforce::rt {

template <class T>
class SpscRing {
  static_assert(std::is_trivially_copyable_v<T>, "records are copied with plain stores");

 public:
  /// capacity >= 1, rounded up to a power of two. Not real-time (allocates).
  explicit SpscRing(std::size_t capacity)
      : capacity_(std::bit_ceil(capacity < 1 ? std::size_t{1} : capacity)),
        mask_(capacity_ - 1),
        slots_(std::make_unique<T[]>(capacity_)) {}

  SpscRing(const SpscRing&) = delete;
  SpscRing& operator=(const SpscRing&) = delete;

  /// Producer side. False when the ring is full (the record is not stored).
  bool try_push(const T& value) noexcept {
    const std::size_t head = head_.value.load(std::memory_order_relaxed);
    if (head - cached_tail_ == capacity_) {
      cached_tail_ = tail_.value.load(std::memory_order_acquire);
      if (head - cached_tail_ == capacity_) return false;
    }
    slots_[head & mask_] = value;
    head_.value.store(head + 1, std::memory_order_release);
    return true;
  }

  /// Consumer side. Empty optional when there is nothing to read.
  std::optional<T> try_pop() noexcept {
    const std::size_t tail = tail_.value.load(std::memory_order_relaxed);
    if (tail == cached_head_) {
      cached_head_ = head_.value.load(std::memory_order_acquire);
      if (tail == cached_head_) return std::nullopt;
    }
    T value = slots_[tail & mask_];
    tail_.value.store(tail + 1, std::memory_order_release);
    return value;
  }

  /// Records waiting; exact when called from either side while the other is idle, otherwise a
  /// snapshot.
  [[nodiscard]] std::size_t size() const noexcept {
    return head_.value.load(std::memory_order_acquire) -
           tail_.value.load(std::memory_order_acquire);
  }
  [[nodiscard]] std::size_t capacity() const noexcept { return capacity_; }

 private:
  static constexpr std::size_t kCacheLine = 64;
  struct alignas(kCacheLine) Index {
    std::atomic<std::size_t> value{0};
  };

  std::size_t capacity_;
  std::size_t mask_;
  std::unique_ptr<T[]> slots_;
  Index head_;                                       // written by the producer
  alignas(kCacheLine) std::size_t cached_tail_ = 0;  // producer's view of tail_
  Index tail_;                                       // written by the consumer
  alignas(kCacheLine) std::size_t cached_head_ = 0;  // consumer's view of head_
};

}  // namespace seaforce::rt
