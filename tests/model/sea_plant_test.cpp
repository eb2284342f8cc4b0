#include "seaforce/model/sea_plant.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "seaforce/core/config_error.hpp"
#include "seaforce/core/numeric.hpp"
#include "seaforce/model/nominal_model.hpp"
#include "support/allocation_counter.hpp"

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

TEST(SeaPlant, UndampedFrictionlessUnforcedPlantConservesEnergy) {
  for (const PlantIntegrator integrator : {PlantIntegrator::kRk4, PlantIntegrator::kExact}) {
    SeaPlant plant(lossless(), integrator);
    // A held human spring on the link stores energy too.
    const LinkLoad load{10.0, 0.0, 0.0015, 0.02, 0.0};
    plant.reset({0.1, 2.0, -0.05, -1.0});
    const double e0 = plant.mechanical_energy(load);
    double worst = 0.0;
    for (int i = 0; i < 120000; ++i) {  // 10 s, ~800 periods of the fastest mode
      plant.step(0.0, load, kSubstep);
      worst = std::fmax(worst, std::fabs(plant.mechanical_energy(load) - e0) / e0);
    }
    EXPECT_LT(worst, 1e-9) << "integrator " << static_cast<int>(integrator);
  }
}

TEST(SeaPlant, FreeResponseMatchesTheTwoMassModes) {
  const SeaParameters p = lossless();
  SeaPlant plant(p);
  const double jm = p.motor_inertia;
  const double jl = p.link_inertia;
  const double k = p.spring_stiffness;
  // Twist mode sqrt(k (1/Jm + 1/Jl)) plus the rigid mode (uniform drift of the inertia centre).
  const double omega = std::sqrt(k * (1.0 / jm + 1.0 / jl));
  const double twist0 = 0.05;
  const double drift = 0.7;  // [rad/s], both bodies
  plant.reset({twist0, drift, 0.0, drift});
  const double centre0 = jm * twist0 / (jm + jl);
  double worst = 0.0;
  double worst_velocity = 0.0;
  for (int i = 1; i <= 24000; ++i) {
    plant.step(0.0, {}, kSubstep);
    const double t = i * kSubstep;
    const double twist = twist0 * std::cos(omega * t);
    const double centre = centre0 + drift * t;
    const double theta_m = centre + jl / (jm + jl) * twist;
    const double theta_h = centre - jm / (jm + jl) * twist;
    const SeaState& x = plant.state();
    worst = std::fmax(worst, std::fabs(x.theta_m - theta_m));
    worst = std::fmax(worst, std::fabs(x.theta_h - theta_h));
    const double omega_m = drift - jl / (jm + jl) * twist0 * omega * std::sin(omega * t);
    worst_velocity = std::fmax(worst_velocity, std::fabs(x.omega_m - omega_m));
  }
  // RK4's phase error after 2 s (26 periods) at omega h = 0.0068 is ~1e-10 of the amplitude.
  EXPECT_LT(worst, 1e-9);           // rad
  EXPECT_LT(worst_velocity, 1e-7);  // rad/s, against an amplitude of 0.62 rad/s
}

TEST(SeaPlant, EnergyDecreasesMonotonicallyWithFrictionAndDamping) {
  SeaParameters p;  // default friction
  p.spring_damping = 0.002;
  SeaPlant plant(p);
  const LinkLoad load{5.0, 0.05, 0.0005, 0.0, 0.0};
  plant.reset({0.4, 3.0, -0.2, 0.0});
  double previous = plant.mechanical_energy(load);
  const double e0 = previous;
  int increases = 0;
  for (int i = 0; i < 36000; ++i) {
    plant.step(0.0, load, kSubstep);
    const double e = plant.mechanical_energy(load);
    if (e > previous + 1e-15 * e0) ++increases;
    previous = e;
  }
  EXPECT_EQ(increases, 0);
  // The motor ends stuck by friction, keeping a little spring twist (|tau_s| <= F_c).
  EXPECT_LT(previous, 0.02 * e0);
  EXPECT_EQ(plant.state().omega_m, 0.0);
}

