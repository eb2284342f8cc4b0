#pragma once
/// MuJoCo's soft contact standing in for the built-in unilateral spring-damper
/// (unilateral_contact.hpp): where the obstacle sits and which solref/solimp make it the same
/// spring-damper.
///
/// MuJoCo solves each contact row with the reference acceleration aref = -B v - K I r and the
/// regulariser R = (1 - I)/I A~ (A~ = efc_diagApprox, a mass-matrix estimate frozen at qpos0;
/// K = -solref[0]/I^2, B = -solref[1]/I for the direct form with dmin = dmax = I). Solving the
/// row for a body of effective mass m_e = 1/(J M^-1 J') under an external force F gives
///
///   m_e / (1 - eps) r'' = F - [solref0 / ((1 - I) A~)] r - [solref1 / ((1 - I) A~)] r',
///   eps = I m~ / (I m~ + (1 - I) m_e),  m~ = 1 / A~,
///
/// i.e. a spring-damper on the contact distance r whose stiffness and damping do not depend on
/// m_e, acting on a mass inflated by 1/(1 - eps) while in contact. With r = -lever (theta_h -
/// position) the built-in contact (k, d in Nm/rad, Nm s/rad) is matched by
///
///   solref = -(1 - I) (k, d) / sum_rows(lever^2 / A~),   solimp = (I, I, 0.001, 0.5, 2),
///
/// and I is chosen small enough that eps (the inflated inertia, and the fraction eps of the
/// external force that the contact cancels) is kMujocoContactInflation. What remains different
/// from the built-in contact is listed in docs/mujoco.md: eps, the geometry (the distance is a
/// sine of the angle, the lever arm changes slightly with penetration), and the step at which
/// the contact is detected.

#include "seaforce/model/human_parameters.hpp"
#include "seaforce/mujoco/mujoco_sea_binding.hpp"

struct mjModel_;
struct mjData_;

namespace seaforce {

/// Target mass inflation eps of the contact [-].
inline constexpr double kMujocoContactInflation = 0.005;

struct MujocoContactCalibration {
  double touch_angle = 0.0;       ///< theta_h where the link meets the obstacle [rad]
  double lever_arm = 0.0;         ///< |dr / dtheta_h| at the probe [m]
  double effective_mass = 0.0;    ///< m_e of the contact row at the probe [kg]
  double approximate_mass = 0.0;  ///< m~ = 1 / efc_diagApprox [kg]
  double impedance = 0.0;         ///< I [-]
  double inflation = 0.0;         ///< eps [-]
  double solref[2] = {0.0, 0.0};
  int rows = 0;  ///< contact rows at the probe
};

/// The link angle at which it first touches the obstacle when moving towards `side` (+1: growing
/// theta_h), the crossing nearest to `near`. Searches [-pi, pi] with a temporary margin. Throws
/// ConfigError (naming sim.mujoco_obstacle_geom) when there is none.
[[nodiscard]] double find_touch_angle(mjModel_& model, mjData_& data,
                                      const MujocoSeaBinding& binding, double side, double near);

/// Turns the obstacle geom about the link's hinge axis by `angle` [rad].
void rotate_obstacle(mjModel_& model, mjData_& data, const MujocoSeaBinding& binding, double angle);

/// Moves the obstacle so that the link touches it at contact.position from contact.side, makes
/// it frictionless, and sets solref/solimp as in the header comment. Requires mj_setConst to
/// have run on the final inertias. Returns what it found and chose.
MujocoContactCalibration calibrate_contact(mjModel_& model, mjData_& data,
                                           const MujocoSeaBinding& binding,
                                           const ContactParameters& contact);

/// Makes the obstacle geom collide with nothing (contact disabled).
void disable_obstacle(mjModel_& model, const MujocoSeaBinding& binding);

}  // namespace seaforce
