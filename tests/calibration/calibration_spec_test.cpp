// A calibration spec is checked before any simulation: each error names the field of the spec,
// the value and what is allowed.

#include "seaforce/calibration/calibration_spec.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "seaforce/calibration/calibrator.hpp"
#include "seaforce/core/config_error.hpp"

namespace seaforce::testing {
namespace {

const std::filesystem::path kRepository(SEAFORCE_SOURCE_DIR);

CalibrationSpec valid_spec() {
  CalibrationSpec spec;
  spec.configs_dir = kRepository / "configs";
  spec.parameters = {{"plant.motor_friction", 0.0, 0.4}};
  CalibrationTarget held;
  held.id = "high_ila_rms";
  held.config = "sine_held.yaml";
  held.overrides = {"controller.kind=ila"};
  held.periods = 4;
  held.paper = 13.9e-3;
  CalibrationTarget step;
  step.id = "sm_reaching_0.5";
  step.config = "step.yaml";
  step.metric = TargetMetric::kSurfaceReachingTime;
  step.paper = 0.1;
  step.role = TargetRole::kPredict;
  spec.targets = {held, step};
  spec.budget = 8;
  return spec;
}

std::string message_of(const CalibrationSpec& spec) {
  try {
    const Calibrator calibrator(spec);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(CalibrationSpec, AValidSpecIsAccepted) { EXPECT_EQ(message_of(valid_spec()), "(accepted)"); }

TEST(CalibrationSpec, ABoundOutsideTheFieldsRangeNamesTheParameterAndTheRange) {
  CalibrationSpec spec = valid_spec();
  spec.parameters[0].upper = 200.0;
  const std::string m = message_of(spec);
  EXPECT_NE(m.find("parameters[0] (plant.motor_friction) bound 200"), std::string::npos) << m;
  EXPECT_NE(m.find("allowed [0, 100] Nm"), std::string::npos) << m;
}

TEST(CalibrationSpec, ACrossFieldRuleOfTheScenarioNarrowsTheBounds) {
  CalibrationSpec spec = valid_spec();
  spec.parameters = {{"sensors.acceleration_cutoff", 5.0, 2000.0}};  // above half of 3 kHz
  const std::string m = message_of(spec);
  EXPECT_NE(m.find("parameters[0] (sensors.acceleration_cutoff) bound 2000"), std::string::npos)
      << m;
  EXPECT_NE(m.find("sensors.acceleration_cutoff"), std::string::npos) << m;
}

TEST(CalibrationSpec, BoundsMustBeOrderedAndPositiveForALogSearch) {
  CalibrationSpec spec = valid_spec();
  spec.parameters[0] = {"plant.motor_friction", 0.3, 0.1};
  EXPECT_NE(message_of(spec).find("parameters[0].lower = 0.3, upper = 0.1: expected finite bounds "
                                  "with lower < upper [Nm]"),
            std::string::npos)
      << message_of(spec);
  spec.parameters[0] = {"plant.motor_friction", 0.0, 0.4};
  spec.parameters[0].log = true;
  EXPECT_NE(message_of(spec).find("parameters[0].lower = 0 with log: true: allowed (0, upper)"),
            std::string::npos)
      << message_of(spec);
}

TEST(CalibrationSpec, AStartOutsideTheBoundsIsRefused) {
  CalibrationSpec spec = valid_spec();
  spec.parameters[0] = {"plant.motor_friction", 0.1, 0.4};  // the shipped value is 0.05
  EXPECT_NE(message_of(spec).find("parameters[0].start = 0.05 is outside [0.1, 0.4] (the value in "
                                  "the first target's scenario: give start)"),
            std::string::npos)
      << message_of(spec);
}

TEST(CalibrationSpec, AnUnknownOrNonNumericFieldIsRefused) {
  CalibrationSpec spec = valid_spec();
  spec.parameters[0].path = "plant.motor_frition";
  EXPECT_NE(message_of(spec).find("did you mean 'plant.motor_friction'"), std::string::npos)
      << message_of(spec);
  spec.parameters[0].path = "human.schedule";
  EXPECT_NE(message_of(spec).find("parameters[0].path = human.schedule is of type enum: only "
                                  "number fields can be calibrated"),
            std::string::npos)
      << message_of(spec);
}

TEST(CalibrationSpec, AMetricMustBeDefinedForItsRun) {
  CalibrationSpec spec = valid_spec();
  spec.targets[0].config = "step.yaml";
  EXPECT_NE(message_of(spec).find("targets[0] (high_ila_rms).metric = rms_mean: needs a sine "
                                  "reference (the scenario's reference.kind is step)"),
            std::string::npos)
      << message_of(spec);
  spec = valid_spec();
  spec.targets[1].overrides = {"controller.kind=pid"};
  EXPECT_NE(message_of(spec).find("targets[1] (sm_reaching_0.5).metric = surface_reaching_time: "
                                  "controller.kind pid has no sliding variable w"),
            std::string::npos)
      << message_of(spec);
}

TEST(CalibrationSpec, TargetsNeedAFitRoleAPositiveScaleAndUniqueIds) {
  CalibrationSpec spec = valid_spec();
  spec.targets[0].role = TargetRole::kPredict;
  EXPECT_NE(message_of(spec).find("targets: none has role fit"), std::string::npos);
  spec = valid_spec();
  spec.targets[0].weight = 0.0;
  EXPECT_NE(message_of(spec).find("targets[0] (high_ila_rms).weight = 0: allowed (0, inf)"),
            std::string::npos)
      << message_of(spec);
  spec = valid_spec();
  spec.targets[1].id = spec.targets[0].id;
  EXPECT_NE(message_of(spec).find("targets[1] (high_ila_rms).id: given twice"), std::string::npos);
}

TEST(CalibrationSpec, TheBudgetMustHoldEveryStartAndTheSeedNeedsAStartToDraw) {
  CalibrationSpec spec = valid_spec();
  spec.budget = 3;
  EXPECT_NE(message_of(spec).find("budget = 3: allowed 4 or more (bobyqa needs 4 evaluations per "
                                  "start for 1 parameters, 1 start(s))"),
            std::string::npos)
      << message_of(spec);
  spec = valid_spec();
  spec.seed = 5;
  EXPECT_NE(message_of(spec).find("seed = 5: the seed only draws the starts after the first, and "
                                  "starts = 1"),
            std::string::npos)
      << message_of(spec);
}

std::filesystem::path write_spec(const std::string& name, const std::string& text) {
  const auto file = std::filesystem::temp_directory_path() / ("seaforce_calibration_" + name);
  std::ofstream(file) << text;
  return file;
}

TEST(CalibrationSpec, YamlKeysAreCheckedWithTheLine) {
  const auto file = write_spec("typo.yaml",
                               "parameters:\n"
                               "  - {path: plant.motor_friction, lower: 0, upper: 0.4}\n"
                               "targets:\n"
                               "  - id: a\n"
                               "    config: sine_held.yaml\n"
                               "    metric: rms_mean\n"
                               "    paper: 0.0139\n"
                               "    role: fit\n"
                               "    peroids: 4\n");
  try {
    (void)load_calibration_spec(file);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(file.string() + ":9: targets[0]: unknown key 'peroids' "
                                                         "(allowed: id, source,"),
              std::string::npos)
        << e.what();
  }
  const auto role = write_spec("role.yaml",
                               "parameters: []\ntargets:\n  - {id: a, config: x.yaml, metric: "
                               "rms_max, paper: 1, role: fit}\n");
  try {
    (void)load_calibration_spec(role);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(":3: targets[0] (a).metric = 'rms_max' is not a target "
                                         "metric: allowed rms_mean, max_mean, rms_std, max_std, "
                                         "surface_reaching_time"),
              std::string::npos)
        << e.what();
  }
}

TEST(CalibrationSpec, TheShippedPaperSpecLoadsAndPassesTheChecks) {
  const CalibrationSpec spec =
      load_calibration_spec(kRepository / "configs" / "calibration" / "paper.yaml");
  EXPECT_EQ(spec.configs_dir.lexically_normal(),
            (kRepository / "configs" / "calibration" / "..").lexically_normal());
  const Calibrator calibrator(spec);
  std::size_t fit = 0, predict = 0;
  for (const CalibrationTarget& t : calibrator.spec().targets) {
    (t.role == TargetRole::kFit ? fit : predict) += 1;
  }
  EXPECT_GE(fit, 6u);
  EXPECT_GE(predict, 6u);
}

}  // namespace
}  // namespace seaforce::testing
