#pragma once
/// The human coupled to the link: a time-varying impedance plus active torques.
///
///   tau_human = K(t) (theta_h - rest_angle) + B(t) theta_h' + J(t) theta_h''   (impedance)
///             + tau_voluntary(t) + tau_tremor(t) + tau_reflex(t)                (active)
///
/// The sign convention follows Eq. (8): tau_human opposes the spring torque on the link. The
/// schedule moves K, B, J from the "held" values to the "released" ones at release_time, over
/// release_duration (0 = a step). Default values and their sources are in docs/model.md.

#include <cstdint>
#include <optional>
#include <string>

namespace seaforce {

enum class HumanSchedule : std::uint8_t {
  kHoldRelease,  ///< held until release_time, then released (Figs. 4-9)
  kHeld,         ///< held for the whole run (Table 4, high impedance)
  kFree,         ///< never held (Table 4, low impedance; free wood frame)
};

enum class VoluntaryKind : std::uint8_t {
  kNone,
  kSine,    ///< voluntary_amplitude sin(2 pi voluntary_frequency t)
  kRandom,  ///< band-limited Gaussian noise, RMS voluntary_amplitude, cut-off voluntary_frequency
};

struct HumanParameters {
  HumanSchedule schedule = HumanSchedule::kHoldRelease;
  double stiffness = 10.0;          ///< K while held [Nm/rad]: a co-contracted wrist/hand grip
  double damping = 0.15;            ///< B while held [Nm s/rad]
  double inertia = 0.0015;          ///< J added while held (hand) [kg m^2]
  double released_stiffness = 0.0;  ///< K after release [Nm/rad]
  double released_damping = 0.0;    ///< B after release [Nm s/rad]
  double released_inertia = 0.0;    ///< J after release [kg m^2]
  double release_time = 1.4;        ///< [s], used by kHoldRelease
  double release_duration = 0.0;    ///< smooth transition length [s]; 0 = a step
  double rest_angle = 0.0;          ///< equilibrium of the impedance [rad]

  VoluntaryKind voluntary = VoluntaryKind::kNone;
  double voluntary_amplitude = 0.0;  ///< [Nm]
  double voluntary_frequency = 1.0;  ///< [Hz]: sine frequency or noise cut-off

  double tremor_amplitude = 0.0;   ///< physiological tremor [Nm]
  double tremor_frequency = 10.0;  ///< [Hz], 8-12 Hz for physiological tremor

  /// Delayed stretch reflex while held: tau = reflex_stiffness (theta(t-d) - rest) +
  /// reflex_damping theta'(t-d); d = reflex_delay. Zero gains disable it.
  double reflex_stiffness = 0.0;  ///< [Nm/rad]
  double reflex_damping = 0.0;    ///< [Nm s/rad]
  double reflex_delay = 0.04;     ///< [s], spinal stretch reflex latency

  [[nodiscard]] std::optional<std::string> validate(const std::string& prefix = "human") const;
};

/// A unilateral spring-damper: pushes the link back when theta_h passes position in direction
/// side (+1: theta_h > position, -1: theta_h < position). It never pulls.
struct ContactParameters {
  bool enabled = false;
  double position = 0.3;    ///< [rad]
  double side = 1.0;        ///< +1 or -1
  double stiffness = 30.0;  ///< semi-rigid body [Nm/rad]
  double damping = 0.02;    ///< [Nm s/rad]

  [[nodiscard]] std::optional<std::string> validate(const std::string& prefix = "contact") const;
};

}  // namespace seaforce
