#pragma once
/// A sweep split across processes or machines: shard K of N runs the K-th of N contiguous,
/// disjoint blocks of run indices, and the blocks of K = 1 .. N together are every run once.
/// Since a run depends on the plan and its index alone (sweep_plan.hpp), the rows of the shards,
/// concatenated in K order, are the rows of the whole sweep.
///
///   const Shard shard = parse_shard("2/3");
///   const RunRange runs = shard_runs(plan.runs(), shard);   // [runs / 3, 2 runs / 3)

#include <cstddef>
#include <string>
#include <string_view>

namespace seaforce {

/// [begin, end) of run indices.
struct RunRange {
  std::size_t begin = 0;
  std::size_t end = 0;
  [[nodiscard]] std::size_t size() const noexcept { return end - begin; }
};

struct Shard {
  std::size_t index = 1;  ///< K, 1 <= K <= count
  std::size_t count = 1;  ///< N >= 1
};

/// "K/N" with whole numbers 1 <= K <= N; throws ConfigError naming --shard otherwise.
[[nodiscard]] Shard parse_shard(std::string_view text);
/// "K/N".
[[nodiscard]] std::string to_string(const Shard& shard);

/// The runs of a shard: [floor((K - 1) runs / N), floor(K runs / N)), so the blocks differ in
/// size by one run at most.
[[nodiscard]] RunRange shard_runs(std::size_t runs, const Shard& shard) noexcept;

}  // namespace seaforce