// Work of the motor torque minus all dissipation equals the change of stored energy.
TEST(SeaPlant, EnergyBalanceWithAnInput) {
  SeaParameters p;
  p.spring_damping = 0.001;
  SeaPlant plant(p);
  const LinkLoad load{2.0, 0.01, 0.001, 0.0, 0.0};
  plant.reset({});
  const double e0 = plant.mechanical_energy(load);
  double input = 0.0;
  double dissipated = 0.0;
  const auto power_loss = [&](const SeaState& x) {
    const double dw = x.omega_m - x.omega_h;
    return p.motor_viscous_friction * x.omega_m * x.omega_m +
           (p.link_viscous_friction + load.damping) * x.omega_h * x.omega_h +
           p.spring_damping * dw * dw;
  };
  for (int i = 0; i < 24000; ++i) {
    const double tau = 0.4 * std::sin(2.0 * kPi * 3.0 * i * kSubstep);
    const SeaState before = plant.state();
    plant.step(tau, load, kSubstep);
    const SeaState& after = plant.state();
    input += tau * (after.theta_m - before.theta_m);  // exact for a held torque
    dissipated += 0.5 * kSubstep * (power_loss(before) + power_loss(after)) +
                  p.motor_friction * std::fabs(after.theta_m - before.theta_m);
  }
  const double stored = plant.mechanical_energy(load) - e0;
  ASSERT_GT(input, 0.1);
  // Measured residual: 5.6e-5 of the input, from the trapezoid and the friction reversals.
  EXPECT_NEAR(input - dissipated, stored, 2e-4 * input);
}

TEST(SeaPlant, CoulombFrictionHoldsTheMotorBelowBreakaway) {
  SeaParameters p;
  p.motor_friction = 0.1;
  SeaPlant plant(p);
  // Link pinned by a stiff load; 0.06 Nm of motor torque cannot overcome 0.1 Nm of friction
  // even with the spring's reaction.
  const LinkLoad pinned{1.0e4, 1.0, 0.0, 0.0, 0.0};
  plant.reset({});
  for (int i = 0; i < 12000; ++i) plant.step(0.06, pinned, kSubstep);
  EXPECT_EQ(plant.state().omega_m, 0.0);
  EXPECT_NEAR(plant.state().theta_m, 0.0, 1e-12);
}

TEST(SeaPlant, CoulombFrictionAboveBreakawayLeavesTheNetTorque) {
  SeaParameters p = lossless();
  p.motor_friction = 0.1;
  SeaPlant plant(p);
  plant.reset({});
  // Over 1 ms the spring barely twists: omega_m = (tau - F_c) t / Jm to first order.
  for (int i = 0; i < 12; ++i) plant.step(0.3, {}, kSubstep);
  const double t = 12 * kSubstep;
  EXPECT_NEAR(plant.state().omega_m, (0.3 - 0.1) * t / p.motor_inertia, 1e-3);
}

// Coulomb friction F_c on a motor sliding at omega_0 with no other torque (no spring twist, the
// link moving along) removes the impulse F_c h / Jm from its velocity in a sub-step of h, and
// stops it, never reverses it, when that impulse is larger: omega = max(0, omega_0 - F_c h / Jm).
// A friction that pushed (the wrong sign) would leave the velocity positive but larger.
TEST(SeaPlant, FrictionImpulseStopsButNeverReversesAtAnyStepSize) {
  SeaParameters p = lossless();
  p.motor_friction = 1.0;
  const double omega0 = 0.5;
  for (const PlantIntegrator integrator :
       {PlantIntegrator::kRk4, PlantIntegrator::kExact, PlantIntegrator::kExactEvents}) {
    // 1e-5 s slides (the impulse is 0.024 rad/s), 1e-3 s and 0.1 s stop the motor.
    for (const double h : {1e-5, 1e-3, 0.1}) {
      SeaPlant plant(p, integrator);
      plant.reset({0.0, omega0, 0.0, omega0});
      const double kinetic0 = 0.5 * p.motor_inertia * omega0 * omega0;
      plant.step(0.0, {}, h);
      const double omega = plant.state().omega_m;
      const double expected = std::fmax(0.0, omega0 - p.motor_friction * h / p.motor_inertia);
      // The spring twist built up within the sub-step changes it by ~1e-9 rad/s at 1e-5 s.
      EXPECT_NEAR(omega, expected, 1e-6)
          << "h = " << h << ", integrator " << static_cast<int>(integrator);
      EXPECT_LE(0.5 * p.motor_inertia * omega * omega, kinetic0) << "friction did work";
    }
  }
  // The sliding case is the one a sign error shows in: omega_0 - F_c h / Jm = 0.4756 rad/s.
  SeaPlant plant(p);
  plant.reset({0.0, omega0, 0.0, omega0});
  plant.step(0.0, {}, 1e-5);
  EXPECT_LT(plant.state().omega_m, omega0 - 0.02);
}

