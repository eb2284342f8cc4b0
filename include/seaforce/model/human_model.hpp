#pragma once
/// The human holding the link (human_parameters.hpp): a scheduled impedance plus voluntary
/// torque, tremor and a delayed stretch reflex, turned into one LinkLoad per plant sub-step.
///
///   s(t)     = 0 while held, 1 released; hold_release ramps 0 -> 1 over release_duration from
///              release_time as s = (1 - cos(pi (t - t_r) / T_r)) / 2 (a step when T_r = 0)
///   K, B, J  = held + s (released - held)
///   T        = tau_voluntary(t) + tau_tremor(t) + (1 - s) [K_r (theta_h(t-d) - r) + B_r
///   theta_h'(t-d)]
///
/// Voluntary torque: a sine, or Gaussian white noise held per sub-step through a Butterworth
/// low-pass at voluntary_frequency, scaled to an RMS of voluntary_amplitude and started in its
/// stationary distribution. Tremor: tremor_amplitude sin(2 pi f t + phi(t)), phi' = 2 pi df,
/// where the frequency deviation df is an Ornstein-Uhlenbeck process (std 0.4 Hz, correlation
/// time 0.5 s): the phase wanders smoothly (a spectral line about 1 Hz wide) while the
/// amplitude stays exactly tremor_amplitude; the initial phase is random. (A random-walk phase
/// would be rough: at 12 kHz its per-step jitter exceeds the 10 Hz phase advance.) The
/// reflex reads a ring buffer of past link angles and velocities, sized at construction for
/// d = round(reflex_delay / h) sub-steps (at most 0.2 s).
///
///   HumanModel human(parameters, h, seed);   // validates, allocates the reflex buffer
///   human.reset(initial_state);
///   LinkLoad l = human.load(t, state);        // once per sub-step, in time order; real-time safe

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "seaforce/core/numeric.hpp"
#include "seaforce/core/portable_random.hpp"
#include "seaforce/model/human_parameters.hpp"
#include "seaforce/model/link_load.hpp"
#include "seaforce/model/plant_engine.hpp"
#include "seaforce/model/sea_state.hpp"
#include "seaforce/model/second_order_low_pass.hpp"

namespace seaforce {

class HumanModel final : public LinkLoadSource {
 public:
  /// Standard deviation of the tremor's instantaneous frequency [Hz].
  static constexpr double kTremorFrequencySpread = 0.4;
  /// Correlation time of the tremor's frequency deviation [s].
  static constexpr double kTremorCorrelationTime = 0.5;

  struct Impedance {
    double stiffness;  ///< K [Nm/rad]
    double damping;    ///< B [Nm s/rad]
    double inertia;    ///< J [kg m^2]
  };

  /// substep h [s] is the plant sub-step at which load() will be called; seed is sim.seed.
  HumanModel(const HumanParameters& parameters, double substep, std::uint64_t seed);

  /// Back to t = 0: reflex history filled with the initial state, random streams re-seeded.
  void reset(const SeaState& initial) noexcept;

  /// The load for the sub-step starting at t in state s; records s for the reflex and advances
  /// the random processes by one sub-step.
  LinkLoad load(double t, const SeaState& s) noexcept override {
    if (passive_) return impedance_load(release_fraction(t));
    const LinkLoad out = current_load_with(t, s, record(s));
    advance_random();
    return out;
  }

  /// What load(t, s) would return, without side effects.
  [[nodiscard]] LinkLoad current_load(double t, const SeaState& s) const noexcept {
    return current_load_with(
        t, s, reflex_delay_ == 0 ? History{s.theta_h, s.omega_h} : history_[next_index(write_)]);
  }

  /// s(t) of the schedule: 0 held, 1 released [-].
  [[nodiscard]] double release_fraction(double t) const noexcept {
    switch (p_.schedule) {
      case HumanSchedule::kHeld:
        return 0.0;
      case HumanSchedule::kFree:
        return 1.0;
      case HumanSchedule::kHoldRelease:
        break;
    }
    if (t < p_.release_time) return 0.0;
    const double elapsed = t - p_.release_time;
    if (elapsed >= p_.release_duration) return 1.0;
    return 0.5 * (1.0 - std::cos(kPi * elapsed / p_.release_duration));
  }
  [[nodiscard]] Impedance impedance(double t) const noexcept {
    const double s = release_fraction(t);
    return {blend(s, p_.stiffness, p_.released_stiffness),
            blend(s, p_.damping, p_.released_damping), blend(s, p_.inertia, p_.released_inertia)};
  }
  /// Voluntary torque at t (the random one: its current value) [Nm].
  [[nodiscard]] double voluntary_torque(double t) const noexcept {
    switch (p_.voluntary) {
      case VoluntaryKind::kSine:
        return p_.voluntary_amplitude * std::sin(voluntary_omega_ * t);
      case VoluntaryKind::kRandom:
        return voluntary_gain_ * voluntary_filter_.output();
      case VoluntaryKind::kNone:
        break;
    }
    return 0.0;
  }
  [[nodiscard]] double tremor_torque(double t) const noexcept {
    if (p_.tremor_amplitude == 0.0) return 0.0;
    return p_.tremor_amplitude * std::sin(tremor_omega_ * t + tremor_phase_);
  }

