#pragma once
/// Seeded packet-level faults on a datagram stream, for tests and `seaforce drive-sim`: loss,
/// duplication, corruption (one flipped bit, which CRC-32 always detects) and delay by a number
/// of periods (which reorders packets). The same seed and the same stream give the same faults.
///
/// Per packet, in order: lost with probability `loss`; else corrupted with `corrupt`; then
/// delayed with `delay` (held for delay_periods calls of tick()) or sent now; and sent a second
/// time right after with `duplicate`. Real-time safe: a fixed queue of delayed packets, no
/// allocation; a packet that finds the queue full is sent at once (counted).

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include "seaforce/core/portable_random.hpp"
#include "seaforce/rt/drive_protocol.hpp"

namespace seaforce::rt {

struct LinkFaultOptions {
  double loss = 0.0;       ///< probability that a packet is dropped [-]
  double duplicate = 0.0;  ///< probability that a packet is sent twice [-]
  double corrupt = 0.0;    ///< probability that one bit of a packet is flipped [-]
  double delay = 0.0;      ///< probability that a packet is held back [-]
  int delay_periods = 3;   ///< how long a delayed packet is held [periods]
  std::uint64_t seed = 1;  ///< seeds the fault pattern

  [[nodiscard]] bool any() const noexcept {
    return loss > 0.0 || duplicate > 0.0 || corrupt > 0.0 || delay > 0.0;
  }
  [[nodiscard]] std::optional<std::string> validate(const std::string& prefix = "faults") const;
};

struct LinkFaultCounters {
  std::uint64_t submitted = 0;
  std::uint64_t lost = 0;
  std::uint64_t duplicated = 0;
  std::uint64_t corrupted = 0;
  std::uint64_t delayed = 0;
  std::uint64_t queue_full = 0;  ///< delayed packets sent at once because the queue was full
};

class LinkFaultInjector {
 public:
  static constexpr std::size_t kQueueSize = 64;

  explicit LinkFaultInjector(const LinkFaultOptions& options = {}) noexcept
      : options_(options), random_(options.seed) {}

  /// Passes one packet through the faults; `send(std::span<const std::uint8_t>)` is called for
  /// each copy that goes out now.
  template <class Send>
  void submit(std::span<const std::uint8_t> packet, Send&& send) noexcept {
    ++counters_.submitted;
    if (packet.size() > kMaxPacketSize) return;
    if (!options_.any()) {
      send(packet);
      return;
    }
    if (random_.uniform() < options_.loss) {
      ++counters_.lost;
      return;
    }
    Entry entry;
    entry.size = packet.size();
    for (std::size_t i = 0; i < packet.size(); ++i) entry.bytes[i] = packet[i];
    if (random_.uniform() < options_.corrupt && entry.size > 0) {
      const std::uint64_t bit = random_.next() % (entry.size * 8);
      entry.bytes[bit / 8] = static_cast<std::uint8_t>(entry.bytes[bit / 8] ^ (1u << (bit % 8)));
      ++counters_.corrupted;
    }
    const bool twice = random_.uniform() < options_.duplicate;
    if (twice) ++counters_.duplicated;
    if (random_.uniform() < options_.delay) {
      entry.due = ticks_ + static_cast<std::uint64_t>(options_.delay_periods);
      const int copies = twice ? 2 : 1;
      for (int c = 0; c < copies; ++c) {
        if (count_ < kQueueSize) {
          queue_[(first_ + count_) % kQueueSize] = entry;
          ++count_;
          ++counters_.delayed;
        } else {
          ++counters_.queue_full;
          send(entry.view());
        }
      }
      return;
    }
    send(entry.view());
    if (twice) send(entry.view());
  }

  /// Advances one period and sends the delayed packets that are due, oldest first.
  template <class Send>
  void tick(Send&& send) noexcept {
    ++ticks_;
    while (count_ > 0 && queue_[first_].due <= ticks_) {
      send(queue_[first_].view());
      first_ = (first_ + 1) % kQueueSize;
      --count_;
    }
  }

  [[nodiscard]] const LinkFaultCounters& counters() const noexcept { return counters_; }
  [[nodiscard]] const LinkFaultOptions& options() const noexcept { return options_; }

 private:
  struct Entry {
    std::array<std::uint8_t, kMaxPacketSize> bytes{};
    std::size_t size = 0;
    std::uint64_t due = 0;
    [[nodiscard]] std::span<const std::uint8_t> view() const noexcept {
      return {bytes.data(), size};
    }
  };

  LinkFaultOptions options_;
  SplitMix64 random_;
  std::array<Entry, kQueueSize> queue_{};
  std::size_t first_ = 0;
  std::size_t count_ = 0;
  std::uint64_t ticks_ = 0;
  LinkFaultCounters counters_;
};

}  // namespace seaforce::rt
