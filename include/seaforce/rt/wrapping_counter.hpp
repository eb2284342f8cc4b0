#pragma once
/// Free-running counters that wrap: encoder counts and packet sequence numbers.
///
/// A counter of `bits` bits (1..32) lives in Z / 2^bits. The difference of two readings is only
/// known modulo 2^bits, so it is taken as the representative in [-2^(bits-1), 2^(bits-1)): that is
/// right whenever the true change between two readings is smaller than half the range, which the
/// caller guarantees by sampling fast enough (a 16-bit encoder with 20000 counts/rev read at 3 kHz
/// allows 2.4 rev per period, about 45000 rad/s). CounterUnwrapper accumulates those differences
/// into a 64-bit position that does not wrap, so wrap-around in either direction is invisible to
/// the controller.

#include <cstdint>

namespace seaforce::rt {

/// The mask of a counter of `bits` bits (bits in 1..32).
[[nodiscard]] constexpr std::uint32_t counter_mask(int bits) noexcept {
  return bits >= 32 ? 0xFFFFFFFFu : ((1u << bits) - 1u);
}

/// newer - older for a counter of `bits` bits, in [-2^(bits-1), 2^(bits-1)).
[[nodiscard]] constexpr std::int64_t wrapping_difference(std::uint32_t newer, std::uint32_t older,
                                                         int bits) noexcept {
  const std::uint32_t mask = counter_mask(bits);
  const std::uint32_t raw = (newer - older) & mask;
  const std::uint32_t half = (mask >> 1) + 1u;  // 2^(bits-1)
  return raw >= half ? static_cast<std::int64_t>(raw) - static_cast<std::int64_t>(mask) - 1
                     : static_cast<std::int64_t>(raw);
}

/// Accumulates a wrapping counter into a 64-bit position relative to a zero count.
///
/// The first reading is placed within half a range of `zero` (an absolute encoder of `bits` bits
/// cannot tell more); every later one adds its wrapped difference, so the position then follows
/// any number of turns in either direction.
///
///   CounterUnwrapper u(16);
///   u.update(65535);  // first reading: position -1
///   u.update(2);      // wrapped forwards: +3, position 2
class CounterUnwrapper {
 public:
  explicit constexpr CounterUnwrapper(int bits = 32, std::uint32_t zero = 0) noexcept
      : bits_(bits), zero_(zero & counter_mask(bits)) {}

  /// Forgets the history: the next reading is placed relative to zero again.
  constexpr void reset() noexcept { primed_ = false; }

  /// Takes a reading and returns the change since the previous one [counts] (0 for the first).
  constexpr std::int64_t update(std::uint32_t raw) noexcept {
    raw &= counter_mask(bits_);
    if (!primed_) {
      primed_ = true;
      last_ = raw;
      position_ = wrapping_difference(raw, zero_, bits_);
      return 0;
    }
    const std::int64_t delta = wrapping_difference(raw, last_, bits_);
    last_ = raw;
    position_ += delta;
    return delta;
  }

  /// The change the next reading would produce, without taking it.
  [[nodiscard]] constexpr std::int64_t peek_difference(std::uint32_t raw) const noexcept {
    return primed_ ? wrapping_difference(raw & counter_mask(bits_), last_, bits_) : 0;
  }

  [[nodiscard]] constexpr std::int64_t position() const noexcept { return position_; }
  [[nodiscard]] constexpr bool primed() const noexcept { return primed_; }
  [[nodiscard]] constexpr int bits() const noexcept { return bits_; }
  [[nodiscard]] constexpr std::uint32_t last_raw() const noexcept { return last_; }

 private:
  int bits_;
  std::uint32_t zero_;
  bool primed_ = false;
  std::uint32_t last_ = 0;
  std::int64_t position_ = 0;
};

}  // namespace seaforce::rt
