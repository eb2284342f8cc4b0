#pragma once
/// The replay window of one protocol session: classifies the sequence number of each
/// authenticated datagram. A session numbers its datagrams 1, 2, 3, ... and never wraps (a sender
/// that reaches 2^32 - 1 must start a new session), so ordering is plain unsigned comparison and a
/// replay can never pass for a new datagram, however old it is.
///
/// Only a number above the newest accepted one is fresh; the 64 numbers below it are remembered
/// in a bitmap so that a second copy (a network duplicate or a replay) is told apart from a late
/// first arrival (reordered or delayed). Both are dropped: a controller and a drive act only on
/// the newest data. Real-time safe.

#include <cstdint>

namespace seaforce::rt {

enum class ReplayVerdict : std::uint8_t {
  kFresh,      ///< newer than every accepted number: accept
  kDuplicate,  ///< seen before (the newest or one in the window): a duplicate or a replay
  kLate,       ///< within the window, not seen before, but older than the newest
  kTooOld,     ///< below the window, or 0 (never sent)
};

struct ReplayCounters {
  std::uint64_t accepted = 0;
  std::uint64_t lost = 0;  ///< numbers skipped by a fresh one (not yet arrived)
  std::uint64_t duplicates = 0;
  std::uint64_t old = 0;  ///< kLate and kTooOld
};

class ReplayWindow {
 public:
  static constexpr std::uint32_t kWidth = 64;

  constexpr void reset() noexcept { *this = ReplayWindow{}; }

  /// Classifies and, for a fresh number, accepts it. Call only for authenticated datagrams, so
  /// that a forged number can never move the window.
  constexpr ReplayVerdict observe(std::uint32_t sequence) noexcept {
    if (sequence > newest_) {
      const std::uint32_t advance = sequence - newest_;
      seen_ = advance >= kWidth ? 0 : (seen_ << advance);
      seen_ |= 1;                     // bit 0 is the newest
      counters_.lost += advance - 1;  // numbering starts at 1, so this holds for the first too
      newest_ = sequence;
      ++counters_.accepted;
      return ReplayVerdict::kFresh;
    }
    const std::uint32_t behind = newest_ - sequence;
    if (sequence == 0 || behind >= kWidth) {
      ++counters_.old;
      return ReplayVerdict::kTooOld;
    }
    const std::uint64_t bit = std::uint64_t{1} << behind;
    if ((seen_ & bit) != 0) {
      ++counters_.duplicates;
      return ReplayVerdict::kDuplicate;
    }
    seen_ |= bit;
    ++counters_.old;
    return ReplayVerdict::kLate;
  }

  /// The newest accepted number; 0 before the first.
  [[nodiscard]] constexpr std::uint32_t newest() const noexcept { return newest_; }
  [[nodiscard]] constexpr const ReplayCounters& counters() const noexcept { return counters_; }

 private:
  std::uint32_t newest_ = 0;
  std::uint64_t seen_ = 0;  // bit k: newest_ - k has been seen
  ReplayCounters counters_;
};

}  // namespace seaforce::rt
