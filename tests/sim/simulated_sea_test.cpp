#include "seaforce/sim/simulated_sea.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>

#include "seaforce/core/assert.hpp"
#include "seaforce/core/config_error.hpp"
#include "seaforce/model/builtin_plant_engine.hpp"
#include "seaforce/sim/closed_loop.hpp"
#include "support/allocation_counter.hpp"
#include "test_controllers.hpp"

namespace seaforce {
namespace {

/// Every random source and every sensor effect switched on.
Scenario busy_scenario(std::uint64_t seed) {
  Scenario s;
  s.sim.duration = 0.5;
  s.sim.seed = seed;
  s.human.release_time = 0.25;
  s.human.release_duration = 0.05;
  s.human.voluntary = VoluntaryKind::kRandom;
  s.human.voluntary_amplitude = 0.05;
  s.human.tremor_amplitude = 0.01;
  s.human.reflex_stiffness = 1.0;
  s.human.reflex_damping = 0.01;
  s.contact.enabled = true;
  s.contact.position = 0.05;
  s.sensors.angle_noise = 2e-4;
  return s;
}

Trace run_pd(const Scenario& scenario) {
  SimulatedSea sea(scenario);
  const ReferenceGenerator reference(scenario.reference, scenario.sim.duration);
  testing::TestPdController controller;
  controller.configure({}, scenario.sim.control_period());
  Trace trace(scenario.sim);
  run_closed_loop(sea, controller, reference, trace);
  return trace;
}

bool identical(const Trace& a, const Trace& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t c = 0; c < Trace::kDoubleColumns; ++c) {
    // Bitwise, so that NaN columns compare equal too.
    if (std::memcmp(a.column(c).data(), b.column(c).data(), a.size() * sizeof(double)) != 0) {
      return false;
    }
  }
  return std::memcmp(a.status().data(), b.status().data(), a.size() * 2) == 0;
}

TEST(SimulatedSea, StartsAtRestAtTheHumanRestAngle) {
  Scenario s;
  s.human.rest_angle = 0.1;
  const SimulatedSea sea(s);
  const ControllerInput in = sea.measure();
  const double r = 0.018 * kPi / 180.0;
  EXPECT_NEAR(in.theta_m, 0.1, r);
  EXPECT_LE(in.theta_m, 0.1);
  EXPECT_EQ(in.theta_m, in.theta_h);
  EXPECT_EQ(in.omega_m, 0.0);
  EXPECT_EQ(in.alpha_h, 0.0);
  EXPECT_EQ(in.tau_d, 0.0);
  EXPECT_EQ(sea.time(), 0.0);
  EXPECT_EQ(sea.spring_torque(), 0.0);
  EXPECT_EQ(sea.human_torque(), 0.0);
}

TEST(SimulatedSea, StepAndMeasureAllocateNothing) {
  SimulatedSea sea(busy_scenario(1));
  testing::AllocationCounter counter;
  double sum = 0.0;
  for (int k = 0; k < 3000; ++k) {
    const ControllerInput in = sea.measure();
    sum += in.theta_m + in.omega_h + in.alpha_h;
    sea.step(0.3 * std::sin(k * 0.01));
  }
  sea.reset();
  EXPECT_EQ(counter.allocations(), 0u);
  EXPECT_TRUE(std::isfinite(sum));
}

TEST(SimulatedSea, CommandReachesTheMotorAfterTheActuationDelay) {
  Scenario s;
  s.sensors.actuation_delay_samples = 3;
  SimulatedSea sea(s);
  sea.step(0.5);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(sea.delivered_motor_torque(), 0.0);
    sea.step(0.0);
  }
  EXPECT_EQ(sea.delivered_motor_torque(), 0.5);
  sea.step(0.0);
  EXPECT_EQ(sea.delivered_motor_torque(), 0.0);
}

TEST(SimulatedSea, CurrentLoopUsesTheNominalTorqueConstantAndSaturates) {
  Scenario s;
  s.sensors.actuation_delay_samples = 0;
  s.plant.torque_constant = 0.42 * 1.04;  // 4 % loop-gain error
  s.plant.motor_torque_limit = 1.5;
  SimulatedSea sea(s);
  sea.step(1.0);
  EXPECT_NEAR(sea.delivered_motor_torque(), 1.04, 1e-14);
  sea.step(10.0);
  EXPECT_EQ(sea.delivered_motor_torque(), 1.5);
  sea.step(kNaN);
  EXPECT_EQ(sea.delivered_motor_torque(), 0.0);
}

