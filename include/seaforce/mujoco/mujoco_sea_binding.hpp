#pragma once
/// Where the SEA of Eq. (8) lives in a MuJoCo model: the coordinates that give the motor angle,
/// the link angle and the spring torque from MuJoCo's qpos and qvel.
///
///   theta_m = q_m - q0_m
///   theta_h = s (q_l - q0_l)                 link hinge on the world      (absolute coordinates)
///   theta_h = theta_m + s (q_l - q0_l)        link hinge on the rotor      (relative coordinates)
///   L       = c (theta_m - theta_h) + L0      the spring element (fixed tendon or hinge)
///   tau_s   = c^2 k_e (theta_m - theta_h) + c k_e (L0 - L_ref) + c^2 d_e (theta_m' - theta_h')
///
/// s = +-1 is the direction of the link hinge's axis against the motor's; k_e, d_e and L_ref are
/// the element's stiffness, damping and spring length (springlength / springref). MuJoCo applies
/// the element's passive force -k_e (L - L_ref) - d_e L' through dL/dq = c (dtheta_m/dq -
/// dtheta_h/dq), so this tau_s is exactly the torque the simulated spring exerts: -tau_s on the
/// motor, +tau_s on the link, as in Eq. (8).
///
/// bind_sea() resolves the names of SimulationParameters (sim.mujoco_*) and checks that the
/// model is an SEA in this sense: hinges with parallel axes, nothing else between them and the
/// world, no inertial coupling between motor and link (M restricted to theta_m, theta_h is
/// diagonal), a spring element with L = c (theta_m - theta_h) + L0, a human body welded to the
/// link whose inertia has a principal axis along the hinge. Each failure is a ConfigError that
/// names the field and the model element.

#include <string>

#include "seaforce/model/sea_state.hpp"
#include "seaforce/sim/simulation_parameters.hpp"

struct mjModel_;
struct mjData_;

namespace seaforce {

enum class MujocoSpringKind : unsigned char {
  kTendon,  ///< a fixed tendon: stiffness, damping, springlength of the tendon
  kJoint,   ///< a hinge: its stiffness, damping and springref
};

struct MujocoSeaBinding {
  int motor_joint = -1;
  int motor_dof = -1;
  int motor_qpos = -1;
  int link_joint = -1;
  int link_dof = -1;
  int link_qpos = -1;
  int link_body = -1;
  bool link_on_rotor = false;  ///< relative coordinates: the link's body hangs on the rotor's
  double link_sign = 1.0;      ///< s
  double motor_q0 = 0.0;       ///< q0_m [rad]
  double link_q0 = 0.0;        ///< q0_l [rad]

  MujocoSpringKind spring_kind = MujocoSpringKind::kTendon;
  int spring_id = -1;               ///< tendon or joint id
  double spring_coefficient = 1.0;  ///< c [-]
  double spring_length0 = 0.0;      ///< L0: L with theta_m = theta_h = 0 [rad]

  int human_body = -1;  ///< the body whose inertia carries the human's J
  int human_axis = -1;  ///< its principal axis (0, 1, 2) along the hinge
  int link_axis = -1;   ///< the link body's principal axis along the hinge; -1 if none
  int obstacle_geom = -1;

  /// dtheta_h / dq_l = s; dtheta_h / dq_m = 1 on the rotor, 0 on the world.
  [[nodiscard]] double link_motor_gain() const noexcept { return link_on_rotor ? 1.0 : 0.0; }

  /// The true state from MuJoCo's coordinates.
  [[nodiscard]] SeaState state(const mjData_& data) const noexcept;
  /// Writes a state into MuJoCo's coordinates (other dofs untouched).
  void set_state(mjData_& data, const SeaState& state) const noexcept;
  /// Puts the link at theta_h with the motor at theta_m = 0 (positions only).
  void set_link_angle(mjData_& data, double theta_h) const noexcept;

  /// Spring element parameters as the model holds them now.
  [[nodiscard]] double element_stiffness(const mjModel_& model) const noexcept;
  [[nodiscard]] double element_damping(const mjModel_& model) const noexcept;
  [[nodiscard]] double element_spring_length(const mjModel_& model) const noexcept;

  /// tau_s of the header's formula [Nm].
  [[nodiscard]] double spring_torque(const mjModel_& model, const SeaState& s) const noexcept;

  /// Adds a generalised force for a torque on the motor (tau_motor) and one on the link
  /// (tau_link, positive along theta_h) to qfrc: Q = tau_motor dtheta_m/dq + tau_link dtheta_h/dq.
  void add_torques(double* qfrc, double tau_motor, double tau_link) const noexcept;
};

/// Resolves and checks the binding (see the header comment). `data` is used for mj_forward at
/// the model's reference pose; `model_name` names the file in messages.
[[nodiscard]] MujocoSeaBinding bind_sea(const mjModel_& model, mjData_& data,
                                        const SimulationParameters& sim,
                                        const std::string& model_name);

/// The effective inertias about theta_m and theta_h (M restricted to them), from a forward pass
/// at the data's current pose, and their normalised coupling (0 for an SEA) [kg m^2, -].
struct MujocoInertias {
  double motor = 0.0;
  double link = 0.0;
  double coupling = 0.0;
};
[[nodiscard]] MujocoInertias effective_inertias(const mjModel_& model, mjData_& data,
                                                const MujocoSeaBinding& binding);

}  // namespace seaforce
