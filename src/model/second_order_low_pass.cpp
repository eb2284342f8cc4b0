#include "seaforce/model/second_order_low_pass.hpp"

#include <Eigen/Core>
#include <unsupported/Eigen/MatrixFunctions>

#include "seaforce/core/validation.hpp"

namespace seaforce {

SecondOrderLowPass::SecondOrderLowPass(double natural_frequency, double damping_ratio, double dt,
                                       const std::string& field) {
  Validator v(field);
  v.positive("natural_frequency", natural_frequency, 1.0e7, "rad/s")
      .positive("damping_ratio", damping_ratio, 100.0)
      .positive("dt", dt, 10.0, "s")
      .throw_if_invalid();
  const double wn = natural_frequency;
  Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
  m(0, 1) = 1.0;
  m(1, 0) = -wn * wn;
  m(1, 1) = -2.0 * damping_ratio * wn;
  m(1, 2) = wn * wn;
  const Eigen::Matrix3d e = (m * dt).exp();
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) phi_[i][j] = e(i, j);
    gamma_[i] = e(i, 2);
  }
}

// Doubling: P = sum_k Phi^k Q Phi'^k is summed over 2^n terms after n iterations, so 60 of them
// reach any horizon a stable filter needs.
std::array<double, 3> SecondOrderLowPass::stationary_covariance() const noexcept {
  Eigen::Matrix2d a;
  a << phi_[0][0], phi_[0][1], phi_[1][0], phi_[1][1];
  const Eigen::Vector2d g(gamma_[0], gamma_[1]);
  Eigen::Matrix2d p = g * g.transpose();
  for (int i = 0; i < 60; ++i) {
    const Eigen::Matrix2d next = p + a * p * a.transpose();
    a = a * a;
    const bool converged = (next - p).norm() <= 1e-16 * next.norm();
    p = next;
    if (converged) break;
  }
  return {p(0, 0), p(0, 1), p(1, 1)};
}

}  // namespace seaforce
