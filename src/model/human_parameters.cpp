#include "seaforce/model/human_parameters.hpp"

#include "seaforce/core/numeric.hpp"
#include "seaforce/core/validation.hpp"

namespace seaforce {

namespace {
// Upper bounds well above any human joint (a braced elbow reaches a few hundred Nm/rad) but low
// enough to catch unit mistakes such as Nm/deg entered as Nm/rad times 1000.
constexpr double kMaxStiffness = 1.0e4;  // [Nm/rad]
constexpr double kMaxDamping = 100.0;    // [Nm s/rad]
constexpr double kMaxInertia = 10.0;     // [kg m^2]
constexpr double kMaxAngle = 2.0 * kPi;  // [rad]
}  // namespace

std::optional<std::string> HumanParameters::validate(const std::string& prefix) const {
  Validator v(prefix);
  v.require(schedule == HumanSchedule::kHoldRelease || schedule == HumanSchedule::kHeld ||
                schedule == HumanSchedule::kFree,
            "schedule", "unknown value: allowed hold_release, held, free")
      .in_range("stiffness", stiffness, 0.0, kMaxStiffness, "Nm/rad")
      .in_range("damping", damping, 0.0, kMaxDamping, "Nm s/rad")
      .in_range("inertia", inertia, 0.0, kMaxInertia, "kg m^2")
      .in_range("released_stiffness", released_stiffness, 0.0, kMaxStiffness, "Nm/rad")
      .in_range("released_damping", released_damping, 0.0, kMaxDamping, "Nm s/rad")
      .in_range("released_inertia", released_inertia, 0.0, kMaxInertia, "kg m^2")
      .in_range("release_time", release_time, 0.0, 3600.0, "s")
      .in_range("release_duration", release_duration, 0.0, 60.0, "s")
      .in_range("rest_angle", rest_angle, -kMaxAngle, kMaxAngle, "rad")
      .require(voluntary == VoluntaryKind::kNone || voluntary == VoluntaryKind::kSine ||
                   voluntary == VoluntaryKind::kRandom,
               "voluntary", "unknown value: allowed none, sine, random")
      .in_range("voluntary_amplitude", voluntary_amplitude, 0.0, 100.0, "Nm")
      .positive("voluntary_frequency", voluntary_frequency, 100.0, "Hz")
      .in_range("tremor_amplitude", tremor_amplitude, 0.0, 100.0, "Nm")
      .positive("tremor_frequency", tremor_frequency, 100.0, "Hz")
      .in_range("reflex_stiffness", reflex_stiffness, 0.0, kMaxStiffness, "Nm/rad")
      .in_range("reflex_damping", reflex_damping, 0.0, kMaxDamping, "Nm s/rad")
      .in_range("reflex_delay", reflex_delay, 0.0, 0.2, "s");
  return v.error();
}

std::optional<std::string> ContactParameters::validate(const std::string& prefix) const {
  Validator v(prefix);
  v.in_range("position", position, -kMaxAngle, kMaxAngle, "rad")
      .require(side == 1.0 || side == -1.0, "side",
               "= " + format_number(side) + " is not allowed: +1 (theta_h > position) or -1")
      .positive("stiffness", stiffness, 1.0e6, "Nm/rad")
      .in_range("damping", damping, 0.0, 1.0e3, "Nm s/rad");
  return v.error();
}

}  // namespace seaforce
