#pragma once
/// An incremental encoder (E1, E2 of Fig. 3): the angle is floored to whole counts of one
/// resolution step, 0.018 deg on the prototype (Section 5).
///
///   n = floor(theta / r),   theta_measured = n r
///
/// Counts are int64, like a hardware counter read in software; angles beyond +-4e18 counts and
/// non-finite angles saturate instead of overflowing. A resolution of 0 disables quantisation.

#include <cmath>
#include <cstdint>

#include "seaforce/core/numeric.hpp"

namespace seaforce {

class EncoderQuantizer {
 public:
  /// resolution_deg in [0, 10] deg (ConfigError naming sensors.encoder_resolution_deg).
  explicit EncoderQuantizer(double resolution_deg);

  [[nodiscard]] bool enabled() const noexcept { return resolution_ > 0.0; }
  /// One count [rad]; 0 when disabled.
  [[nodiscard]] double resolution() const noexcept { return resolution_; }

  /// floor(theta / r) [counts]; 0 when disabled.
  [[nodiscard]] std::int64_t counts(double angle) const noexcept {
    constexpr double kLimit = 4.0e18;
    // Disabled: inverse_resolution_ = 0 gives q = 0 (NaN for a non-finite angle, caught below).
    const double q = angle * inverse_resolution_;
    if (!(std::fabs(q) < kLimit)) {
      if (q > 0.0) return static_cast<std::int64_t>(kLimit);
      if (q < 0.0) return -static_cast<std::int64_t>(kLimit);
      return 0;  // NaN
    }
    // Truncation rounds towards zero; step down for negative non-integers (a floor without a
    // libm call on the sub-step path).
    std::int64_t n = static_cast<std::int64_t>(q);
    if (static_cast<double>(n) > q) --n;
    return n;
  }
  /// The angle of a count [rad].
  [[nodiscard]] double angle(std::int64_t counts) const noexcept {
    return static_cast<double>(counts) * resolution_;
  }
  /// What the encoder reads for a true angle [rad]; the angle itself when disabled.
  [[nodiscard]] double quantize(double angle) const noexcept {
    return enabled() ? this->angle(counts(angle)) : angle;
  }

 private:
  double resolution_;
  double inverse_resolution_;
};

}  // namespace seaforce
