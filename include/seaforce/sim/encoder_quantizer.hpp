#pragma once
/// An incremental encoder (E1, E2 of Fig. 3): the angle is read in whole counts of one
/// resolution step, 0.018 deg on the prototype (Section 5). How a count is read is the
/// encoder's (or its drive's) convention:
///
///   floor:    n = floor(theta / r)         an angle in [n r, (n + 1) r) reads n r
///   nearest:  n = floor(theta / r + 1/2)   an angle in [(n - 1/2) r, (n + 1/2) r) reads n r
///
/// A quadrature counter zeroed on an edge floors; an absolute encoder, or a drive that reports
/// the count nearest the angle, reads the nearest. The two differ by half a count on average,
/// which a model fitted to a log must know (docs/identification.md).
///
/// Counts are int64, like a hardware counter read in software; angles beyond +-4e18 counts and
/// non-finite angles saturate instead of overflowing. A resolution of 0 disables quantisation.

#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <string_view>

#include "seaforce/core/numeric.hpp"

namespace seaforce {

enum class EncoderReading : std::uint8_t {
  kFloor,    ///< [n r, (n + 1) r) reads n r
  kNearest,  ///< [(n - 1/2) r, (n + 1/2) r) reads n r
};
inline constexpr std::array<std::string_view, 2> kEncoderReadingNames = {"floor", "nearest"};
[[nodiscard]] constexpr std::span<const std::string_view> field_choices(EncoderReading) noexcept {
  return kEncoderReadingNames;
}

class EncoderQuantizer {
 public:
  /// resolution_deg in [0, 10] deg (ConfigError naming sensors.encoder_resolution_deg).
  explicit EncoderQuantizer(double resolution_deg, EncoderReading reading = EncoderReading::kFloor);

  [[nodiscard]] bool enabled() const noexcept { return resolution_ > 0.0; }
  /// One count [rad]; 0 when disabled.
  [[nodiscard]] double resolution() const noexcept { return resolution_; }

  /// The count an angle reads [counts]; 0 when disabled.
  [[nodiscard]] std::int64_t counts(double angle) const noexcept {
    constexpr double kLimit = 4.0e18;
    // Disabled: inverse_resolution_ = 0 gives q = 0 (NaN for a non-finite angle, caught below).
    // Reading the nearest count floors a half-count shift; for floor the shift is 0 (exact).
    const double q = angle * inverse_resolution_ + shift_;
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
  /// The angle a count reads [rad].
  [[nodiscard]] double angle(std::int64_t counts) const noexcept {
    return static_cast<double>(counts) * resolution_;
  }
  /// The smallest angle that reads `counts` [rad]: the edge an encoder crosses into the count
  /// going up, and out of it going down (n r for floor, (n - 1/2) r for nearest).
  [[nodiscard]] double lower_edge(std::int64_t counts) const noexcept {
    return (static_cast<double>(counts) - shift_) * resolution_;
  }
  /// The mean of (reading - true angle) over angles spread evenly within a count [rad]:
  /// -r/2 for floor, 0 for nearest.
  [[nodiscard]] double mean_reading_offset() const noexcept { return (shift_ - 0.5) * resolution_; }
  /// What the encoder reads for a true angle [rad]; the angle itself when disabled.
  [[nodiscard]] double quantize(double angle) const noexcept {
    return enabled() ? this->angle(counts(angle)) : angle;
  }

 private:
  double resolution_;
  double inverse_resolution_;
  double shift_;  // [counts]: 0 for floor, 1/2 for nearest
};

}  // namespace seaforce
