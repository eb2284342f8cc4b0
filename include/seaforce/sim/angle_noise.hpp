#pragma once
/// White Gaussian noise on the encoder readings, std sensors.angle_noise, from its own seeded
/// std::mt19937_64 stream (stream_seed(sim.seed, kAngleNoise)). The draws come from
/// std::normal_distribution, whose algorithm is the standard library's (libstdc++: Marsaglia's
/// polar method), so bit-identical runs need the same standard library, not only the same seed.

#include <cstdint>
#include <random>

namespace seaforce {

class AngleNoise {
 public:
  /// std [rad] in [0, 0.1] (ConfigError naming sensors.angle_noise).
  AngleNoise(double standard_deviation, std::uint64_t seed);

  /// Re-seeds: the same sequence again.
  void reset() noexcept;
  /// One draw [rad]; exactly 0 (and no draw) when the std is 0.
  double sample() noexcept {
    if (standard_deviation_ == 0.0) return 0.0;
    return standard_deviation_ * normal_(engine_);
  }
  [[nodiscard]] double standard_deviation() const noexcept { return standard_deviation_; }

 private:
  double standard_deviation_;
  std::uint64_t seed_;
  std::mt19937_64 engine_;
  std::normal_distribution<double> normal_;
};

}  // namespace seaforce
