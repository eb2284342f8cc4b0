#include "seaforce/control/resonator.hpp"

#include <algorithm>
#include <cmath>

#include "seaforce/control/law_fields.hpp"
#include "seaforce/core/numeric.hpp"
#include "seaforce/core/validation.hpp"

namespace seaforce {

void Resonator::configure(double frequency, double damping, double dt, const std::string& prefix) {
  Validator v(prefix);
  v.positive("dt", dt, law_fields::kControlPeriod.range.hi, "s");
  if (v.ok()) {
    // Below 0.45 of the sampling rate tan() in the pre-warp stays well conditioned.
    v.positive("frequency", frequency, std::min(law_fields::kMaxFrequency, 0.45 / dt), "Hz");
  }
  v.positive("damping", damping, 10.0);
  v.throw_if_invalid();

  omega_r_ = hz_to_rad_per_s(frequency);
  damping_ = damping;
  dt_ = dt;
  // Tustin pre-warped at omega_r: s = K (z - 1)/(z + 1) with K = omega_r / tan(omega_r dt / 2).
  const double k = omega_r_ / std::tan(0.5 * omega_r_ * dt);
  const double wr2 = omega_r_ * omega_r_;
  const double a0 = k * k + 2.0 * damping * omega_r_ * k + wr2;
  c_.b0 = wr2 / a0;
  c_.b1 = 2.0 * wr2 / a0;
  c_.b2 = wr2 / a0;
  c_.a1 = 2.0 * (wr2 - k * k) / a0;
  c_.a2 = (k * k - 2.0 * damping * omega_r_ * k + wr2) / a0;
}

std::complex<double> Resonator::frequency_response(double omega) const noexcept {
  const std::complex<double> z_inv = std::polar(1.0, -omega * dt_);
  const std::complex<double> numerator = c_.b0 + z_inv * (c_.b1 + z_inv * c_.b2);
  const std::complex<double> denominator = 1.0 + z_inv * (c_.a1 + z_inv * c_.a2);
  return numerator / denominator;
}

std::complex<double> Resonator::continuous_response(double omega) const noexcept {
  const std::complex<double> s(0.0, omega);
  const double wr2 = omega_r_ * omega_r_;
  return wr2 / (s * s + 2.0 * damping_ * omega_r_ * s + wr2);
}

}  // namespace seaforce
