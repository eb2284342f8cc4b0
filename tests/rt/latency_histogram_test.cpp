#include "seaforce/rt/latency_histogram.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <random>
#include <vector>

namespace seaforce::rt {
namespace {

TEST(LatencyHistogram, SmallValuesAreExact) {
  LatencyHistogram h;
  for (int v = 1; v <= 100; ++v) h.record(v);
  EXPECT_EQ(h.count(), 100u);
  EXPECT_EQ(h.percentile(0.5), 50u);
  EXPECT_EQ(h.percentile(0.99), 99u);
  EXPECT_EQ(h.min(), 1u);
  EXPECT_EQ(h.max(), 100u);
  EXPECT_DOUBLE_EQ(h.mean(), 50.5);
}

TEST(LatencyHistogram, BucketsTileTheRangeWithoutGaps) {
  for (std::size_t i = 0; i + 1 < LatencyHistogram::kBucketCount; ++i) {
    const std::uint64_t upper = LatencyHistogram::bucket_upper(i);
    EXPECT_EQ(LatencyHistogram::bucket_of(upper), i);
    EXPECT_EQ(LatencyHistogram::bucket_of(upper + 1), i + 1);
  }
  EXPECT_EQ(LatencyHistogram::bucket_of(~0ull), LatencyHistogram::kBucketCount - 1);
}

TEST(LatencyHistogram, PercentilesAreWithinOneSixtyFourthOfTheSortedSample) {
  std::mt19937_64 random(7);
  std::lognormal_distribution<double> latency(10.0, 1.0);  // median ~22 us, long tail
  auto h = std::make_unique<LatencyHistogram>();
  std::vector<std::int64_t> values;
  for (int i = 0; i < 20000; ++i) {
    values.push_back(static_cast<std::int64_t>(latency(random)));
    h->record(values.back());
  }
  std::sort(values.begin(), values.end());
  for (const double q : {0.5, 0.9, 0.99, 0.999}) {
    const auto exact = static_cast<double>(values[static_cast<std::size_t>(q * 20000) - 1]);
    const auto reported = static_cast<double>(h->percentile(q));
    EXPECT_GE(reported, exact) << q;
    EXPECT_LE(reported, exact * (1.0 + 1.0 / 64.0) + 1.0) << q;
  }
  EXPECT_EQ(h->percentile(1.0), static_cast<std::uint64_t>(values.back()));
}

TEST(LatencyHistogram, NegativeValuesCountAsZeroAndMergeAdds) {
  auto a = std::make_unique<LatencyHistogram>();
  auto b = std::make_unique<LatencyHistogram>();
  a->record(-5);
  b->record(1000);
  b->record(2000);
  a->merge(*b);
  EXPECT_EQ(a->count(), 3u);
  EXPECT_EQ(a->min(), 0u);
  EXPECT_EQ(a->max(), 2000u);
  const LatencySummary s = a->summary();
  EXPECT_DOUBLE_EQ(s.max_us, 2.0);
  EXPECT_EQ(s.count, 3u);
}

TEST(LatencyHistogram, EmptyReportsZeros) {
  LatencyHistogram h;
  EXPECT_EQ(h.percentile(0.99), 0u);
  EXPECT_EQ(h.summary().count, 0u);
}

}  // namespace
}  // namespace seaforce::rt