  /// d [sub-steps].
  [[nodiscard]] int reflex_delay_substeps() const noexcept { return reflex_delay_; }
  [[nodiscard]] double substep() const noexcept { return h_; }
  [[nodiscard]] const HumanParameters& parameters() const noexcept { return p_; }

 private:
  struct History {
    double theta_h;
    double omega_h;
  };

  /// The impedance part of the load; held and released are precomputed, only a ramp blends.
  [[nodiscard]] LinkLoad impedance_load(double fraction) const noexcept {
    if (fraction == 0.0) return held_load_;
    if (fraction == 1.0) return released_load_;
    return {blend(fraction, p_.stiffness, p_.released_stiffness),
            blend(fraction, p_.damping, p_.released_damping),
            blend(fraction, p_.inertia, p_.released_inertia), p_.rest_angle, 0.0};
  }
  /// held at s = 0, released at s = 1, both exactly.
  [[nodiscard]] static double blend(double s, double held, double released) noexcept {
    return (1.0 - s) * held + s * released;
  }
  [[nodiscard]] std::size_t next_index(std::size_t i) const noexcept {
    return i + 1 == history_.size() ? 0 : i + 1;
  }
  /// Stores s and returns the sample of d sub-steps ago (s itself when d = 0).
  History record(const SeaState& s) noexcept {
    if (!reflex_enabled_) return {s.theta_h, s.omega_h};
    history_[write_] = {s.theta_h, s.omega_h};
    write_ = next_index(write_);
    return history_[write_];
  }
  [[nodiscard]] LinkLoad current_load_with(double t, const SeaState& s,
                                           const History& delayed) const noexcept {
    (void)s;
    const double fraction = release_fraction(t);
    LinkLoad out = impedance_load(fraction);
    out.torque = voluntary_torque(t) + tremor_torque(t);
    if (reflex_enabled_) {
      out.torque += (1.0 - fraction) * (p_.reflex_stiffness * (delayed.theta_h - p_.rest_angle) +
                                        p_.reflex_damping * delayed.omega_h);
    }
    return out;
  }
  void advance_random() noexcept {
    if (p_.voluntary == VoluntaryKind::kRandom) {
      voluntary_filter_.update(voluntary_noise_.normal());
    }
    if (p_.tremor_amplitude != 0.0) {
      tremor_phase_ += tremor_phase_rate_ * tremor_deviation_;
      tremor_deviation_ =
          tremor_decay_ * tremor_deviation_ + tremor_innovation_ * tremor_noise_.normal();
      // Keep the phase small so that sin() stays exact over hour-long runs.
      if (tremor_phase_ > kPi) tremor_phase_ -= 2.0 * kPi;
      if (tremor_phase_ < -kPi) tremor_phase_ += 2.0 * kPi;
    }
  }

  HumanParameters p_;
  LinkLoad held_load_;      // {K, B, J, r, 0} while held
  LinkLoad released_load_;  // after the release
  double h_;
  std::uint64_t seed_;
  bool reflex_enabled_;
  bool passive_;  // no voluntary torque, tremor or reflex: the load is the impedance alone
  int reflex_delay_ = 0;
  std::vector<History> history_;  // reflex_delay_ + 1 entries
  std::size_t write_ = 0;

  double voluntary_omega_;
  SecondOrderLowPass voluntary_filter_;
  double voluntary_gain_ = 0.0;
  std::array<double, 3> voluntary_covariance_{};
  NormalStream voluntary_noise_;

  double tremor_omega_;
  double tremor_phase_rate_;  // 2 pi h: phase change per sub-step per Hz of deviation
  double tremor_decay_;       // exp(-h / correlation time)
  double tremor_innovation_;  // spread sqrt(1 - decay^2): keeps the deviation stationary
  double tremor_phase_ = 0.0;
  double tremor_deviation_ = 0.0;  // df [Hz]
  NormalStream tremor_noise_;
};

}  // namespace seaforce
