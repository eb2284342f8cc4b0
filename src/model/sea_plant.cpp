#include "seaforce/model/sea_plant.hpp"

#include <Eigen/Core>
#include <unsupported/Eigen/MatrixFunctions>

#include "seaforce/core/assert.hpp"
#include "seaforce/core/config_error.hpp"

namespace seaforce {

SeaPlant::SeaPlant(const SeaParameters& parameters, PlantIntegrator integrator)
    : p_(parameters), integrator_(integrator), inv_motor_inertia_(0.0) {
  if (const auto error = parameters.validate()) throw ConfigError(*error);
  SEAFORCE_DEMAND(integrator == PlantIntegrator::kRk4 || integrator == PlantIntegrator::kExact ||
                      integrator == PlantIntegrator::kExactEvents,
                  "SeaPlant: unknown plant integrator");
  inv_motor_inertia_ = 1.0 / p_.motor_inertia;
  reset({});
}

void SeaPlant::reset(const SeaState& state, const LinkLoad& load) noexcept {
  x_ = state;
  last_torque_ = 0.0;
  last_load_ = load;
  friction_work_ = 0.0;
}

double SeaPlant::mechanical_energy(const LinkLoad& load) const noexcept {
  const double twist = x_.theta_m - x_.theta_h;
  const double stretch = x_.theta_h - load.rest_angle;
  return 0.5 * (p_.motor_inertia * x_.omega_m * x_.omega_m +
                (p_.link_inertia + load.inertia) * x_.omega_h * x_.omega_h +
                p_.spring_stiffness * twist * twist + load.stiffness * stretch * stretch);
}

PlantMatrix plant_system_matrix(const SeaParameters& p, const LinkLoad& load,
                                bool motor_stuck) noexcept {
  const double k = p.spring_stiffness;
  const double d = p.spring_damping;
  const double jm = p.motor_inertia;
  const double jl = p.link_inertia + load.inertia;
  PlantMatrix a{};
  if (!motor_stuck) {
    a[0][1] = 1.0;
    a[1][0] = -k / jm;
    a[1][1] = -(d + p.motor_viscous_friction) / jm;
    a[1][2] = k / jm;
    a[1][3] = d / jm;
  }
  a[2][3] = 1.0;
  a[3][0] = k / jl;
  a[3][1] = d / jl;
  a[3][2] = -(k + load.stiffness) / jl;
  a[3][3] = -(d + load.damping + p.link_viscous_friction) / jl;
  return a;
}

// u = [tau_motor, K r - T]. For RK4, S = h (I + hA/2 + (hA)^2/6 + (hA)^3/24) gives D = S A,
// G = S B (see the header). For the exact map, exp([[A, B], [0, 0]] h) = [[exp(hA), G], [0, I]].
// Fixed-size Eigen matrices keep every temporary (the Pade approximant and its LU included) on
// the stack, so a cache miss on the real-time path does not allocate (tested).
void SeaPlant::compute_map(const LinkLoad& load, double h, bool motor_stuck,
                           LinearMap& out) const noexcept {
  const PlantMatrix rows = plant_system_matrix(p_, load, motor_stuck);
  Eigen::Matrix4d a;
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) a(i, j) = rows[i][j];
  }
  Eigen::Matrix<double, 4, 2> b = Eigen::Matrix<double, 4, 2>::Zero();
  if (!motor_stuck) b(1, 0) = 1.0 / p_.motor_inertia;
  b(3, 1) = 1.0 / (p_.link_inertia + load.inertia);

  Eigen::Matrix4d dm;
  Eigen::Matrix<double, 4, 2> gm;
  if (integrator_ != PlantIntegrator::kRk4) {
    Eigen::Matrix<double, 6, 6> m = Eigen::Matrix<double, 6, 6>::Zero();
    m.topLeftCorner<4, 4>() = a * h;
    m.topRightCorner<4, 2>() = b * h;
    const Eigen::Matrix<double, 6, 6> e = m.exp();
    dm = e.topLeftCorner<4, 4>() - Eigen::Matrix4d::Identity();
    gm = e.topRightCorner<4, 2>();
  } else {
    const Eigen::Matrix4d ha = a * h;
    const Eigen::Matrix4d s = h * (Eigen::Matrix4d::Identity() +
                                   ha * (0.5 * Eigen::Matrix4d::Identity() +
                                         ha * (Eigen::Matrix4d::Identity() / 6.0 + ha / 24.0)));
    dm = s * a;
    gm = s * b;
  }
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) out.columns[j][i] = dm(i, j);
    out.columns[4][i] = gm(i, 0);
    out.columns[5][i] = gm(i, 1);
  }
  out.friction_impulse = p_.motor_friction * h * inv_motor_inertia_;
  out.stiffness = load.stiffness;
  out.damping = load.damping;
  out.inertia = load.inertia;
  out.h = h;
}

}  // namespace seaforce
