#pragma once
/// The true physical parameters of the series elastic actuator (Eq. (8), Table 1).
///
///   Jm theta_m'' = tau_motor - tau_s - friction(theta_m')
///   Jl theta_h'' = tau_s - tau_human - tau_contact - b_l theta_h'
///   tau_s        = k (theta_m - theta_h) + d_s (theta_m' - theta_h')
///
/// The plant is simulated from Eq. (8), never from Eq. (10)/(11) (ERRATA 1). These are the
/// *true* values used by the simulator; the controller's belief lives in NominalModel, so that a
/// few percent of model mismatch can be simulated.

#include <optional>
#include <string>

namespace seaforce {

/// Table 1 load inertias [kg m^2]. The paper's unit "kg/m^2" is a typo for kg m^2.
inline constexpr double kWoodLoadInertia = 0.00025;
inline constexpr double kMetalLoadInertia = 0.00390;

struct SeaParameters {
  double spring_stiffness = 1.040;         ///< k [Nm/rad], Table 1
  double spring_damping = 0.0;             ///< d_s, internal spring damping [Nm s/rad]
  double torque_constant = 0.42;           ///< kt [Nm/A], Table 1
  double motor_inertia = 0.00041;          ///< Jm [kg m^2], Table 1
  double link_inertia = kWoodLoadInertia;  ///< Jl [kg m^2]: wood frame by default
  /// Motor Coulomb friction [Nm]. Not in Table 1: a few tenths of a Nm explain the prototype's
  /// SM reaching times (ERRATA 12); see docs/model.md for the calibration.
  double motor_friction = 0.1;
  double motor_viscous_friction = 2.0e-4;  ///< [Nm s/rad]
  double link_viscous_friction = 1.0e-3;   ///< bearing friction of the arm support [Nm s/rad]
  double motor_torque_limit = 2.5;         ///< drive saturation of the delivered torque [Nm]

  /// The first violated constraint, naming "<prefix>.<field>", or nullopt.
  [[nodiscard]] std::optional<std::string> validate(const std::string& prefix = "plant") const;
};

}  // namespace seaforce
