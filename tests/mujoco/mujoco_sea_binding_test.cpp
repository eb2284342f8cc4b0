// Resolving the SEA in an MJCF: coordinates, signs, spring element, human body, and the
// ConfigErrors that name the offending field.

#include "seaforce/mujoco/mujoco_sea_binding.hpp"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <string>

#include "engine_runs.hpp"
#include "seaforce/core/config_error.hpp"
#include "seaforce/mujoco/mujoco_model.hpp"

namespace seaforce {
namespace {

const std::string kRelativeModel = testing::test_file("models/sea_relative.xml");

struct Loaded {
  MjModelPtr model;
  MjDataPtr data;
};

Loaded load(const std::string& file) {
  Loaded out;
  out.model = load_mjcf(resolve_mjcf_path(file, "sim.mujoco_model"), "sim.mujoco_model");
  out.data = make_data(*out.model);
  return out;
}

SimulationParameters exoskeleton_names() {
  SimulationParameters sim;
  sim.mujoco_model = "exoskeleton_knee.xml";
  sim.mujoco_motor_joint = "knee_motor";
  sim.mujoco_link_joint = "knee_spring";
  sim.mujoco_spring = "knee_spring";
  sim.mujoco_human_body = "shank_cuff";
  sim.mujoco_obstacle_geom = "";
  return sim;
}

SimulationParameters relative_names() {
  SimulationParameters sim;
  sim.mujoco_motor_joint = "rotor";
  sim.mujoco_link_joint = "deflection";
  sim.mujoco_spring = "deflection";
  sim.mujoco_human_body = "grip";
  return sim;
}

// The message of the ConfigError that binding throws, or "" when it does not throw.
std::string binding_error(const std::string& file, const SimulationParameters& sim) {
  Loaded l = load(file);
  try {
    (void)bind_sea(*l.model, *l.data, sim, file);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(MujocoSeaBinding, ShippedModelUsesAbsoluteCoordinatesAndATendonSpring) {
  Loaded l = load("sea_wood.xml");
  const MujocoSeaBinding b = bind_sea(*l.model, *l.data, SimulationParameters{}, "sea_wood.xml");
  EXPECT_FALSE(b.link_on_rotor);
  EXPECT_EQ(b.link_sign, 1.0);
  EXPECT_EQ(b.spring_kind, MujocoSpringKind::kTendon);
  EXPECT_EQ(b.spring_coefficient, 1.0);
  EXPECT_EQ(b.human_body, mj_name2id(l.model.get(), mjOBJ_BODY, "hand"));
  EXPECT_EQ(b.obstacle_geom, mj_name2id(l.model.get(), mjOBJ_GEOM, "obstacle"));
  EXPECT_DOUBLE_EQ(b.spring_torque(*l.model, {0.1, 0.0, -0.05, 0.0}), 1.040 * 0.15);
}

TEST(MujocoSeaBinding, ExoskeletonUsesRelativeCoordinatesAndAJointSpring) {
  Loaded l = load("exoskeleton_knee.xml");
  const MujocoSeaBinding b =
      bind_sea(*l.model, *l.data, exoskeleton_names(), "exoskeleton_knee.xml");
  EXPECT_TRUE(b.link_on_rotor);
  EXPECT_EQ(b.link_sign, 1.0);
  EXPECT_EQ(b.spring_kind, MujocoSpringKind::kJoint);
  // L = q_spring = theta_h - theta_m = -(theta_m - theta_h).
  EXPECT_EQ(b.spring_coefficient, -1.0);
  EXPECT_EQ(b.obstacle_geom, -1);
  EXPECT_DOUBLE_EQ(b.spring_torque(*l.model, {0.02, 0.0, 0.0, 0.0}), 100.0 * 0.02);

  const MujocoInertias inertias = effective_inertias(*l.model, *l.data, b);
  EXPECT_NEAR(inertias.motor, 0.001 + 0.0099, 1e-12);
  EXPECT_NEAR(inertias.link, 0.045 + 3.2 * 0.24 * 0.24 + 1e-6 * 0.24 * 0.24, 1e-12);
  EXPECT_NEAR(inertias.coupling, 0.0, 1e-12);
}

TEST(MujocoSeaBinding, StateRoundTripsThroughRelativeCoordinates) {
  Loaded l = load(kRelativeModel);
  const MujocoSeaBinding b = bind_sea(*l.model, *l.data, relative_names(), kRelativeModel);
  const SeaState s{0.3, -1.5, 0.2, 2.5};
  b.set_state(*l.data, s);
  // q_rotor = theta_m; q_deflection = theta_h - theta_m (both axes point down: s = +1).
  EXPECT_DOUBLE_EQ(l.data->qpos[0], 0.3);
  EXPECT_NEAR(l.data->qpos[1], -0.1, 1e-15);
  EXPECT_DOUBLE_EQ(l.data->qvel[1], 4.0);
  const SeaState back = b.state(*l.data);
  EXPECT_DOUBLE_EQ(back.theta_m, s.theta_m);
  EXPECT_DOUBLE_EQ(back.omega_m, s.omega_m);
  EXPECT_NEAR(back.theta_h, s.theta_h, 1e-15);
  EXPECT_DOUBLE_EQ(back.omega_h, s.omega_h);
}

TEST(MujocoSeaBinding, RelativeInertiasAddArmatureAndTheOffAxisBodies) {
  Loaded l = load(kRelativeModel);
  const MujocoSeaBinding b = bind_sea(*l.model, *l.data, relative_names(), kRelativeModel);
  const MujocoInertias inertias = effective_inertias(*l.model, *l.data, b);
  EXPECT_NEAR(inertias.motor, 0.0002 + 0.0001, 1e-15);
  // arm: Izz 1e-4 + 0.05 (0.03^2 + 0.01^2); grip: 1e-7 + 1e-3 (0.06^2 + 0.02^2).
  EXPECT_NEAR(inertias.link, 1e-4 + 0.05 * 1e-3 + 1e-7 + 1e-3 * 0.004, 1e-15);
}

TEST(MujocoSeaBinding, UnknownNamesAreRejectedNamingTheField) {
  SimulationParameters sim;
  sim.mujoco_motor_joint = "rotor_typo";
  EXPECT_NE(binding_error("sea_wood.xml", sim).find("sim.mujoco_motor_joint = 'rotor_typo'"),
            std::string::npos);
  sim = {};
  sim.mujoco_link_joint = "";
  EXPECT_NE(binding_error("sea_wood.xml", sim).find("sim.mujoco_link_joint = ''"),
            std::string::npos);
  sim = {};
  sim.mujoco_spring = "coil";
  EXPECT_NE(binding_error("sea_wood.xml", sim).find("sim.mujoco_spring = 'coil'"),
            std::string::npos);
  sim = {};
  sim.mujoco_human_body = "wrist";
  EXPECT_NE(binding_error("sea_wood.xml", sim).find("sim.mujoco_human_body = 'wrist'"),
            std::string::npos);
}

TEST(MujocoSeaBinding, ElementsThatAreNotAnSeaAreRejected) {
  SimulationParameters sim;
  sim.mujoco_link_joint = "motor";  // the same hinge twice
  EXPECT_NE(binding_error("sea_wood.xml", sim).find("sim.mujoco_link_joint"), std::string::npos);

  sim = {};
  sim.mujoco_spring = "link";  // a hinge on the world: its angle is theta_h, not the twist
  EXPECT_NE(binding_error("sea_wood.xml", sim).find("not proportional to theta_m - theta_h"),
            std::string::npos);

  sim = {};
  sim.mujoco_human_body = "rotor";  // moves with the motor, not the link
  EXPECT_NE(binding_error("sea_wood.xml", sim).find("is not welded to the link body"),
            std::string::npos);

  SimulationParameters exo = exoskeleton_names();
  exo.mujoco_motor_joint = "knee_spring";  // the rotor would hang on the link
  exo.mujoco_link_joint = "knee_motor";
  EXPECT_NE(binding_error("exoskeleton_knee.xml", exo).find("sim.mujoco_motor_joint"),
            std::string::npos);
}

TEST(MujocoSeaBinding, MissingFileIsAConfigErrorNamingTheField) {
  try {
    (void)resolve_mjcf_path("no_such_model.xml", "sim.mujoco_model");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("sim.mujoco_model = 'no_such_model.xml'"),
              std::string::npos);
  }
  EXPECT_NE(resolve_mjcf_path("", "sim.mujoco_model").find("sea_wood.xml"), std::string::npos);
}

TEST(MujocoSeaBinding, MalformedMjcfIsAConfigErrorWithMujocosMessage) {
  try {
    (void)load_mjcf(testing::test_file("engine_runs.hpp"), "sim.mujoco_model");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("MuJoCo cannot load it"), std::string::npos);
  }
}

}  // namespace
}  // namespace seaforce
