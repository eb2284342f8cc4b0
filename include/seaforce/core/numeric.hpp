#pragma once
/// Small numeric helpers used on the real-time path: all constexpr/noexcept, none allocate.

#include <cmath>
#include <limits>

namespace seaforce {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
inline constexpr double kInf = std::numeric_limits<double>::infinity();

/// True for a finite number; false for NaN and +-Inf. Written without std::isfinite so that it
/// stays constexpr and is not optimised away by -ffinite-math-only style flags.
[[nodiscard]] constexpr bool is_finite(double x) noexcept { return x - x == 0.0; }

/// True when every argument is finite.
template <class... T>
[[nodiscard]] constexpr bool all_finite(T... x) noexcept {
  return (is_finite(static_cast<double>(x)) && ...);
}

/// Clamps x to [-limit, limit]; NaN maps to 0 so that a bad value can never reach an actuator.
[[nodiscard]] constexpr double clamp_symmetric(double x, double limit) noexcept {
  if (!(x == x)) return 0.0;
  if (x > limit) return limit;
  if (x < -limit) return -limit;
  return x;
}

/// Sign with sign(0) = 0, as used by the sliding-mode switching term.
[[nodiscard]] constexpr double sign(double x) noexcept {
  return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0);
}

/// Hz to rad/s.
[[nodiscard]] constexpr double hz_to_rad_per_s(double f) noexcept { return 2.0 * kPi * f; }

}  // namespace seaforce
