#include "seaforce/sim/pulse_timing_velocity_estimator.hpp"

#include "seaforce/core/numeric.hpp"
#include "seaforce/core/validation.hpp"

namespace seaforce {

PulseTimingVelocityEstimator::PulseTimingVelocityEstimator(const EncoderQuantizer& quantizer,
                                                           double timer_resolution,
                                                           double timeout)
    : quantizer_(quantizer),
      tick_(timer_resolution),
      inverse_tick_(timer_resolution > 0.0 ? 1.0 / timer_resolution : 0.0),
      timeout_(timeout) {
  Validator("sensors")
      .positive("pulse_timer_resolution", timer_resolution, 1.0e-3, "s")
      .positive("pulse_timeout", timeout, 10.0, "s")
      .throw_if_invalid();
  reset(0.0, 0.0);
}

void PulseTimingVelocityEstimator::reset(double t, double angle) noexcept {
  count_ = quantizer_.counts(angle);
  previous_time_ = t;
  previous_angle_ = angle;
  direction_ = 0;
  edge_seen_ = false;
  edge_in_window_ = false;
  last_ticks_ = reference_ticks_ = reference_count_ = 0;
  edges_[0] = edges_[1] = {count_, t, angle, t, angle};
  last_untimed_ = false;
  velocity_ = 0.0;
}

double PulseTimingVelocityEstimator::last_edge_time() const noexcept {
  if (!edge_seen_) return kNaN;
  return static_cast<double>(last_untimed_ ? untimed_last_ticks() : last_ticks_) * tick_;
}

// The timer counts ticks; an edge between two ticks reads the earlier one.
std::int64_t PulseTimingVelocityEstimator::crossing_ticks(double boundary, double t0,
                                                          double angle0, double t1,
                                                          double angle1) const noexcept {
  const double span = angle1 - angle0;
  double fraction = span != 0.0 ? (boundary - angle0) / span : 1.0;
  fraction = fraction < 0.0 ? 0.0 : (fraction > 1.0 ? 1.0 : fraction);
  const double ticks = (t0 + fraction * (t1 - t0)) * inverse_tick_;
  std::int64_t n = static_cast<std::int64_t>(ticks);
  if (static_cast<double>(n) > ticks) --n;
  return n;
}

// Within one sub-step the interpolated angle is monotone, so the reversal is the sub-step's
// first edge and the window's last edge is the sub-step's last one (timed in sample()).
void PulseTimingVelocityEstimator::start_direction(int direction, double t,
                                                   double angle) noexcept {
  // Count c spans [c r, (c + 1) r): going up from c crosses (c + 1) r, going down crosses c r.
  const double first_boundary = quantizer_.angle(direction > 0 ? count_ + 1 : count_);
  reference_ticks_ = crossing_ticks(first_boundary, previous_time_, previous_angle_, t, angle);
  reference_count_ = count_ + direction;
  direction_ = direction;
  edge_seen_ = true;
}

// The last boundary crossed: n r going up to count n, (n + 1) r going down to it.
std::int64_t PulseTimingVelocityEstimator::untimed_last_ticks() const noexcept {
  const EdgeStep& e = edges_[1];
  const double boundary = quantizer_.angle(e.angle1 > e.angle0 ? e.count : e.count + 1);
  return crossing_ticks(boundary, e.t0, e.angle0, e.t1, e.angle1);
}

void PulseTimingVelocityEstimator::time_last_edge() noexcept {
  last_ticks_ = untimed_last_ticks();
  last_untimed_ = false;
}

double PulseTimingVelocityEstimator::sample(double t) noexcept {
  if (last_untimed_) time_last_edge();
  if (edge_in_window_) {
    edge_in_window_ = false;
    const std::int64_t last_count = edges_[1].count;
    const std::int64_t edges = last_count - reference_count_;
    if (edges != 0) {
      // Two edges inside one tick read as one tick apart: the timer's best bound.
      const std::int64_t ticks = last_ticks_ - reference_ticks_;
      velocity_ = static_cast<double>(edges) * quantizer_.resolution() /
                  (static_cast<double>(ticks > 1 ? ticks : 1) * tick_);
    } else {
      velocity_ = 0.0;
    }
    reference_ticks_ = last_ticks_;
    reference_count_ = last_count;
  } else if (edge_seen_) {
    const double since = t - static_cast<double>(last_ticks_) * tick_;
    if (since >= timeout_) {
      velocity_ = 0.0;
    } else if (since > 0.0) {
      const double bound = quantizer_.resolution() / since;
      if (velocity_ > bound) velocity_ = bound;
      if (velocity_ < -bound) velocity_ = -bound;
    }
  }
  return velocity_;
}

}  // namespace seaforce
