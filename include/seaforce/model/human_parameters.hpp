#pragma once
/// The human coupled to the link: a time-varying impedance plus active torques.
///
///   tau_human = K(t) (theta_h - rest_angle) + B(t) theta_h' + J(t) theta_h''   (impedance)
///             + tau_voluntary(t) + tau_tremor(t) + tau_reflex(t)                (active)
///
/// The sign convention follows Eq. (8): tau_human opposes the spring torque on the link. The
/// schedule moves K, B, J from the "held" values to the "released" ones at release_time, over
/// release_duration (0 = a step). Default values and their sources are in docs/model.md.

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "seaforce/core/field_spec.hpp"
#include "seaforce/core/numeric.hpp"
#include "seaforce/core/validation_error.hpp"

namespace seaforce {

enum class HumanSchedule : std::uint8_t {
  kHoldRelease,  ///< held until release_time, then released (Figs. 4-9)
  kHeld,         ///< held for the whole run (Table 4, high impedance)
  kFree,         ///< never held (Table 4, low impedance; free wood frame)
};
inline constexpr std::array<std::string_view, 3> kHumanScheduleNames = {"hold_release", "held",
                                                                        "free"};
[[nodiscard]] constexpr std::span<const std::string_view> field_choices(HumanSchedule) noexcept {
  return kHumanScheduleNames;
}

enum class VoluntaryKind : std::uint8_t {
  kNone,
  kSine,    ///< voluntary_amplitude sin(2 pi voluntary_frequency t)
  kRandom,  ///< band-limited Gaussian noise, RMS voluntary_amplitude, cut-off voluntary_frequency
};
inline constexpr std::array<std::string_view, 3> kVoluntaryKindNames = {"none", "sine", "random"};
[[nodiscard]] constexpr std::span<const std::string_view> field_choices(VoluntaryKind) noexcept {
  return kVoluntaryKindNames;
}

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

  // Upper bounds well above any human joint (a braced elbow reaches a few hundred Nm/rad) but
  // low enough to catch unit mistakes such as Nm/deg entered as Nm/rad times 1000.
  static constexpr Range kStiffness = closed(0.0, 1.0e4);         // [Nm/rad]
  static constexpr Range kDamping = closed(0.0, 100.0);           // [Nm s/rad]
  static constexpr Range kInertia = closed(0.0, 10.0);            // [kg m^2]
  static constexpr Range kAngle = closed(-2.0 * kPi, 2.0 * kPi);  // [rad]

  template <class V>
  void visit(V& v) {
    v.field("schedule", schedule,
            {.doc = "hold_release: held until release_time then released (Figs. 4-9); held: "
                    "the whole run; free: never held"});
    v.field("stiffness", stiffness, {"Nm/rad", kStiffness, "impedance stiffness K while held"});
    v.field("damping", damping, {"Nm s/rad", kDamping, "impedance damping B while held"});
    v.field("inertia", inertia, {"kg m^2", kInertia, "inertia J added to the link while held"});
    v.field("released_stiffness", released_stiffness,
            {"Nm/rad", kStiffness, "stiffness K after the release"});
    v.field("released_damping", released_damping,
            {"Nm s/rad", kDamping, "damping B after the release"});
    v.field("released_inertia", released_inertia,
            {"kg m^2", kInertia, "inertia J after the release"});
    v.field("release_time", release_time,
            {"s", closed(0.0, 3600.0),
             "when the hand lets go (schedule hold_release); at most sim.duration"});
    v.field(
        "release_duration", release_duration,
        {"s", closed(0.0, 60.0), "length of the smooth held-to-released transition; 0 = a step"});
    v.field("rest_angle", rest_angle, {"rad", kAngle, "equilibrium angle of the impedance"});
    v.field("voluntary", voluntary,
            {.doc = "voluntary torque: none, a sine, or band-limited Gaussian noise"});
    v.field("voluntary_amplitude", voluntary_amplitude,
            {"Nm", closed(0.0, 100.0), "voluntary torque amplitude (sine) or RMS (random)"});
    v.field("voluntary_frequency", voluntary_frequency,
            {"Hz", positive(100.0), "voluntary sine frequency, or the noise cut-off"});
    v.field("tremor_amplitude", tremor_amplitude,
            {"Nm", closed(0.0, 100.0), "physiological tremor amplitude"});
    v.field("tremor_frequency", tremor_frequency,
            {"Hz", positive(100.0), "tremor frequency (8-12 Hz physiological)"});
    v.field("reflex_stiffness", reflex_stiffness,
            {"Nm/rad", kStiffness, "delayed stretch reflex while held: stiffness; 0 disables"});
    v.field("reflex_damping", reflex_damping,
            {"Nm s/rad", kDamping, "stretch reflex damping; 0 disables"});
    v.field("reflex_delay", reflex_delay, {"s", closed(0.0, 0.2), "stretch reflex latency d"});
  }

  /// The first field outside its declared range, named "<prefix>.<field>", or nullopt.
  [[nodiscard]] std::optional<ValidationError> check(std::string_view prefix = "human") const;
  /// check()'s message.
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

  template <class V>
  void visit(V& v) {
    v.field("enabled", enabled, {.doc = "whether the link can hit the semi-rigid body"});
    v.field("position", position,
            {"rad", HumanParameters::kAngle, "link angle where contact begins"});
    v.field(
        "side", side,
        {"", closed(-1.0, 1.0), "+1: contact for theta_h > position; -1: below (no other value)"});
    v.field("stiffness", stiffness, {"Nm/rad", positive(1.0e6), "contact stiffness"});
    v.field("damping", damping, {"Nm s/rad", closed(0.0, 1.0e3), "contact damping"});
  }

  /// The first field outside its declared range or a side other than +-1, or nullopt.
  [[nodiscard]] std::optional<ValidationError> check(std::string_view prefix = "contact") const;
  /// check()'s message.
  [[nodiscard]] std::optional<std::string> validate(const std::string& prefix = "contact") const;
};

}  // namespace seaforce
