#pragma once
/// White Gaussian noise on the encoder readings, std sensors.angle_noise, from its own seeded
/// stream (stream_seed(sim.seed, kAngleNoise)) of portable normals (core/portable_random.hpp):
/// the same seed gives the same draws with any C++ standard library.

#include <cstdint>

#include "seaforce/core/portable_random.hpp"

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
    return standard_deviation_ * normal_.normal();
  }
  [[nodiscard]] double standard_deviation() const noexcept { return standard_deviation_; }

 private:
  double standard_deviation_;
  std::uint64_t seed_;
  NormalStream normal_;
};

}  // namespace seaforce
