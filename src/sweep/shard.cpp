#include "seaforce/sweep/shard.hpp"

#include <charconv>

#include "seaforce/core/config_error.hpp"

namespace seaforce {
namespace {

constexpr std::size_t kMaxShards = 1000000;

bool parse_count(std::string_view token, std::size_t& value) {
  if (token.empty()) return false;
  const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
  return error == std::errc() && end == token.data() + token.size();
}

}  // namespace

Shard parse_shard(std::string_view text) {
  const std::size_t slash = text.find('/');
  Shard shard;
  if (slash == std::string_view::npos || !parse_count(text.substr(0, slash), shard.index) ||
      !parse_count(text.substr(slash + 1), shard.count)) {
    throw ConfigError("--shard '" + std::string(text) +
                      "': expected K/N with whole numbers, e.g. 2/8 (the second of 8 parts)");
  }
  if (shard.count == 0 || shard.count > kMaxShards) {
    throw ConfigError("--shard '" + std::string(text) + "': N = " + std::to_string(shard.count) +
                      " is out of range: allowed 1 to " + std::to_string(kMaxShards));
  }
  if (shard.index == 0 || shard.index > shard.count) {
    throw ConfigError("--shard '" + std::string(text) + "': K = " + std::to_string(shard.index) +
                      " is out of range: allowed 1 to N = " + std::to_string(shard.count));
  }
  return shard;
}

std::string to_string(const Shard& shard) {
  return std::to_string(shard.index) + "/" + std::to_string(shard.count);
}

RunRange shard_runs(std::size_t runs, const Shard& shard) noexcept {
  // A plan has at most kMaxSweepRuns runs and K <= N <= kMaxShards: runs * K fits in 64 bits.
  const auto bound = [&](std::size_t k) { return runs * k / shard.count; };
  return {bound(shard.index - 1), bound(shard.index)};
}

}  // namespace seaforce
