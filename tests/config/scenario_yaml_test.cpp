#include "seaforce/config/scenario_yaml.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "seaforce/config/field_table.hpp"
#include "seaforce/config/scenario_builder.hpp"
#include "seaforce/core/config_error.hpp"
#include "support/law_parameters.hpp"

namespace seaforce {
namespace {

const std::filesystem::path kRepository = SEAFORCE_SOURCE_DIR;

void expect_same_fields(const Scenario& a, const Scenario& b) {
  ASSERT_EQ(a.controller.kind(), b.controller.kind());
  for (const FieldInfo& f : scenario_fields()) {
    if (field_applies(f, a)) EXPECT_EQ(f.get(a), f.get(b)) << f.path;
  }
}

// A scenario with every section away from its defaults, and text that needs quoting.
Scenario modified_scenario() {
  Scenario s;
  s.name = "modified: \"quoted\" # not a comment";
  s.description = "true";
  s.plant.spring_stiffness = 1.234567890123;
  s.plant.link_inertia = kMetalLoadInertia;
  s.human.schedule = HumanSchedule::kHeld;
  s.human.voluntary = VoluntaryKind::kRandom;
  s.human.voluntary_amplitude = 0.05;
  s.contact.enabled = true;
  s.contact.side = -1.0;
  s.sensors.velocity_estimator = VelocityEstimatorKind::kFiniteDifference;
  s.sensors.actuation_delay_samples = 3;
  s.reference.kind = ReferenceKind::kChirp;
  s.reference.frequency_end = 12.5;
  s.controller.set_kind(ControllerKind::kIlar);
  s.controller.nominal().spring_stiffness = 1.1;  // mismatch against the plant
  testing::ism(s.controller).lambda1 = 80.0;      // lambda2 stays auto
  testing::ism(s.controller).reinitialize = false;
  testing::ism(s.controller).resonator.gain = 0.3;
  s.sim.duration = 2.0;
  s.sim.integrator = PlantIntegrator::kExact;
  s.sim.mujoco_model = "";
  s.sim.seed = 18446744073709551615ull;
  return s;
}

TEST(ScenarioYaml, DefaultsRoundTripFieldByField) {
  const Scenario defaults;
  const Scenario loaded = load_scenario_string(to_yaml(defaults), "defaults.yaml");
  expect_same_fields(defaults, loaded);
  EXPECT_TRUE(std::isnan(testing::ism(loaded.controller).lambda1));
}

TEST(ScenarioYaml, ModifiedScenarioRoundTripsFieldByField) {
  const Scenario s = modified_scenario();
  ASSERT_EQ(s.validate(), std::nullopt);
  const Scenario loaded = load_scenario_string(to_yaml(s), "modified.yaml");
  expect_same_fields(s, loaded);
  EXPECT_EQ(loaded.name, s.name);
  EXPECT_EQ(loaded.controller.nominal().spring_stiffness, 1.1);
  EXPECT_EQ(loaded.plant.spring_stiffness, 1.234567890123);
  EXPECT_TRUE(std::isnan(testing::ism(loaded.controller).lambda2));
}

TEST(ScenarioYaml, WrittenYamlCarriesUnitsAsComments) {
  const std::string yaml = to_yaml(Scenario{});
  EXPECT_NE(yaml.find("  spring_stiffness: 1.04"), std::string::npos);
  EXPECT_NE(yaml.find("# [Nm/rad] spring stiffness k"), std::string::npos);
  EXPECT_NE(yaml.find("\ncontroller:\n  kind: ila"), std::string::npos);
  EXPECT_NE(yaml.find("  nominal:\n    spring_stiffness: 1.04"), std::string::npos);
}

// PyYAML (YAML 1.1) reads "1e-04" as a string; the written form must be a float to it as well.
TEST(ScenarioYaml, ExponentsAreWrittenWithAMantissaDot) {
  Scenario s;
  s.plant.motor_viscous_friction = 2.0e-4;
  s.plant.spring_stiffness = 1.0e6;
  s.sim.integrator = PlantIntegrator::kExact;  // RK4 cannot follow this spring (plant_stability)
  const std::string yaml = to_yaml(s);
  EXPECT_NE(yaml.find("motor_viscous_friction: 2.0e-04 "), std::string::npos);
  EXPECT_NE(yaml.find("spring_stiffness: 1.0e+06 "), std::string::npos);
  const Scenario back = load_scenario_string(yaml, "exponents.yaml");
  EXPECT_EQ(back.plant.motor_viscous_friction, 2.0e-4);
  EXPECT_EQ(back.plant.spring_stiffness, 1.0e6);
}

TEST(ScenarioYaml, UnsetFieldsKeepTheirDefaults) {
  const Scenario s = load_scenario_string("reference:\n  amplitude: 0.5\n", "partial.yaml");
  EXPECT_EQ(s.reference.amplitude, 0.5);
  Scenario expected;
  expected.reference.amplitude = 0.5;
  expect_same_fields(expected, s);
}

TEST(ScenarioYaml, NominalModelFollowsThePlantUnlessSet) {
  const Scenario follows = load_scenario_string(
      "plant:\n  spring_stiffness: 2.0\n  link_inertia: 0.0039\n  torque_constant: 0.5\n",
      "plant_only.yaml");
  EXPECT_EQ(follows.controller.nominal().spring_stiffness, 2.0);
  EXPECT_EQ(follows.controller.nominal().link_inertia, 0.0039);
  EXPECT_EQ(follows.controller.nominal().torque_constant, 0.5);
  EXPECT_EQ(follows.controller.nominal().motor_inertia, follows.plant.motor_inertia);

  const Scenario mismatch = load_scenario_string(
      "plant:\n  spring_stiffness: 2.0\ncontroller:\n  nominal:\n    spring_stiffness: 1.9\n",
      "mismatch.yaml");
  EXPECT_EQ(mismatch.plant.spring_stiffness, 2.0);
  EXPECT_EQ(mismatch.controller.nominal().spring_stiffness, 1.9);
}

TEST(ScenarioYaml, OverridesComeBeforeTheNominalRule) {
  ScenarioBuilder b;
  b.merge_yaml("sim:\n  duration: 2.0\n", "base.yaml");
  b.apply_override("plant.motor_inertia=0.0005");
  const Scenario s = b.build();
  EXPECT_EQ(s.controller.nominal().motor_inertia, 0.0005);
  EXPECT_TRUE(b.is_set("plant.motor_inertia"));
  EXPECT_FALSE(b.is_set("controller.nominal.motor_inertia"));
  EXPECT_EQ(b.origin("sim.duration"), "base.yaml:2");
  EXPECT_EQ(b.origin("plant.motor_inertia"), "--set 'plant.motor_inertia=0.0005'");
}

TEST(ScenarioYaml, ApplyOverrideSetsEachType) {
  Scenario s;
  apply_override(s, "plant.spring_stiffness=2");
  apply_override(s, "controller.lambda1 = 90");
  apply_override(s, "controller.lambda2=auto");
  apply_override(s, "sensors.actuation_delay_samples=2");
  apply_override(s, "sim.seed=42");
  apply_override(s, "contact.enabled=true");
  apply_override(s, "controller.kind=stw");
  apply_override(s, "description=a=b");  // only the first '=' separates
  EXPECT_EQ(s.plant.spring_stiffness, 2.0);
  EXPECT_EQ(s.controller.nominal().spring_stiffness, 1.04);  // s is taken as a whole
  // lambda1 was set on ILA, so the switch to STW keeps it (docs/configuration.md).
  EXPECT_EQ(testing::stw(s.controller).lambda1, 90.0);
  EXPECT_TRUE(std::isnan(testing::stw(s.controller).lambda2));
  EXPECT_EQ(s.sensors.actuation_delay_samples, 2);
  EXPECT_EQ(s.sim.seed, 42u);
  EXPECT_TRUE(s.contact.enabled);
  EXPECT_EQ(s.controller.kind(), ControllerKind::kStw);
  EXPECT_EQ(s.description, "a=b");
}

TEST(ScenarioYaml, LoadScenarioAppliesOverridesInOrder) {
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / "seaforce_config_test_overrides.yaml";
  {
    std::FILE* out = std::fopen(file.c_str(), "w");
    ASSERT_NE(out, nullptr);
    std::fputs("controller:\n  switching_gain: 0.3\n", out);
    std::fclose(out);
  }
  const std::vector<std::string> overrides = {"controller.switching_gain=0.4",
                                              "controller.switching_gain=0.6"};
  const Scenario s = load_scenario(file, overrides);
  EXPECT_EQ(testing::ism(s.controller).switching_gain, 0.6);
  std::filesystem::remove(file);
}

TEST(ScenarioYaml, BuilderFromABaseKeepsItsNominalModel) {
  Scenario base;
  base.controller.nominal().spring_stiffness = 0.9;
  ScenarioBuilder b(base);
  b.apply_override("plant.spring_stiffness=1.5");
  EXPECT_EQ(b.build().controller.nominal().spring_stiffness, 0.9);
}

TEST(ScenarioYaml, YamlSpellingsOfNumbersAndBooleans) {
  const Scenario s = load_scenario_string(
      "plant:\n  motor_friction: 1e-1\n  spring_damping: .5\n  motor_inertia: 4.1E-4\n"
      "contact:\n  enabled: True\n",
      "spellings.yaml");
  EXPECT_EQ(s.plant.motor_friction, 0.1);
  EXPECT_EQ(s.plant.spring_damping, 0.5);
  EXPECT_EQ(s.plant.motor_inertia, 4.1e-4);
  EXPECT_TRUE(s.contact.enabled);
}

TEST(ScenarioYaml, EmptyMapTakesEveryDefault) {
  expect_same_fields(load_scenario_string("{}", "empty_map.yaml"), Scenario{});
}

// The shipped scenario files are the loader's first users: every one must load.
TEST(ScenarioYaml, ShippedConfigsLoad) {
  const std::filesystem::path dir = kRepository / "configs";
  ASSERT_TRUE(std::filesystem::is_directory(dir)) << dir;
  int loaded = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().string());
    EXPECT_NO_THROW({
      const Scenario s = load_scenario(entry.path());
      EXPECT_FALSE(s.name.empty());
    });
    ++loaded;
  }
  EXPECT_GT(loaded, 0);
}

}  // namespace
}  // namespace seaforce
