// The MuJoCo engine against the builtin one, open loop: the same plant, load and torque give
// the same motion. Also the parameter mapping, the plug-in of other MJCF models and the
// real-time contract.

#include "seaforce/mujoco/mujoco_plant_engine.hpp"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "engine_runs.hpp"
#include "seaforce/core/config_error.hpp"
#include "seaforce/model/builtin_plant_engine.hpp"
#include "seaforce/sim/simulated_sea.hpp"
#include "support/allocation_counter.hpp"

namespace seaforce {
namespace {

using testing::ConstantLoad;
using testing::cycle_amplitudes;
using testing::EngineSample;
using testing::run_engine;
using testing::spring_torque_of;
using testing::upward_crossings;

constexpr double kPeriod = 1.0 / 3000.0;
constexpr int kSubsteps = 4;

double no_torque(double) { return 0.0; }
double sine_torque(double t) { return 0.3 * std::sin(2.0 * kPi * 4.0 * t); }

double max_difference(const std::vector<EngineSample>& a, const std::vector<EngineSample>& b,
                      double (*value)(const EngineSample&)) {
  double out = 0.0;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    out = std::fmax(out, std::fabs(value(a[i]) - value(b[i])));
  }
  return out;
}
double max_abs(const std::vector<EngineSample>& a, double (*value)(const EngineSample&)) {
  double out = 0.0;
  for (const EngineSample& s : a) out = std::fmax(out, std::fabs(value(s)));
  return out;
}
double theta_h_of(const EngineSample& s) { return s.state.theta_h; }
double human_torque_of(const EngineSample& s) { return s.human_torque; }
double link_acceleration_of(const EngineSample& s) { return s.link_acceleration; }

SimulationParameters relative_model() {
  SimulationParameters sim;
  sim.mujoco_model = testing::test_file("models/sea_relative.xml");
  sim.mujoco_motor_joint = "rotor";
  sim.mujoco_link_joint = "deflection";
  sim.mujoco_spring = "deflection";
  sim.mujoco_human_body = "grip";
  return sim;
}

SimulationParameters exoskeleton() {
  SimulationParameters sim;
  sim.mujoco_model = "exoskeleton_knee.xml";
  sim.mujoco_motor_joint = "knee_motor";
  sim.mujoco_link_joint = "knee_spring";
  sim.mujoco_spring = "knee_spring";
  sim.mujoco_human_body = "shank_cuff";
  sim.mujoco_obstacle_geom = "";
  sim.mujoco_use_model_parameters = true;
  return sim;
}

// Released from a twist, without Coulomb friction: both engines integrate the same linear ODE
// with classical RK4 at the same step, so they agree to round-off.
TEST(MujocoPlantEngine, FrictionlessFreeResponseMatchesBuiltinEngine) {
  SeaParameters plant;
  plant.motor_friction = 0.0;
  plant.spring_damping = 0.002;
  BuiltinPlantEngine builtin(plant, {}, PlantIntegrator::kRk4);
  MujocoPlantEngine mujoco(plant, {}, SimulationParameters{});
  ConstantLoad load;
  const SeaState start{0.3, 0.0, 0.0, 0.0};
  const auto a = run_engine(builtin, start, load, 3000, kPeriod, kSubsteps, no_torque);
  const auto b = run_engine(mujoco, start, load, 3000, kPeriod, kSubsteps, no_torque);

  const auto crossings_a = upward_crossings(a, spring_torque_of);
  const auto crossings_b = upward_crossings(b, spring_torque_of);
  ASSERT_GE(crossings_a.size(), 10u);
  ASSERT_EQ(crossings_a.size(), crossings_b.size());
  const double frequency_a =
      static_cast<double>(crossings_a.size() - 1) / (crossings_a.back() - crossings_a[0]);
  const double frequency_b =
      static_cast<double>(crossings_b.size() - 1) / (crossings_b.back() - crossings_b[0]);
  EXPECT_NEAR(frequency_b, frequency_a, 1e-6 * frequency_a);  // 13.02 Hz
  const auto amplitudes_a = cycle_amplitudes(a, crossings_a, spring_torque_of);
  const auto amplitudes_b = cycle_amplitudes(b, crossings_b, spring_torque_of);
  for (std::size_t i = 0; i < amplitudes_a.size(); ++i) {
    EXPECT_NEAR(amplitudes_b[i], amplitudes_a[i], 1e-6 * amplitudes_a[0]) << "cycle " << i;
  }
  EXPECT_LT(max_difference(a, b, spring_torque_of), 1e-9);
  EXPECT_LT(max_difference(a, b, link_acceleration_of), 1e-6);
}

// With the metal support (J_M = 0.0039 kg m^2) in its own model file.
TEST(MujocoPlantEngine, MetalSupportFreeResponseMatchesBuiltinEngine) {
  SeaParameters plant;
  plant.motor_friction = 0.0;
  plant.link_inertia = kMetalLoadInertia;
  SimulationParameters sim;
  sim.mujoco_model = "sea_metal.xml";
  BuiltinPlantEngine builtin(plant, {}, PlantIntegrator::kRk4);
  MujocoPlantEngine mujoco(plant, {}, sim);
  ConstantLoad load;
  const SeaState start{0.3, 0.0, 0.0, 0.0};
  const auto a = run_engine(builtin, start, load, 3000, kPeriod, kSubsteps, no_torque);
  const auto b = run_engine(mujoco, start, load, 3000, kPeriod, kSubsteps, no_torque);
  EXPECT_LT(max_difference(a, b, spring_torque_of), 1e-9);
  EXPECT_LT(max_difference(a, b, theta_h_of), 1e-9);
}

// Coulomb friction is an impulse in the builtin plant and a frictionloss constraint in MuJoCo;
// the decaying oscillation and the angle where the rotor sticks still agree.
TEST(MujocoPlantEngine, FreeResponseWithCoulombFrictionMatchesBuiltinEngine) {
  const SeaParameters plant;  // 0.1 Nm of motor friction
  BuiltinPlantEngine builtin(plant, {}, PlantIntegrator::kRk4);
  MujocoPlantEngine mujoco(plant, {}, SimulationParameters{});
  ConstantLoad load;
  const SeaState start{0.3, 0.0, 0.0, 0.0};
  const auto a = run_engine(builtin, start, load, 3000, kPeriod, kSubsteps, no_torque);
  const auto b = run_engine(mujoco, start, load, 3000, kPeriod, kSubsteps, no_torque);
  const auto crossings_a = upward_crossings(a, spring_torque_of);
  const auto crossings_b = upward_crossings(b, spring_torque_of);
  ASSERT_GE(crossings_a.size(), 8u);
  ASSERT_EQ(crossings_a.size(), crossings_b.size());
  for (std::size_t i = 0; i < crossings_a.size(); ++i) {
    EXPECT_NEAR(crossings_b[i], crossings_a[i], 2e-5) << "crossing " << i;  // [s]
  }
  const auto amplitudes_a = cycle_amplitudes(a, crossings_a, spring_torque_of);
  const auto amplitudes_b = cycle_amplitudes(b, crossings_b, spring_torque_of);
  for (std::size_t i = 0; i + 1 < amplitudes_a.size(); ++i) {
    EXPECT_NEAR(amplitudes_b[i], amplitudes_a[i], 5e-3 * amplitudes_a[i]) << "cycle " << i;
  }
  // Where the rotor comes to rest (MuJoCo's friction is a stiff but soft constraint).
  EXPECT_NEAR(b.back().state.theta_m, a.back().state.theta_m, 1e-3);  // [rad]
  EXPECT_LT(max_difference(a, b, spring_torque_of), 2e-3 * max_abs(a, spring_torque_of));
}

// The held hand (K, B, J of the default human) under a 4 Hz motor torque: the impedance enters
// as a generalised force per sub-step and J through the hand body's inertia.
TEST(MujocoPlantEngine, HeldHumanLoadMatchesBuiltinEngine) {
  const SeaParameters plant;
  const HumanParameters human;  // held: K = 10 Nm/rad, B = 0.15 Nm s/rad, J = 0.0015 kg m^2
  ConstantLoad load(LinkLoad{human.stiffness, human.damping, human.inertia, 0.02, 0.01});
  BuiltinPlantEngine builtin(plant, {}, PlantIntegrator::kRk4);
  MujocoPlantEngine mujoco(plant, {}, SimulationParameters{});
  const auto a = run_engine(builtin, {}, load, 3000, kPeriod, kSubsteps, sine_torque);
  const auto b = run_engine(mujoco, {}, load, 3000, kPeriod, kSubsteps, sine_torque);
  EXPECT_LT(max_difference(a, b, spring_torque_of), 2e-3 * max_abs(a, spring_torque_of));
  EXPECT_LT(max_difference(a, b, theta_h_of), 2e-3 * max_abs(a, theta_h_of));
  EXPECT_LT(max_difference(a, b, human_torque_of), 2e-3 * max_abs(a, human_torque_of));
}

// The same with bodies MuJoCo would treat as "simple" (mass matrix frozen at compile time) and
// the human inertia on the link body itself.
TEST(MujocoPlantEngine, HumanInertiaOnASimpleLinkBodyMatchesBuiltinEngine) {
  const SeaParameters plant;
  const HumanParameters human;
  ConstantLoad load(LinkLoad{human.stiffness, human.damping, human.inertia, 0.0, 0.0});
  SimulationParameters sim;
  sim.mujoco_model = testing::test_file("models/sea_simple.xml");
  sim.mujoco_human_body = "";
  BuiltinPlantEngine builtin(plant, {}, PlantIntegrator::kRk4);
  MujocoPlantEngine mujoco(plant, {}, sim);
  const auto a = run_engine(builtin, {}, load, 3000, kPeriod, kSubsteps, sine_torque);
  const auto b = run_engine(mujoco, {}, load, 3000, kPeriod, kSubsteps, sine_torque);
  EXPECT_LT(max_difference(a, b, spring_torque_of), 2e-3 * max_abs(a, spring_torque_of));
  EXPECT_LT(max_difference(a, b, theta_h_of), 2e-3 * max_abs(a, theta_h_of));
}

// A load whose inertia steps (the hand lets go): the mass matrix is rebuilt at the step.
class ReleasingHand final : public LinkLoadSource {
 public:
  LinkLoad load(double t, const SeaState&) noexcept override {
    return t < 0.3 ? LinkLoad{10.0, 0.15, 0.0015, 0.0, 0.0} : LinkLoad{};
  }
};

TEST(MujocoPlantEngine, HumanInertiaChangeMatchesBuiltinEngine) {
  SeaParameters plant;
  plant.motor_friction = 0.0;
  BuiltinPlantEngine builtin(plant, {}, PlantIntegrator::kRk4);
  MujocoPlantEngine mujoco(plant, {}, SimulationParameters{});
  ReleasingHand hand;
  const auto a = run_engine(builtin, {}, hand, 1800, kPeriod, kSubsteps, sine_torque);
  const auto b = run_engine(mujoco, {}, hand, 1800, kPeriod, kSubsteps, sine_torque);
  EXPECT_LT(max_difference(a, b, spring_torque_of), 2e-3 * max_abs(a, spring_torque_of));
  EXPECT_LT(max_difference(a, b, theta_h_of), 2e-3 * max_abs(a, theta_h_of));
}

// Relative coordinates, a rotor with armature, a turned link inertia, an off-axis human body:
// after the engine writes Table 1 into it, the model is Eq. (8) again.
TEST(MujocoPlantEngine, RelativeCoordinateModelMatchesBuiltinEngine) {
  SeaParameters plant;
  plant.spring_damping = 0.001;
  const HumanParameters human;
  ConstantLoad load(LinkLoad{human.stiffness, human.damping, human.inertia, 0.0, 0.0});
  BuiltinPlantEngine builtin(plant, {}, PlantIntegrator::kRk4);
  MujocoPlantEngine mujoco(plant, {}, relative_model());
  EXPECT_TRUE(mujoco.effective_parameters().link_on_rotor);
  const auto a = run_engine(builtin, {}, load, 3000, kPeriod, kSubsteps, sine_torque);
  const auto b = run_engine(mujoco, {}, load, 3000, kPeriod, kSubsteps, sine_torque);
  EXPECT_LT(max_difference(a, b, spring_torque_of), 2e-3 * max_abs(a, spring_torque_of));
  EXPECT_LT(max_difference(a, b, theta_h_of), 2e-3 * max_abs(a, theta_h_of));
}

TEST(MujocoPlantEngine, PlantSectionIsWrittenIntoTheModel) {
  SeaParameters plant;
  plant.spring_stiffness = 2.5;
  plant.spring_damping = 0.003;
  plant.motor_inertia = 0.0012;
  plant.link_inertia = 0.004;
  plant.motor_friction = 0.2;
  plant.motor_viscous_friction = 0.001;
  plant.link_viscous_friction = 0.002;
  for (const SimulationParameters& sim : {SimulationParameters{}, relative_model()}) {
    const MujocoPlantEngine engine(plant, {}, sim);
    const MujocoEffectiveParameters& e = engine.effective_parameters();
    EXPECT_NEAR(e.spring_stiffness, 2.5, 1e-12) << sim.mujoco_model;
    EXPECT_NEAR(e.spring_damping, 0.003, 1e-12) << sim.mujoco_model;
    EXPECT_NEAR(e.spring_preload, 0.0, 1e-12) << sim.mujoco_model;
    EXPECT_NEAR(e.motor_inertia, 0.0012, 1e-15) << sim.mujoco_model;
    EXPECT_NEAR(e.link_inertia, 0.004, 1e-15) << sim.mujoco_model;
    EXPECT_EQ(e.motor_friction, 0.2) << sim.mujoco_model;
    EXPECT_EQ(e.motor_viscous_friction, 0.001) << sim.mujoco_model;
    EXPECT_EQ(e.link_viscous_friction, 0.002) << sim.mujoco_model;
  }
}

TEST(MujocoPlantEngine, TimestepIsThePlantSubstep) {
  SimulationParameters sim;
  sim.control_rate = 2000.0;
  sim.plant_substeps = 5;
  const MujocoPlantEngine engine(SeaParameters{}, {}, sim);
  EXPECT_DOUBLE_EQ(engine.effective_parameters().timestep, 1.0 / 10000.0);
}

TEST(MujocoPlantEngine, InertiasBelowTheModelsOwnAreRejected) {
  SeaParameters plant;
  plant.link_inertia = 1e-5;  // the wood frame's mass alone gives 1.25e-4 kg m^2
  try {
    const MujocoPlantEngine engine(plant, {}, SimulationParameters{});
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("plant.link_inertia = 1e-05"), std::string::npos)
        << e.what();
  }
  plant = {};
  plant.motor_inertia = 1e-4;  // below the relative model's rotor body (2e-4 kg m^2)
  EXPECT_THROW((MujocoPlantEngine(plant, {}, relative_model())), ConfigError);
}

