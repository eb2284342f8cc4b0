#pragma once
/// Independent random streams from one run seed (sim.seed): every random source (human
/// voluntary torque, tremor, angle noise) draws from its own NormalStream
/// (core/portable_random.hpp) seeded with stream_seed(seed, its stream id), so enabling one
/// source never changes another's draws, and the draws are the same on every standard library.

#include <cstdint>

#include "seaforce/core/portable_random.hpp"

namespace seaforce {

enum class RandomStream : std::uint64_t {
  kVoluntary = 1,
  kTremor = 2,
  kAngleNoise = 3,
};

/// SplitMix64's finaliser applied to seed + golden-ratio increments: well-mixed, distinct seeds
/// for distinct (seed, stream) pairs.
[[nodiscard]] constexpr std::uint64_t stream_seed(std::uint64_t seed,
                                                  RandomStream stream) noexcept {
  return splitmix64_mix(seed + kSplitMixGamma * (static_cast<std::uint64_t>(stream) + 1));
}

}  // namespace seaforce
