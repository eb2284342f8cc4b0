#pragma once
/// Velocity from encoder pulse inter-periods, as on the prototype (Section 5, ERRATA 11): every
/// count edge is time-stamped by a timer of resolution tick, and at each control sample
///
///   v = (n_last - n_ref) r / (t_last - t_ref)
///
/// where (t_last, n_last) is the last edge of this window and (t_ref, n_ref) the last edge of
/// the previous one, so at high speed the several inter-periods of a window are averaged and at
/// low speed a single inter-period is used. Rules:
///  - No edge in the window: |v| decays as r / (t - t_last) and never grows; after
///    pulse_timeout without an edge v = 0.
///  - Direction reversal: the first edge in the new direction becomes the reference, and v = 0
///    until a second edge in that direction gives an inter-period (the velocity passes through
///    zero at a reversal; the inter-period across it would span no angle).
///  - The first edge after reset is a reference too (no inter-period is known yet).
/// The simulator feeds the true angle at every plant sub-step; an edge's time is found by linear
/// interpolation of the angle within the sub-step, then floored to the timer tick. Only the edges
/// that matter are timed: a reversal's first edge at once, the window's last edge lazily at the
/// sample (the sub-step that produced it is kept), so a fast shaft costs no division per
/// sub-step.
///
///   PulseTimingVelocityEstimator v(quantizer, 1e-7, 0.02);
///   v.reset(0.0, theta0);
///   v.feed(t_i, theta_i);            // every sub-step, real-time safe
///   double omega = v.sample(t_k);    // every control sample, after feeding theta(t_k)

#include <cstdint>

#include "seaforce/sim/encoder_quantizer.hpp"

namespace seaforce {

class PulseTimingVelocityEstimator {
 public:
  /// timer_resolution tick [s] in (0, 1e-3], timeout [s] in (0, 10] (ConfigError naming
  /// sensors.pulse_timer_resolution / sensors.pulse_timeout).
  PulseTimingVelocityEstimator(const EncoderQuantizer& quantizer, double timer_resolution,
                               double timeout);

  /// At rest at `angle` at time t: no edge seen yet, v = 0.
  void reset(double t, double angle) noexcept;

  /// The true angle at time t (non-decreasing t).
  void feed(double t, double angle) noexcept {
    const std::int64_t n = quantizer_.counts(angle);
    const bool changed = n != count_;
    const int direction = n > count_ ? 1 : -1;
    // Rare (a reversal or the first edge), so the branch is well predicted.
    if (changed && direction != direction_) start_direction(direction, t, angle);
    // Whether a sub-step crosses an edge is a coin toss at speed: the bookkeeping is a store to
    // slot `changed` (slot 0 is scratch) instead of a branch that would be mispredicted.
    edges_[changed] = {n, previous_time_, previous_angle_, t, angle};
    last_untimed_ = last_untimed_ | changed;
    edge_in_window_ = edge_in_window_ | changed;
    count_ = n;
    previous_time_ = t;
    previous_angle_ = angle;
  }

  /// The estimate at control sample time t [rad/s].
  double sample(double t) noexcept;

  [[nodiscard]] double velocity() const noexcept { return velocity_; }
  /// The current count [counts].
  [[nodiscard]] std::int64_t counts() const noexcept { return count_; }
  /// Time stamp of the last edge [s] (NaN before the first edge).
  [[nodiscard]] double last_edge_time() const noexcept;

 private:
  /// The first edge in a new direction (or ever) becomes the reference.
  void start_direction(int direction, double t, double angle) noexcept;
  /// Time stamp [ticks] of the crossing of `boundary` between (t0, angle0) and (t1, angle1).
  [[nodiscard]] std::int64_t crossing_ticks(double boundary, double t0, double angle0, double t1,
                                            double angle1) const noexcept;
  /// Times the window's last edge from the stored sub-step.
  void time_last_edge() noexcept;
  [[nodiscard]] std::int64_t untimed_last_ticks() const noexcept;

  EncoderQuantizer quantizer_;
  double tick_;
  double inverse_tick_;
  double timeout_;

  std::int64_t count_ = 0;
  double previous_time_ = 0.0;
  double previous_angle_ = 0.0;

  int direction_ = 0;  // of the last edge: +1, -1, 0 before the first
  bool edge_seen_ = false;
  bool edge_in_window_ = false;
  /// The sub-step of an edge: count n reached between (t0, angle0) and (t1, angle1).
  struct EdgeStep {
    std::int64_t count;
    double t0, angle0, t1, angle1;
  };
  EdgeStep edges_[2] = {};  // [1]: the last edge's sub-step; [0]: scratch
  bool last_untimed_ = false;  // edges_[1] not yet turned into last_ticks_
  std::int64_t last_ticks_ = 0;
  std::int64_t reference_ticks_ = 0;
  std::int64_t reference_count_ = 0;
  double velocity_ = 0.0;
};

}  // namespace seaforce
