#include "seaforce/sim/pulse_timing_velocity_estimator.hpp"

#include "seaforce/core/numeric.hpp"
#include "seaforce/core/validation.hpp"

namespace seaforce {

PulseTimingVelocityEstimator::PulseTimingVelocityEstimator(const EncoderQuantizer& quantizer,
                                                           double timer_resolution, double timeout)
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
  times_[0] = t;
  angles_[0] = angle;
  pending_ = 1;
  count_ = quantizer_.counts(angle);
  direction_ = 0;
  edge_seen_ = false;
  edge_in_window_ = false;
  last_edge_ = {count_, t, angle, t, angle};
  last_untimed_ = false;
  last_ticks_ = reference_ticks_ = reference_count_ = 0;
  velocity_ = 0.0;
}

// The timer counts ticks; an edge between two ticks reads the earlier one.
std::int64_t PulseTimingVelocityEstimator::crossing_ticks(double boundary, double t0, double angle0,
                                                          double t1, double angle1) const noexcept {
  const double span = angle1 - angle0;
  double fraction = span != 0.0 ? (boundary - angle0) / span : 1.0;
  fraction = fraction < 0.0 ? 0.0 : (fraction > 1.0 ? 1.0 : fraction);
  const double ticks = (t0 + fraction * (t1 - t0)) * inverse_tick_;
  std::int64_t n = static_cast<std::int64_t>(ticks);
  if (static_cast<double>(n) > ticks) --n;
  return n;
}

// Within one sub-step the interpolated angle is monotone, so a reversal is the first edge of its
// sub-step and the window's last edge is the last one of its sub-step.
void PulseTimingVelocityEstimator::start_direction(std::int64_t from, int direction, double t0,
                                                   double angle0, double t1,
                                                   double angle1) noexcept {
  // Going up from count c crosses into c + 1 at its lower edge; going down leaves c at its own.
  const double first_boundary = quantizer_.lower_edge(direction > 0 ? from + 1 : from);
  reference_ticks_ = crossing_ticks(first_boundary, t0, angle0, t1, angle1);
  reference_count_ = from + direction;
  direction_ = direction;
  edge_seen_ = true;
}

void PulseTimingVelocityEstimator::process_pending() noexcept {
  const int end = pending_ - 1;
  const PendingEdges edges =
      direction_ != 0 && moves_along_direction(end) ? monotone_edges(end) : each_edge(end);
  if (edges.last > 0) {
    const int last = edges.last;
    last_edge_ = {edges.last_count, times_[last - 1], angles_[last - 1], times_[last],
                  angles_[last]};
    last_untimed_ = true;
    edge_in_window_ = true;
  }
  count_ = edges.end_count;
  times_[0] = times_[end];
  angles_[0] = angles_[end];
  pending_ = 1;
}

// Counts are a monotone function of the angle (a product with the positive 1/r, a floor, a
// saturation), so samples that never move against direction_ give counts that never do either:
// no reversal can be among them. A NaN fails every comparison and takes the general path.
bool PulseTimingVelocityEstimator::moves_along_direction(int end) const noexcept {
  bool along = true;
  if (direction_ > 0) {
    for (int i = 1; i <= end; ++i) along &= angles_[i] >= angles_[i - 1];
  } else {
    for (int i = 1; i <= end; ++i) along &= angles_[i] <= angles_[i - 1];
  }
  return along;
}

// Monotone counts: equal counts at both ends mean no edge at all, and otherwise the last edge is
// the last change, found from the end; at speed that is the last sub-step, so two counts are
// computed instead of one per sample.
PulseTimingVelocityEstimator::PendingEdges PulseTimingVelocityEstimator::monotone_edges(
    int end) const noexcept {
  PendingEdges out{0, 0, end > 0 ? quantizer_.counts(angles_[end]) : count_};
  if (out.end_count == count_) return out;
  std::int64_t after = out.end_count;
  for (int i = end; i > 0; --i) {
    const std::int64_t before = i > 1 ? quantizer_.counts(angles_[i - 1]) : count_;
    if (before != after) {
      out.last = i;
      out.last_count = after;
      return out;
    }
    after = before;
  }
  return out;  // not reached: the end counts differ
}

PulseTimingVelocityEstimator::PendingEdges PulseTimingVelocityEstimator::each_edge(
    int end) noexcept {
  std::int64_t counts[kBuffer];
  counts[0] = count_;
  int last = 0;  // the entry that ends the last sub-step with an edge; 0: none
  for (int i = 1; i <= end; ++i) {
    const std::int64_t n = quantizer_.counts(angles_[i]);
    counts[i] = n;
    const std::int64_t previous = counts[i - 1];
    // The sign of the count's change (0: no edge). An edge against direction_ (a reversal, or
    // the first edge) is the one case with direction (direction - direction_) != 0, tested as
    // one product so that the compiler does not branch on "was there an edge" (at speed a coin
    // toss for the branch predictor); only the rare reversal branches.
    const int direction = static_cast<int>(n > previous) - static_cast<int>(n < previous);
    if (direction * (direction - direction_) != 0) {
      start_direction(previous, direction, times_[i - 1], angles_[i - 1], times_[i], angles_[i]);
    }
    last = direction != 0 ? i : last;
  }
  return {last, counts[last], counts[end]};
}

void PulseTimingVelocityEstimator::time_last_edge() noexcept {
  // The last boundary crossed: count n's lower edge going up to n, n + 1's going down to it.
  const EdgeStep& e = last_edge_;
  const double boundary = quantizer_.lower_edge(e.angle1 > e.angle0 ? e.count : e.count + 1);
  last_ticks_ = crossing_ticks(boundary, e.t0, e.angle0, e.t1, e.angle1);
  last_untimed_ = false;
}

double PulseTimingVelocityEstimator::last_edge_time() const noexcept {
  if (!edge_seen_) return kNaN;
  PulseTimingVelocityEstimator copy = *this;  // processing is state-changing; keep this const
  copy.process_pending();
  if (copy.last_untimed_) copy.time_last_edge();
  return static_cast<double>(copy.last_ticks_) * tick_;
}

double PulseTimingVelocityEstimator::sample(double t) noexcept {
  process_pending();
  if (last_untimed_) time_last_edge();
  if (edge_in_window_) {
    edge_in_window_ = false;
    const std::int64_t last_count = last_edge_.count;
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
