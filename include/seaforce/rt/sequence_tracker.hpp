#pragma once
/// Classifies the sequence numbers of received packets: the next one, a gap (packets lost), a
/// duplicate, an old packet overtaken by newer ones (reordered or delayed), or a restart of the
/// sender (a jump backwards too large to be reordering). Counter arithmetic wraps at 2^bits
/// (wrapping_counter.hpp), so 0xFFFFFFFF -> 0 is "next", not a restart.
///
/// Only kFirst, kNext, kGap and kRestart carry new data; a receiver drops duplicates and old
/// packets after counting them.

#include <cstdint>

#include "seaforce/rt/wrapping_counter.hpp"

namespace seaforce::rt {

enum class SequenceVerdict : std::uint8_t {
  kFirst,      ///< no packet accepted before
  kNext,       ///< exactly one after the newest accepted
  kGap,        ///< newer, with packets missing in between (counted as lost)
  kDuplicate,  ///< the same as the newest accepted
  kOld,        ///< older than the newest accepted, within the reorder window
  kRestart,    ///< older by more than the reorder window: the sender restarted; resynchronised
};

[[nodiscard]] constexpr bool carries_new_data(SequenceVerdict v) noexcept {
  return v == SequenceVerdict::kFirst || v == SequenceVerdict::kNext ||
         v == SequenceVerdict::kGap || v == SequenceVerdict::kRestart;
}

struct SequenceCounters {
  std::uint64_t accepted = 0;  ///< packets with new data
  std::uint64_t lost = 0;      ///< sequence numbers skipped over (never seen before a newer one)
  std::uint64_t duplicates = 0;
  std::uint64_t old = 0;  ///< reordered or delayed beyond a newer packet
  std::uint64_t restarts = 0;
};

class SequenceTracker {
 public:
  /// bits: width of the sequence counter (16 for CAN-style counters, 32 for the UDP protocol).
  /// reorder_window: how far back a packet may arrive late before it is taken as a restart.
  explicit constexpr SequenceTracker(int bits = 32, std::uint32_t reorder_window = 1024) noexcept
      : bits_(bits), reorder_window_(reorder_window) {}

  constexpr void reset() noexcept {
    primed_ = false;
    counters_ = {};
    last_gap_ = 0;
  }

  constexpr SequenceVerdict observe(std::uint32_t sequence) noexcept {
    sequence &= counter_mask(bits_);
    if (!primed_) {
      primed_ = true;
      newest_ = sequence;
      ++counters_.accepted;
      last_gap_ = 0;
      return SequenceVerdict::kFirst;
    }
    const std::int64_t delta = wrapping_difference(sequence, newest_, bits_);
    if (delta == 0) {
      ++counters_.duplicates;
      return SequenceVerdict::kDuplicate;
    }
    if (delta < 0 && -delta <= static_cast<std::int64_t>(reorder_window_)) {
      ++counters_.old;
      return SequenceVerdict::kOld;
    }
    newest_ = sequence;
    ++counters_.accepted;
    if (delta < 0) {
      ++counters_.restarts;
      last_gap_ = 0;
      return SequenceVerdict::kRestart;
    }
    last_gap_ = static_cast<std::uint64_t>(delta - 1);
    counters_.lost += last_gap_;
    return last_gap_ == 0 ? SequenceVerdict::kNext : SequenceVerdict::kGap;
  }

  [[nodiscard]] constexpr std::uint32_t newest() const noexcept { return newest_; }
  [[nodiscard]] constexpr bool primed() const noexcept { return primed_; }
  /// Packets skipped by the latest accepted one (0 unless it was a kGap).
  [[nodiscard]] constexpr std::uint64_t last_gap() const noexcept { return last_gap_; }
  [[nodiscard]] constexpr const SequenceCounters& counters() const noexcept { return counters_; }

 private:
  int bits_;
  std::uint32_t reorder_window_;
  bool primed_ = false;
  std::uint32_t newest_ = 0;
  std::uint64_t last_gap_ = 0;
  SequenceCounters counters_;
};

}  // namespace seaforce::rt
