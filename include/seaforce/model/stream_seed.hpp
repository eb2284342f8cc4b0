#pragma once
/// Independent random streams from one run seed (sim.seed): every random source (human
/// voluntary torque, tremor, angle noise) seeds its own std::mt19937_64 with
/// stream_seed(seed, its stream id), so enabling one source never changes another's draws.

#include <cstdint>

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
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (static_cast<std::uint64_t>(stream) + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

/// A double uniform in [0, 1) from the top 53 bits of a 64-bit draw (exact and portable, unlike
/// std::uniform_real_distribution whose algorithm is implementation-defined).
template <class Engine>
[[nodiscard]] double uniform_01(Engine& engine) noexcept {
  return static_cast<double>(engine() >> 11) * 0x1.0p-53;
}

}  // namespace seaforce
