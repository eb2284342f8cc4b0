// Shards: K/N parsing, and blocks that are disjoint, contiguous, cover every run once and
// differ in size by one run at most.

#include "seaforce/sweep/shard.hpp"

#include <gtest/gtest.h>

#include "seaforce/core/config_error.hpp"

namespace seaforce::testing {
namespace {

TEST(Shard, BlocksPartitionTheRuns) {
  for (std::size_t runs = 0; runs <= 40; ++runs) {
    for (std::size_t count = 1; count <= 9; ++count) {
      std::size_t next = 0;
      std::size_t smallest = runs;
      std::size_t largest = 0;
      for (std::size_t k = 1; k <= count; ++k) {
        const RunRange r = shard_runs(runs, {k, count});
        EXPECT_EQ(r.begin, next) << runs << " runs, shard " << k << "/" << count;
        EXPECT_LE(r.begin, r.end);
        next = r.end;
        smallest = std::min(smallest, r.size());
        largest = std::max(largest, r.size());
      }
      EXPECT_EQ(next, runs) << runs << " runs in " << count << " shards";
      EXPECT_LE(largest - smallest, 1u);
    }
  }
}

TEST(Shard, ParsesKOfN) {
  const Shard s = parse_shard("2/8");
  EXPECT_EQ(s.index, 2u);
  EXPECT_EQ(s.count, 8u);
  EXPECT_EQ(to_string(s), "2/8");
  for (const char* bad : {"0/3", "4/3", "1/0", "a/b", "3", "1/3/4", "", "-1/3", " 1/3"}) {
    EXPECT_THROW((void)parse_shard(bad), ConfigError) << bad;
  }
}

}  // namespace
}  // namespace seaforce::testing
