// Every way a configuration can be wrong is rejected with a message that names the source, the
// line (for files) and the field, so that the author of a file can fix it from the message alone.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "seaforce/config/scenario_builder.hpp"
#include "seaforce/config/scenario_yaml.hpp"
#include "seaforce/core/config_error.hpp"
#include "seaforce/core/field_values.hpp"

namespace seaforce {
namespace {

struct BadConfig {
  const char* name;  ///< test name
  const char* yaml;  ///< file contents (nullptr: none, only the overrides)
  std::vector<const char*> overrides;
  const char* location;  ///< the message starts with this ("bad.yaml:3", "--set 'k=v'")
  std::vector<const char*> mentions;  ///< the message contains each of these
};

void PrintTo(const BadConfig& c, std::ostream* os) { *os << c.name; }

std::string rejection(const BadConfig& c) {
  try {
    ScenarioBuilder b;
    if (c.yaml != nullptr) b.merge_yaml(c.yaml, "bad.yaml");
    for (const char* o : c.overrides) b.apply_override(o);
    (void)b.build();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return {};
}

class BadConfigTest : public ::testing::TestWithParam<BadConfig> {};

TEST_P(BadConfigTest, IsRejectedNamingTheLocationAndTheField) {
  const BadConfig& c = GetParam();
  const std::string message = rejection(c);
  ASSERT_FALSE(message.empty()) << "accepted";
  EXPECT_EQ(message.rfind(std::string(c.location) + ": ", 0), 0u) << message;
  for (const char* m : c.mentions) EXPECT_NE(message.find(m), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << "one line: " << message;
}

const BadConfig kBadConfigs[] = {
    // Keys.
    {"UnknownKeySuggestsClosest",
     "plant:\n  spring_stifness: 1.0\n",
     {},
     "bad.yaml:2",
     {"unknown key 'plant.spring_stifness'", "did you mean 'plant.spring_stiffness'?"}},
    {"MisspelledSection",
     "plnat:\n  spring_stiffness: 1.0\n",
     {},
     "bad.yaml:1",
     {"unknown key 'plnat'", "did you mean 'plant'?"}},
    {"FieldInTheWrongSection",
     "plant:\n  switching_gain: 0.5\n",
     {},
     "bad.yaml:2",
     {"unknown key 'plant.switching_gain'", "did you mean 'controller.switching_gain'?"}},
    {"MisspelledNestedSection",
     "controller:\n  resonater:\n    frequency: 4\n",
     {},
     "bad.yaml:2",
     {"unknown key 'controller.resonater'", "did you mean 'controller.resonator'?"}},
    {"FieldOutsideItsSection",
     "plant:\nspring_stiffness: 1.0\n",
     {},
     "bad.yaml:1",
     {"plant is a section", "got nothing"}},
    {"KeyNothingLikeAnyName",
     "sim:\n  zzzzzzzzzzzz: 1\n",
     {},
     "bad.yaml:2",
     {"unknown key 'sim.zzzzzzzzzzzz'", "sim has: duration"}},
    {"DuplicateKey",
     "plant:\n  spring_stiffness: 1.0\n  motor_friction: 0.1\n"
     "  spring_stiffness: 2.0\n",
     {},
     "bad.yaml:4",
     {"duplicate key 'plant.spring_stiffness'", "first set at line 2"}},
    {"DuplicateSection",
     "plant:\n  spring_stiffness: 1.0\nplant:\n  motor_friction: 0.1\n",
     {},
     "bad.yaml:3",
     {"duplicate key 'plant'", "line 1"}},
    {"SameFieldNestedThenDotted",
     "plant:\n  spring_stiffness: 1\nplant.spring_stiffness: 5\n",
     {},
     "bad.yaml:3",
     {"duplicate field 'plant.spring_stiffness'", "first set at line 2"}},
    {"SameFieldDottedThenNested",
     "controller.nominal.motor_inertia: 0.001\ncontroller:\n  nominal:\n"
     "    motor_inertia: 0.002\n",
     {},
     "bad.yaml:4",
     {"duplicate field 'controller.nominal.motor_inertia'", "first set at line 1"}},
    {"SameFieldInADottedSection",
     "controller:\n  kind: ilar\n  resonator:\n    gain: 0.1\ncontroller.resonator:\n  gain: 0.2\n",
     {},
     "bad.yaml:6",
     {"duplicate field 'controller.resonator.gain'", "first set at line 4"}},
    {"ComplexKey",
     "plant:\n  ? [a, b]\n  : 1\n",
     {},
     "bad.yaml:2",
     {"a key must be a plain name", "plant"}},
    // Types.
    {"StringWhereNumber",
     "plant:\n  spring_stiffness: stiff\n",
     {},
     "bad.yaml:2",
     {"plant.spring_stiffness = 'stiff' is not a number", "[Nm/rad]"}},
    {"QuotedNumber",
     "controller:\n  switching_gain: \"0.5\"\n",
     {},
     "bad.yaml:2",
     {"controller.switching_gain = '0.5' is text", "without quotes"}},
    {"QuotedBoolean",
     "controller:\n  reinitialize: \"true\"\n",
     {},
     "bad.yaml:2",
     {"controller.reinitialize = 'true' is text", "expected true or false"}},
    {"TaggedValue",
     "plant:\n  spring_stiffness: !!str 1.0\n",
     {},
     "bad.yaml:2",
     {"plant.spring_stiffness has the YAML tag 'tag:yaml.org,2002:str'"}},
    {"NumberWithTrailingText",
     "reference:\n  frequency: 4Hz\n",
     {},
     "bad.yaml:2",
     {"reference.frequency = '4Hz' is not a number"}},
    {"DecimalComma",
     "reference:\n  amplitude: 0,2\n",
     {},
     "bad.yaml:2",
     {"reference.amplitude = '0,2' is not a number"}},
    {"MapWhereScalar",
     "plant:\n  spring_stiffness: {value: 1}\n",
     {},
     "bad.yaml:2",
     {"plant.spring_stiffness", "got a map"}},
    {"ListWhereScalar",
     "reference:\n  amplitude: [0.1, 0.2]\n",
     {},
     "bad.yaml:2",
     {"reference.amplitude", "got a list"}},
    {"ScalarWhereSection",
     "plant: 3\n",
     {},
     "bad.yaml:1",
     {"plant is a section", "spring_stiffness", "got the value '3'"}},
    {"EmptyValue",
     "sim:\n  duration:\n",
     {},
     "bad.yaml:2",
     {"sim.duration has no value", "expected a number [s]"}},
    {"NotANumber",
     "plant:\n  motor_inertia: .nan\n",
     {},
     "bad.yaml:2",
     {"plant.motor_inertia = '.nan' is not finite"}},
    {"Infinity",
     "controller:\n  torque_limit: .inf\n",
     {},
     "bad.yaml:2",
     {"controller.torque_limit = '.inf' is not finite"}},
    {"NegativeInfinity",
     "human:\n  stiffness: -.Inf\n",
     {},
     "bad.yaml:2",
     {"human.stiffness = '-.Inf' is not finite"}},
    {"FractionalInteger",
     "sim:\n  plant_substeps: 2.5\n",
     {},
     "bad.yaml:2",
     {"sim.plant_substeps = '2.5' is not an integer"}},
    {"IntegerOverflow",
     "sensors:\n  actuation_delay_samples: 99999999999\n",
     {},
     "bad.yaml:2",
     {"sensors.actuation_delay_samples", "too large"}},
    {"NegativeSeed",
     "sim:\n  seed: -1\n",
     {},
     "bad.yaml:2",
     {"sim.seed = '-1' is not a non-negative integer"}},
    {"YesIsNotABoolean",
     "contact:\n  enabled: yes\n",
     {},
     "bad.yaml:2",
     {"contact.enabled = 'yes' is not a boolean", "true or false"}},
    {"UnknownAutoSpelling",
     "controller:\n  lambda1: automatic\n",
     {},
     "bad.yaml:2",
     {"controller.lambda1 = 'automatic'", "or auto"}},
    // Enums.
    {"UnknownReferenceKind",
     "reference:\n  kind: sinus\n",
     {},
     "bad.yaml:2",
     {"reference.kind = 'sinus' is not allowed", "sine, step, square, chirp, zero",
      "did you mean 'sine'?"}},
    {"UnknownControllerKind",
     "controller:\n  kind: smc\n",
     {},
     "bad.yaml:2",
     {"controller.kind = 'smc'", "sm, ism, ila, ilar, stw, pid, pd, adaptive"}},
    {"UppercaseEnum",
     "sim:\n  integrator: RK4\n",
     {},
     "bad.yaml:2",
     {"sim.integrator = 'RK4'", "rk4, exact", "did you mean 'rk4'?"}},
    {"UnknownVelocityEstimator",
     "sensors:\n  velocity_estimator: pulse\n",
     {},
     "bad.yaml:2",
     {"sensors.velocity_estimator", "pulse_timing, finite_difference"}},
    {"UnknownSchedule",
     "human:\n  schedule: release\n",
     {},
     "bad.yaml:2",
     {"human.schedule = 'release'", "hold_release, held, free"}},
    // Ranges and consistency (Scenario::validate()), reported at the line that set the value.
    {"NegativeStiffness",
     "name: x\nplant:\n  spring_stiffness: -1\n",
     {},
     "bad.yaml:3",
     {"plant.spring_stiffness = -1 is out of range: allowed (0, 1e+06] Nm/rad"}},
    {"ZeroSubsteps",
     "sim:\n  plant_substeps: 0\n",
     {},
     "bad.yaml:2",
     {"sim.plant_substeps = 0 is out of range: allowed [1, 1000]"}},
    {"ReleaseTimePastTheEnd",
     "human:\n  release_time: 5.0\nsim:\n  duration: 3.0\n",
     {},
     "bad.yaml:2",
     {"human.release_time = 5", "sim.duration"}},
    {"ReleaseTimeDefaultPastAShortRun",
     "sim:\n  duration: 1.0\n",
     {},
     "bad.yaml",
     {"human.release_time = 1.4", "is not set", "default"}},
    {"SwitchingGainTooLarge",
     "controller:\n  switching_gain: 1000\n",
     {},
     "bad.yaml:2",
     {"controller.switching_gain = 1000 is out of range: allowed [0, 100] Nm"}},
    {"NegativeLambda",
     "controller:\n  lambda2: -5\n",
     {},
     "bad.yaml:2",
     {"controller.lambda2 = -5 is out of range"}},
    {"ContactSideNotPlusMinusOne",
     "contact:\n  side: 0.5\n",
     {},
     "bad.yaml:2",
     {"contact.side", "0.5"}},
    {"CutoffAboveNyquist",
     "sim:\n  control_rate: 800\n",
     {},
     "bad.yaml",
     {"sensors.velocity_cutoff", "Nyquist"}},
    {"NominalFollowingAnInvalidPlant",
     "plant:\n  motor_inertia: 0\n",
     {},
     "bad.yaml:2",
     {"plant.motor_inertia = 0 is out of range"}},
    // Documents.
    {"ListAsRoot",
     "- plant\n- sim\n",
     {},
     "bad.yaml:1",
     {"the top level must be a map of sections", "plant", "got a list"}},
    {"ScalarAsRoot",
     "hello\n",
     {},
     "bad.yaml:1",
     {"the top level must be a map", "got the value 'hello'"}},
    {"EmptyFile", "", {}, "bad.yaml", {"empty"}},
    {"OnlyComments", "# nothing here\n", {}, "bad.yaml", {"empty"}},
    {"MalformedYaml",
     "plant:\n  spring_stiffness: [1.0\nsim:\n  duration: 1\n",
     {},
     "bad.yaml:3",
     {"malformed YAML"}},
    {"BadIndentation",
     "plant:\n  spring_stiffness: 1.0\n   motor_friction: 0.1\n",
     {},
     "bad.yaml:3",
     {"malformed YAML"}},
    {"TwoDocuments",
     "plant:\n  spring_stiffness: 1.0\n---\nsim:\n  duration: 1\n",
     {},
     "bad.yaml:4",
     {"second YAML document"}},
    // yaml-cpp 0.7's LoadAll() loops for ever on these, allocating without bound.
    {"LoneComma", ",\n", {}, "bad.yaml:1", {"malformed YAML"}},
    {"CommaAfterTheMap", "plant: {}\n,\n", {}, "bad.yaml:2", {"malformed YAML"}},
    // Overrides.
    {"OverrideWithoutEquals",
     nullptr,
     {"controller.switching_gain"},
     "--set 'controller.switching_gain'",
     {"expected dotted.key=value"}},
    {"OverrideWithEmptyKey", nullptr, {"=3"}, "--set '=3'", {"key before '=' is empty"}},
    {"OverrideOfUnknownPath",
     nullptr,
     {"plant.spring_stifness=2"},
     "--set 'plant.spring_stifness=2'",
     {"unknown key 'plant.spring_stifness'", "did you mean 'plant.spring_stiffness'?"}},
    {"OverrideOfASection",
     nullptr,
     {"plant=3"},
     "--set 'plant=3'",
     {"'plant' is a section", "plant.spring_stiffness"}},
    {"OverrideWithWrongType",
     nullptr,
     {"sim.duration=long"},
     "--set 'sim.duration=long'",
     {"sim.duration = 'long' is not a number"}},
    {"OverrideWithEmptyValue",
     nullptr,
     {"sim.duration="},
     "--set 'sim.duration='",
     {"sim.duration = '' is empty"}},
    // Values derived from `auto` name what they were derived from and where that was set.
    {"DerivedLambda1FromATinyMotorInertia",
     nullptr,
     {"plant.motor_inertia=1e-12"},
     "--set 'plant.motor_inertia=1e-12'",
     {"controller.lambda1 = 2039607.8054371139 is out of range: allowed (0, 1e+05] rad/s",
      "controller.lambda1 was derived (auto)",
      "controller.nominal.motor_inertia = 1.0e-12 (follows plant.motor_inertia, from --set "
      "'plant.motor_inertia=1e-12')",
      "controller.nominal.spring_stiffness = 1.04 (follows plant.spring_stiffness, the built-in "
      "default)"}},
    {"DerivedLambda1FromAFileValue",
     "plant:\n  spring_stiffness: 1\ncontroller:\n  nominal:\n    motor_inertia: 1e-12\n",
     {},
     "bad.yaml:5",
     {"controller.lambda1 = 2e+06 is out of range", "controller.lambda1 was derived (auto)",
      "controller.nominal.motor_inertia = 1.0e-12 (from bad.yaml:5)",
      "controller.nominal.spring_stiffness = 1 (follows plant.spring_stiffness, from bad.yaml:2)"}},
    {"DerivedLambda1FromAnExplicitLambda2",
     "controller:\n  lambda2: 1e10\n",
     {},
     "bad.yaml:2",
     {"controller.lambda1 = 2e+05 is out of range",
      "derived (auto) as 2 sqrt(lambda2) from controller.lambda2 = 1e+10 (from bad.yaml:2)"}},
    {"DerivedLambda2",
     nullptr,
     {"controller.lambda1=100", "controller.nominal.motor_inertia=1e-12"},
     "--set 'controller.nominal.motor_inertia=1e-12'",
     {"controller.lambda2 = 1.04e+12 is out of range",
      "controller.lambda2 was derived (auto) as k/J_m",
      "controller.nominal.motor_inertia = 1.0e-12 (from --set "
      "'controller.nominal.motor_inertia=1e-12')"}},
    {"OverrideOutOfRange",
     "sim:\n  duration: 2\n",
     {"sim.duration=-2"},
     "--set 'sim.duration=-2'",
     {"sim.duration = -2 is out of range"}},
    // A setting the chosen engine never reads.
    {"MujocoModelWithTheBuiltinEngine",
     "sim:\n  engine: builtin\n  mujoco_model: sea_metal.xml\n",
     {},
     "bad.yaml:3",
     {"sim.mujoco_model = \"sea_metal.xml\" is read only by sim.engine = mujoco"}},
    {"MujocoFlagWithTheBuiltinEngine",
     nullptr,
     {"sim.mujoco_use_model_parameters=true"},
     "--set 'sim.mujoco_use_model_parameters=true'",
     {"sim.mujoco_use_model_parameters = true is read only by sim.engine = mujoco"}},
    {"BuiltinIntegratorWithMujoco",
     "sim:\n  engine: mujoco\n  integrator: exact_events\n",
     {},
     "bad.yaml:3",
     {"sim.integrator = exact_events is the builtin engine's integrator"}},
};

std::string case_name(const ::testing::TestParamInfo<BadConfig>& param) { return param.param.name; }
INSTANTIATE_TEST_SUITE_P(All, BadConfigTest, ::testing::ValuesIn(kBadConfigs), case_name);

TEST(BadConfigFile, MissingFileIsNamed) {
  try {
    (void)load_scenario("/nonexistent/seaforce/x.yaml");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(),
                 "/nonexistent/seaforce/x.yaml: cannot read the configuration: No such file or "
                 "directory");
  }
}

TEST(BadConfigFile, DirectoryIsNotAFile) {
  const auto dir = std::filesystem::temp_directory_path();
  try {
    (void)load_scenario(dir);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("it is a directory"), std::string::npos) << e.what();
  }
}

TEST(BadConfigFile, DerivedGainsAreCheckedOnlyForTheControllersThatUseThem) {
  // lambda1 = auto derived from a tiny motor inertia is out of range. The sliding-mode laws use
  // it; PID and PD have no sliding surface, and nothing uses it there. (The exact integrator
  // follows such a stiff plant, RK4 would not; the adaptive law is refused for this plant on its
  // own account: its tracking bandwidth is far below sqrt(k/Jm).)
  auto builds = [](const std::string& kind) {
    ScenarioBuilder b;
    b.apply_override("controller.kind=" + kind);
    b.apply_override("plant.motor_inertia=1e-12");
    b.apply_override("sim.integrator=exact");
    try {
      (void)b.build();
      return true;
    } catch (const ConfigError&) {
      return false;
    }
  };
  for (const char* kind : {"sm", "ism", "ila", "ilar", "stw"}) EXPECT_FALSE(builds(kind)) << kind;
  for (const char* kind : {"pid", "pd"}) EXPECT_TRUE(builds(kind)) << kind;
}

TEST(BadConfigFile, AQuotedAutoIsAuto) {
  // Python can only write auto as a str; the YAML loader takes the same text the same way.
  const Scenario s = load_scenario_string("controller:\n  lambda1: \"auto\"\n", "q.yaml");
  EXPECT_TRUE(std::isnan(*find_number(s.controller, "lambda1")));
}

TEST(BadConfigFile, LineNumbersReferToTheFile) {
  const auto file = std::filesystem::temp_directory_path() / "seaforce_bad_config_line.yaml";
  std::ofstream(file) << "# a comment\nname: x\n\ncontroller:\n  kind: ila\n  switching_gain: -3\n";
  try {
    (void)load_scenario(file);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(file.string() + ":6: controller.switching_gain = -3", 0),
              0u)
        << e.what();
  }
  std::filesystem::remove(file);
}

TEST(BadConfigFile, ApplyOverrideOnAScenarioRejectsBadInput) {
  Scenario s;
  EXPECT_THROW(apply_override(s, "plant.spring_stiffness"), ConfigError);
  EXPECT_THROW(apply_override(s, "plant.nope=1"), ConfigError);
  EXPECT_THROW(apply_override(s, "plant.spring_stiffness=x"), ConfigError);
  EXPECT_EQ(s.plant.spring_stiffness, 1.04);  // untouched by the failures
}

}  // namespace
}  // namespace seaforce
