#pragma once
/// The human acceleration estimate of Section 4.1, theta_h''-hat: a finite difference of the
/// link velocity estimate through a critically damped second-order low-pass at
/// acceleration_cutoff (the prototype measures no acceleration, ERRATA 11).
///
///   a_k = (omega_k - omega_(k-1)) / T,   alpha = wc^2 / (s + wc)^2 a,   wc = 2 pi f_a
///
/// Critical damping gives a monotone step response: the filter never overshoots an impact.

#include "seaforce/model/second_order_low_pass.hpp"

namespace seaforce {

class LinkAccelerationEstimator {
 public:
  /// cutoff [Hz] > 0, period T [s] > 0 (ConfigError naming sensors.acceleration_cutoff).
  LinkAccelerationEstimator(double cutoff, double period);

  /// At rest with velocity estimate `velocity`.
  void reset(double velocity = 0.0) noexcept {
    previous_velocity_ = velocity;
    filter_.reset(0.0);
  }
  /// One control sample with the link velocity estimate [rad/s]; returns [rad/s^2].
  double update(double velocity) noexcept {
    const double raw = (velocity - previous_velocity_) * inverse_period_;
    previous_velocity_ = velocity;
    return filter_.update(raw);
  }
  [[nodiscard]] double acceleration() const noexcept { return filter_.output(); }

 private:
  double inverse_period_;
  double previous_velocity_ = 0.0;
  SecondOrderLowPass filter_;
};

}  // namespace seaforce
