#include "seaforce/mujoco/mujoco_sea_binding.hpp"

#include <mujoco/mujoco.h>

#include <cmath>
#include <vector>

#include "seaforce/core/config_error.hpp"
#include "seaforce/core/validation.hpp"

namespace seaforce {

namespace {

// Axes closer than this to parallel (|cos| above 1 - kParallelTolerance) count as parallel.
constexpr double kParallelTolerance = 1e-9;
// A relative coupling of motor and link inertia below this is round-off.
constexpr double kCouplingTolerance = 1e-9;

std::string joint_name(const mjModel& m, int joint) {
  const char* name = mj_id2name(&m, mjOBJ_JOINT, joint);
  return name != nullptr ? name : "#" + std::to_string(joint);
}

std::string body_name(const mjModel& m, int body) {
  const char* name = mj_id2name(&m, mjOBJ_BODY, body);
  return name != nullptr ? name : "#" + std::to_string(body);
}

// Joints on the path from a body to the world, the body's own first.
std::vector<int> joint_chain(const mjModel& m, int body) {
  std::vector<int> joints;
  for (int b = body; b > 0; b = m.body_parentid[b]) {
    for (int j = 0; j < m.body_jntnum[b]; ++j) joints.push_back(m.body_jntadr[b] + j);
  }
  return joints;
}

bool contains(const std::vector<int>& v, int x) {
  for (int y : v) {
    if (y == x) return true;
  }
  return false;
}

double dot3(const double* a, const double* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// The principal axis (0, 1, 2) of a body's inertia that is parallel to a world direction, or -1.
int principal_axis_along(const mjData& d, int body, const double* axis) {
  const double* r = d.ximat + 9 * body;  // row-major; column i is principal axis i in world
  for (int i = 0; i < 3; ++i) {
    const double column[3] = {r[i], r[3 + i], r[6 + i]};
    if (std::fabs(dot3(column, axis)) > 1.0 - kParallelTolerance) return i;
  }
  return -1;
}

int hinge_named(const mjModel& m, const std::string& name, const std::string& field,
                const std::string& model_name) {
  const int joint = name.empty() ? -1 : mj_name2id(&m, mjOBJ_JOINT, name.c_str());
  if (joint < 0) {
    throw ConfigError(field + " = '" + name + "' is not a joint of " + model_name);
  }
  if (m.jnt_type[joint] != mjJNT_HINGE) {
    throw ConfigError(field + " = '" + name + "' in " + model_name +
                      " is not a hinge: the SEA's joints must be hinges");
  }
  return joint;
}

}  // namespace

SeaState MujocoSeaBinding::state(const mjData& d) const noexcept {
  const double theta_m = d.qpos[motor_qpos] - motor_q0;
  const double omega_m = d.qvel[motor_dof];
  const double relative = link_sign * (d.qpos[link_qpos] - link_q0);
  const double relative_rate = link_sign * d.qvel[link_dof];
  const double g = link_motor_gain();
  return {theta_m, omega_m, g * theta_m + relative, g * omega_m + relative_rate};
}

void MujocoSeaBinding::set_state(mjData& d, const SeaState& s) const noexcept {
  const double g = link_motor_gain();
  d.qpos[motor_qpos] = motor_q0 + s.theta_m;
  d.qvel[motor_dof] = s.omega_m;
  d.qpos[link_qpos] = link_q0 + link_sign * (s.theta_h - g * s.theta_m);
  d.qvel[link_dof] = link_sign * (s.omega_h - g * s.omega_m);
}

void MujocoSeaBinding::set_link_angle(mjData& d, double theta_h) const noexcept {
  d.qpos[motor_qpos] = motor_q0;
  d.qpos[link_qpos] = link_q0 + link_sign * theta_h;
}

double MujocoSeaBinding::element_stiffness(const mjModel& m) const noexcept {
  return spring_kind == MujocoSpringKind::kTendon ? m.tendon_stiffness[spring_id]
                                                  : m.jnt_stiffness[spring_id];
}

double MujocoSeaBinding::element_damping(const mjModel& m) const noexcept {
  return spring_kind == MujocoSpringKind::kTendon ? m.tendon_damping[spring_id]
                                                  : m.dof_damping[m.jnt_dofadr[spring_id]];
}

double MujocoSeaBinding::element_spring_length(const mjModel& m) const noexcept {
  return spring_kind == MujocoSpringKind::kTendon ? m.tendon_lengthspring[spring_id]
                                                  : m.qpos_spring[m.jnt_qposadr[spring_id]];
}

double MujocoSeaBinding::spring_torque(const mjModel& m, const SeaState& s) const noexcept {
  const double c = spring_coefficient;
  const double k = element_stiffness(m);
  return c * c * k * (s.theta_m - s.theta_h) + c * k * (spring_length0 - element_spring_length(m)) +
         c * c * element_damping(m) * (s.omega_m - s.omega_h);
}

void MujocoSeaBinding::add_torques(double* qfrc, double tau_motor, double tau_link) const noexcept {
  qfrc[motor_dof] += tau_motor + link_motor_gain() * tau_link;
  qfrc[link_dof] += link_sign * tau_link;
}

MujocoSeaBinding bind_sea(const mjModel& m, mjData& d, const SimulationParameters& sim,
                          const std::string& model_name) {
  MujocoSeaBinding b;
  b.motor_joint = hinge_named(m, sim.mujoco_motor_joint, "sim.mujoco_motor_joint", model_name);
  b.link_joint = hinge_named(m, sim.mujoco_link_joint, "sim.mujoco_link_joint", model_name);
  if (b.motor_joint == b.link_joint) {
    throw ConfigError("sim.mujoco_link_joint = '" + sim.mujoco_link_joint +
                      "' is also sim.mujoco_motor_joint: the motor and the link need their own "
                      "hinges");
  }
  b.motor_dof = m.jnt_dofadr[b.motor_joint];
  b.motor_qpos = m.jnt_qposadr[b.motor_joint];
  b.link_dof = m.jnt_dofadr[b.link_joint];
  b.link_qpos = m.jnt_qposadr[b.link_joint];
  b.motor_q0 = m.qpos0[b.motor_qpos];
  b.link_q0 = m.qpos0[b.link_qpos];
  b.link_body = m.jnt_bodyid[b.link_joint];
  const int motor_body = m.jnt_bodyid[b.motor_joint];

  // Chains to the world: {motor} for the rotor; {link} or {link, motor} for the link.
  const std::vector<int> motor_chain = joint_chain(m, motor_body);
  if (motor_chain.size() != 1) {
    const int other = motor_chain[0] == b.motor_joint ? motor_chain[1] : motor_chain[0];
    throw ConfigError("sim.mujoco_motor_joint = '" + sim.mujoco_motor_joint + "' in " + model_name +
                      ": joint '" + joint_name(m, other) +
                      "' also moves the rotor; the rotor must hang on the world by its hinge "
                      "alone");
  }
  const std::vector<int> link_chain = joint_chain(m, b.link_body);
  b.link_on_rotor = contains(link_chain, b.motor_joint);
  for (int j : link_chain) {
    if (j != b.link_joint && j != b.motor_joint) {
      throw ConfigError("sim.mujoco_link_joint = '" + sim.mujoco_link_joint + "' in " + model_name +
                        ": joint '" + joint_name(m, j) +
                        "' also moves the link; only the link hinge (and the motor hinge, if "
                        "the link hangs on the rotor) may");
    }
  }
  // Any other dof must move neither the rotor nor the link nor anything attached to them.
  for (int dof = 0; dof < m.nv; ++dof) {
    if (dof == b.motor_dof || dof == b.link_dof) continue;
    const std::vector<int> chain = joint_chain(m, m.dof_bodyid[dof]);
    if (contains(chain, b.motor_joint) || contains(chain, b.link_joint)) {
      throw ConfigError("sim.mujoco_link_joint = '" + sim.mujoco_link_joint + "' in " + model_name +
                        ": joint '" + joint_name(m, m.dof_jntid[dof]) +
                        "' moves a body carried by the SEA; Eq. (8) has two degrees of "
                        "freedom");
    }
  }

  mj_resetData(&m, &d);
  mj_forward(&m, &d);
  const double* motor_axis = d.xaxis + 3 * b.motor_joint;
  const double* link_axis = d.xaxis + 3 * b.link_joint;
  const double cosine = dot3(motor_axis, link_axis);
  if (std::fabs(cosine) < 1.0 - kParallelTolerance) {
    throw ConfigError(
        "sim.mujoco_link_joint = '" + sim.mujoco_link_joint + "' in " + model_name +
        ": its axis is not parallel to the motor hinge's (cos = " + format_number(cosine) + ")");
  }
  b.link_sign = cosine > 0.0 ? 1.0 : -1.0;
  if (b.link_on_rotor) {
    // Off-axis, the link's centre of mass would swing with the rotor: a double pendulum.
    const double* pm = d.xanchor + 3 * b.motor_joint;
    const double* pl = d.xanchor + 3 * b.link_joint;
    const double offset[3] = {pl[0] - pm[0], pl[1] - pm[1], pl[2] - pm[2]};
    const double along = dot3(offset, motor_axis);
    const double off_axis = std::sqrt(std::fmax(dot3(offset, offset) - along * along, 0.0));
    if (off_axis > 1e-9) {
      throw ConfigError("sim.mujoco_link_joint = '" + sim.mujoco_link_joint + "' in " + model_name +
                        ": the link hinge hangs on the rotor " + format_number(off_axis) +
                        " m off the motor axis; it must be coaxial");
    }
  }

  // The spring: a fixed tendon, else a hinge, with dL/dq = c (dtheta_m/dq - dtheta_h/dq).
  std::vector<double> gradient(static_cast<std::size_t>(m.nv), 0.0);
  const int tendon = mj_name2id(&m, mjOBJ_TENDON, sim.mujoco_spring.c_str());
  if (tendon >= 0) {
    b.spring_kind = MujocoSpringKind::kTendon;
    b.spring_id = tendon;
    for (int w = 0; w < m.tendon_num[tendon]; ++w) {
      if (m.wrap_type[m.tendon_adr[tendon] + w] != mjWRAP_JOINT) {
        throw ConfigError("sim.mujoco_spring = '" + sim.mujoco_spring + "' in " + model_name +
                          " is a spatial tendon; the spring must be a fixed tendon or a hinge");
      }
    }
    for (int dof = 0; dof < m.nv; ++dof) {
      gradient[static_cast<std::size_t>(dof)] = d.ten_J[tendon * m.nv + dof];
    }
    b.spring_length0 = d.ten_length[tendon];
  } else {
    const int joint =
        sim.mujoco_spring.empty() ? -1 : mj_name2id(&m, mjOBJ_JOINT, sim.mujoco_spring.c_str());
    if (joint < 0) {
      throw ConfigError("sim.mujoco_spring = '" + sim.mujoco_spring +
                        "' is neither a tendon nor a joint of " + model_name);
    }
    if (m.jnt_type[joint] != mjJNT_HINGE) {
      throw ConfigError("sim.mujoco_spring = '" + sim.mujoco_spring + "' in " + model_name +
                        " is not a hinge");
    }
    b.spring_kind = MujocoSpringKind::kJoint;
    b.spring_id = joint;
    gradient[static_cast<std::size_t>(m.jnt_dofadr[joint])] = 1.0;
    b.spring_length0 = m.qpos0[m.jnt_qposadr[joint]];
  }
  // d(theta_m - theta_h)/dq on the two SEA dofs; zero elsewhere.
  const double twist_motor = 1.0 - b.link_motor_gain();
  const double twist_link = -b.link_sign;
  const bool use_motor = std::fabs(twist_motor) > std::fabs(twist_link);
  b.spring_coefficient = use_motor ? gradient[static_cast<std::size_t>(b.motor_dof)] / twist_motor
                                   : gradient[static_cast<std::size_t>(b.link_dof)] / twist_link;
  bool proportional = std::fabs(b.spring_coefficient) > 1e-12;
  for (int dof = 0; dof < m.nv && proportional; ++dof) {
    const double expected = dof == b.motor_dof  ? b.spring_coefficient * twist_motor
                            : dof == b.link_dof ? b.spring_coefficient * twist_link
                                                : 0.0;
    proportional = std::fabs(gradient[static_cast<std::size_t>(dof)] - expected) <=
                   1e-9 * std::fabs(b.spring_coefficient);
  }
  if (!proportional) {
    throw ConfigError("sim.mujoco_spring = '" + sim.mujoco_spring + "' in " + model_name +
                      ": its length is not proportional to theta_m - theta_h (the twist "
                      "across the spring)");
  }

  // The human body: welded to the link (same joints to the world), principal axis on the hinge.
  b.human_body = b.link_body;
  if (!sim.mujoco_human_body.empty()) {
    b.human_body = mj_name2id(&m, mjOBJ_BODY, sim.mujoco_human_body.c_str());
    if (b.human_body < 0) {
      throw ConfigError("sim.mujoco_human_body = '" + sim.mujoco_human_body +
                        "' is not a body of " + model_name +
                        "; name a body welded to the link, or leave it empty for the link body");
    }
    if (joint_chain(m, b.human_body) != link_chain) {
      throw ConfigError("sim.mujoco_human_body = '" + sim.mujoco_human_body + "' in " + model_name +
                        " is not welded to the link body '" + body_name(m, b.link_body) + "'");
    }
  }
  b.human_axis = principal_axis_along(d, b.human_body, motor_axis);
  if (b.human_axis < 0) {
    throw ConfigError("sim.mujoco_human_body = '" + body_name(m, b.human_body) + "' in " +
                      model_name +
                      ": no principal axis of its inertia is parallel to the hinge, so the "
                      "human inertia cannot be added to it");
  }
  b.link_axis = principal_axis_along(d, b.link_body, motor_axis);

  if (!sim.mujoco_obstacle_geom.empty()) {
    b.obstacle_geom = mj_name2id(&m, mjOBJ_GEOM, sim.mujoco_obstacle_geom.c_str());
    if (b.obstacle_geom >= 0 && m.body_weldid[m.geom_bodyid[b.obstacle_geom]] != 0) {
      throw ConfigError("sim.mujoco_obstacle_geom = '" + sim.mujoco_obstacle_geom + "' in " +
                        model_name + " moves; the obstacle must be fixed to the world");
    }
  }

  const MujocoInertias inertias = effective_inertias(m, d, b);
  if (std::fabs(inertias.coupling) > kCouplingTolerance) {
    throw ConfigError("sim.mujoco_link_joint = '" + sim.mujoco_link_joint + "' in " + model_name +
                      ": the motor and the link are inertially coupled (" +
                      format_number(inertias.coupling) +
                      "); Eq. (8) needs a rotor and a link that only the spring connects");
  }
  return b;
}

MujocoInertias effective_inertias(const mjModel& m, mjData& d, const MujocoSeaBinding& b) {
  mj_forward(&m, &d);
  std::vector<double> full(static_cast<std::size_t>(m.nv) * static_cast<std::size_t>(m.nv));
  mj_fullM(&m, full.data(), d.qM);
  const auto at = [&](int i, int j) {
    return full[static_cast<std::size_t>(i) * static_cast<std::size_t>(m.nv) +
                static_cast<std::size_t>(j)];
  };
  const double a = at(b.motor_dof, b.motor_dof);
  const double c = at(b.motor_dof, b.link_dof);
  const double e = at(b.link_dof, b.link_dof);
  const double det = a * e - c * c;
  // M^-1 on (q_m, q_l); theta rows gm = (1, 0), gh = (g, s).
  const double inv_mm = e / det;
  const double inv_ml = -c / det;
  const double inv_ll = a / det;
  const double g = b.link_motor_gain();
  const double s = b.link_sign;
  const double motor_inverse = inv_mm;
  const double link_inverse = g * g * inv_mm + 2.0 * g * s * inv_ml + s * s * inv_ll;
  const double cross = g * inv_mm + s * inv_ml;
  MujocoInertias out;
  out.motor = 1.0 / motor_inverse;
  out.link = 1.0 / link_inverse;
  out.coupling = cross / std::sqrt(motor_inverse * link_inverse);
  return out;
}

}  // namespace seaforce
