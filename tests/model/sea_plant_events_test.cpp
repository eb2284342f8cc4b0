// PlantIntegrator::kExactEvents: zero-order hold with the Coulomb friction events located on the
// exact solution (model/sea_plant.hpp).

#include <gtest/gtest.h>

#include <cmath>

#include "seaforce/core/numeric.hpp"
#include "seaforce/model/sea_plant.hpp"

namespace seaforce {
namespace {

constexpr double kSubstep = 1.0 / 12000.0;  // 3 kHz control, 4 sub-steps

SeaParameters lossless() {
  SeaParameters p;
  p.spring_damping = 0.0;
  p.motor_friction = 0.0;
  p.motor_viscous_friction = 0.0;
  p.link_viscous_friction = 0.0;
  return p;
}

// Coulomb friction as the only loss, so that the energy balance has a single dissipation term.
SeaParameters coulomb_only() {
  SeaParameters p = lossless();
  p.motor_friction = 0.1;
  return p;
}

// Held per sub-step of the coarse step, and crossing the breakaway torque both ways: the motor
// stops, sticks, breaks away and reverses many times.
double drive(int coarse_step) { return 0.3 * std::sin(2.0 * kPi * 2.0 * coarse_step * kSubstep); }

TEST(SeaPlantExactEvents, FreeResponseMatchesTheTwoMassModesToRounding) {
  for (const PlantIntegrator integrator :
       {PlantIntegrator::kExact, PlantIntegrator::kExactEvents}) {
    const SeaParameters p = lossless();
    SeaPlant plant(p, integrator);
    const double jm = p.motor_inertia;
    const double jl = p.link_inertia;
    const double omega = std::sqrt(p.spring_stiffness * (1.0 / jm + 1.0 / jl));
    const double twist0 = 0.05;
    const double drift = 0.7;  // [rad/s], both bodies
    plant.reset({twist0, drift, 0.0, drift});
    const double centre0 = jm * twist0 / (jm + jl);
    double worst = 0.0;
    double worst_velocity = 0.0;
    for (int i = 1; i <= 2400; ++i) {  // 0.2 s, 2.6 periods of the twist mode
      plant.step(0.0, {}, kSubstep);
      const double t = i * kSubstep;
      const double twist = twist0 * std::cos(omega * t);
      const double centre = centre0 + drift * t;
      const SeaState& x = plant.state();
      worst = std::fmax(worst, std::fabs(x.theta_m - (centre + jl / (jm + jl) * twist)));
      worst = std::fmax(worst, std::fabs(x.theta_h - (centre - jm / (jm + jl) * twist)));
      const double omega_m = drift - jl / (jm + jl) * twist0 * omega * std::sin(omega * t);
      worst_velocity = std::fmax(worst_velocity, std::fabs(x.omega_m - omega_m));
    }
    // Relative to the angle reached (0.15 rad) and to the velocity amplitude: no truncation
    // error, only the rounding of 2400 steps (RK4 is off by 5e-11 and 9e-11 here).
    EXPECT_LT(worst / (centre0 + drift * 0.2), 1e-12) << static_cast<int>(integrator);
    EXPECT_LT(worst_velocity / (drift + twist0 * omega), 1e-12) << static_cast<int>(integrator);
  }
}

TEST(SeaPlantExactEvents, FrictionWorkClosesTheEnergyBalance) {
  SeaPlant plant(coulomb_only(), PlantIntegrator::kExactEvents);
  const LinkLoad load{2.0, 0.0, 0.001, 0.0, 0.0};  // a human spring, no damping
  plant.reset({});
  const double e0 = plant.mechanical_energy(load);
  double input = 0.0;
  for (int i = 0; i < 24000; ++i) {
    const double tau = drive(i);
    const double theta_m = plant.state().theta_m;
    plant.step(tau, load, kSubstep);
    input += tau * (plant.state().theta_m - theta_m);  // exact for a held torque
  }
  const double stored = plant.mechanical_energy(load) - e0;
  ASSERT_GT(plant.friction_work(), 0.1 * input);  // friction matters in this run
  // The impulse friction of kRk4 and kExact leaves ~6e-5 of the input here (sea_plant_test).
  EXPECT_NEAR(input - plant.friction_work(), stored, 1e-11 * input);
}

TEST(SeaPlantExactEvents, TheSolutionDoesNotDependOnTheSubstep) {
  // The same held torques over each coarse step, integrated in 1 and in 8 pieces: with every
  // stop and breakaway located exactly both are the one exact solution.
  SeaPlant coarse(coulomb_only(), PlantIntegrator::kExactEvents);
  SeaPlant fine(coulomb_only(), PlantIntegrator::kExactEvents);
  SeaPlant impulse_coarse(coulomb_only(), PlantIntegrator::kExact);
  SeaPlant impulse_fine(coulomb_only(), PlantIntegrator::kExact);
  const LinkLoad load{2.0, 0.0, 0.001, 0.0, 0.0};
  int stuck_steps = 0;
  for (int i = 0; i < 12000; ++i) {
    const double tau = drive(i);
    coarse.step(tau, load, kSubstep);
    impulse_coarse.step(tau, load, kSubstep);
    for (int k = 0; k < 8; ++k) {
      fine.step(tau, load, kSubstep / 8);
      impulse_fine.step(tau, load, kSubstep / 8);
    }
    stuck_steps += coarse.state().omega_m == 0.0 ? 1 : 0;
  }
  ASSERT_GT(stuck_steps, 100);
  const auto distance = [](const SeaPlant& a, const SeaPlant& b) {
    return std::fmax(std::fabs(a.state().theta_m - b.state().theta_m),
                     std::fabs(a.state().theta_h - b.state().theta_h));
  };
  // Measured: 6.8e-14 rad for exact_events, 8.9e-7 rad for the impulse friction of kExact.
  EXPECT_LT(distance(coarse, fine), 1e-11);                 // rad
  EXPECT_GT(distance(impulse_coarse, impulse_fine), 1e-7);  // the impulse method is not exact
  EXPECT_NEAR(coarse.friction_work(), fine.friction_work(), 1e-12);
}

TEST(SeaPlantExactEvents, AStuckMotorStaysExactlyWhereItIsBelowBreakaway) {
  SeaPlant plant(coulomb_only(), PlantIntegrator::kExactEvents);
  // The link swings on a human spring; the spring torque it puts on the motor stays below
  // F_c - |tau| = 0.04 Nm (amplitude 0.02 rad through k = 1.04 Nm/rad).
  const LinkLoad load{5.0, 0.0, 0.001, 0.0, 0.0};
  plant.reset({0.0, 0.0, 0.02, 0.0});
  int reversals = 0;
  double previous_omega_h = 0.0;
  for (int i = 0; i < 24000; ++i) {
    plant.step(0.06, load, kSubstep);
    ASSERT_EQ(plant.state().theta_m, 0.0) << "step " << i;
    ASSERT_EQ(plant.state().omega_m, 0.0) << "step " << i;
    reversals += plant.state().omega_h * previous_omega_h < 0.0 ? 1 : 0;
    previous_omega_h = plant.state().omega_h;
  }
  EXPECT_GT(reversals, 20);  // the link did move
  EXPECT_EQ(plant.friction_work(), 0.0);
}

TEST(SeaPlantExactEvents, BreakawayHappensWhenTheNetTorqueReachesFriction) {
  // Stuck motor, link released from a twist: the spring torque on the motor falls as the link
  // swings in, and the motor breaks away inside a sub-step. Right after that sub-step the
  // motor moves with the sign of the net torque, and the net torque at the sub-step's start
  // was within F_c.
  SeaPlant plant(coulomb_only(), PlantIntegrator::kExactEvents);
  const LinkLoad load{0.0, 0.0, 0.0, 0.0, 0.0};
  plant.reset({0.0, 0.0, -0.2, 0.0});  // tau_s = 0.208 Nm
  const double tau = 0.15;             // net -0.058 Nm, held by friction at first
  int breakaway = -1;
  for (int i = 0; i < 2400 && breakaway < 0; ++i) {
    const SeaState before = plant.state();
    plant.step(tau, load, kSubstep);
    if (plant.state().omega_m != 0.0) {
      breakaway = i;
      const double net_before =
          tau - plant.parameters().spring_stiffness * (before.theta_m - before.theta_h);
      EXPECT_LE(std::fabs(net_before), 0.1);
      EXPECT_EQ(before.omega_m, 0.0);
    }
  }
  ASSERT_GT(breakaway, 0);
  // The net torque at breakaway was +F_c: the motor goes forward.
  EXPECT_GT(plant.state().omega_m, 0.0);
}

}  // namespace
}  // namespace seaforce