// The user's own MJCF with its own numbers: the effective parameters are the file's, and its
// small oscillations about the hanging pose match the builtin plant given those parameters and
// the shank's pendulum stiffness m g d as a load.
TEST(MujocoPlantEngine, ExoskeletonModelRunsWithItsOwnParameters) {
  const MujocoPlantEngine probe(SeaParameters{}, {}, exoskeleton());
  const MujocoEffectiveParameters& e = probe.effective_parameters();
  EXPECT_NEAR(e.spring_stiffness, 100.0, 1e-12);
  EXPECT_NEAR(e.motor_inertia, 0.0109, 1e-12);
  EXPECT_NEAR(e.link_inertia, 0.045 + 3.2 * 0.24 * 0.24 + 1e-6 * 0.24 * 0.24, 1e-12);
  EXPECT_EQ(e.motor_friction, 0.3);
  EXPECT_EQ(e.motor_viscous_friction, 0.02);
  EXPECT_TRUE(e.link_on_rotor);

  SeaParameters plant;
  plant.spring_stiffness = e.spring_stiffness;
  plant.motor_inertia = e.motor_inertia;
  plant.link_inertia = e.link_inertia;
  plant.motor_friction = e.motor_friction;
  plant.motor_viscous_friction = e.motor_viscous_friction;
  plant.link_viscous_friction = e.link_viscous_friction;
  plant.motor_torque_limit = 50.0;
  const double pendulum = (3.2 + 1e-6) * 9.81 * 0.24;  // [Nm/rad]
  ConstantLoad gravity(LinkLoad{pendulum, 0.0, 0.0, 0.0, 0.0});
  ConstantLoad none;
  BuiltinPlantEngine builtin(plant, {}, PlantIntegrator::kRk4);
  MujocoPlantEngine mujoco(plant, {}, exoskeleton());
  const auto torque = [](double t) { return 2.0 * std::sin(2.0 * kPi * 3.0 * t); };
  const auto a = run_engine(builtin, {}, gravity, 6000, kPeriod, kSubsteps, torque);
  const auto b = run_engine(mujoco, {}, none, 6000, kPeriod, kSubsteps, torque);
  // Small angles (< 0.1 rad): sin(theta) = theta to 0.2 %; semi-implicit Euler in this model.
  // Measured: 0.11 % of the spring torque, 0.07 % of the angle.
  EXPECT_LT(max_abs(b, theta_h_of), 0.1);
  EXPECT_LT(max_difference(a, b, spring_torque_of), 3e-3 * max_abs(a, spring_torque_of));
  EXPECT_LT(max_difference(a, b, theta_h_of), 3e-3 * max_abs(a, theta_h_of));
}

