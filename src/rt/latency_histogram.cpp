#include "seaforce/rt/latency_histogram.hpp"

#include <algorithm>
#include <cmath>

namespace seaforce::rt {

void LatencyHistogram::merge(const LatencyHistogram& other) noexcept {
  if (other.count_ == 0) return;
  for (std::size_t i = 0; i < kBucketCount; ++i) buckets_[i] += other.buckets_[i];
  min_ = count_ == 0 ? other.min_ : std::min(min_, other.min_);
  max_ = std::max(max_, other.max_);
  count_ += other.count_;
  sum_ += other.sum_;
}

std::uint64_t LatencyHistogram::percentile(double q) const noexcept {
  if (count_ == 0) return 0;
  if (!(q > 0.0)) return min_;
  if (q >= 1.0) return max_;
  // The rank of the sample at quantile q (1-based, rounded up, as in a sorted list).
  const auto rank = static_cast<std::uint64_t>(std::ceil(q * static_cast<double>(count_)));
  std::uint64_t seen = 0;
  for (std::size_t i = 0; i < kBucketCount; ++i) {
    seen += buckets_[i];
    if (seen >= rank) return std::clamp(bucket_upper(i), min_, max_);
  }
  return max_;
}

LatencySummary LatencyHistogram::summary() const noexcept {
  constexpr double kNsPerUs = 1000.0;
  LatencySummary s;
  s.count = count_;
  s.mean_us = mean() / kNsPerUs;
  s.p50_us = static_cast<double>(percentile(0.50)) / kNsPerUs;
  s.p99_us = static_cast<double>(percentile(0.99)) / kNsPerUs;
  s.p999_us = static_cast<double>(percentile(0.999)) / kNsPerUs;
  s.max_us = static_cast<double>(max()) / kNsPerUs;
  s.min_us = static_cast<double>(min()) / kNsPerUs;
  return s;
}

}  // namespace seaforce::rt
