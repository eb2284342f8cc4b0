#pragma once
/// A second-order low-pass, discretised exactly for an input held over each sample interval:
///
///   y'' + 2 zeta wn y' + wn^2 y = wn^2 u,   x = [y, y'],   x_k = Phi x_(k-1) + Gamma u_k
///
/// u_k is the input held over (t_(k-1), t_k], so a finite difference over that interval enters
/// without an extra sample of delay. Used by the link acceleration estimator (critically damped)
/// and by the human's band-limited voluntary torque (Butterworth, zeta = 1/sqrt 2).
///
///   SecondOrderLowPass f(hz_to_rad_per_s(60.0), 1.0, 1.0 / 3000.0);  // throws ConfigError
///   double y = f.update(u);                                          // real-time safe

#include <array>
#include <string>

namespace seaforce {

class SecondOrderLowPass {
 public:
  /// natural_frequency wn [rad/s] > 0, damping_ratio zeta > 0, dt [s] > 0; `field` names the
  /// configuration entry in error messages.
  SecondOrderLowPass(double natural_frequency, double damping_ratio, double dt,
                     const std::string& field = "low_pass");

  /// Steady state at y = value (y' = 0).
  void reset(double value = 0.0) noexcept {
    y_ = value;
    y_dot_ = 0.0;
  }
  void set_state(double y, double y_dot) noexcept {
    y_ = y;
    y_dot_ = y_dot;
  }
  /// One sample: u held over the last interval; returns y at the new sample.
  double update(double u) noexcept {
    const double y = phi_[0][0] * y_ + phi_[0][1] * y_dot_ + gamma_[0] * u;
    y_dot_ = phi_[1][0] * y_ + phi_[1][1] * y_dot_ + gamma_[1] * u;
    y_ = y;
    return y;
  }
  [[nodiscard]] double output() const noexcept { return y_; }
  [[nodiscard]] double output_rate() const noexcept { return y_dot_; }

  /// Stationary covariance of [y, y'] for a white, unit-variance input held per sample (the
  /// solution P of P = Phi P Phi' + Gamma Gamma'), row-major [P00, P01, P11].
  [[nodiscard]] std::array<double, 3> stationary_covariance() const noexcept;

 private:
  double phi_[2][2] = {};
  double gamma_[2] = {};
  double y_ = 0.0;
  double y_dot_ = 0.0;
};

}  // namespace seaforce
