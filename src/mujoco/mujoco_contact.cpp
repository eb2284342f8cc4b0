#include "seaforce/mujoco/mujoco_contact.hpp"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "seaforce/core/config_error.hpp"
#include "seaforce/core/numeric.hpp"
#include "seaforce/core/validation.hpp"

namespace seaforce {

namespace {

constexpr int kSearchPoints = 720;          // 0.5 deg grid over [-pi, pi]
constexpr double kSearchMargin = 1.0;       // [m]: contacts reported well before touching
constexpr double kProbePenetration = 1e-3;  // [rad] past the touch angle
constexpr double kMinImpedance = 1e-4;      // MuJoCo's mjMINIMP
constexpr double kMaxImpedance = 0.5;

// True for geoms on bodies that the link hinge moves (the link and what is welded to it).
std::vector<bool> link_geoms(const mjModel& m, const MujocoSeaBinding& b) {
  std::vector<bool> out(static_cast<std::size_t>(m.ngeom), false);
  for (int g = 0; g < m.ngeom; ++g) {
    for (int body = m.geom_bodyid[g]; body > 0; body = m.body_parentid[body]) {
      if (body == b.link_body) {
        out[static_cast<std::size_t>(g)] = true;
        break;
      }
    }
  }
  return out;
}

bool is_link_contact(const mjContact& c, const MujocoSeaBinding& b,
                     const std::vector<bool>& on_link) {
  if (c.geom1 == b.obstacle_geom) return on_link[static_cast<std::size_t>(c.geom2)];
  if (c.geom2 == b.obstacle_geom) return on_link[static_cast<std::size_t>(c.geom1)];
  return false;
}

// Smallest obstacle-link distance at a link angle; NaN when no contact is reported.
double obstacle_distance(const mjModel& m, mjData& d, const MujocoSeaBinding& b,
                         const std::vector<bool>& on_link, double theta_h) {
  b.set_link_angle(d, theta_h);
  mj_fwdPosition(&m, &d);
  double best = kNaN;
  for (int i = 0; i < d.ncon; ++i) {
    const mjContact& c = d.contact[i];
    if (is_link_contact(c, b, on_link) && !(c.dist >= best)) best = c.dist;
  }
  return best;
}

void require_obstacle(const MujocoSeaBinding& b) {
  if (b.obstacle_geom < 0) {
    throw ConfigError(
        "sim.mujoco_obstacle_geom: contact.enabled needs an obstacle geom in the MuJoCo model "
        "(none found under that name)");
  }
}

}  // namespace

double find_touch_angle(mjModel& m, mjData& d, const MujocoSeaBinding& b, double side,
                        double near) {
  require_obstacle(b);
  const std::vector<bool> on_link = link_geoms(m, b);
  const double saved_margin = m.geom_margin[b.obstacle_geom];
  m.geom_margin[b.obstacle_geom] = kSearchMargin;
  mj_resetData(&m, &d);

  const double step = 2.0 * kPi / kSearchPoints;
  double best_lo = kNaN;
  double best_hi = kNaN;
  double previous = obstacle_distance(m, d, b, on_link, -kPi);
  for (int i = 1; i <= kSearchPoints; ++i) {
    const double theta = -kPi + i * step;
    const double current = obstacle_distance(m, d, b, on_link, theta);
    // Entering means the distance falls through zero when moving towards `side`.
    const bool enters =
        side > 0.0 ? (previous > 0.0 && current <= 0.0) : (current > 0.0 && previous <= 0.0);
    if (enters) {
      const double middle = theta - 0.5 * step;
      if (!(std::fabs(middle - near) >= std::fabs(0.5 * (best_lo + best_hi) - near))) {
        best_lo = theta - step;
        best_hi = theta;
      }
    }
    previous = current;
  }
  if (!is_finite(best_lo)) {
    m.geom_margin[b.obstacle_geom] = saved_margin;
    mj_resetData(&m, &d);
    throw ConfigError("sim.mujoco_obstacle_geom: the link never meets the obstacle from side " +
                      format_number(side) +
                      " (check its contype/conaffinity against the link's geoms)");
  }
  // Bisection on the sign of the distance: `outside` is the side of the bracket not yet in.
  double outside = side > 0.0 ? best_lo : best_hi;
  double inside = side > 0.0 ? best_hi : best_lo;
  for (int i = 0; i < 60; ++i) {
    const double middle = 0.5 * (outside + inside);
    if (obstacle_distance(m, d, b, on_link, middle) > 0.0) {
      outside = middle;
    } else {
      inside = middle;
    }
  }
  m.geom_margin[b.obstacle_geom] = saved_margin;
  mj_resetData(&m, &d);
  return 0.5 * (outside + inside);
}

void rotate_obstacle(mjModel& m, mjData& d, const MujocoSeaBinding& b, double angle) {
  require_obstacle(b);
  mj_resetData(&m, &d);
  mj_kinematics(&m, &d);
  const int g = b.obstacle_geom;
  const int body = m.geom_bodyid[g];
  double axis[3];
  mju_copy3(axis, d.xaxis + 3 * b.motor_joint);
  const double* anchor = d.xanchor + 3 * b.link_joint;
  double turn[4];
  mju_axisAngle2Quat(turn, axis, angle);

  // New world pose of the geom: turned about the hinge line.
  double arm[3];
  mju_sub3(arm, d.geom_xpos + 3 * g, anchor);
  double turned_arm[3];
  mju_rotVecQuat(turned_arm, arm, turn);
  double world_pos[3];
  mju_add3(world_pos, anchor, turned_arm);
  double geom_quat[4];
  mju_mat2Quat(geom_quat, d.geom_xmat + 9 * g);
  double world_quat[4];
  mju_mulQuat(world_quat, turn, geom_quat);

  // Back into the (static) body's frame.
  double body_inverse[4];
  mju_negQuat(body_inverse, d.xquat + 4 * body);
  double offset[3];
  mju_sub3(offset, world_pos, d.xpos + 3 * body);
  mju_rotVecQuat(m.geom_pos + 3 * g, offset, body_inverse);
  mju_mulQuat(m.geom_quat + 4 * g, body_inverse, world_quat);
  mju_normalize4(m.geom_quat + 4 * g);
  m.geom_sameframe[g] = 0;
  mj_resetData(&m, &d);
}

MujocoContactCalibration calibrate_contact(mjModel& m, mjData& d, const MujocoSeaBinding& b,
                                           const ContactParameters& contact) {
  require_obstacle(b);
  MujocoContactCalibration out;
  const int g = b.obstacle_geom;

  // Place: turn the obstacle so that the touch happens at contact.position.
  const double found = find_touch_angle(m, d, b, contact.side, contact.position);
  rotate_obstacle(m, d, b, contact.position - found);
  out.touch_angle = find_touch_angle(m, d, b, contact.side, contact.position);
  if (std::fabs(out.touch_angle - contact.position) > 1e-7) {
    throw ConfigError(
        "sim.mujoco_obstacle_geom: turning the obstacle about the hinge put the "
        "touch at " +
        format_number(out.touch_angle) +
        " rad instead of "
        "contact.position = " +
        format_number(contact.position));
  }

  // Frictionless, and its parameters win over the link geoms' (priority).
  int top_priority = 0;
  for (int i = 0; i < m.ngeom; ++i) top_priority = std::max(top_priority, m.geom_priority[i]);
  m.geom_condim[g] = 1;
  m.geom_priority[g] = top_priority + 1;
  m.geom_margin[g] = 0.0;
  m.geom_gap[g] = 0.0;
  for (int p = 0; p < m.npair; ++p) {
    if (m.pair_geom1[p] != g && m.pair_geom2[p] != g) continue;
    m.pair_dim[p] = 1;
    m.pair_margin[p] = 0.0;
    m.pair_gap[p] = 0.0;
  }

  // Probe a shallow penetration: lever arms, the solver's mass estimate and the true mass.
  const std::vector<bool> on_link = link_geoms(m, b);
  mj_resetData(&m, &d);
  b.set_link_angle(d, contact.position + contact.side * kProbePenetration);
  mj_forward(&m, &d);
  double weight = 0.0;  // sum of lever^2 / A~ over the rows
  double largest_lever = 0.0;
  int row_of_largest = -1;
  for (int i = 0; i < d.ncon; ++i) {
    const mjContact& c = d.contact[i];
    if (!is_link_contact(c, b, on_link) || c.efc_address < 0) continue;
    const int r = c.efc_address;
    const double lever = d.efc_J[r * m.nv + b.link_dof] * b.link_sign;
    weight += lever * lever / d.efc_diagApprox[r];
    ++out.rows;
    if (std::fabs(lever) > largest_lever) {
      largest_lever = std::fabs(lever);
      row_of_largest = r;
    }
  }
  if (row_of_largest < 0 || weight <= 0.0) {
    throw ConfigError("sim.mujoco_obstacle_geom: no contact row at the probe penetration");
  }
  std::vector<double> jacobian(d.efc_J + row_of_largest * m.nv,
                               d.efc_J + (row_of_largest + 1) * m.nv);
  std::vector<double> solved(static_cast<std::size_t>(m.nv));
  mj_solveM(&m, &d, solved.data(), jacobian.data(), 1);
  double inverse_mass = 0.0;
  for (int i = 0; i < m.nv; ++i) {
    inverse_mass += jacobian[static_cast<std::size_t>(i)] * solved[static_cast<std::size_t>(i)];
  }
  out.lever_arm = largest_lever;
  out.effective_mass = 1.0 / inverse_mass;
  out.approximate_mass = 1.0 / d.efc_diagApprox[row_of_largest];

  const double eps = kMujocoContactInflation;
  const double me = out.effective_mass;
  const double ma = out.approximate_mass;
  out.impedance =
      std::clamp(eps * me / ((1.0 - eps) * ma + eps * me), kMinImpedance, kMaxImpedance);
  const double imp = out.impedance;
  out.inflation = imp * ma / (imp * ma + (1.0 - imp) * me);
  out.solref[0] = -(1.0 - imp) * contact.stiffness / weight;
  out.solref[1] = -(1.0 - imp) * contact.damping / weight;

  const double solimp[mjNIMP] = {imp, imp, 0.001, 0.5, 2.0};
  mju_copy(m.geom_solref + mjNREF * g, out.solref, mjNREF);
  mju_copy(m.geom_solimp + mjNIMP * g, solimp, mjNIMP);
  for (int p = 0; p < m.npair; ++p) {
    if (m.pair_geom1[p] != g && m.pair_geom2[p] != g) continue;
    mju_copy(m.pair_solref + mjNREF * p, out.solref, mjNREF);
    mju_copy(m.pair_solimp + mjNIMP * p, solimp, mjNIMP);
  }
  mj_resetData(&m, &d);
  return out;
}

void disable_obstacle(mjModel& m, const MujocoSeaBinding& b) {
  if (b.obstacle_geom < 0) return;
  m.geom_contype[b.obstacle_geom] = 0;
  m.geom_conaffinity[b.obstacle_geom] = 0;
  for (int p = 0; p < m.npair; ++p) {
    if (m.pair_geom1[p] != b.obstacle_geom && m.pair_geom2[p] != b.obstacle_geom) continue;
    // Detected but never included: dist < margin - gap cannot hold.
    m.pair_margin[p] = 0.0;
    m.pair_gap[p] = std::numeric_limits<double>::max() / 4.0;
  }
}

}  // namespace seaforce
