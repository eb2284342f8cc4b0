#include "seaforce/rt/oscillation_detector.hpp"

#include <cmath>

namespace seaforce::rt {

namespace {
int sign_of(double x) noexcept { return x > 0.0 ? 1 : (x < 0.0 ? -1 : 0); }
}  // namespace

void OscillationDetector::reset() noexcept {
  flags_.fill(0);
  head_ = filled_ = saturated_ = reversals_ = last_saturated_sign_ = 0;
  error_sign_ = 0;
  half_cycle_peak_ = previous_peak_ = 0.0;
  half_cycle_length_ = growth_run_ = 0;
}

bool OscillationDetector::update(double torque, double tracking_error) noexcept {
  const bool bang_bang = update_bang_bang(torque);
  const bool growth = update_growth(tracking_error);
  return bang_bang || growth;
}

bool OscillationDetector::update_bang_bang(double torque) noexcept {
  const int window =
      limits_.window < 1 ? 1 : (limits_.window > kMaxWindow ? kMaxWindow : limits_.window);
  if (filled_ == window) {
    const std::uint8_t oldest = flags_[static_cast<std::size_t>(head_)];
    if (oldest & kSaturated) --saturated_;
    if (oldest & kReversal) --reversals_;
  } else {
    ++filled_;
  }
  std::uint8_t flags = 0;
  const bool finite = std::isfinite(torque);
  if (finite && std::abs(torque) >= limits_.saturation_level * limits_.torque_limit) {
    flags |= kSaturated;
    ++saturated_;
    const int sign = sign_of(torque);
    if (last_saturated_sign_ != 0 && sign != last_saturated_sign_) {
      flags |= kReversal;
      ++reversals_;
    }
    last_saturated_sign_ = sign;
  }
  flags_[static_cast<std::size_t>(head_)] = flags;
  head_ = head_ + 1 == window ? 0 : head_ + 1;
  return static_cast<double>(saturated_) >= limits_.duty * static_cast<double>(window) &&
         reversals_ >= limits_.reversals;
}

bool OscillationDetector::update_growth(double error) noexcept {
  if (limits_.growth_half_cycles <= 0 || !std::isfinite(error)) return false;
  const double magnitude = std::abs(error);
  // Hysteresis: the sign changes only well past zero, so that noise around a zero crossing does
  // not split one half-cycle into many small ones.
  const double band = 0.5 * limits_.growth_floor;
  const int sign = error > band ? 1 : (error < -band ? -1 : 0);
  if (error_sign_ == 0) {
    if (sign != 0) {
      error_sign_ = sign;
      half_cycle_peak_ = magnitude;
      half_cycle_length_ = 1;
    }
    return false;
  }
  if (sign != 0 && sign != error_sign_) {
    const bool counts =
        half_cycle_peak_ > limits_.growth_floor && half_cycle_length_ <= limits_.window;
    if (!counts) {
      growth_run_ = 0;
      previous_peak_ = 0.0;
    } else {
      growth_run_ = previous_peak_ > 0.0 && half_cycle_peak_ > previous_peak_ ? growth_run_ + 1 : 0;
      previous_peak_ = half_cycle_peak_;
    }
    error_sign_ = sign;
    half_cycle_peak_ = magnitude;
    half_cycle_length_ = 1;
  } else {
    ++half_cycle_length_;
    if (magnitude > half_cycle_peak_) half_cycle_peak_ = magnitude;
    if (half_cycle_length_ > limits_.window) {
      growth_run_ = 0;
      previous_peak_ = 0.0;
    }
  }
  return growth_run_ >= limits_.growth_half_cycles;
}

}  // namespace seaforce::rt
