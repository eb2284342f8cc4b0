#pragma once
/// Velocity from the sampled (quantised) angle: a backward difference through a first-order
/// low-pass at velocity_cutoff f_c.
///
///   v_k = (theta_k - theta_(k-1)) / T,   y_k = a y_(k-1) + (1 - a) v_k,   a = exp(-2 pi f_c T)
///
/// v_k is the mean velocity over (t_(k-1), t_k]; the filter is the exact discretisation of
/// 1 / (1 + s / (2 pi f_c)) for an input held over that interval, so it adds no sample of delay
/// and is stable for any f_c. Quantisation makes v_k jump by multiples of r / T at slow speeds,
/// the high-spectrum uncertainty Section 4.1 warns about.

namespace seaforce {

class FiniteDifferenceVelocityEstimator {
 public:
  /// cutoff [Hz] > 0, period T [s] > 0 (ConfigError naming sensors.velocity_cutoff).
  FiniteDifferenceVelocityEstimator(double cutoff, double period);

  /// At rest at `angle`.
  void reset(double angle) noexcept {
    previous_angle_ = angle;
    velocity_ = 0.0;
  }
  /// One control sample with the measured angle [rad]; returns the velocity estimate [rad/s].
  double update(double measured_angle) noexcept {
    const double raw = (measured_angle - previous_angle_) * inverse_period_;
    previous_angle_ = measured_angle;
    velocity_ = pole_ * velocity_ + (1.0 - pole_) * raw;
    return velocity_;
  }
  [[nodiscard]] double velocity() const noexcept { return velocity_; }
  /// a [-].
  [[nodiscard]] double pole() const noexcept { return pole_; }

 private:
  double inverse_period_;
  double pole_;
  double previous_angle_ = 0.0;
  double velocity_ = 0.0;
};

}  // namespace seaforce