TEST(MujocoPlantEngine, NonFiniteTorqueActsAsZero) {
  MujocoPlantEngine engine(SeaParameters{}, {}, SimulationParameters{});
  MujocoPlantEngine reference(SeaParameters{}, {}, SimulationParameters{});
  ConstantLoad load;
  const SeaState start{0.3, 0.0, 0.0, 0.0};
  engine.reset(start, {});
  reference.reset(start, {});
  for (int i = 0; i < 300; ++i) {
    engine.advance(kNaN, i * kPeriod, kPeriod, kSubsteps, load);
    reference.advance(0.0, i * kPeriod, kPeriod, kSubsteps, load);
  }
  EXPECT_EQ(engine.state().theta_m, reference.state().theta_m);
  EXPECT_EQ(engine.state().theta_h, reference.state().theta_h);
  EXPECT_EQ(engine.warnings(), 0);
}

TEST(MujocoPlantEngine, TorqueIsClampedToTheDriveLimit) {
  SeaParameters plant;
  plant.motor_friction = 0.0;
  BuiltinPlantEngine builtin(plant, {}, PlantIntegrator::kRk4);
  MujocoPlantEngine mujoco(plant, {}, SimulationParameters{});
  ConstantLoad load;
  const auto huge = [](double) { return 1e3; };
  const auto a = run_engine(builtin, {}, load, 30, kPeriod, kSubsteps, huge);
  const auto b = run_engine(mujoco, {}, load, 30, kPeriod, kSubsteps, huge);
  EXPECT_LT(max_difference(a, b, spring_torque_of), 1e-9);
}

