#pragma once
/// A fixed-size log-linear histogram of durations [ns] for the real-time loop's statistics
/// (wake-up latency, period jitter, update() execution time): record() is O(1), noexcept and
/// allocation-free, so it runs inside the loop; percentiles are read afterwards.
///
/// Values below 128 ns are kept exactly; above, each power-of-two octave is split into 64
/// buckets, so a reported percentile is within 1/64 (1.6 %) of the true sample above it. The
/// exact minimum, maximum and mean are kept besides. All of 0 .. 2^63 ns fits in 3776 buckets.

#include <array>
#include <cstddef>
#include <cstdint>

namespace seaforce::rt {

/// The figures every report prints [us].
struct LatencySummary {
  std::uint64_t count = 0;
  double mean_us = 0.0;
  double p50_us = 0.0;
  double p99_us = 0.0;
  double p999_us = 0.0;  ///< 99.9th percentile
  double max_us = 0.0;
  double min_us = 0.0;
};

class LatencyHistogram {
 public:
  static constexpr int kSubBucketBits = 7;
  static constexpr std::uint64_t kSubBuckets = 1u << kSubBucketBits;  // 128
  static constexpr std::uint64_t kHalf = kSubBuckets / 2;             // 64
  static constexpr std::size_t kBucketCount = kSubBuckets + (64 - kSubBucketBits) * kHalf;

  /// Records one duration [ns]; negative values count as 0.
  void record(std::int64_t nanoseconds) noexcept {
    const std::uint64_t v = nanoseconds < 0 ? 0 : static_cast<std::uint64_t>(nanoseconds);
    ++buckets_[bucket_of(v)];
    if (count_ == 0 || v < min_) min_ = v;
    if (v > max_) max_ = v;
    ++count_;
    sum_ += static_cast<double>(v);
  }

  void reset() noexcept { *this = LatencyHistogram{}; }
  /// Adds another histogram's samples to this one.
  void merge(const LatencyHistogram& other) noexcept;

  [[nodiscard]] std::uint64_t count() const noexcept { return count_; }
  [[nodiscard]] std::uint64_t min() const noexcept { return count_ ? min_ : 0; }  ///< [ns]
  [[nodiscard]] std::uint64_t max() const noexcept { return max_; }               ///< [ns]
  [[nodiscard]] double mean() const noexcept {                                    ///< [ns]
    return count_ ? sum_ / static_cast<double>(count_) : 0.0;
  }
  /// The smallest bucket upper edge below which a fraction q in [0, 1] of the samples lie,
  /// clipped to [min, max] [ns]. 0 for an empty histogram.
  [[nodiscard]] std::uint64_t percentile(double q) const noexcept;
  [[nodiscard]] LatencySummary summary() const noexcept;

  /// Bucket arithmetic, public for tests.
  [[nodiscard]] static constexpr std::size_t bucket_of(std::uint64_t v) noexcept {
    if (v < kSubBuckets) return static_cast<std::size_t>(v);
    const int msb = 63 - __builtin_clzll(v);
    const int shift = msb - (kSubBucketBits - 1);
    return static_cast<std::size_t>(kSubBuckets + static_cast<std::uint64_t>(shift - 1) * kHalf +
                                    ((v >> shift) - kHalf));
  }
  /// The largest value that falls in bucket i [ns].
  [[nodiscard]] static constexpr std::uint64_t bucket_upper(std::size_t i) noexcept {
    if (i < kSubBuckets) return i;
    const std::uint64_t j = i - kSubBuckets;
    const int shift = static_cast<int>(j / kHalf) + 1;
    const std::uint64_t mantissa = j % kHalf + kHalf;
    return ((mantissa + 1) << shift) - 1;
  }

 private:
  std::array<std::uint64_t, kBucketCount> buckets_{};
  std::uint64_t count_ = 0;
  std::uint64_t min_ = 0;
  std::uint64_t max_ = 0;
  double sum_ = 0.0;
};

}  // namespace seaforce::rt
