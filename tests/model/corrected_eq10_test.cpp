// Eq. (10) as printed, (Jm/k) tau_s'' + tau_s = tau_m + Jm theta_h'', has a sign slip; Eq. (8)
// gives (Jm/k) tau_s'' + tau_s = tau_m - Jm theta_h'' (docs/errata.md, item 1). The simulated
// plant integrates Eq. (8) itself, so its spring torque must obey the corrected form.

#include <gtest/gtest.h>

#include <cmath>

#include "seaforce/model/sea_plant.hpp"

namespace seaforce {
namespace {

TEST(SeaPlant, SpringTorqueObeysEq10WithAMinusSign) {
  SeaParameters p;
  p.spring_damping = 0.0;
  p.motor_friction = 0.0;
  p.motor_viscous_friction = 0.0;
  p.link_viscous_friction = 0.0;
  SeaPlant plant(p, PlantIntegrator::kExact);
  // A held hand (10 Nm/rad, 1.5 g m^2) and a wound spring: theta_h'' is about 120 rad/s^2, so
  // Jm theta_h'' is about 0.05 Nm, far above the error of the second difference below.
  const LinkLoad hand{10.0, 0.0, 0.0015, 0.0, 0.0};
  const double tau_m = 0.3;
  const double h = 1e-5;
  plant.reset({0.2, 0.0, 0.0, 0.0}, hand);
  const double tau_s0 = plant.spring_torque();
  plant.step(tau_m, hand, h);
  const double tau_s1 = plant.spring_torque();
  const double theta_h_ddot = plant.link_acceleration();
  plant.step(tau_m, hand, h);
  const double tau_s2 = plant.spring_torque();
  const double tau_s_ddot = (tau_s0 - 2.0 * tau_s1 + tau_s2) / (h * h);

  const double jm_over_k = p.motor_inertia / p.spring_stiffness;
  const double human_term = p.motor_inertia * theta_h_ddot;
  ASSERT_GT(std::abs(human_term), 0.04);
  const double left = jm_over_k * tau_s_ddot + tau_s1;
  EXPECT_NEAR(left, tau_m - human_term, 1e-6);             // derived
  EXPECT_GT(std::abs(left - (tau_m + human_term)), 0.08);  // as printed: off by 2 Jm theta_h''
}

}  // namespace
}  // namespace seaforce