TEST(SimulatedSea, MeasuredSpringTorqueIsWithinOneCountOfTheTruth) {
  Scenario s = busy_scenario(3);
  s.sensors.angle_noise = 0.0;
  s.plant.spring_damping = 0.0;
  SimulatedSea sea(s);
  const double k = s.plant.spring_stiffness;
  const double r = 0.018 * kPi / 180.0;
  double worst = 0.0;
  for (int k_step = 0; k_step < 1500; ++k_step) {
    sea.step(0.4 * std::sin(2.0 * kPi * 4.0 * sea.time()));
    worst = std::fmax(worst, std::fabs(sea.measured_spring_torque() - sea.spring_torque()));
  }
  EXPECT_LT(worst, k * r);
  EXPECT_GT(worst, 0.1 * k * r);  // quantisation is visible
}

TEST(SimulatedSea, PulseTimingVelocityTracksTheTrueVelocity) {
  Scenario s;
  s.human.schedule = HumanSchedule::kFree;
  s.sensors.actuation_delay_samples = 0;
  SimulatedSea sea(s);
  double worst = 0.0;
  double peak = 0.0;
  for (int k = 0; k < 3000; ++k) {
    sea.step(0.3 * std::sin(2.0 * kPi * 4.0 * sea.time()));
    if (k > 300) {
      worst = std::fmax(worst, std::fabs(sea.measure().omega_m - sea.true_state().omega_m));
      peak = std::fmax(peak, std::fabs(sea.true_state().omega_m));
    }
  }
  ASSERT_GT(peak, 1.0);
  // The estimate is the mean over the last inter-periods, at most a period (and an
  // inter-period) old; at this speed its error is a few percent of the peak.
  EXPECT_LT(worst, 0.05 * peak);
}

TEST(SimulatedSea, ZeroResolutionGivesTheTrueVelocity) {
  Scenario s;
  s.sensors.encoder_resolution_deg = 0.0;
  SimulatedSea sea(s);
  for (int k = 0; k < 100; ++k) sea.step(0.2);
  EXPECT_EQ(sea.measure().omega_m, sea.true_state().omega_m);
  EXPECT_EQ(sea.measure().theta_h, sea.true_state().theta_h);
}

TEST(SimulatedSea, AFixedSeedGivesBitIdenticalTracesAndAnotherSeedDiffers) {
  const Trace a = run_pd(busy_scenario(7));
  const Trace b = run_pd(busy_scenario(7));
  const Trace c = run_pd(busy_scenario(8));
  EXPECT_TRUE(identical(a, b));
  EXPECT_FALSE(identical(a, c));
}

TEST(SimulatedSea, ResetRepeatsTheRunBitForBit) {
  const Scenario s = busy_scenario(5);
  SimulatedSea sea(s);
  const ReferenceGenerator reference(s.reference, s.sim.duration);
  testing::TestPdController controller;
  Trace first(s.sim);
  Trace second(s.sim);
  run_closed_loop(sea, controller, reference, first);
  sea.reset();
  controller.reset();
  run_closed_loop(sea, controller, reference, second);
  EXPECT_TRUE(identical(first, second));
}

TEST(SimulatedSea, AcceptsAnyPlantEngine) {
  const Scenario s;
  SimulatedSea sea(s, std::make_unique<BuiltinPlantEngine>(s.plant, s.contact));
  sea.step(0.5);  // delivered one period later, above the 0.1 Nm of Coulomb friction
  sea.step(0.5);
  EXPECT_GT(sea.true_state().omega_m, 0.0);
  EXPECT_THROW(SimulatedSea(s, nullptr), InvariantError);  // a caller's mistake, not a setting
}

TEST(SimulatedSea, MujocoEngineMustBeGivenExplicitly) {
  Scenario s;
  s.sim.engine = PlantEngineKind::kMujoco;
  try {
    SimulatedSea sea(s);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("sim.engine = mujoco", 0), 0u);
  }
}

TEST(SimulatedSea, RejectsAnInvalidScenarioNamingTheField) {
  Scenario s;
  s.sensors.velocity_cutoff = 2000.0;  // above 1.5 kHz Nyquist
  try {
    SimulatedSea sea(s);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              "sensors.velocity_cutoff = 2000 is out of range: allowed [0, 1500] Hz (Nyquist of "
              "sim.control_rate)");
  }
}

}  // namespace
}  // namespace seaforce
