#include "seaforce/sim/reference.hpp"

#include <cmath>

#include "seaforce/core/config_error.hpp"
#include "seaforce/core/numeric.hpp"
#include "seaforce/core/validation.hpp"

namespace seaforce {

ReferenceGenerator::ReferenceGenerator(const ReferenceParameters& parameters, double duration)
    : p_(parameters), omega_(0.0), sweep_time_(0.0), sweep_rate_(0.0) {
  if (const auto error = parameters.validate()) throw ConfigError(*error);
  Validator("sim").positive("duration", duration, 3600.0, "s").throw_if_invalid();
  omega_ = hz_to_rad_per_s(p_.frequency);
  sweep_time_ = duration - p_.start_time;
  if (p_.kind == ReferenceKind::kChirp) {
    Validator("reference")
        .require(sweep_time_ > 0.0, "start_time",
                 "= " + format_number(p_.start_time) +
                     " leaves no time for the chirp: must be < "
                     "sim.duration = " +
                     format_number(duration) + " s")
        .throw_if_invalid();
    sweep_rate_ = (p_.frequency_end - p_.frequency) / sweep_time_;
  }
}

ReferenceSample ReferenceGenerator::sample(double t) const noexcept {
  const double u = t - p_.start_time;
  const double a = p_.amplitude;
  switch (p_.kind) {
    case ReferenceKind::kZero:
      return {};
    case ReferenceKind::kStep:
      return {u >= 0.0 ? p_.offset + a : p_.offset, 0.0, 0.0};
    case ReferenceKind::kSquare: {
      if (u < 0.0) return {p_.offset, 0.0, 0.0};
      // Position within the period from the cycle count, exact at the switching instants.
      const double cycles = u * p_.frequency;
      const double phase = cycles - std::floor(cycles);
      return {p_.offset + (phase < 0.5 ? a : -a), 0.0, 0.0};
    }
    case ReferenceKind::kSine: {
      if (u < 0.0) return {p_.offset, 0.0, 0.0};
      const double angle = omega_ * u;
      const double s = std::sin(angle);
      const double c = std::cos(angle);
      return {p_.offset + a * s, a * omega_ * c, -a * omega_ * omega_ * s};
    }
    case ReferenceKind::kChirp: {
      if (u < 0.0) return {p_.offset, 0.0, 0.0};
      // Instantaneous frequency f0 + rate u up to the sweep's end, then f1 held.
      const double swept = u < sweep_time_ ? u : sweep_time_;
      const double held = u - swept;
      const double f = p_.frequency + sweep_rate_ * swept;
      const double phase =
          2.0 * kPi * (p_.frequency * swept + 0.5 * sweep_rate_ * swept * swept + f * held);
      const double rate = 2.0 * kPi * f;                                     // phi' [rad/s]
      const double accel = u < sweep_time_ ? 2.0 * kPi * sweep_rate_ : 0.0;  // phi''
      const double s = std::sin(phase);
      const double c = std::cos(phase);
      return {p_.offset + a * s, a * rate * c, a * (accel * c - rate * rate * s)};
    }
  }
  return {};
}

}  // namespace seaforce