TEST(SeaPlant, DeliveredTorqueIsSaturatedAndNaNGivesZero) {
  SeaParameters p = lossless();
  p.motor_torque_limit = 1.0;
  SeaPlant a(p);
  SeaPlant b(p);
  a.step(50.0, {}, kSubstep);
  b.step(1.0, {}, kSubstep);
  EXPECT_EQ(a.state().omega_m, b.state().omega_m);
  SeaPlant c(p);
  c.step(kNaN, {}, kSubstep);
  EXPECT_EQ(c.state().omega_m, 0.0);
}

TEST(SeaPlant, ExactIntegratorMatchesRk4) {
  SeaParameters p;
  p.motor_friction = 0.0;
  p.spring_damping = 0.001;
  SeaPlant rk4(p, PlantIntegrator::kRk4);
  SeaPlant exact(p, PlantIntegrator::kExact);
  const LinkLoad load{10.0, 0.15, 0.0015, 0.01, 0.02};
  double worst = 0.0;
  for (int i = 0; i < 12000; ++i) {
    const double tau = 0.3 * std::sin(2.0 * kPi * 4.0 * i * kSubstep);
    rk4.step(tau, load, kSubstep);
    exact.step(tau, load, kSubstep);
    worst = std::fmax(worst, std::fabs(rk4.spring_torque() - exact.spring_torque()));
  }
  EXPECT_LT(worst, 1e-9);  // Nm
}

TEST(SeaPlant, StepsAllocateNothingEvenOnAnExactCacheMiss) {
  SeaPlant rk4(SeaParameters{});
  SeaPlant exact(SeaParameters{}, PlantIntegrator::kExact);
  testing::AllocationCounter counter;
  for (int i = 0; i < 100; ++i) {
    const LinkLoad load{1.0 + i, 0.0, 0.0, 0.0, 0.0};  // a new impedance every step
    rk4.step(0.1, load, kSubstep);
    exact.step(0.1, load, kSubstep);
  }
  EXPECT_EQ(counter.allocations(), 0u);
}

TEST(SeaPlant, LinkAccelerationFollowsEquation8) {
  SeaParameters p = lossless();
  SeaPlant plant(p);
  plant.reset({0.01, 0.0, 0.0, 0.0});
  const LinkLoad load{0.0, 0.0, 0.001, 0.0, 0.003};
  plant.step(0.0, load, 1e-9);
  // (Jl + J) theta_h'' = tau_s - tau_load
  EXPECT_NEAR(plant.link_acceleration(),
              (p.spring_stiffness * 0.01 - 0.003) / (p.link_inertia + 0.001), 1e-4);
}

TEST(SeaParameters, ValidationRejectsBadValuesNamingTheField) {
  SeaParameters p;
  EXPECT_FALSE(p.validate().has_value());
  p.spring_stiffness = 0.0;
  ASSERT_TRUE(p.validate().has_value());
  EXPECT_EQ(*p.validate(), "plant.spring_stiffness = 0 is out of range: allowed (0, 1e+06] Nm/rad");
  p = {};
  p.motor_inertia = 11.0;
  EXPECT_NE(p.validate()->find("plant.motor_inertia = 11"), std::string::npos);
  p = {};
  p.motor_friction = -0.1;
  EXPECT_NE(p.validate("truth")->find("truth.motor_friction"), std::string::npos);
  p = {};
  p.link_inertia = kNaN;
  EXPECT_NE(p.validate()->find("plant.link_inertia = nan"), std::string::npos);
  p = {};
  p.motor_torque_limit = 0.0;
  EXPECT_THROW(SeaPlant{p}, ConfigError);
}

TEST(NominalModel, ValidationRejectsBadValuesNamingTheField) {
  NominalModel m;
  EXPECT_FALSE(m.validate().has_value());
  m.torque_constant = -0.42;
  ASSERT_TRUE(m.validate().has_value());
  EXPECT_NE(m.validate()->find("controller.nominal.torque_constant = -0.42"), std::string::npos);
  m = {};
  m.spring_stiffness = 2e6;
  EXPECT_NE(m.validate()->find("controller.nominal.spring_stiffness"), std::string::npos);
}

}  // namespace
}  // namespace seaforce
