#pragma once
/// The one interface every force controller implements.
///
/// A controller sees only what a real one measures: encoder angles, velocity and acceleration
/// estimates, and the reference with its derivatives. It never sees the plant's true state.
///
///   Controller c;
///   c.configure(params, 1.0 / 3000.0);     // not real-time: validates, throws ConfigError
///   c.reset();                             // real-time safe
///   ControllerOutput out = c.update(in);   // real-time safe: no allocation, lock, throw or I/O
///
/// update() always returns a finite tau_m within the configured torque limit, whatever the input
/// (NaN, Inf, huge values), and says what happened in `status`.

#include <concepts>
#include <cstdint>
#include <type_traits>

#include "seaforce/core/numeric.hpp"

namespace seaforce {

/// What the controller measures each period.
struct ControllerInput {
  double tau_d = 0.0;       ///< desired spring torque [Nm]
  double tau_d_dot = 0.0;   ///< its derivative [Nm/s]
  double tau_d_ddot = 0.0;  ///< its second derivative [Nm/s^2]
  double theta_m = 0.0;     ///< motor angle, encoder E1 [rad]
  double theta_h = 0.0;     ///< link (human joint) angle, encoder E2 [rad]
  double omega_m = 0.0;     ///< motor velocity estimate [rad/s]
  double omega_h = 0.0;     ///< link velocity estimate [rad/s]
  double alpha_h = 0.0;     ///< link acceleration estimate [rad/s^2] (filtered finite difference)
};

/// Bit flags describing one update(); several can be set at once.
enum StatusFlag : std::uint16_t {
  kStatusOk = 0,
  kStatusSaturated = 1u << 0,        ///< the command was clamped to the torque limit
  kStatusInvalidInput = 1u << 1,     ///< an input was NaN/Inf: safe zero torque, state untouched
  kStatusSurfaceReset = 1u << 2,     ///< integral surface re-initialised (Eq. (20))
  kStatusOutsideBoundary = 1u << 3,  ///< |w| beyond the boundary layer (switching regime)
  kStatusNonFiniteOutput = 1u << 4,  ///< the law produced NaN/Inf (overflow): zero torque
  kStatusStateClamped = 1u << 5,     ///< an internal state hit its safety bound
};

struct ControllerStatus {
  std::uint16_t flags = kStatusOk;
  [[nodiscard]] constexpr bool has(StatusFlag f) const noexcept { return (flags & f) != 0; }
  constexpr void set(StatusFlag f) noexcept { flags = static_cast<std::uint16_t>(flags | f); }
  [[nodiscard]] constexpr bool ok() const noexcept { return flags == kStatusOk; }
};

struct ControllerOutput {
  double tau_m = 0.0;   ///< motor torque command [Nm]: finite, |tau_m| <= torque limit
  double w = kNaN;      ///< sliding variable [Nm/s]; NaN for controllers without one
  double tau_r = kNaN;  ///< reference-model torque [Nm]; adaptive controller only
  ControllerStatus status;
};

/// Spring torque and its rate as the controller measures them, from the encoder angles and the
/// velocity estimates, through the nominal stiffness.
struct MeasuredSpringTorque {
  double tau_s = 0.0;      ///< [Nm]
  double tau_s_dot = 0.0;  ///< [Nm/s]
};
[[nodiscard]] constexpr MeasuredSpringTorque measure_spring_torque(
    const ControllerInput& in, double nominal_stiffness) noexcept {
  return {nominal_stiffness * (in.theta_m - in.theta_h),
          nominal_stiffness * (in.omega_m - in.omega_h)};
}

/// True when every field of the input is finite.
[[nodiscard]] constexpr bool input_is_finite(const ControllerInput& in) noexcept {
  return all_finite(in.tau_d, in.tau_d_dot, in.tau_d_ddot, in.theta_m, in.theta_h, in.omega_m,
                    in.omega_h, in.alpha_h);
}

/// The last step of every update(): NaN/Inf become zero torque, the rest is clamped.
[[nodiscard]] constexpr double finalize_torque(double raw, double limit,
                                               ControllerStatus& status) noexcept {
  if (!is_finite(raw)) {
    status.set(kStatusNonFiniteOutput);
    return 0.0;
  }
  if (raw > limit || raw < -limit) status.set(kStatusSaturated);
  return clamp_symmetric(raw, limit);
}

/// Any type usable in the simulator, the real-time loop and the benchmarks without virtual calls.
/// (Left unformatted: clang-format 14 splits requires-expressions apart.)
// clang-format off
template <class C>
concept Controller = requires(C c, const C cc, const ControllerInput& in,
                              const typename C::Parameters& p, double dt) {
  typename C::Parameters;
  typename C::State;
  { c.configure(p, dt) };
  { c.reset() } noexcept;
  { c.update(in) } noexcept -> std::same_as<ControllerOutput>;
  { cc.state() } noexcept -> std::convertible_to<const typename C::State&>;
  { cc.parameters() } noexcept -> std::convertible_to<const typename C::Parameters&>;
};
// clang-format on

/// A Controller that the real-time loop can run (rt/control_cycle.hpp, rt/runner.hpp): it is
/// built and configured off the real-time thread and handed over by value through the triple
/// buffer's slots, so it must be movable, and its destruction must not throw.
template <class C>
concept RealtimeController = Controller<C> && std::movable<C> && std::is_nothrow_destructible_v<C>;

}  // namespace seaforce
