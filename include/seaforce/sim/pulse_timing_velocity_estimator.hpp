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
/// interpolation of the angle within the sub-step, then floored to the timer tick. feed() only
/// stores the sample; the samples are turned into edges in a batch (at sample(), or when the
/// 16-entry buffer is full). When no sample moves against the direction of the last edge (the
/// usual case) there is no reversal among them, and only the counts from the end back to the
/// last change are computed; otherwise the count of every sub-step is computed independently
/// and the last edge is picked with a select rather than a branch (at speed, whether a sub-step
/// crosses an edge is a coin toss for the branch predictor). Only the edges that matter are
/// timed: the first edge in a new direction, and the window's last edge.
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

  /// The true angle at time t (non-decreasing t). Stores it: no other work on the sub-step path.
  void feed(double t, double angle) noexcept {
    times_[pending_] = t;
    angles_[pending_] = angle;
    if (++pending_ == kBuffer) process_pending();
  }

  /// The estimate at control sample time t [rad/s].
  double sample(double t) noexcept;

  [[nodiscard]] double velocity() const noexcept { return velocity_; }
  /// The count of the last angle fed [counts].
  [[nodiscard]] std::int64_t counts() const noexcept {
    return quantizer_.counts(angles_[pending_ - 1]);
  }
  /// Time stamp of the last edge [s] (NaN before the first edge).
  [[nodiscard]] double last_edge_time() const noexcept;

 private:
  /// Samples held before processing; entry 0 is the last processed sample.
  static constexpr int kBuffer = 17;

  /// Turns the stored samples into edges.
  void process_pending() noexcept;
  /// What the stored samples 1..end hold: the entry ending the sub-step of the last edge (0:
  /// none) and the count it reaches, and the count of entry end.
  struct PendingEdges {
    int last;
    std::int64_t last_count;
    std::int64_t end_count;
  };
  /// True when no sample moves against direction_ (which must be +1 or -1).
  [[nodiscard]] bool moves_along_direction(int end) const noexcept;
  /// The edges of samples that move along direction_: no reversal among them.
  [[nodiscard]] PendingEdges monotone_edges(int end) const noexcept;
  /// The edges sample by sample, starting a direction at each reversal.
  PendingEdges each_edge(int end) noexcept;
  /// The first edge in a new direction (or ever) becomes the reference: count `from` left
  /// between (t0, angle0) and (t1, angle1).
  void start_direction(std::int64_t from, int direction, double t0, double angle0, double t1,
                       double angle1) noexcept;
  /// Time stamp [ticks] of the crossing of `boundary` between (t0, angle0) and (t1, angle1).
  [[nodiscard]] std::int64_t crossing_ticks(double boundary, double t0, double angle0, double t1,
                                            double angle1) const noexcept;
  /// Times the window's last edge from its stored sub-step.
  void time_last_edge() noexcept;

  EncoderQuantizer quantizer_;
  double tick_;
  double inverse_tick_;
  double timeout_;

  double times_[kBuffer] = {};
  double angles_[kBuffer] = {};
  int pending_ = 1;
  std::int64_t count_ = 0;  // of times_[0], angles_[0]

  int direction_ = 0;  // of the last edge: +1, -1, 0 before the first
  bool edge_seen_ = false;
  bool edge_in_window_ = false;
  /// The sub-step of the window's last edge: count reached between (t0, angle0), (t1, angle1).
  struct EdgeStep {
    std::int64_t count;
    double t0, angle0, t1, angle1;
  };
  EdgeStep last_edge_{};
  bool last_untimed_ = false;  // last_edge_ not yet turned into last_ticks_
  std::int64_t last_ticks_ = 0;
  std::int64_t reference_ticks_ = 0;
  std::int64_t reference_count_ = 0;
  double velocity_ = 0.0;
};

}  // namespace seaforce
