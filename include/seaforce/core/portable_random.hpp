#pragma once
/// Random numbers that are the same whichever C++ standard library built the program.
///
/// The engines of <random> are specified bit for bit, but its distributions are not: libstdc++'s
/// and libc++'s std::normal_distribution (and uniform_real_distribution, ...) turn the same engine
/// output into different numbers. seaforce therefore draws from its own small, documented
/// transforms over SplitMix64 (Steele, Lea and Flood, "Fast splittable pseudorandom number
/// generators", OOPSLA 2014), a counter-based generator: its k-th output is a fixed mixing
/// function of seed + (k + 1) gamma, so it needs 8 bytes of state and seeding costs nothing.
///
///   uniform [0, 1):  the top 53 bits of a 64-bit output times 2^-53 (exact, every value is a
///                    multiple of 2^-53)
///   standard normal: Box-Muller, z0 = r cos(2 pi u2), z1 = r sin(2 pi u2), r = sqrt(-2 ln u1)
///                    with u1 = 1 - uniform in (0, 1], so |z| <= sqrt(106 ln 2) = 8.57 (a tail
///                    of probability 1e-17 is cut)
///
/// The arithmetic is IEEE 754 double and std::sqrt is exactly rounded; std::log, std::cos and
/// std::sin come from the C math library, which both C++ standard libraries call on a given
/// system. Numbers are therefore identical for GCC/libstdc++ and Clang/libc++ on the same
/// libm and CPU architecture (tests/portable checks it), and may differ in the last bit on
/// another libm.
///
///   NormalStream noise(stream_seed(seed, RandomStream::kTremor));
///   double z = noise.normal();   // real-time safe: no allocation, noexcept

#include <cmath>
#include <cstdint>
#include <numbers>
#include <string_view>

namespace seaforce {

/// SplitMix64's increment: 2^64 divided by the golden ratio, odd.
inline constexpr std::uint64_t kSplitMixGamma = 0x9E3779B97F4A7C15ull;

/// SplitMix64's finaliser: a bijective, well-mixed 64-bit function (MurmurHash3's fmix64 with
/// Stafford's "Mix13" constants).
[[nodiscard]] constexpr std::uint64_t splitmix64_mix(std::uint64_t z) noexcept {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

/// A double uniform in [0, 1) from the top 53 bits of a 64-bit value.
[[nodiscard]] constexpr double uniform_from_bits(std::uint64_t bits) noexcept {
  return static_cast<double>(bits >> 11) * 0x1.0p-53;
}

/// FNV-1a (64-bit) of a string: a portable key for a name.
[[nodiscard]] constexpr std::uint64_t fnv1a_64(std::string_view text) noexcept {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (const char c : text) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ull;
  }
  return h;
}

/// A uniform [0, 1) that is a pure function of (seed, a, b, c): for draws that must not depend
/// on the order in which they are made (Monte Carlo samples on several threads).
[[nodiscard]] constexpr double keyed_uniform(std::uint64_t seed, std::uint64_t a, std::uint64_t b,
                                             std::uint64_t c) noexcept {
  std::uint64_t h = splitmix64_mix(seed + kSplitMixGamma);
  h = splitmix64_mix(h ^ (kSplitMixGamma * (a + 1)));
  h = splitmix64_mix(h ^ b);
  h = splitmix64_mix(h ^ (kSplitMixGamma * (c + 1)));
  return uniform_from_bits(h);
}

/// Two independent standard normals from u1 in (0, 1] and u2 in [0, 1) (Box-Muller).
struct NormalPair {
  double first;   ///< r cos(2 pi u2)
  double second;  ///< r sin(2 pi u2)
};
[[nodiscard]] inline NormalPair box_muller(double u1, double u2) noexcept {
  const double r = std::sqrt(-2.0 * std::log(u1));
  const double angle = 2.0 * std::numbers::pi * u2;
  return {r * std::cos(angle), r * std::sin(angle)};
}

/// SplitMix64 as a sequential generator; also a UniformRandomBitGenerator.
class SplitMix64 {
 public:
  using result_type = std::uint64_t;
  explicit constexpr SplitMix64(std::uint64_t seed = 0) noexcept : state_(seed) {}

  [[nodiscard]] static constexpr result_type min() noexcept { return 0; }
  [[nodiscard]] static constexpr result_type max() noexcept { return ~result_type{0}; }
  constexpr result_type operator()() noexcept { return next(); }

  constexpr std::uint64_t next() noexcept { return splitmix64_mix(state_ += kSplitMixGamma); }
  /// Uniform in [0, 1).
  constexpr double uniform() noexcept { return uniform_from_bits(next()); }

 private:
  std::uint64_t state_;
};

/// Uniform and standard normal draws from one SplitMix64 stream. Normals come in Box-Muller
/// pairs: the second of a pair is kept for the next call, so each normal costs one uniform.
class NormalStream {
 public:
  explicit constexpr NormalStream(std::uint64_t seed = 0) noexcept : bits_(seed) {}

  /// Starts the stream again from this seed (drops a kept normal).
  constexpr void seed(std::uint64_t seed) noexcept {
    bits_ = SplitMix64(seed);
    has_spare_ = false;
  }
  /// Uniform in [0, 1); does not touch a kept normal.
  constexpr double uniform() noexcept { return bits_.uniform(); }
  /// Standard normal.
  double normal() noexcept {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const double u1 = 1.0 - bits_.uniform();
    const double u2 = bits_.uniform();
    const NormalPair z = box_muller(u1, u2);
    spare_ = z.second;
    has_spare_ = true;
    return z.first;
  }

 private:
  SplitMix64 bits_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace seaforce