TEST(MujocoPlantEngine, AdvanceDoesNotAllocate) {
  Scenario scenario;
  scenario.contact.enabled = true;
  MujocoPlantEngine engine(scenario.plant, scenario.contact, scenario.sim);
  ConstantLoad load(LinkLoad{0.0, 0.0, 0.0015, 0.0, 0.0});
  engine.reset({}, {});
  engine.advance(0.5, 0.0, kPeriod, kSubsteps, load);
  double deepest = 0.0;
  const seaforce::testing::AllocationCounter counter;
  for (int i = 1; i < 600; ++i) {
    engine.advance(0.5, i * kPeriod, kPeriod, kSubsteps, load);
    deepest = std::fmax(deepest, engine.state().theta_h);
  }
  EXPECT_EQ(counter.allocations(), 0u);
  EXPECT_GT(deepest, scenario.contact.position);  // it did hit the obstacle
}

// sim.engine = mujoco through SimulatedSea(scenario): the factory registered by this library.
TEST(MujocoPlantEngine, SimulatedSeaBuildsItFromTheScenario) {
  Scenario scenario;
  scenario.sim.engine = PlantEngineKind::kMujoco;
  SimulatedSea sea(scenario);
  EXPECT_NE(dynamic_cast<const MujocoPlantEngine*>(&sea.engine()), nullptr);
  scenario.sim.engine = PlantEngineKind::kBuiltin;
  EXPECT_NE(dynamic_cast<const BuiltinPlantEngine*>(&make_plant_engine(scenario).operator*()),
            nullptr);
  // The sensors run on MuJoCo's state: after a few periods of torque the encoders have moved.
  scenario.sim.engine = PlantEngineKind::kMujoco;
  SimulatedSea moving(scenario);
  for (int i = 0; i < 300; ++i) moving.step(0.5);
  const ControllerInput in = moving.measure();
  const double resolution = scenario.sensors.encoder_resolution_deg * kPi / 180.0;
  EXPECT_GT(moving.true_state().theta_m, 10.0 * resolution);
  EXPECT_NEAR(in.theta_m, moving.true_state().theta_m, resolution);
  EXPECT_NEAR(in.theta_h, moving.true_state().theta_h, resolution);
}

}  // namespace
}  // namespace seaforce
