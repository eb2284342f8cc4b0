#pragma once
/// Guards for the internal states of the controllers. Whatever the input, a state stays finite and
/// within a fixed safety bound, so that one wild sample (a glitching encoder, an overflow) cannot
/// poison the samples that follow it.

#include "seaforce/control/controller.hpp"
#include "seaforce/core/numeric.hpp"

namespace seaforce {

/// The value to store for a state whose update produced `candidate`: a non-finite candidate keeps
/// `previous`, a finite one is clamped to [-limit, limit]. Either correction sets
/// kStatusStateClamped.
[[nodiscard]] constexpr double commit_bounded(double previous, double candidate, double limit,
                                              ControllerStatus& status) noexcept {
  if (!is_finite(candidate)) {
    status.set(kStatusStateClamped);
    return previous;
  }
  if (candidate > limit || candidate < -limit) {
    status.set(kStatusStateClamped);
    return candidate > 0.0 ? limit : -limit;
  }
  return candidate;
}

/// For a state whose bound is part of the law (an anti-windup clip, the amplitude of a term): a
/// finite candidate is clipped to [-limit, limit] silently; a non-finite one keeps `previous` and
/// sets kStatusStateClamped.
[[nodiscard]] constexpr double commit_saturated(double previous, double candidate, double limit,
                                                ControllerStatus& status) noexcept {
  if (!is_finite(candidate)) {
    status.set(kStatusStateClamped);
    return previous;
  }
  return clamp_symmetric(candidate, limit);
}

/// The output of an update() that received a NaN/Inf input: zero torque, nothing else known.
[[nodiscard]] constexpr ControllerOutput invalid_input_output() noexcept {
  ControllerOutput out;
  out.tau_m = 0.0;
  out.status.set(kStatusInvalidInput);
  return out;
}

}  // namespace seaforce
