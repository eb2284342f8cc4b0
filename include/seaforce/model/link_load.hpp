#pragma once
/// The load that the human and the environment put on the link during one plant sub-step.
///
///   tau_load = stiffness (theta_h - rest_angle) + damping theta_h' + torque
///
/// enters Eq. (8) as  (Jl + inertia) theta_h'' = tau_s - tau_load - b_l theta_h'.
/// The impedance part (stiffness, damping, inertia) is integrated with the plant inside the
/// sub-step, so that a stiff human grip is as accurate as the spring itself; `torque` (voluntary,
/// tremor, reflex) is held constant over the sub-step.

#include "seaforce/core/numeric.hpp"

namespace seaforce {

struct LinkLoad {
  double stiffness = 0.0;   ///< [Nm/rad]
  double damping = 0.0;     ///< [Nm s/rad]
  double inertia = 0.0;     ///< added to the link inertia [kg m^2]
  double rest_angle = 0.0;  ///< equilibrium angle of the stiffness [rad]
  double torque = 0.0;      ///< held torque, same sign as tau_load [Nm]

  /// tau_load at a link angle and velocity, without the inertial term [Nm].
  [[nodiscard]] constexpr double torque_at(double theta_h, double omega_h) const noexcept {
    return stiffness * (theta_h - rest_angle) + damping * omega_h + torque;
  }
};

/// Two loads acting together (human and contact): stiffnesses, dampings, inertias and torques
/// add; the rest angle is the stiffness-weighted mean so that
/// K_a (theta - r_a) + K_b (theta - r_b) = (K_a + K_b) (theta - r) holds exactly.
[[nodiscard]] constexpr LinkLoad combine(const LinkLoad& a, const LinkLoad& b) noexcept {
  const double stiffness = a.stiffness + b.stiffness;
  const double rest =
      stiffness > 0.0 ? (a.stiffness * a.rest_angle + b.stiffness * b.rest_angle) / stiffness : 0.0;
  return {stiffness, a.damping + b.damping, a.inertia + b.inertia, rest, a.torque + b.torque};
}

}  // namespace seaforce
