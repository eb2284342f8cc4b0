#include "seaforce/rt/limit_cycle_detector.hpp"

#include <cmath>

#include "seaforce/core/numeric.hpp"

namespace seaforce::rt {

void LimitCycleDetector::configure(const LimitCycleLimits& limits, double period) noexcept {
  limits_ = limits;
  // Bilinear transform with the corner pre-warped, Q = 1/sqrt(2) (Butterworth).
  const double k = std::tan(kPi * limits.frequency * period);
  const double q = 1.0 / std::sqrt(2.0);
  const double norm = 1.0 / (1.0 + k / q + k * k);
  b0_ = norm;
  b1_ = -2.0 * norm;
  b2_ = norm;
  a1_ = 2.0 * (k * k - 1.0) * norm;
  a2_ = (1.0 - k / q + k * k) * norm;
  smoothing_ = 1.0 - std::exp(-period / limits.time_constant);
  threshold_power_ = limits.rms * limits.rms;
  reset();
}

void LimitCycleDetector::reset() noexcept {
  x1_ = x2_ = y1_ = y2_ = 0.0;
  primed_ = false;
  power_ = 0.0;
}

bool LimitCycleDetector::update(double torque) noexcept {
  if (!std::isfinite(torque)) return power_ > threshold_power_;
  if (!primed_) {
    // Start from rest at the first command, so that its level is not taken for a step.
    x1_ = x2_ = torque;
    primed_ = true;
  }
  const double y = b0_ * torque + b1_ * x1_ + b2_ * x2_ - a1_ * y1_ - a2_ * y2_;
  x2_ = x1_;
  x1_ = torque;
  y2_ = y1_;
  y1_ = y;
  power_ += smoothing_ * (y * y - power_);
  return power_ > threshold_power_;
}

double LimitCycleDetector::rms() const noexcept { return std::sqrt(power_); }

}  // namespace seaforce::rt
